// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_DETECT_SYMMETRIES_H
#define CGAL_SYMMETRY_DETECTION_DETECT_SYMMETRIES_H

#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/extract_symmetry.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/sample_surface.h>
#include <CGAL/Symmetry_detection/internal/compose_symmetries.h>
#include <CGAL/Symmetry_detection/internal/extraction_context.h>
#include <CGAL/Symmetry_detection/internal/surface_cells.h>
#include <CGAL/Symmetry_detection/internal/surface_components.h>
#include <CGAL/Symmetry_detection/internal/pluggable_parameters.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <CGAL/for_each.h>

#include <chrono>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {

// How far from the surface a mapped point may be and still count as mapped:
// 1% of the input's scale and 3 noise levels, added in quadrature (a mapped
// centroid and the noisy surface it lands on both carry noise: at low noise
// their distance spreads over about 1.2 noise levels, and the extraction
// wants 80% of a true region within half the tolerance).
inline double extraction_tolerance(const Sample_set& samples)
{
  return std::hypot(0.01 * samples.scale, 3. * samples.noise.level);
}

// Whether the noise accounts for much of the tolerance (3 noise levels over
// half of the 1% of the scale): true symmetries then share an error floor,
// and the extraction measures on the denoised surface (Surface_index).
inline bool noise_sets_tolerance(double noise_level, double scale) { return 3. * noise_level > 0.5 * 0.01 * scale; }
inline bool noise_sets_tolerance(const Sample_set& samples)
{
  return noise_sets_tolerance(samples.noise.level, samples.scale);
}

// Normals of a noisy mesh or scan are averaged over 10 noise levels (nothing
// on a clean one, whose noise level is below its elements' size).
inline double normal_smoothing_radius(double noise_level) { return 10. * noise_level; }

