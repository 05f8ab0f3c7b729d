// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_PAIR_SAMPLES_H
#define CGAL_SYMMETRY_DETECTION_PAIR_SAMPLES_H

#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/internal/progress.h>
#include <CGAL/Symmetry_detection/internal/random.h>
#include <CGAL/Symmetry_detection/internal/point_grid.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <CGAL/assertions.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief A candidate transformation proposed by a pair of samples.
*/
struct Transformation
{
  /// the candidate symmetry acting on the input (4x4, homogeneous): it maps
  /// sample `source` onto sample `target`. For a `mirrored` pair its 3x3 block
  /// has a negative determinant (a reflection composed with a similarity).
  Eigen::Matrix4d matrix;
  /// the log-vector that votes: that of `matrix` in normalised coordinates
  /// (centroid at the origin, unit scale), for a `mirrored` pair of the proper
  /// similarity `mirror * matrix`.
  Eigen::Matrix<double, 7, 1> log;
  std::size_t source = 0; ///< index of the source sample in `Sample_set::samples`
  std::size_t target = 0; ///< index of the target sample
  bool mirrored = false;  ///< whether the pair went through the mirrored copy of the input
};

/*!
\ingroup PkgSymmetryDetectionRef

\brief The voting cloud: the output of `pair_samples()`.
*/
struct Transformation_cloud
{
  std::vector<Transformation> transformations; ///< in a deterministic order
  /// maps input coordinates to normalised ones: \f$ x \mapsto (x - c) / \mathrm{scale} \f$
  Eigen::Matrix4d normalization = Eigen::Matrix4d::Identity();
  /// the reflection used for the mirrored copy, in input coordinates: through
  /// the centroid, normal to the least principal axis of the surface (so it
  /// moves with the input); it is its own inverse
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  std::size_t pairs_tested = 0;         ///< frame alignments tried (both sign choices counted)
  std::size_t rejected_signature = 0;   ///< rejected because the curvatures differ
  std::size_t rejected_alignment = 0;   ///< rejected because the neighbouring patches do not align
};

