// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_PAIR_SAMPLES_H
#define CGAL_SYMMETRY_DETECTION_PAIR_SAMPLES_H

#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/internal/pluggable_parameters.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/internal/progress.h>
#include <CGAL/Symmetry_detection/internal/random.h>
#include <CGAL/Symmetry_detection/internal/distinct_positions.h>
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
  /// maps input coordinates to those of the votes: \f$ x \mapsto (x - c) / \mathrm{scale} \f$
  /// (the samples' centroid and the input's scale), or the identity with `parameters::normalize_input(false)`
  Eigen::Matrix4d normalization = Eigen::Matrix4d::Identity();
  /// the samples' centroid in the votes' coordinates: the origin with
  /// normalised votes, the centroid itself with `parameters::normalize_input(false)`.
  /// The mean shift's seeding measures the distance of a vote's rotation axis
  /// from it, so that the seeds move with the input in either coordinates.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /// the reflection used for the mirrored copy, in input coordinates: through
  /// the centroid, normal to the least principal axis of the surface (so it
  /// moves with the input); it is its own inverse
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  std::size_t pairs_tested = 0;         ///< frame alignments tried (both sign choices counted)
  std::size_t rejected_signature = 0;   ///< rejected because the curvatures differ
  std::size_t rejected_alignment = 0;   ///< rejected because the neighbouring patches do not align
  /// alignments of surface pairs whose curvatures agree, left untried by `parameters::maximum_number_of_votes`
  /// (both sign choices counted; counted in `pairs_tested`)
  std::size_t pairs_thinned = 0;
  /// the probability with which a surface pair whose curvatures agree was aligned: 1 unless
  /// `parameters::maximum_number_of_votes` thinned the pairs
  double aligned_fraction = 1.;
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
// queries were half of the test's time on refined_elephant.off. A point in
// a crowded cell gets its exact distance from the tree at once. The bound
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
  auto exact = [&tree](const Eigen::Vector3d& q) {
    Pairing_search search(tree, to_point(q), 1);
    return std::sqrt(search.begin()->second);
  };
  for(std::size_t k = 0; k < patch.size(); ++k) {
    mapped[k] = A.topLeftCorner<3, 3>() * patch[k] + A.topRightCorner<3, 1>();
    std::size_t index;
    const double d2 = grid.nearest_within_cell_size(mapped[k], index);
    if(index == Point_grid::unknown) // a crowded cell (a degenerate support): the tree's distance
      distance[k] = exact(mapped[k]);
    else
      distance[k] = d2 <= h * h ? std::sqrt(d2) : -1.;
    lower += distance[k] >= 0 ? distance[k] : h;
    if(lower > budget)
      return std::numeric_limits<double>::infinity();
  }
  double sum = 0;
  for(std::size_t k = 0; k < patch.size(); ++k) {
    if(distance[k] < 0)
      distance[k] = exact(mapped[k]);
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

// The similarity to the samples' frame: their centroid at the origin, the
// input's scale 1.
inline Eigen::Matrix4d sample_frame(const Sample_set& samples)
{
  Eigen::Matrix4d frame = Eigen::Matrix4d::Identity();
  frame.topLeftCorner<3, 3>() /= samples.scale;
  frame.topRightCorner<3, 1>() = -samples.centroid / samples.scale;
  return frame;
}

// The reflection of the mirrored copy (Transformation_cloud::mirror): through
// the centroid, normal to the least principal axis of the surface, so that it
// is attached to the shape and moving the input conjugates the mirrored
// votes too (a plane fixed in space would not)
inline Eigen::Matrix4d shape_mirror(const Sample_set& samples)
{
  const Eigen::Vector3d c = samples.centroid;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& p : samples.support)
    covariance += (p - c) * (p - c).transpose();
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror.topLeftCorner<3, 3>() -= 2. * axis * axis.transpose();
  mirror.topRightCorner<3, 1>() = 2. * axis * axis.dot(c);
  return mirror;
}