// The extraction of the modes of `clusters` on `surface` (a Surface_index,
// a Point_set_index, or Surface_cells of one), as detect_symmetries()
// documents it; sets the tolerance and the diagonal of `stats`. Once
// `progress` says the work is cancelled (checked before each mode), the
// symmetries extracted until then.
template <class ConcurrencyTag, class Surface, class Metric, class NamedParameters>
std::vector<Symmetry_record> extract_modes(const Surface& surface, const Sample_set& samples, const Transformation_cloud& cloud,
                                    const std::vector<Cluster>& clusters, const Metric& metric,
                                    const NamedParameters& np, Progress& progress, Detection_statistics& stats)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double minimum_area = choose_parameter(get_parameter(np, internal_np::minimum_area_ratio), parameters::defaults::minimum_area_ratio);
  const std::size_t maximum = choose_parameter(get_parameter(np, internal_np::maximum_number_of_symmetries), parameters::defaults::maximum_number_of_symmetries);
  const bool rigid_only = choose_parameter(get_parameter(np, internal_np::rigid_only), false);
  bool cancelled = false;
  const Extraction_context<Surface> context(
      surface, samples.support, extraction_tolerance(samples), samples.scale, minimum_area, cloud.mirror);
  const double tolerance = stats.tolerance = context.tolerance;
  stats.bbox_diagonal = context.diagonal;
  // the modes are points of the map's domain
  const typename Pluggable<NamedParameters>::Lie_algebra_map lie = Pluggable<NamedParameters>::lie_algebra_map(np);
  // about 4000 faces (points), evenly strided, to tell how much of the surface a transformation maps
  std::vector<std::size_t> probes_faces;
  for(std::size_t f = 0; f < surface.number_of_faces(); f += (std::max<std::size_t>)(1, surface.number_of_faces() / 4000))
    probes_faces.push_back(f);
  const Eigen::Matrix4d N = cloud.normalization, N_inv = N.inverse();
  auto transformation_of = [&](const Cluster& cluster) {
    const Eigen::Matrix4d A = lie.exp(cluster.center);
    return Eigen::Matrix4d(N_inv * (cluster.mirrored ? Eigen::Matrix4d(N * cloud.mirror * N_inv * A) : A) * N);
  };

  // whether the noise sets the tolerance (the surface is then the denoised one)
  const bool noisy = noise_sets_tolerance(samples);
  const Surface_components components(surface);
  // A mode: its region grown from the faces of its votes' sources (targets
  // for votes of T^-1), T refined on it and the region regrown, twice. Under
  // noise the weak motions (the tilt of a gear's axis) take more steps to
  // settle: 5 left the gear at 1 mean edge of noise 1-4% of its diagonal off.
  const int refinement_steps = noisy ? 10 : 5;
  auto extract = [&](const Cluster& cluster, Symmetry_record& s) {
    Eigen::Matrix4d T = transformation_of(cluster);
    std::vector<std::size_t> seeds;
    for(std::size_t id : cluster.members) {
      const Transformation& t = cloud.transformations[id];
      const bool forward = (t.log - cluster.center).squaredNorm() <= (t.log + cluster.center).squaredNorm();
      seeds.push_back(surface.element_of(samples.samples[forward ? t.source : t.target].face));
    }
    std::vector<std::size_t> region = grow_region(surface, T, seeds, 3. * tolerance);
    // a mode of scattered votes maps almost nothing even within 3 tolerances:
    // it is rejected before any refinement
    if(area_of(surface, region) < 0.25 * minimum_area * surface.total_area())
      return false;
    for(int round = 0; round < 2 && region.size() >= 4; ++round) {
      T = refine(surface, T, subset(region_points(surface, region), 500), !rigid_only, refinement_steps);
      if(context.near_identity(T))
        return false;
      region = grow_region(surface, T, seeds, round == 0 ? 2. * tolerance : tolerance);
    }
    // corrections of slides the votes and the refinement leave in (gears)
    drop_axial_slide(surface, T, region, seeds, tolerance, samples.scale, !rigid_only);
    fix_weak_slide(surface, T, region, seeds, probes_faces, tolerance, !rigid_only);
    add_unreached_components(surface, components, T, region, tolerance);
    s.votes = cluster.members.size();
    return context.measure(T, region, s);
  };
  // a duplicate (the same transformation or its inverse) adds its votes to
  // the one found first; the better extraction (larger region) stays
  std::vector<Symmetry_record> found;
  auto merge = [&](Symmetry_record&& s) {
    for(Symmetry_record& k : found)
      if(context.same(k.matrix, s.matrix)) {
        const std::size_t votes = k.votes + s.votes;
        if(s.region_area > k.region_area)
          k = std::move(s);
        k.votes = votes;
        k.composed = false;
        return false;
      }
    found.push_back(std::move(s));
    return true;
  };

  // No fixed number of modes: they are taken by votes in chunks of 8
  // (extracted in parallel, merged in mode order), the 30 most-voted ones and
  // then as long as one of the last 8 chunks found a new map of whole copies
  // of a part onto others (voted or composed: many copies have many
  // symmetries, each with few votes), skipping modes that a found symmetry
  // already explains (they add their votes to it); after each chunk, the
  // products of the found maps of copies through the copies they share are
  // added (`add_compositions()`).
  const std::size_t chunk = 8, patience = 8, leading = 30;
  Shared_parts parts;
  // Under noise that sets the tolerance, a true symmetry's error is the
  // noise floor, the lowest among the extracted modes, and an accidental
  // one's is at least 1.5 times it (measured on copies under 0.5 to 2 mean
  // edges of noise: 1.5 to 1.7 times)
  double floor = std::numeric_limits<double>::infinity();
  // extracts the next chunk of `list` from `next` on (advancing it): whether
  // it (or the products it makes) found a new map of copies
  auto extract_chunk = [&](const std::vector<Cluster>& list, std::size_t& next) {
    std::vector<std::size_t> picked;
    for(; next < list.size() && picked.size() < chunk; ++next) {
      bool explained = false;
      const Eigen::Matrix4d T = transformation_of(list[next]);
      for(std::size_t k = 0; k < parts.points.size() && !explained; ++k)
        if(parts.same(context, found, k, T)) {
          explained = true;
          found[k].votes += list[next].members.size();
          found[k].composed = false;
        }
      if(!explained)
        picked.push_back(next);
    }
    std::vector<Symmetry_record> candidates(picked.size());
    std::vector<char> kept(picked.size(), 0);
    std::vector<std::size_t> slots(picked.size());
    std::iota(slots.begin(), slots.end(), std::size_t(0));
    CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t k) {
      if(progress.cancelled())
        return false;
      kept[k] = extract(list[picked[k]], candidates[k]) ? 1 : 0;
      return progress(0.7 + 0.25 * double(next) / double(list.size()));
    });
    if(progress.cancelled())
      return false;
    for(std::size_t k = 0; k < picked.size(); ++k)
      if(kept[k])
        floor = (std::min)(floor, candidates[k].rms_error);
    for(std::size_t k = 0; k < picked.size(); ++k)
      if(kept[k] && !(noisy && candidates[k].rms_error > 1.4 * floor))
        merge(std::move(candidates[k]));
    return add_compositions<ConcurrencyTag>(context, found, parts, maximum, !rigid_only, &progress);
  };
  std::size_t next = 0, idle = patience;
  while(next < clusters.size() && (next < leading || idle < patience) && found.size() < maximum) {
    if(!progress(0.7 + 0.25 * double(next) / double(clusters.size()))) {
      cancelled = true;
      break;
    }
    idle = extract_chunk(clusters, next) ? 0 : idle + 1;
  }
  // A copy that no map of copies reaches got too few votes per pair for a
  // mode of the whole cloud (the climb runs on a subset of it): its own
  // votes are clustered alone, with the same kernel, and their modes
  // extracted until a map of copies reaches it; the products then reach the
  // rest. Largest copies first; a few in a row that find nothing end it
  // (parts that have no copy).
  const std::size_t n_seeds = choose_parameter(get_parameter(np, internal_np::number_of_seeds), parameters::defaults::number_of_seeds);
  std::vector<char> reached = parts.reached_components();
  std::vector<std::size_t> lone;
  for(std::size_t c = 0; c < reached.size(); ++c)
    if(!reached[c] && parts.component_area[c] >= minimum_area * surface.total_area())
      lone.push_back(c);
  std::stable_sort(lone.begin(), lone.end(), [&](std::size_t a, std::size_t b) { return parts.component_area[a] > parts.component_area[b]; });
  const bool some_reached = std::find(reached.begin(), reached.end(), 1) != reached.end();
  for(std::size_t k = 0, misses = 0; some_reached && !cancelled && k < lone.size() && misses < 4 && found.size() < maximum; ++k) {
    const std::size_t c = lone[k];
    if(reached[c])
      continue;
    if(!progress(0.95 + 0.05 * double(k) / double(lone.size()))) {
      cancelled = true;
      break;
    }
    std::vector<std::size_t> own;
    for(std::size_t id = 0; id < cloud.transformations.size(); ++id) {
      const Transformation& t = cloud.transformations[id];
      if(parts.component[surface.element_of(samples.samples[t.source].face)] == c ||
         parts.component[surface.element_of(samples.samples[t.target].face)] == c)
        own.push_back(id);
    }
    const std::vector<Cluster> modes = mean_shift_modes<ConcurrencyTag>(
        cloud, own, metric, stats.kernel_size, (std::max<std::size_t>)(64, n_seeds * own.size() / cloud.transformations.size()),
        progress);
    for(std::size_t from = 0; from < modes.size() && from < 2 * chunk && !reached[c] && found.size() < maximum;) {
      extract_chunk(modes, from);
      reached = parts.reached_components();
    }
    misses = reached[c] ? 0 : misses + 1;
  }
  // the floor may have dropped since a symmetry was kept
  if(noisy)
    found.erase(std::remove_if(found.begin(), found.end(), [&](const Symmetry_record& s) { return s.rms_error > 1.4 * floor; }),
                found.end());
  // (once cancelled, what was extracted until then: each symmetry whole)
  return found;
}