/// \cond SKIP_IN_MANUAL
namespace internal {

typedef CGAL::Simple_cartesian<double> Pairing_kernel;
typedef CGAL::Search_traits_3<Pairing_kernel> Pairing_search_traits;
typedef CGAL::Orthogonal_k_neighbor_search<Pairing_search_traits> Pairing_search;

inline Pairing_kernel::Point_3 to_point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// The points of a sample's patch (see pair_samples())
constexpr std::size_t patch_size = 12;

// Mean distance from the patch points mapped by A to the support, or infinity
// when it exceeds the threshold. The grid answers points near the surface;
// a point farther than the grid's cell counts as that far (a lower bound)
// until the whole patch is seen, and only then gets its exact distance from
// the tree: a wrong alignment fails at its first, farthest points, whose tree
// queries were half of the test's time on refined_elephant.off. The bound
// rejects only what the exact sum would, and the sum is taken in patch
// order, so the result is that of the exact test.
inline double patch_error(const std::vector<Eigen::Vector3d>& patch, const Eigen::Matrix4d& A, const Point_grid& grid,
                          const Pairing_search::Tree& tree, double threshold)
{
  CGAL_precondition(patch.size() <= patch_size);
  const double budget = threshold * static_cast<double>(patch.size());
  const double h = grid.cell_size();
  std::array<double, patch_size> distance; // negative: farther than h
  std::array<Eigen::Vector3d, patch_size> mapped;
  double lower = 0;
  for(std::size_t k = 0; k < patch.size(); ++k) {
    mapped[k] = A.topLeftCorner<3, 3>() * patch[k] + A.topRightCorner<3, 1>();
    const double d2 = grid.squared_distance_within_cell_size(mapped[k]);
    distance[k] = d2 <= h * h ? std::sqrt(d2) : -1.;
    lower += d2 <= h * h ? distance[k] : h;
    if(lower > budget)
      return std::numeric_limits<double>::infinity();
  }
  double sum = 0;
  for(std::size_t k = 0; k < patch.size(); ++k) {
    if(distance[k] < 0) {
      Pairing_search search(tree, to_point(mapped[k]), 1);
      distance[k] = std::sqrt(search.begin()->second);
    }
    sum += distance[k];
    if(sum > budget)
      return std::numeric_limits<double>::infinity();
  }
  return patch.empty() ? 0. : sum / static_cast<double>(patch.size());
}

// The signature of corner samples: the same number of sharp edges, and the
// same angles (the edge's to the normal, the faces' sum) within 0.15 rad,
// which a similarity keeps.
inline bool corners_agree(const Sample::Corner& a, const Sample::Corner& b)
{
  return a.sharp_edges == b.sharp_edges && std::abs(a.edge_angle - b.edge_angle) <= 0.15 &&
         std::abs(a.cone_angle - b.cone_angle) <= 0.15;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

proposes candidate symmetries from pairs of samples (Shi et al. 2016, Sec. 5.1, steps 2 and 4).

Each sample of a random subset \f$ P' \f$ of the surface samples (\f$ |P'| = |P| / 5 \f$)
is paired with every sample of \f$ P \f$ and with every sample of the mirrored
copy of \f$ P \f$ (the input reflected through a fixed plane): the
transformation aligns the two local frames, for both sign choices of the
principal directions, with the scale from the ratio of the curvatures (1
when `rigid_only`, and when the curvatures already agree at scale 1: the
ratio is too noisy to tell a rigid symmetry from a slight similarity) and
the translation from the two points. A pair is kept
when its curvatures agree (the cheap signature test of Mitra et al. 2006) and
when the neighbouring patch of the source, mapped by the transformation,
lies on the surface near the target (mean distance to the support sampling
over a patch of about 9 support spacings, the paper's alignment error).
Corner samples (`Sample::is_corner()`) are all sources, and pair with
corner samples only: as rigid motions, with the one frame their edge fixes,
when their `Sample::Corner` signatures agree (as many sharp edges, angles
within 0.15 radians); the patch test is the same.
Both tests widen with the noise that `sample_surface()` measured: the
curvatures may also differ by \f$ \sqrt{2} \f$ times their noise's standard
error, and the accepted patch distance is `alignment_tolerance` times
\f$ \sqrt{h^2 + 4\nu^2} \f$ (\f$ h \f$ the support spacing, \f$ \nu \f$ the
noise level), which is \f$ h \f$ on a clean input. Every kept transformation is mapped to the
Lie algebra in normalised coordinates, so that its log-vector does not depend
on the placement, orientation or scale of the input except through the adjoint.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result (and its order) does not depend on it.
\tparam LieAlgebraMap a model of `LieAlgebraMap`

\param samples the output of `sample_surface()`
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParam{`random_seed`, seed of the choice of \f$ P' \f$, `unsigned int`, 0}
\cgalParam{`parameters::rigid_only`, restrict to rigid motions (scale 1), `bool`, `false`}
\cgalParam{`parameters::reflections`, also pair with the mirrored copy, `bool`, `true`}
\cgalParam{`parameters::curvature_tolerance`, relative difference of curvatures accepted, `double`, 0.15}
\cgalParam{`parameters::alignment_tolerance`, accepted mean patch distance\, in support spacings, `double`, 1.0}
\cgalParam{`callback`, called with the progress in [0\, 1] (from the threads of its parallel loops\, one at a time\, at most every 20 ms); returning `false` cancels: the cloud returned then has no transformation, `std::function<bool(double)>`, none}
\cgalNamedParamsEnd
\param lie the map of the transformations to the voting domain (default: the SIM(3) logarithm)

\pre `curvature_tolerance` > 0, `alignment_tolerance` > 0, and `samples` has a
positive scale and a support (as `sample_surface()` makes them).
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class LieAlgebraMap = Sim3_log_map<>,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Transformation_cloud pair_samples(const Sample_set& samples,
                                  const NamedParameters& np = CGAL::parameters::default_values(),
                                  const LieAlgebraMap& lie = LieAlgebraMap())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  const bool rigid_only = choose_parameter(get_parameter(np, internal_np::rigid_only), false);
  const bool reflections = choose_parameter(get_parameter(np, internal_np::reflections), true);
  const double curvature_tolerance = choose_parameter(get_parameter(np, internal_np::curvature_tolerance), parameters::defaults::curvature_tolerance);
  const double alignment_tolerance = choose_parameter(get_parameter(np, internal_np::alignment_tolerance), parameters::defaults::alignment_tolerance);
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(curvature_tolerance > 0 && alignment_tolerance > 0,
      "pair_samples: tolerances must be positive");
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(samples.scale > 0 && !samples.support.empty(),
      "pair_samples: the sample set has no scale or support (use sample_surface())");

  internal::Progress progress = internal::Progress::of(np);
  Transformation_cloud cloud;
  const double translation_snap_angle = 0.3; // radians
  const std::vector<Sample>& P = samples.samples;
  const std::size_t n = P.size();
  const double scale = samples.scale;
  const Eigen::Vector3d c = samples.centroid;
  cloud.normalization.topLeftCorner<3, 3>() /= scale;
  cloud.normalization.topRightCorner<3, 1>() = -c / scale;
  // The mirror plane goes through the centroid, normal to the least principal
  // axis of the surface: attached to the shape, so that moving the input
  // conjugates the mirrored votes too (a plane fixed in space would not).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& p : samples.support)
    covariance += (p - c) * (p - c).transpose();
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
  cloud.mirror.topLeftCorner<3, 3>() -= 2. * axis * axis.transpose();
  cloud.mirror.topRightCorner<3, 1>() = 2. * axis * axis.dot(c);
  if(n < 2)
    return cloud;

  // The support, in normalised coordinates, and each sample's patch: 12 of
  // its 256 nearest support points (radius about 9 support spacings), spread
  // over the distances and farthest first. A small patch would not
  // discriminate: surfaces with the same curvatures agree to second order, so
  // the patch must reach the size of the features; and a wrong alignment
  // fails fastest at the far points, which the early exit uses.
  std::vector<Eigen::Vector3d> normalised_support;
  std::vector<internal::Pairing_kernel::Point_3> support;
  normalised_support.reserve(samples.support.size());
  support.reserve(samples.support.size());
  for(const Eigen::Vector3d& p : samples.support) {
    normalised_support.push_back((p - c) / scale);
    support.push_back(internal::to_point(normalised_support.back()));
  }
  internal::Pairing_search::Tree tree(support.begin(), support.end());
  tree.build();
  const double normalised_area = samples.area / (scale * scale);
  // under noise, a well-aligned patch point is off the noisy surface by
  // about the noise of both: the accepted distance grows with it
  const double noise = samples.noise.level / scale;
  const double spacing = std::sqrt(normalised_area / static_cast<double>(support.size()) + 4. * noise * noise);
  // two estimates of a curvature may differ by their noise, whatever the curvature
  const double curvature_noise = std::sqrt(2.) * samples.noise.curvature_error * scale;
  // The patch test's nearest support points come from a grid of cells of 4
  // accepted distances where a mapped point is near the surface (the same
  // distances as the tree's). Cells of 1, 2, 4, 8 distances: pairing on
  // refined_elephant.off in 3.38, 3.20, 2.30, 2.26 s (tree alone: 3.27 s);
  // 8 doubles it on blade.off, whose flat parts fill the cells.
  const internal::Point_grid grid(normalised_support, 4. * alignment_tolerance * spacing);
  const unsigned int patch_neighbors = static_cast<unsigned int>((std::min<std::size_t>)(256, support.size()));
  std::vector<std::vector<Eigen::Vector3d> > patches(n);
  std::vector<std::size_t> all_samples(n);
  std::iota(all_samples.begin(), all_samples.end(), std::size_t(0));
  CGAL::for_each<ConcurrencyTag>(all_samples, [&](std::size_t i) {
    const Eigen::Vector3d p = (P[i].point - c) / scale;
    internal::Pairing_search search(tree, internal::to_point(p), patch_neighbors);
    std::vector<Eigen::Vector3d> near;
    for(const auto& neighbor : search)
      near.emplace_back(neighbor.first.x(), neighbor.first.y(), neighbor.first.z());
    for(std::size_t k = near.size(); k >= 1 && patches[i].size() < internal::patch_size;
        k -= (std::max<std::size_t>)(1, near.size() / internal::patch_size))
      patches[i].push_back(near[k - 1]);
    return true;
  });

  // P', by a seeded partial Fisher-Yates shuffle of the surface samples;
  // corner samples are few and exact: every one is a source.
  const std::size_t n_surface = n - samples.corners;
  internal::Random_generator rng(seed);
  std::vector<std::size_t> order(n_surface);
  std::iota(order.begin(), order.end(), std::size_t(0));
  const std::size_t n_drawn = n_surface == 0 ? 0 : (std::max<std::size_t>)(1, n_surface / 5);
  for(std::size_t k = 0; k < n_drawn; ++k)
    std::swap(order[k], order[k + rng.index(n_surface - k)]);
  std::vector<std::size_t> sources(order.begin(), order.begin() + n_drawn);
  std::sort(sources.begin(), sources.end());
  for(std::size_t i = n_surface; i < n; ++i)
    sources.push_back(i);
  const std::size_t n_sources = sources.size();

  // Frames in normalised coordinates; the mirrored frame negates d_min to stay direct.
  const Eigen::Matrix3d M3 = cloud.mirror.topLeftCorner<3, 3>();
  auto frame = [&](const Sample& s, bool mirrored) {
    Eigen::Matrix3d F;
    if(mirrored)
      F << M3 * s.d_max, -(M3 * s.d_min), M3 * s.normal;
    else
      F << s.d_max, s.d_min, s.normal;
    return F;
  };
  const Eigen::Matrix4d denormalization = cloud.normalization.inverse();
  const Eigen::Matrix4d mirror_normalised = cloud.normalization * cloud.mirror * denormalization;

  struct Counts { std::size_t tested = 0, signature = 0, alignment = 0; };
  std::vector<std::vector<Transformation> > found(n_sources);
  std::vector<Counts> counts(n_sources);
  std::vector<std::size_t> source_slots(n_sources);
  std::iota(source_slots.begin(), source_slots.end(), std::size_t(0));
  internal::Progress::Loop pairing(progress, 0.05, 0.95, n_sources);
  CGAL::for_each<ConcurrencyTag>(source_slots, [&](std::size_t slot) {
    if(pairing.cancelled())
      return false;
    const std::size_t i = sources[slot];
    const Sample& a = P[i];
    const Eigen::Vector3d pa = (a.point - c) / scale;
    const Eigen::Matrix3d Fa = frame(a, false);
    const double ka = std::hypot(a.k_max, a.k_min) * scale;
    // surface samples pair with surface samples, corners with corners
    const std::size_t j_begin = a.is_corner() ? n_surface : 0, j_end = a.is_corner() ? n : n_surface;
    for(int pass = 0; pass < (reflections ? 2 : 1); ++pass) {
      const bool mirrored = pass == 1;
      for(std::size_t j = j_begin; j < j_end; ++j) {
        if(j == i && !mirrored)
          continue;
        const Sample& b = P[j];
        if(a.is_corner()) {
          ++counts[slot].tested;
          if(!internal::corners_agree(a.corner, b.corner)) {
            ++counts[slot].signature;
            continue;
          }
        }
        // signature: same curvatures, up to the scale of the transformation.
        // The curvature ratio is a noisy scale estimate (about 10%), which
        // would smear every rigid symmetry's votes along s: a pair whose
        // curvatures agree at scale 1 votes as a rigid motion, the simpler model.
        const double kb = std::hypot(b.k_max, b.k_min) * scale;
        auto agree = [&](double w) {
          const double tolerance = curvature_tolerance * (std::max)(ka, w * kb) + curvature_noise * (std::max)(1., w);
          return std::abs(a.k_max * scale - w * b.k_max * scale) <= tolerance &&
                 std::abs(a.k_min * scale - w * b.k_min * scale) <= tolerance;
        };
        const double w = rigid_only || a.is_corner() || agree(1.) ? 1. : ka / kb;
        if(!a.is_corner())
          counts[slot].tested += 2;
        if(!a.is_corner() && !agree(w)) {
          counts[slot].signature += 2;
          continue;
        }
        Eigen::Vector3d pb = (b.point - c) / scale;
        if(mirrored)
          pb = (mirror_normalised * pb.homogeneous()).head<3>();
        const Eigen::Matrix3d Fb = frame(b, mirrored);
        // principal directions are defined up to a joint sign, so which sign
        // choice comes first depends on the input's frame: the kept candidates
        // of a pair are emitted by decreasing trace of the symmetry's linear
        // part, which conjugation does not change.
        // (a corner's frame has no sign choice: its d_max is an edge)
        const std::size_t first = found[slot].size();
        for(int sign = 1; sign >= (a.is_corner() ? 1 : -1); sign -= 2) {
          const Eigen::Matrix3d R = Fb * Eigen::Vector3d(sign, sign, 1).asDiagonal() * Fa.transpose();
          Eigen::Matrix4d A = Eigen::Matrix4d::Identity(); // normalised, proper
          A.topLeftCorner<3, 3>() = w * R;
          A.topRightCorner<3, 1>() = pb - w * R * pa;
          // the symmetry of the input itself (M A for a mirrored pair) must map
          // the source patch onto the surface
          Eigen::Matrix4d symmetry_normalised = mirrored ? Eigen::Matrix4d(mirror_normalised * A) : A;
          const double error = internal::patch_error(patches[i], symmetry_normalised, grid, tree, alignment_tolerance * spacing);
          if(!(error <= alignment_tolerance * spacing)) {
            ++counts[slot].alignment;
            continue;
          }
          // Principal directions are noisy (often 0.1 rad), and the invariant
          // metric ignores the translation of a small rotation across its
          // axis: noisy votes of a translation would not cluster. A direct
          // pair whose rotation is small votes as the pure translation when
          // that aligns the patches too (the simpler model; a true rotation
          // this small would tilt the far patch points off the surface).
          if(!mirrored && w == 1. && R.trace() > 1. + 2. * std::cos(translation_snap_angle)) {
            Eigen::Matrix4d shift = Eigen::Matrix4d::Identity();
            shift.topRightCorner<3, 1>() = pb - pa;
            if(internal::patch_error(patches[i], shift, grid, tree, alignment_tolerance * spacing) <= alignment_tolerance * spacing) {
              A = shift;
              symmetry_normalised = shift;
            }
          }
          Transformation t;
          t.log = lie.log(A);
          t.matrix = denormalization * symmetry_normalised * cloud.normalization;
          t.source = i;
          t.target = j;
          t.mirrored = mirrored;
          found[slot].push_back(t);
        }
        if(found[slot].size() == first + 2) {
          // key: trace, then (for ties, e.g. the two reflections of a sample
          // with itself) how far the candidate moves the patch's far point
          auto key = [&](const Transformation& t) {
            const Eigen::Vector3d q = patches[i].empty() ? pa : patches[i].front();
            const Eigen::Matrix4d normalised = cloud.normalization * t.matrix * denormalization;
            return std::make_pair(t.matrix.topLeftCorner<3, 3>().trace(),
                                  ((normalised * q.homogeneous()).head<3>() - q).norm());
          };
          const auto k0 = key(found[slot][first]), k1 = key(found[slot][first + 1]);
          const bool tie = std::abs(k0.first - k1.first) <= 1e-9;
          if(tie ? k0.second < k1.second : k0.first < k1.first)
            std::swap(found[slot][first], found[slot][first + 1]);
        }
      }
    }
    return pairing.step();
  });
  if(progress.cancelled())
    return cloud; // no votes
  // the slots' votes in slot order, each slot freed once appended: the
  // reserved block is touched only as it is written, so the peak is about
  // the votes once, not twice (on a continuum, 3 million votes of 208 bytes:
  // CGAL's cylinder.off peaked at 1.2 GB)
  std::size_t total = 0;
  for(std::size_t slot = 0; slot < n_sources; ++slot) {
    total += found[slot].size();
    cloud.pairs_tested += counts[slot].tested;
    cloud.rejected_signature += counts[slot].signature;
    cloud.rejected_alignment += counts[slot].alignment;
  }
  cloud.transformations.reserve(total);
  for(std::vector<Transformation>& votes : found) {
    cloud.transformations.insert(cloud.transformations.end(), votes.begin(), votes.end());
    std::vector<Transformation>().swap(votes);
  }
  progress.report(1.);
  return cloud;
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_PAIR_SAMPLES_H