// The support in normalised coordinates, and what the patch test asks of it.
// Each sample's patch: 12 of its 256 nearest support points (radius about 9
// support spacings), spread over the distances and farthest first. A small
// patch would not discriminate: surfaces with the same curvatures agree to
// second order, so the patch must reach the size of the features; and a
// wrong alignment fails fastest at the far points, which the early exit uses.
// Under noise, a well-aligned patch point is off the noisy surface by about
// the noise of both: the accepted distance grows with it.
class Pairing_support
{
public:
  // Beyond this many points in a cell, a query asks the tree: the support
  // of a degenerate surface (a fuzzed triangle soup on a few lines) crowds
  // a few cells, whose scans took a minute of pairing.
  static constexpr std::size_t crowded_cell = 256;

  template <class ConcurrencyTag>
  Pairing_support(const Sample_set& samples, double alignment_tolerance, ConcurrencyTag)
  {
    const double scale = samples.scale;
    const Eigen::Vector3d c = samples.centroid;
    std::vector<Eigen::Vector3d> normalised;
    std::vector<Pairing_kernel::Point_3> points;
    normalised.reserve(samples.support.size());
    points.reserve(samples.support.size());
    for(const Eigen::Vector3d& p : samples.support)
      normalised.push_back((p - c) / scale);
    // (each position once in the tree, see distinct_positions(): distinct
    // support points may round to one once normalised)
    for(std::size_t i : distinct_positions(normalised.size(), [&](std::size_t i) { return normalised[i]; }))
      points.push_back(to_point(normalised[i]));
    m_tree.insert(points.begin(), points.end());
    m_tree.build();
    const double normalised_area = samples.area / (scale * scale);
    const double noise = samples.noise.level / scale;
    const double spacing =
        std::sqrt(normalised_area / static_cast<double>(normalised.size()) + 4. * noise * noise);
    m_accepted = alignment_tolerance * spacing;
    // The patch test's nearest support points come from a grid of cells of 4
    // accepted distances where a mapped point is near the surface (the same
    // distances as the tree's). Cells of 1, 2, 4, 8 distances: pairing on
    // refined_elephant.off in 3.38, 3.20, 2.30, 2.26 s (tree alone: 3.27 s);
    // 8 doubles it on blade.off, whose flat parts fill the cells.
    m_grid = Point_grid(normalised, 4. * alignment_tolerance * spacing, crowded_cell);
    add_patches<ConcurrencyTag>(samples.samples, c, scale, points.size());
  }

  const std::vector<Eigen::Vector3d>& patch(std::size_t i) const { return m_patches[i]; }
  // whether A (normalised) maps the patch of sample i onto the support
  bool aligns(std::size_t i, const Eigen::Matrix4d& A) const
  {
    return patch_error(m_patches[i], A, m_grid, m_tree, m_accepted) <= m_accepted;
  }

private:
  template <class ConcurrencyTag>
  void add_patches(const std::vector<Sample>& P, const Eigen::Vector3d& c, double scale, std::size_t support_size)
  {
    const unsigned int patch_neighbors = static_cast<unsigned int>((std::min<std::size_t>)(256, support_size));
    m_patches.resize(P.size());
    std::vector<std::size_t> all_samples(P.size());
    std::iota(all_samples.begin(), all_samples.end(), std::size_t(0));
    CGAL::for_each<ConcurrencyTag>(all_samples, [&](std::size_t i) {
      const Eigen::Vector3d p = (P[i].point - c) / scale;
      Pairing_search search(m_tree, to_point(p), patch_neighbors);
      std::vector<Eigen::Vector3d> near;
      for(const auto& neighbor : search)
        near.emplace_back(neighbor.first.x(), neighbor.first.y(), neighbor.first.z());
      for(std::size_t k = near.size(); k >= 1 && m_patches[i].size() < patch_size;
          k -= (std::max<std::size_t>)(1, near.size() / patch_size))
        m_patches[i].push_back(near[k - 1]);
      return true;
    });
  }

  Pairing_search::Tree m_tree;
  Point_grid m_grid;
  double m_accepted = 0;
  std::vector<std::vector<Eigen::Vector3d> > m_patches;
};

