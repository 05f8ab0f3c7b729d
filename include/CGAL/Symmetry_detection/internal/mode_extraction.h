// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_MODE_EXTRACTION_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_MODE_EXTRACTION_H

#include <CGAL/Symmetry_detection/Detection_statistics.h>
#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/internal/compose_symmetries.h>
#include <CGAL/Symmetry_detection/internal/extract_symmetry.h>
#include <CGAL/Symmetry_detection/internal/extraction_context.h>
#include <CGAL/Symmetry_detection/internal/pluggable_parameters.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>
#include <CGAL/Symmetry_detection/internal/progress.h>
#include <CGAL/Symmetry_detection/internal/surface_cells.h>
#include <CGAL/Symmetry_detection/internal/surface_components.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// The parameters of the extraction, read and checked once (`function` names
// the entry point in the messages).
struct Extraction_parameters
{
  double minimum_area = parameters::defaults::minimum_area_ratio;
  // whether a map of whole copies is kept below `minimum_area` (unless a
  // `minimum_area_ratio` is given: a user's value holds for every symmetry)
  bool copies_at_any_size = true;
  std::size_t maximum = parameters::defaults::maximum_number_of_symmetries;
  bool rigid_only = false;
  std::size_t number_of_seeds = parameters::defaults::number_of_seeds;
  // How far from the surface a mapped point may be and still count as
  // mapped: by default 1% of the input's scale and 3 noise levels, added in
  // quadrature (a mapped centroid and the noisy surface it lands on both
  // carry noise: at low noise their distance spreads over about 1.2 noise
  // levels, and the extraction wants 80% of a true region within half the
  // tolerance).
  double tolerance_ratio = parameters::defaults::distance_tolerance_ratio;
  double noise_factor = parameters::defaults::noise_tolerance_factor;

  template <class NamedParameters>
  static Extraction_parameters of(const NamedParameters& np, const std::string& function)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Extraction_parameters p;
    p.minimum_area = choose_parameter(get_parameter(np, internal_np::minimum_area_ratio), p.minimum_area);
    p.copies_at_any_size = CGAL::parameters::is_default_parameter<NamedParameters, internal_np::minimum_area_ratio_t>::value;
    p.maximum = choose_parameter(get_parameter(np, internal_np::maximum_number_of_symmetries), p.maximum);
    p.rigid_only = choose_parameter(get_parameter(np, internal_np::rigid_only), false);
    p.number_of_seeds = choose_parameter(get_parameter(np, internal_np::number_of_seeds), p.number_of_seeds);
    p.tolerance_ratio = choose_parameter(get_parameter(np, internal_np::distance_tolerance_ratio), p.tolerance_ratio);
    p.noise_factor = choose_parameter(get_parameter(np, internal_np::noise_tolerance_factor), p.noise_factor);
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(p.minimum_area >= 0 && p.minimum_area <= 1,
                                             function + ": minimum_area_ratio must be in [0, 1]");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(p.tolerance_ratio > 0 && p.tolerance_ratio <= 1,
                                             function + ": distance_tolerance_ratio must be in (0, 1]");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(p.noise_factor >= 0 && p.noise_factor <= 100,
                                             function + ": noise_tolerance_factor must be in [0, 100]");
    return p;
  }
  // the tolerance's term of the noise; with tolerance_ratio times a length
  // (the input's scale, or a region's), added in quadrature, the tolerance
  double noise_tolerance(const Sample_set& samples) const { return noise_factor * samples.noise.level; }
  // Whether the noise accounts for much of the tolerance (its term over half
  // of the clean one): true symmetries then share an error floor, and the
  // extraction measures on the denoised surface (Surface_index).
  bool noise_sets_tolerance(const Sample_set& samples) const
  {
    return noise_tolerance(samples) > 0.5 * tolerance_ratio * samples.scale;
  }
};

// Normals of a noisy mesh or scan are averaged over 10 noise levels (nothing
// on a clean one, whose noise level is below its elements' size).
inline double normal_smoothing_radius(double noise_level) { return 10. * noise_level; }