// Surfaces of more elements than this are extracted on cells of them
// (Surface_cells): the work of a mode is then bounded.
constexpr std::size_t maximum_extraction_cells = 65536;

// extract_modes() on `surface`, or on cells of it whose regions are then
// resolved to its elements (Surface_cells::resolve(), at the tolerance)
template <class ConcurrencyTag, class Surface, class Metric, class NamedParameters>
std::vector<Symmetry_record> extract_symmetries(const Surface& surface, const Sample_set& samples,
                                         const Transformation_cloud& cloud, const std::vector<Cluster>& clusters,
                                         const Metric& metric, const NamedParameters& np,
                                         Progress& progress, Detection_statistics& stats)
{
  if(progress.cancelled()) // (`surface` may be incomplete)
    return std::vector<Symmetry_record>();
  if(surface.number_of_faces() <= maximum_extraction_cells)
    return extract_modes<ConcurrencyTag>(surface, samples, cloud, clusters, metric, np, progress, stats);
  const Surface_cells<Surface> cells(surface, maximum_extraction_cells);
  if(!progress(0.7))
    return std::vector<Symmetry_record>();
  std::vector<Symmetry_record> found = extract_modes<ConcurrencyTag>(cells, samples, cloud, clusters, metric, np, progress, stats);
  CGAL::for_each<ConcurrencyTag>(found, [&](Symmetry_record& s) {
    s.region_faces = cells.resolve(s.matrix, s.region_faces, stats.tolerance);
    s.region_area = area_of(surface, s.region_faces);
    s.area_rel = s.region_area / surface.total_area();
    return true;
  });
  return found;
}