// P': a seeded partial Fisher-Yates shuffle draws a fifth of the n - corners
// surface samples (in index order); corner samples are few and exact: every
// one (the last `corners` of the n) is a source.
inline std::vector<std::size_t> pairing_sources(std::size_t n, std::size_t corners, unsigned int seed)
{
  const std::size_t n_surface = n - corners;
  Random_generator rng(seed);
  std::vector<std::size_t> order(n_surface);
  std::iota(order.begin(), order.end(), std::size_t(0));
  const std::size_t n_drawn = n_surface == 0 ? 0 : (std::max<std::size_t>)(1, n_surface / 5);
  for(std::size_t k = 0; k < n_drawn; ++k)
    std::swap(order[k], order[k + rng.index(n_surface - k)]);
  std::vector<std::size_t> sources(order.begin(), order.begin() + n_drawn);
  std::sort(sources.begin(), sources.end());
  for(std::size_t i = n_surface; i < n; ++i)
    sources.push_back(i);
  return sources;
}

// What the pairs of one source sample counted (see Transformation_cloud)
struct Pairing_counts
{
  std::size_t tested = 0, signature = 0, alignment = 0, thinned = 0;
};

// The votes of one source sample against every target, direct then mirrored
// (surface samples with surface samples, corners with corners), as
// pair_samples() documents them, in target order.
template <class LieAlgebraMap>
class Source_pairing
{
public:
  struct Tolerances
  {
    double curvature, curvature_noise;
  };

  // The pairs are aligned in the samples' frame (`sample_frame()`); the
  // votes are taken in the cloud's (the same one, or the input's own).
  Source_pairing(const Sample_set& samples, const Pairing_support& support, const Transformation_cloud& cloud,
                 const LieAlgebraMap& lie, Tolerances tolerances, bool rigid_only, bool reflections)
    : m_P(samples.samples), m_n_surface(samples.samples.size() - samples.corners), m_c(samples.centroid),
      m_scale(samples.scale), m_support(support), m_lie(lie), m_tolerances(tolerances), m_rigid_only(rigid_only),
      m_reflections(reflections), m_M3(cloud.mirror.topLeftCorner<3, 3>()), m_normalization(sample_frame(samples)),
      m_denormalization(m_normalization.inverse()),
      m_mirror_normalised(m_normalization * cloud.mirror * m_denormalization),
      m_votes_in_frame(cloud.normalization == m_normalization),
      m_to_votes(cloud.normalization * m_denormalization), m_from_votes(m_to_votes.inverse())
  {
    m_k.reserve(m_P.size());
    for(const Sample& s : m_P)
      m_k.push_back(std::hypot(s.k_max, s.k_min) * m_scale);
  }

  void operator()(std::size_t i, std::vector<Transformation>& found, Pairing_counts& counts) const
  {
    const Source a(m_P[i], i, *this);
    for_each_compatible(a, counts, [&](std::size_t j, bool mirrored, double w) {
      if(!kept(a, j, mirrored)) {
        counts.thinned += 2;
        return;
      }
      const std::size_t first = found.size();
      add_alignments(a, j, mirrored, w, found, counts);
      if(found.size() == first + 2)
        order_sign_choices(a, found[first], found[first + 1]);
    });
  }

  // From now on, each compatible surface pair is aligned with probability
  // `fraction`, drawn from its key (source, target, mirrored) and `seed`.
  void thin(double fraction, unsigned int seed)
  {
    m_kept_fraction = fraction;
    m_seed = seed;
  }

private:
  // Frames in normalised coordinates; the mirrored frame negates d_min to stay direct.
  Eigen::Matrix3d frame(const Sample& s, bool mirrored) const
  {
    Eigen::Matrix3d F;
    if(mirrored)
      F << m_M3 * s.d_max, -(m_M3 * s.d_min), m_M3 * s.normal;
    else
      F << s.d_max, s.d_min, s.normal;
    return F;
  }

  // what a source's pairs share: its position and frame (normalised), its curvature
  struct Source
  {
    Source(const Sample& sample, std::size_t index, const Source_pairing& pairing)
      : s(sample), i(index), p((sample.point - pairing.m_c) / pairing.m_scale), frame(pairing.frame(sample, false)),
        k(pairing.m_k[index])
    {}
    const Sample& s;
    std::size_t i;
    Eigen::Vector3d p;
    Eigen::Matrix3d frame;
    double k;
  };