// The extraction of the modes of a voting cloud on `surface` (a
// Surface_index, a Point_set_index, or Surface_cells of one), as
// extract_symmetries() documents it, in named steps that share the state
// below. `run()` gives the symmetries; it sets the tolerance and the
// diagonal of `stats`, and reads its kernel size and noise flag. Once
// `progress` says the work is cancelled (checked before each mode), it gives
// the symmetries extracted until then.
template <class ConcurrencyTag, class Surface, class Metric, class NamedParameters>
class Mode_extraction
{
  typedef typename Pluggable<NamedParameters>::Lie_algebra_map Lie_algebra_map;

public:
  Mode_extraction(const Surface& surface, const Sample_set& samples, const Transformation_cloud& cloud,
                  const Metric& metric, const Extraction_parameters& parameters, const NamedParameters& np,
                  Progress& progress, Detection_statistics& stats)
      : m_surface(surface), m_samples(samples), m_cloud(cloud), m_metric(metric), m_parameters(parameters),
        m_progress(progress), m_stats(stats),
        m_context(surface, samples.support, parameters.tolerance_ratio, parameters.noise_tolerance(samples),
                  samples.scale, parameters.minimum_area, parameters.copies_at_any_size, cloud.mirror),
        m_lie(Pluggable<NamedParameters>::lie_algebra_map(np)), m_noisy(stats.noise_sets_tolerance),
        m_components(surface)
  {
    stats.tolerance = m_context.tolerance;
    stats.bbox_diagonal = m_context.diagonal;
    // about 4000 faces (points), evenly strided, to tell how much of the surface a transformation maps
    for(std::size_t f = 0; f < surface.number_of_faces(); f += (std::max<std::size_t>)(1, surface.number_of_faces() / 4000))
      m_probe_faces.push_back(f);
    m_parts.find_components(surface); // (for maps_whole_copies(), from the first mode on)
  }

  std::vector<Symmetry_record> run(const std::vector<Cluster>& clusters)
  {
    extract_leading_modes(clusters);
    if(!m_cancelled)
      extract_lone_components();
    // the floor may have dropped since a symmetry was kept
    if(m_noisy)
      m_found.erase(std::remove_if(m_found.begin(), m_found.end(),
                                   [&](const Symmetry_record& s) { return s.rms_error > 1.4 * m_floor; }),
                    m_found.end());
    // a chunk, and the products after it, may go past the most reported:
    // the most voted are kept
    if(m_found.size() > m_parameters.maximum) {
      std::stable_sort(m_found.begin(), m_found.end(),
                       [](const Symmetry_record& a, const Symmetry_record& b) { return a.votes > b.votes; });
      m_found.resize(m_parameters.maximum);
    }
    // (once cancelled, what was extracted until then: each symmetry whole)
    return std::move(m_found);
  }

private:
  // No fixed number of modes: they are taken by votes in chunks of 8
  // (extracted in parallel, merged in mode order), the 30 most-voted ones and
  // then as long as one of the last 8 chunks found a new map of whole copies
  // of a part onto others (voted or composed: many copies have many
  // symmetries, each with few votes).
  static constexpr std::size_t chunk = 8, patience = 8, leading = 30;

  // the transformation of a mode in the input's coordinates (the modes are
  // points of the map's domain, in the votes' coordinates)
  Eigen::Matrix4d transformation_of(const Cluster& cluster) const
  {
    const Eigen::Matrix4d& N = m_cloud.normalization;
    const Eigen::Matrix4d N_inv = N.inverse();
    const Eigen::Matrix4d A = m_lie.exp(cluster.center);
    return Eigen::Matrix4d(N_inv * (cluster.mirrored ? Eigen::Matrix4d(N * m_cloud.mirror * N_inv * A) : A) * N);
  }

  // the faces of a mode's votes' sources (targets for votes of T^-1)
  std::vector<std::size_t> seeds_of(const Cluster& cluster) const
  {
    std::vector<std::size_t> seeds;
    for(std::size_t id : cluster.members) {
      const Transformation& t = m_cloud.transformations[id];
      const bool forward = (t.log - cluster.center).squaredNorm() <= (t.log + cluster.center).squaredNorm();
      seeds.push_back(m_surface.element_of(m_samples.samples[forward ? t.source : t.target].face));
    }
    return seeds;
  }