// The pipeline, for meshes and point sets alike: `sample(callback)` returns
// the Sample_set, `make_surface(samples, progress)` the surface the
// extraction works on (Surface_index or Point_set_index). Puts the
// symmetries, sorted by votes, in `found` (if cancelled, those extracted
// until then) and returns what was measured.
template <class ConcurrencyTag, class Sampler, class SurfaceMaker, class NamedParameters>
Detection_statistics detect_symmetries(Sampler sample, SurfaceMaker make_surface, std::vector<Symmetry_record>& found,
                                       const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef std::chrono::steady_clock Clock;
  // (the other parameters are checked by the stages that read them, first)
  const double minimum_area =
      choose_parameter(get_parameter(np, internal_np::minimum_area_ratio), parameters::defaults::minimum_area_ratio);
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(minimum_area >= 0 && minimum_area <= 1,
                                           "detect_symmetries: minimum_area_ratio must be in [0, 1]");
  // the user's callback, over the whole run; each stage reports its own
  // progress into its part of [0, 1], from inside its loops
  Progress progress = Progress::of(np);
  Detection_statistics stats;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };

  auto t0 = Clock::now();
  const Sample_set samples = sample(progress.part(0., 0.2));
  auto t1 = Clock::now();
  stats.timings_ms[0] = ms(t0, t1);
  stats.samples = samples.samples.size();
  stats.corner_samples = samples.corners;
  stats.scale = samples.scale;
  stats.noise_level = samples.noise.level;
  stats.number_of_neighbors = samples.noise.number_of_neighbors;
  if(!progress.report(0.2))
    return stats;
  const Transformation_cloud cloud = pair_samples<ConcurrencyTag>(samples, np.callback(progress.part(0.2, 0.5)));
  auto t2 = Clock::now();
  stats.timings_ms[1] = ms(t1, t2);
  stats.pairs = cloud.pairs_tested;
  stats.reference_reflection = cloud.mirror;
  stats.normalization = cloud.normalization;
  stats.transformations = cloud.transformations.size();
  if(!progress.report(0.5))
    return stats;
  // (the metric of np, default_metric() by default; the kernel size to stats)
  const std::vector<Cluster> clusters = cluster_transformations<ConcurrencyTag>(
      cloud, parameters::statistics(&stats, np.callback(progress.part(0.5, 0.7))));
  auto t3 = Clock::now();
  stats.timings_ms[2] = ms(t2, t3);
  stats.clusters = clusters.size();
  if(!progress.report(0.7))
    return stats;

  found = extract_symmetries<ConcurrencyTag>(make_surface(samples, progress), samples, cloud, clusters,
                                             Pluggable<NamedParameters>::metric(np), np, progress, stats);
  std::stable_sort(found.begin(), found.end(),
                   [](const Symmetry_record& a, const Symmetry_record& b) { return a.votes > b.votes; });
  stats.timings_ms[3] = ms(t3, Clock::now());
  progress.report(1.);
  return stats;
}