  // Calls f(j, mirrored, w) for each target j whose signature agrees with
  // the source's at scale w (surface samples with surface samples, corners
  // with corners), direct then mirrored, in target order.
  template <class F>
  void for_each_compatible(const Source& a, Pairing_counts& counts, const F& f) const
  {
    const std::size_t j_begin = a.s.is_corner() ? m_n_surface : 0, j_end = a.s.is_corner() ? m_P.size() : m_n_surface;
    for(int pass = 0; pass < (m_reflections ? 2 : 1); ++pass) {
      const bool mirrored = pass == 1;
      for(std::size_t j = j_begin; j < j_end; ++j) {
        double w;
        if((j != a.i || mirrored) && signatures_agree(a, j, w, counts))
          f(j, mirrored, w);
      }
    }
  }

  bool kept(const Source& a, std::size_t j, bool mirrored) const
  {
    return m_kept_fraction >= 1. || a.s.is_corner() ||
        keyed_uniform(m_seed, a.i, 2 * std::uint64_t(j) + (mirrored ? 1 : 0)) < m_kept_fraction;
  }

  // Corners: the same signature. Surface samples: the same curvatures, up to
  // the scale w of the transformation. The curvature ratio is a noisy scale
  // estimate (about 10%), which would smear every rigid symmetry's votes
  // along s: a pair whose curvatures agree at scale 1 votes as a rigid
  // motion, the simpler model.
  bool signatures_agree(const Source& source, std::size_t j, double& w, Pairing_counts& counts) const
  {
    const Sample& a = source.s;
    const Sample& b = m_P[j];
    w = 1.;
    if(a.is_corner()) {
      ++counts.tested;
      if(!corners_agree(a.corner, b.corner)) {
        ++counts.signature;
        return false;
      }
      return true;
    }
    const double scale = m_scale, ka = source.k, kb = m_k[j];
    auto agree = [&](double w) {
      const double tolerance = m_tolerances.curvature * (std::max)(ka, w * kb) + m_tolerances.curvature_noise * (std::max)(1., w);
      return std::abs(a.k_max * scale - w * b.k_max * scale) <= tolerance &&
             std::abs(a.k_min * scale - w * b.k_min * scale) <= tolerance;
    };
    w = m_rigid_only || agree(1.) ? 1. : ka / kb;
    counts.tested += 2;
    if(!agree(w)) {
      counts.signature += 2;
      return false;
    }
    return true;
  }

  // The transformations of scale w aligning the frames of samples i and j
  // (both sign choices of the principal directions, one for a corner, whose
  // d_max is an edge) whose patch test passes, appended to `found`
  void add_alignments(const Source& a, std::size_t j, bool mirrored, double w, std::vector<Transformation>& found,
                      Pairing_counts& counts) const
  {
    const double translation_snap_angle = 0.3; // radians
    const std::size_t i = a.i;
    const Eigen::Vector3d& pa = a.p;
    const Eigen::Matrix3d& Fa = a.frame;
    Eigen::Vector3d pb = (m_P[j].point - m_c) / m_scale;
    if(mirrored)
      pb = (m_mirror_normalised * pb.homogeneous()).head<3>();
    const Eigen::Matrix3d Fb = frame(m_P[j], mirrored);
    for(int sign = 1; sign >= (a.s.is_corner() ? 1 : -1); sign -= 2) {
      const Eigen::Matrix3d R = Fb * Eigen::Vector3d(sign, sign, 1).asDiagonal() * Fa.transpose();
      Eigen::Matrix4d A = Eigen::Matrix4d::Identity(); // normalised, proper
      A.topLeftCorner<3, 3>() = w * R;
      A.topRightCorner<3, 1>() = pb - w * R * pa;
      // the symmetry of the input itself (M A for a mirrored pair) must map
      // the source patch onto the surface
      Eigen::Matrix4d symmetry_normalised = mirrored ? Eigen::Matrix4d(m_mirror_normalised * A) : A;
      if(!m_support.aligns(i, symmetry_normalised)) {
        ++counts.alignment;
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
        if(m_support.aligns(i, shift)) {
          A = shift;
          symmetry_normalised = shift;
        }
      }
      Transformation t;
      t.log = m_votes_in_frame ? m_lie.log(A) : m_lie.log(Eigen::Matrix4d(m_to_votes * A * m_from_votes));
      t.matrix = m_denormalization * symmetry_normalised * m_normalization;
      t.source = i;
      t.target = j;
      t.mirrored = mirrored;
      found.push_back(t);
    }
  }