  // A mode: its region grown from its seeds, T refined on it and the region
  // regrown, twice. Under noise the weak motions (the tilt of a gear's axis)
  // take more steps to settle: 5 left the gear at 1 mean edge of noise 1-4%
  // of its diagonal off. Whether `s` is a symmetry.
  bool extract(const Cluster& cluster, Symmetry_record& s) const
  {
    const double tolerance = m_context.tolerance;
    const bool similarities = !m_parameters.rigid_only;
    const int refinement_steps = m_noisy ? 10 : 5;
    Eigen::Matrix4d T = transformation_of(cluster);
    const std::vector<std::size_t> seeds = seeds_of(cluster);
    std::vector<std::size_t> region = grow_region(m_surface, T, seeds, 3. * tolerance);
    // a mode of scattered votes maps almost nothing even within 3 tolerances:
    // it is rejected before any refinement (a small copy is no such mode)
    if(area_of(m_surface, region) < 0.25 * m_parameters.minimum_area * m_surface.total_area() &&
       !maps_whole_copies(T, region, 3. * tolerance))
      return false;
    const double mode_scale = scale_of(T);
    for(int round = 0; round < 2 && region.size() >= 4; ++round) {
      T = refine(m_surface, T, subset(region_points(m_surface, region), 500), similarities, refinement_steps);
      if(m_context.near_identity(T) || diverged(T, mode_scale))
        return false;
      region = grow_region(m_surface, T, seeds, round == 0 ? 2. * tolerance : tolerance);
    }
    // corrections of slides the votes and the refinement leave in (gears)
    drop_axial_slide(m_surface, T, region, seeds, tolerance, m_samples.scale, similarities);
    fix_weak_slide(m_surface, T, region, seeds, m_probe_faces, tolerance, similarities);
    if(diverged(T, mode_scale))
      return false;
    add_unreached_components(m_surface, m_components, T, region, tolerance);
    s.votes = cluster.members.size();
    return m_context.measure(T, region, s, maps_whole_copies(T, region, tolerance));
  }

  static double scale_of(const Eigen::Matrix4d& T) { return std::cbrt(std::abs(T.topLeftCorner<3, 3>().determinant())); }

  // Whether the refinement of a mode of scale `mode_scale` ran away: T is
  // not finite, or its scale left [1/4, 4] times the mode's. A similarity
  // that shrinks its region to a point maps it onto the surface, and the
  // point-to-plane refinement can slide into that (a fuzzed scan of 59
  // points reached scales of 1e-167 and 1e185, whose classification then
  // read an uninitialised rank: Eigen 3.4's SVD of a non-finite matrix).
  // The votes' scale (the curvature ratio) is within about 10%.
  static bool diverged(const Eigen::Matrix4d& T, double mode_scale)
  {
    const double ratio = scale_of(T) / mode_scale;
    return !T.allFinite() || !(ratio >= 0.25 && ratio <= 4.);
  }

  // Whether T maps `region`, whole components (80% of their area), onto
  // other whole components within `tolerance`: a copy of a part, which
  // counts at any size (three copies at scales drawn in [1/4, 4] may have
  // one of a fraction of a percent of the area; on 20 draws, 16 of their 60
  // similarities were missed, each from a copy under 2%). Tested only where the area (the
  // smaller of the region and its image, as measure() takes it) is short.
  bool maps_whole_copies(const Eigen::Matrix4d& T, const std::vector<std::size_t>& region, double tolerance) const
  {
    const double w2 = std::pow(std::abs(T.topLeftCorner<3, 3>().determinant()), 2. / 3.);
    if(!m_parameters.copies_at_any_size ||
       area_of(m_surface, region) * (std::min)(1., w2) >= m_parameters.minimum_area * m_surface.total_area())
      return false; // (not needed, or not asked for)
    Symmetry_record s;
    s.matrix = T;
    s.region_faces = region;
    return m_parts.maps_copies(m_surface, region, image_faces(m_surface, s, tolerance));
  }

  // A duplicate (the same transformation or its inverse) adds its votes to
  // the one found first; the better extraction (larger region) stays.
  void merge(Symmetry_record&& s)
  {
    for(Symmetry_record& k : m_found)
      if(m_context.same(k.matrix, s.matrix)) {
        const std::size_t votes = k.votes + s.votes;
        if(s.region_area > k.region_area)
          k = std::move(s);
        k.votes = votes;
        k.composed = false;
        return;
      }
    m_found.push_back(std::move(s));
  }