// Writes `found` to `out` as Symmetry<GeomTraits, FaceDescriptor>, the i-th
// element of the input being `element(i)`, and `stats` to the `statistics`
// named parameter of np.
template <class GeomTraits, class FaceDescriptor, class ElementOf, class OutputIterator, class NamedParameters>
OutputIterator publish(std::vector<Symmetry_record>&& found, const ElementOf& element, Detection_statistics&& stats,
                       OutputIterator out, const NamedParameters& np)
{
  Detection_statistics* statistics = Pluggable<NamedParameters>::statistics(np);
  if(statistics)
    *statistics = stats;
  const std::shared_ptr<const Detection_statistics> detection = std::make_shared<const Detection_statistics>(std::move(stats));
  for(Symmetry_record& s : found)
    *out++ = Symmetry_access::make<GeomTraits, FaceDescriptor>(std::move(s), element, detection);
  return out;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

detects the partial, local and global symmetries of the triangle mesh `mesh`
and writes them, as `Symmetry<Geom_traits, face_descriptor>` objects sorted
by votes, to `out`: their transformations in the input's coordinates and
units, their regions as faces of `mesh`. `Geom_traits` is the `geom_traits`
named parameter, by default the kernel of the vertex point map's points; the
computations convert the points to `double` once.

Chains `sample_surface()`, `pair_samples()` and `cluster_transformations()`,
then extracts the modes by decreasing votes, in chunks of 8: the 30
most-voted ones, and further ones as long as one of the last 8 chunks found
a new map of whole connected components onto others (copies of a part), or
until `maximum_number_of_symmetries` are found; a mode that a found symmetry
already is (on that symmetry's region, for a map of copies) adds its votes
to it and is not extracted, and a mode that maps less than a quarter
of `minimum_area_ratio` from its votes' faces within 3 tolerances is
rejected before any refinement. For each
extracted mode, the symmetric region is grown
over the faces from those of the mode's votes (faces whose centroid the
transformation maps within the tolerance onto the surface, with
agreeing normals, and a face of more than 16 tolerances squared also its
points halfway from the centroid to its corners, within twice the
tolerance, unless the surface is denoised; the tolerance is 1% of the input's scale and 3 times its
noise level, `Sample_set::Noise::level`, added in quadrature, and the normals
of a noisy mesh are averaged over the connected faces within 10 noise levels;
a mesh of more than 65,536 faces is grown over cells of connected faces, one
face tested per cell, and the regions of the symmetries found are resolved
to faces at the end, testing those of the cells at their border), the transformation is refined on it (ICP on about 500 of its faces, keeping a
reflection a reflection) and the region regrown; a screw (glide reflection)
whose rotation (reflection) alone holds on a region at least as large becomes
that rotation (reflection), refined on that region, since refinement cannot fix a slide that only
small parts of the region resist (the end faces of a gear); the RMS error and area are
measured there. Symmetries whose region (or its image, if smaller) covers
less than `minimum_area_ratio` of the surface are dropped, and so are accidental partial symmetries: those
whose RMS error exceeds 30% of the tolerance while less than 80% of their
region maps within half of it (parts that merely cross each other within
the tolerance spread their errors over it), and, when the noise accounts
for much of the tolerance (3 noise levels above half of 1% of the scale), those whose RMS error exceeds 1.4 times the lowest of all
candidates (a true symmetry's error is then the noise floor; accidental
ones measured 1.5 to 1.7 times it); and duplicates (the same transformation or its
inverse, found twice) merged: their votes add up, and the extraction with the
larger region is kept. After each chunk, the found maps of copies compose
through the copies they share: when most of a side (region or image) of one
lies in a side of another, their product maps the other side of the first;
it is grown, refined (3 ICP steps on about 250 points) and measured by the
same tests, and kept, with no votes and `Symmetry::is_composed()` true, if it maps
whole copies and is not a found one on that one's region; round after round
until nothing new holds. So the \f$ n(n-1)/2 \f$ symmetries of \f$ n \f$ copies of a part,
too many for each to get votes of its own, follow from those that span the
copies. A symmetry whose region and image lie in those of a larger one (an
accidental partial similarity between two copies) is no factor. Once maps
of copies are found, a connected component of at least
`minimum_area_ratio` of the area that none of them reaches (its pairs got
too few votes for a mode of the whole cloud, which the climb samples) gets
its own votes (those with a sample on it) clustered alone with the same
kernel and up to 16 of their modes extracted in the same way, until a map
of copies reaches it; largest components first, until 4 in a row find
none. Every threshold is relative to the input's
invariant scale, so moving, rotating or scaling the input gives (with the
default `normalize_input`) the same
symmetries, conjugated.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result does not depend on it.
\tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles
\tparam OutputIterator an output iterator accepting
`Symmetry<Geom_traits, boost::graph_traits<PolygonMesh>::face_descriptor>`

\param mesh the input
\param out where the symmetries go
\param np the named parameters of the stages (`number_of_samples`, `random_seed`,
`parameters::rigid_only`, `parameters::reflections`, `parameters::kernel_size_ratio`, ...), and:
\cgalNamedParamsBegin
\cgalParamNBegin{vertex_point_map}
  \cgalParamDescription{the points of `mesh`}
  \cgalParamType{a readable property map whose value type is a point of a CGAL kernel}
  \cgalParamDefault{`get(CGAL::vertex_point\, mesh)`}
\cgalParamNEnd
\cgalParamNBegin{geom_traits}
  \cgalParamDescription{the kernel of the results' points\, vectors and transformations}
  \cgalParamType{a model of `Kernel`}
  \cgalParamDefault{the kernel of the vertex point map's points}
\cgalParamNEnd
\cgalParamNBegin{parameters::statistics}
  \cgalParamDescription{receives what was measured (also when cancelled: the stages reached)}
  \cgalParamType{`Detection_statistics*`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalParamNBegin{parameters::lie_algebra_map}
  \cgalParamDescription{the map of the transformations to the voting domain (its `exp` also maps the modes back for the extraction)}
  \cgalParamType{a model of `LieAlgebraMap`: `Euler_angle_map` is the \f$ \mathbb{R}^7 \f$ baseline}
  \cgalParamDefault{`Sim3_log_map<>`}
\cgalParamNEnd
\cgalParamNBegin{parameters::metric}
  \cgalParamDescription{the distance between votes in the clustering}
  \cgalParamType{a model of `AdjointInvariantMetric`: `Weighted_euclidean_metric` is the baseline; its \f$ \gamma \f$ and \f$ \varepsilon \f$ are the constructor's}
  \cgalParamDefault{`Adjoint_invariant_metric<>(1\, 1\, 1\, 0.02)`}
\cgalParamNEnd
\cgalParamNBegin{parameters::normalize_input}
  \cgalParamDescription{whether the votes are taken in normalised coordinates (centroid at the origin\, the input's scale 1: any metric is then invariant under similarities of the input) or in the input's own (`false`: for comparisons of spaces and metrics\, see \ref SD_plugging "plugging": the clustering is then not invariant)}
  \cgalParamType{`bool`}
  \cgalParamDefault{`true`}
\cgalParamNEnd
\cgalParamNBegin{callback}
  \cgalParamDescription{called with the progress in [0\, 1] throughout the stages: from the threads of their parallel loops (one at a time\, at most every 20 ms between the ends of stages); returning `false` cancels: the symmetries extracted until then are written to `out` (none if it cancels before the extraction\, in the first 70% of the progress; each one written is whole: measured and merged with its duplicates found until then)\, `parameters::statistics` receives what was measured\, and the function returns within about 20 ms plus the longest single step of a stage (one jet fit\, one source's pairs\, one climb\, one mode's extraction\, one set-up step such as an AABB tree's construction): measured at most 111 ms on meshes of 72k to 89k faces and 722 ms on 1M faces (`benchmark_cancellation`)}
  \cgalParamType{`std::function<bool(double)>`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalParamNBegin{parameters::minimum_area_ratio}
  \cgalParamDescription{smallest region kept\, over the total area}
  \cgalParamType{`double`}
  \cgalParamDefault{0.02}
\cgalParamNEnd
\cgalParamNBegin{parameters::maximum_number_of_symmetries}
  \cgalParamDescription{most symmetries reported\, voted and composed}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{1000}
\cgalParamNEnd
\cgalNamedParamsEnd

\pre the preconditions of `sample_surface()` (for meshes), of `pair_samples()` and
of `cluster_transformations()` on their parameters, and `minimum_area_ratio` in [0, 1].
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PolygonMesh, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<!internal::is_point_range<PolygonMesh>::value, int> = 0
#endif
          >
OutputIterator detect_symmetries(const PolygonMesh& mesh, OutputIterator out,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename GetGeomTraits<PolygonMesh, NamedParameters>::type Geom_traits;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, mesh));
  auto sample = [&](const std::function<bool(double)>& callback) {
    return sample_surface<ConcurrencyTag>(mesh, np.callback(callback));
  };
  auto make_surface = [&](const Sample_set& samples, internal::Progress& progress) {
    return internal::Surface_index(mesh, vpm, internal::normal_smoothing_radius(samples.noise.level),
                                   internal::noise_sets_tolerance(samples), ConcurrencyTag(), &progress);
  };
  std::vector<internal::Symmetry_record> found;
  Detection_statistics stats = internal::detect_symmetries<ConcurrencyTag>(sample, make_surface, found, np);
  // (the faces in the order of `faces(mesh)`, which the surface follows)
  const std::vector<face_descriptor> elements(faces(mesh).begin(), faces(mesh).end());
  return internal::publish<Geom_traits, face_descriptor>(
      std::move(found), [&](std::size_t i) { return elements[i]; }, std::move(stats), out, np);
}

/*!
\ingroup PkgSymmetryDetectionRef

detects the partial, local and global symmetries of a point set with
oriented normals and writes them, as `Symmetry<Geom_traits, Index>` objects
sorted by votes, to `out`: the same pipeline as `detect_symmetries()` for a mesh, on the samples
of `sample_surface()` for a point set. The surface near a point is its
tangent plane, a point stands for the disk of its 8 nearest neighbours, and
regions grow over the 8-nearest-neighbour graph: `Symmetry::region()`
holds points, as their `CGAL::Point_set_3::Index` for a `CGAL::Point_set_3`
(`Index` is that type), and otherwise as their positions in the range
(`Index` is `std::size_t`); areas are those of the disks. `Geom_traits` is the
`geom_traits` named parameter, by default the kernel of the point map's
points.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result does not depend on it.
\tparam PointRange a model of `ConstRange` (it must have an `iterator` type), e.g. a `CGAL::Point_set_3`
\tparam OutputIterator an output iterator accepting `Symmetry<Geom_traits, Index>`

\param points the input
\param out where the symmetries go
\param np `point_map` (by default `CGAL::Identity_property_map`, or the point set's own) and `normal_map`
(required, but for a `CGAL::Point_set_3` that has its own), `geom_traits`, and the named parameters of
`detect_symmetries()` for a mesh

\pre the preconditions of `sample_surface()` (for point sets), of `pair_samples()`
and of `cluster_transformations()` on their parameters, and `minimum_area_ratio` in [0, 1].
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<internal::is_point_range<PointRange>::value, int> = 0
#endif
          >
OutputIterator detect_symmetries(const PointRange& points, OutputIterator out,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits Geom_traits;
  typedef typename internal::Point_descriptor<PointRange>::type point_descriptor;
  auto sample = [&](const std::function<bool(double)>& callback) {
    return sample_surface<ConcurrencyTag>(points, np.callback(callback));
  };
  auto make_surface = [&](const Sample_set& samples, internal::Progress& progress) {
    std::vector<Eigen::Vector3d> positions, normals;
    internal::point_set_coordinates(points, np, positions, normals);
    return internal::Point_set_index(std::move(positions), std::move(normals), ConcurrencyTag(),
                                     internal::normal_smoothing_radius(samples.noise.level),
                                     internal::noise_sets_tolerance(samples), &progress);
  };
  std::vector<internal::Symmetry_record> found;
  Detection_statistics stats = internal::detect_symmetries<ConcurrencyTag>(sample, make_surface, found, np);
  const internal::Point_descriptor<PointRange> element(points);
  return internal::publish<Geom_traits, point_descriptor>(std::move(found), element, std::move(stats), out, np);
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_DETECT_SYMMETRIES_H