  // Principal directions are defined up to a joint sign, so which sign
  // choice comes first depends on the input's frame: the two candidates of
  // a pair are put in decreasing trace of the symmetry's linear part, which
  // conjugation does not change; for ties (e.g. the two reflections of a
  // sample with itself), by how far they move the patch's far point.
  void order_sign_choices(const Source& a, Transformation& t0, Transformation& t1) const
  {
    const std::vector<Eigen::Vector3d>& patch = m_support.patch(a.i);
    const Eigen::Vector3d q = patch.empty() ? a.p : patch.front();
    auto key = [&](const Transformation& t) {
      const Eigen::Matrix4d normalised = m_normalization * t.matrix * m_denormalization;
      return std::make_pair(t.matrix.topLeftCorner<3, 3>().trace(),
                            ((normalised * q.homogeneous()).head<3>() - q).norm());
    };
    const auto k0 = key(t0), k1 = key(t1);
    const bool tie = std::abs(k0.first - k1.first) <= 1e-9;
    if(tie ? k0.second < k1.second : k0.first < k1.first)
      std::swap(t0, t1);
  }

  const std::vector<Sample>& m_P;
  const std::size_t m_n_surface;
  const Eigen::Vector3d m_c;
  const double m_scale;
  const Pairing_support& m_support;
  const LieAlgebraMap& m_lie;
  const Tolerances m_tolerances;
  const bool m_rigid_only, m_reflections;
  const Eigen::Matrix3d m_M3;
  const Eigen::Matrix4d m_normalization, m_denormalization, m_mirror_normalised;
  const bool m_votes_in_frame;
  const Eigen::Matrix4d m_to_votes, m_from_votes; // from the samples' frame to the votes', and back
  std::vector<double> m_k; // each sample's |k| times the scale
  double m_kept_fraction = 1.;
  unsigned int m_seed = 0;
};

// The pairing's pilot: every 8th of the surface sources (corner sources
// are few, and never thinned)
inline std::vector<char> pilot_slots(const std::vector<std::size_t>& sources, std::size_t n_surface)
{
  std::vector<char> pilot(sources.size(), 0);
  std::size_t k = 0;
  for(std::size_t slot = 0; slot < sources.size(); ++slot)
    if(sources[slot] < n_surface)
      pilot[slot] = (k++ % 8) == 0;
  return pilot;
}

// The probability with which a surface pair whose curvatures agree is
// aligned, so that the votes that the pilot's foretell for all surface
// sources are about `maximum` (1 if fewer): on a continuum of
// near-symmetries (a cylinder, a flat blade) nearly every pair votes, and
// the votes, hence the clustering's and the extraction's work and memory,
// grow as the square of the samples. A uniform draw keeps the cloud's
// density in shape, only sparser. (Many copies of a part vote for their
// true symmetries, a few votes each: the budget is on votes, which they
// cast far fewer of than a continuum, not on compatible pairs.)
inline double aligned_fraction(const std::vector<std::vector<Transformation> >& found, const std::vector<char>& pilot,
                               const std::vector<std::size_t>& sources, std::size_t n_surface, std::size_t maximum)
{
  std::size_t pilot_votes = 0, pilot_sources = 0, surface_sources = 0;
  for(std::size_t slot = 0; slot < sources.size(); ++slot) {
    surface_sources += sources[slot] < n_surface ? 1 : 0;
    if(pilot[slot]) {
      pilot_votes += found[slot].size();
      ++pilot_sources;
    }
  }
  if(pilot_sources == 0)
    return 1.;
  const double foretold = double(pilot_votes) * double(surface_sources) / double(pilot_sources);
  return foretold <= double(maximum) ? 1. : double(maximum) / foretold;
}