  // The next chunk of `list` from `next` on (advancing it), skipping modes
  // that a found map of copies already explains (they add their votes to it).
  std::vector<std::size_t> unexplained_chunk(const std::vector<Cluster>& list, std::size_t& next)
  {
    std::vector<std::size_t> picked;
    for(; next < list.size() && picked.size() < chunk; ++next) {
      bool explained = false;
      const Eigen::Matrix4d T = transformation_of(list[next]);
      for(std::size_t k = 0; k < m_parts.points.size() && !explained; ++k)
        if(m_parts.same(m_context, m_found, k, T)) {
          explained = true;
          m_found[k].votes += list[next].members.size();
          m_found[k].composed = false;
        }
      if(!explained)
        picked.push_back(next);
    }
    return picked;
  }

  // Extracts the next chunk of `list` (in parallel, merged in mode order),
  // then adds the products of the found maps of copies through the copies
  // they share (`add_compositions()`): whether that found a new map of copies.
  // Under noise that sets the tolerance, a true symmetry's error is the
  // noise floor, the lowest among the extracted modes, and an accidental
  // one's is at least 1.5 times it (measured on copies under 0.5 to 2 mean
  // edges of noise: 1.5 to 1.7 times).
  bool extract_chunk(const std::vector<Cluster>& list, std::size_t& next)
  {
    const std::vector<std::size_t> picked = unexplained_chunk(list, next);
    std::vector<Symmetry_record> candidates(picked.size());
    std::vector<char> kept(picked.size(), 0);
    std::vector<std::size_t> slots(picked.size());
    std::iota(slots.begin(), slots.end(), std::size_t(0));
    CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t k) {
      if(m_progress.cancelled())
        return false;
      kept[k] = extract(list[picked[k]], candidates[k]) ? 1 : 0;
      return m_progress(0.7 + 0.25 * double(next) / double(list.size()));
    });
    if(m_progress.cancelled())
      return false;
    for(std::size_t k = 0; k < picked.size(); ++k)
      if(kept[k])
        m_floor = (std::min)(m_floor, candidates[k].rms_error);
    for(std::size_t k = 0; k < picked.size(); ++k)
      if(kept[k] && !(m_noisy && candidates[k].rms_error > 1.4 * m_floor))
        merge(std::move(candidates[k]));
    return add_compositions<ConcurrencyTag>(m_context, m_found, m_parts, m_parameters.maximum,
                                            !m_parameters.rigid_only, &m_progress);
  }

  // the modes of the whole cloud, by votes
  void extract_leading_modes(const std::vector<Cluster>& clusters)
  {
    std::size_t next = 0, idle = patience;
    while(next < clusters.size() && (next < leading || idle < patience) && m_found.size() < m_parameters.maximum) {
      if(!m_progress(0.7 + 0.25 * double(next) / double(clusters.size()))) {
        m_cancelled = true;
        return;
      }
      idle = extract_chunk(clusters, next) ? 0 : idle + 1;
    }
  }

  // the components that no map of copies reaches, largest first (none if
  // no map of copies was found); of any size where a map of whole copies
  // counts at any size (`maps_whole_copies()`), else of `minimum_area` at least
  std::vector<std::size_t> lone_components() const
  {
    const std::vector<char> reached = m_parts.reached_components();
    std::vector<std::size_t> lone;
    if(std::find(reached.begin(), reached.end(), 1) == reached.end())
      return lone;
    for(std::size_t c = 0; c < reached.size(); ++c)
      if(!reached[c] && (m_parameters.copies_at_any_size ||
                         m_parts.component_area[c] >= m_parameters.minimum_area * m_surface.total_area()))
        lone.push_back(c);
    std::stable_sort(lone.begin(), lone.end(),
                     [&](std::size_t a, std::size_t b) { return m_parts.component_area[a] > m_parts.component_area[b]; });
    return lone;
  }

  // the votes with a sample on component c
  std::vector<std::size_t> votes_on(std::size_t c) const
  {
    std::vector<std::size_t> own;
    for(std::size_t id = 0; id < m_cloud.transformations.size(); ++id) {
      const Transformation& t = m_cloud.transformations[id];
      if(m_parts.component[m_surface.element_of(m_samples.samples[t.source].face)] == c ||
         m_parts.component[m_surface.element_of(m_samples.samples[t.target].face)] == c)
        own.push_back(id);
    }
    return own;
  }

  // A copy that no map of copies reaches got too few votes per pair for a
  // mode of the whole cloud (the climb runs on a subset of it): its own
  // votes are clustered alone, with the same kernel, and their modes
  // extracted until a map of copies reaches it; the products then reach the
  // rest. Largest copies first; a few in a row that find nothing end it
  // (parts that have no copy).
  void extract_lone_components()
  {
    const std::vector<std::size_t> lone = lone_components();
    std::vector<char> reached = m_parts.reached_components();
    for(std::size_t k = 0, misses = 0; k < lone.size() && misses < 4 && m_found.size() < m_parameters.maximum; ++k) {
      const std::size_t c = lone[k];
      if(reached[c])
        continue;
      if(!m_progress(0.95 + 0.05 * double(k) / double(lone.size()))) {
        m_cancelled = true;
        return;
      }
      const std::vector<std::size_t> own = votes_on(c);
      const std::size_t seeds =
          (std::max<std::size_t>)(64, m_parameters.number_of_seeds * own.size() / m_cloud.transformations.size());
      const std::vector<Cluster> modes =
          mean_shift_modes<ConcurrencyTag>(m_cloud, own, m_metric, m_stats.kernel_size, seeds, m_progress);
      for(std::size_t from = 0; from < modes.size() && from < 2 * chunk && !reached[c] && m_found.size() < m_parameters.maximum;) {
        extract_chunk(modes, from);
        reached = m_parts.reached_components();
      }
      misses = reached[c] ? 0 : misses + 1;
    }
  }

  const Surface& m_surface;
  const Sample_set& m_samples;
  const Transformation_cloud& m_cloud;
  const Metric& m_metric;
  const Extraction_parameters m_parameters;
  Progress& m_progress;
  Detection_statistics& m_stats;
  const Extraction_context<Surface> m_context;
  const Lie_algebra_map m_lie;
  const bool m_noisy; // the noise sets the tolerance (the surface is then the denoised one)
  const Surface_components m_components;
  std::vector<std::size_t> m_probe_faces;
  std::vector<Symmetry_record> m_found;
  Shared_parts m_parts;
  double m_floor = std::numeric_limits<double>::infinity(); // the lowest error extracted
  bool m_cancelled = false;
};

// Surfaces of more elements than this are extracted on cells of them
// (Surface_cells): the work of a mode is then bounded.
constexpr std::size_t maximum_extraction_cells = 65536;

// The modes extracted on `surface`, or on cells of it whose regions are then
// resolved to its elements (Surface_cells::resolve(), at the tolerance).
template <class ConcurrencyTag, class Surface, class Metric, class NamedParameters>
std::vector<Symmetry_record> extract_modes(const Surface& surface, const Sample_set& samples,
                                           const Transformation_cloud& cloud, const std::vector<Cluster>& clusters,
                                           const Metric& metric, const Extraction_parameters& parameters,
                                           const NamedParameters& np, Progress& progress, Detection_statistics& stats)
{
  if(progress.cancelled()) // (`surface` may be incomplete)
    return std::vector<Symmetry_record>();
  if(surface.number_of_faces() <= maximum_extraction_cells)
    return Mode_extraction<ConcurrencyTag, Surface, Metric, NamedParameters>(surface, samples, cloud, metric, parameters,
                                                                            np, progress, stats).run(clusters);
  const Surface_cells<Surface> cells(surface, maximum_extraction_cells);
  if(!progress(0.7))
    return std::vector<Symmetry_record>();
  std::vector<Symmetry_record> found =
      Mode_extraction<ConcurrencyTag, Surface_cells<Surface>, Metric, NamedParameters>(
          cells, samples, cloud, metric, parameters, np, progress, stats).run(clusters);
  CGAL::for_each<ConcurrencyTag>(found, [&](Symmetry_record& s) {
    s.region_faces = cells.resolve(s.matrix, s.region_faces, stats.tolerance);
    s.region_area = area_of(surface, s.region_faces);
    s.area_rel = s.region_area / surface.total_area();
    return true;
  });
  return found;
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_MODE_EXTRACTION_H