// The votes of each source, in source order, into `cloud` (each source's
// freed once appended: the reserved block is touched only as it is
// written, so the peak is about the votes once, not twice: on a continuum,
// 3 million votes of 208 bytes, CGAL's cylinder.off peaked at 1.2 GB)
inline void gather_votes(std::vector<std::vector<Transformation> >& found, const std::vector<Pairing_counts>& counts,
                         Transformation_cloud& cloud)
{
  std::size_t total = 0;
  for(std::size_t slot = 0; slot < found.size(); ++slot) {
    total += found[slot].size();
    cloud.pairs_tested += counts[slot].tested;
    cloud.rejected_signature += counts[slot].signature;
    cloud.rejected_alignment += counts[slot].alignment;
    cloud.pairs_thinned += counts[slot].thinned;
  }
  cloud.transformations.reserve(total);
  for(std::vector<Transformation>& votes : found) {
    cloud.transformations.insert(cloud.transformations.end(), votes.begin(), votes.end());
    std::vector<Transformation>().swap(votes);
  }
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
noise level), which is \f$ h \f$ on a clean input.
Every eighth surface source is paired first: when its votes foretell more
than `maximum_number_of_votes` for all the surface sources (a continuum of
near-symmetries: on a cylinder or a flat blade nearly every pair votes, and
the votes would grow as the square of the samples), every surface pair whose
curvatures agree is aligned with the probability
(`Transformation_cloud::aligned_fraction`) that keeps about that many votes,
drawn from the pair and `random_seed` (the same for any thread count); the
votes keep their density's shape, only sparser. Corner pairs are all
aligned. Every kept transformation is mapped to the
Lie algebra in normalised coordinates, so that its log-vector does not depend
on the placement, orientation or scale of the input except through the adjoint
(with `normalize_input(false)`, in the input's own coordinates).

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result (and its order) does not depend on it.
\param samples the output of `sample_surface()`
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParamNBegin{random_seed}
  \cgalParamDescription{seed of the choice of \f$ P' \f$ (and of the pairs drawn beyond `maximum_number_of_votes`)}
  \cgalParamType{`unsigned int`}
  \cgalParamDefault{0}
\cgalParamNEnd
\cgalParamNBegin{parameters::rigid_only}
  \cgalParamDescription{restrict to rigid motions (scale 1)}
  \cgalParamType{`bool`}
  \cgalParamDefault{`false`}
\cgalParamNEnd
\cgalParamNBegin{parameters::reflections}
  \cgalParamDescription{also pair with the mirrored copy}
  \cgalParamType{`bool`}
  \cgalParamDefault{`true`}
\cgalParamNEnd
\cgalParamNBegin{parameters::curvature_tolerance}
  \cgalParamDescription{relative difference of curvatures accepted}
  \cgalParamType{`double`}
  \cgalParamDefault{0.15}
\cgalParamNEnd
\cgalParamNBegin{parameters::alignment_tolerance}
  \cgalParamDescription{accepted mean patch distance\, in support spacings}
  \cgalParamType{`double`}
  \cgalParamDefault{1.0}
\cgalParamNEnd
\cgalParamNBegin{parameters::maximum_number_of_votes}
  \cgalParamDescription{about the most votes of surface pairs; beyond, a seeded uniform draw of the pairs is aligned}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{1,000,000}
\cgalParamNEnd
\cgalParamNBegin{parameters::lie_algebra_map}
  \cgalParamDescription{the map of the transformations to the voting domain}
  \cgalParamType{a model of `LieAlgebraMap`}
  \cgalParamDefault{`Sim3_log_map<>`}
\cgalParamNEnd
\cgalParamNBegin{parameters::normalize_input}
  \cgalParamDescription{whether the votes are taken in normalised coordinates (`Transformation_cloud::normalization`) rather than the input's}
  \cgalParamType{`bool`}
  \cgalParamDefault{`true`}
\cgalParamNEnd
\cgalParamNBegin{callback}
  \cgalParamDescription{called with the progress in [0\, 1] (from the threads of its parallel loops\, one at a time\, at most every 20 ms); returning `false` cancels: the cloud returned then has no transformation}
  \cgalParamType{`std::function<bool(double)>`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalNamedParamsEnd

\pre `curvature_tolerance` > 0, `alignment_tolerance` > 0, `maximum_number_of_votes` > 0, and `samples` has a
positive scale and a support (as `sample_surface()` makes them).
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class NamedParameters = CGAL::parameters::Default_named_parameters>
Transformation_cloud pair_samples(const Sample_set& samples,
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef internal::Pluggable<NamedParameters> Pluggable;
  typedef typename Pluggable::Lie_algebra_map LieAlgebraMap;
  const LieAlgebraMap lie = Pluggable::lie_algebra_map(np);
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  const bool rigid_only = choose_parameter(get_parameter(np, internal_np::rigid_only), false);
  const bool reflections = choose_parameter(get_parameter(np, internal_np::reflections), true);
  const double curvature_tolerance = choose_parameter(get_parameter(np, internal_np::curvature_tolerance), parameters::defaults::curvature_tolerance);
  const double alignment_tolerance = choose_parameter(get_parameter(np, internal_np::alignment_tolerance), parameters::defaults::alignment_tolerance);
  const std::size_t maximum_votes = choose_parameter(get_parameter(np, internal_np::maximum_number_of_votes), parameters::defaults::maximum_number_of_votes);
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(curvature_tolerance > 0 && alignment_tolerance > 0,
      "pair_samples: tolerances must be positive");
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(maximum_votes > 0, "pair_samples: maximum_number_of_votes must be positive");
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(samples.scale > 0 && !samples.support.empty(),
      "pair_samples: the sample set has no scale or support (use sample_surface())");

  internal::Progress progress = internal::Progress::of(np);
  Transformation_cloud cloud;
  if(Pluggable::normalize_input(np))
    cloud.normalization = internal::sample_frame(samples);
  else
    cloud.center = samples.centroid;
  cloud.mirror = internal::shape_mirror(samples);
  if(samples.samples.size() < 2)
    return cloud;

  const internal::Pairing_support support(samples, alignment_tolerance, ConcurrencyTag());
  // two estimates of a curvature may differ by their noise, whatever the curvature
  const double curvature_noise = std::sqrt(2.) * samples.noise.curvature_error * samples.scale;
  internal::Source_pairing<LieAlgebraMap> pair_source(samples, support, cloud, lie, {curvature_tolerance, curvature_noise},
                                                      rigid_only, reflections);
  const std::vector<std::size_t> sources =
      internal::pairing_sources(samples.samples.size(), samples.corners, seed);
  const std::size_t n_surface = samples.samples.size() - samples.corners;
  const std::vector<char> pilot = internal::pilot_slots(sources, n_surface);
  std::vector<std::vector<Transformation> > found(sources.size());
  std::vector<internal::Pairing_counts> counts(sources.size());
  // the pilot's sources, then the others (all again, thinned, when the pilot foretells too many votes)
  auto pair_slots = [&](bool in_pilot, double from, double to) {
    std::vector<std::size_t> slots;
    for(std::size_t slot = 0; slot < sources.size(); ++slot)
      if(in_pilot ? pilot[slot] != 0 : (pilot[slot] == 0 || cloud.aligned_fraction < 1.))
        slots.push_back(slot);
    internal::Progress::Loop pairing(progress, from, to, slots.size());
    CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t slot) {
      if(pairing.cancelled())
        return false;
      found[slot].clear();
      counts[slot] = internal::Pairing_counts();
      pair_source(sources[slot], found[slot], counts[slot]);
      return pairing.step();
    });
  };
  pair_slots(true, 0.05, 0.15);
  cloud.aligned_fraction = internal::aligned_fraction(found, pilot, sources, n_surface, maximum_votes);
  pair_source.thin(cloud.aligned_fraction, seed);
  if(!progress.cancelled())
    pair_slots(false, 0.15, 0.95);
  if(progress.cancelled())
    return cloud; // no votes
  internal::gather_votes(found, counts, cloud);
  progress.report(1.);
  return cloud;
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_PAIR_SAMPLES_H
