// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_EXTRACT_SYMMETRIES_H
#define CGAL_SYMMETRY_DETECTION_EXTRACT_SYMMETRIES_H

#include <CGAL/Symmetry_detection/Detection_statistics.h>
#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/sample_surface.h>
#include <CGAL/Symmetry_detection/internal/extract_symmetry.h>
#include <CGAL/Symmetry_detection/internal/mode_extraction.h>
#include <CGAL/Symmetry_detection/internal/pluggable_parameters.h>
#include <CGAL/Symmetry_detection/internal/progress.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The surface the extraction works on for a mesh: its faces, in the order of
// `faces(mesh)`, with the normals smoothed under noise, denoised if `noisy`.
template <class ConcurrencyTag, class PolygonMesh, class NamedParameters>
Surface_index mesh_surface(const PolygonMesh& mesh, const NamedParameters& np, double noise_level, bool noisy,
                           Progress& progress)
{
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, mesh));
  return Surface_index(mesh, vpm, normal_smoothing_radius(noise_level), noisy, ConcurrencyTag(), &progress);
}

// The same for a point set with oriented normals: its points, in its order.
template <class ConcurrencyTag, class PointRange, class NamedParameters>
Point_set_index point_set_surface(const PointRange& points, const NamedParameters& np, double noise_level, bool noisy,
                                  Progress& progress)
{
  std::vector<Eigen::Vector3d> positions, normals;
  point_set_coordinates(points, np, positions, normals);
  return Point_set_index(std::move(positions), std::move(normals), ConcurrencyTag(), normal_smoothing_radius(noise_level),
                         noisy, &progress);
}

// What the extraction stage knows of the detection before it starts: the
// samples' and the cloud's measures, and the kernel size of the clustering
// with the same named parameters.
template <class NamedParameters>
Detection_statistics statistics_before_extraction(const Sample_set& samples, const Transformation_cloud& cloud,
                                                  const std::vector<Cluster>& clusters,
                                                  const Extraction_parameters& parameters, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Detection_statistics stats;
  stats.samples = samples.samples.size();
  stats.corner_samples = samples.corners;
  stats.scale = samples.scale;
  stats.noise_level = samples.noise.level;
  stats.number_of_neighbors = samples.noise.number_of_neighbors;
  stats.noise_sets_tolerance = parameters.noise_sets_tolerance(samples);
  stats.pairs = cloud.pairs_tested;
  stats.pairs_thinned = cloud.pairs_thinned;
  stats.reference_reflection = cloud.mirror;
  stats.normalization = cloud.normalization;
  stats.transformations = cloud.transformations.size();
  stats.clusters = clusters.size();
  const double ratio = choose_parameter(get_parameter(np, internal_np::kernel_size_ratio), parameters::defaults::kernel_size_ratio);
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  stats.kernel_size = kernel_size(cloud, Pluggable<NamedParameters>::metric(np), ratio, seed);
  return stats;
}

// Sorts `found` by votes and writes it to `out` as Symmetry<GeomTraits,
// FaceDescriptor>, the i-th element of the input being `element(i)`, and
// `stats` to the `statistics` named parameter of np.
template <class GeomTraits, class FaceDescriptor, class ElementOf, class OutputIterator, class NamedParameters>
OutputIterator publish(std::vector<Symmetry_record>&& found, const ElementOf& element, Detection_statistics&& stats,
                       OutputIterator out, const NamedParameters& np)
{
  std::stable_sort(found.begin(), found.end(),
                   [](const Symmetry_record& a, const Symmetry_record& b) { return a.votes > b.votes; });
  Detection_statistics* statistics = Pluggable<NamedParameters>::statistics(np);
  if(statistics)
    *statistics = stats;
  const std::shared_ptr<const Detection_statistics> detection = std::make_shared<const Detection_statistics>(std::move(stats));
  for(Symmetry_record& s : found)
    *out++ = Symmetry_access::make<GeomTraits, FaceDescriptor>(std::move(s), element, detection);
  return out;
}

// The extraction stage on the surface `make_surface(samples, noisy, progress)` makes
// (Surface_index or Point_set_index), with its own progress and statistics.
template <class ConcurrencyTag, class SurfaceMaker, class NamedParameters>
std::vector<Symmetry_record> extract_stage(SurfaceMaker make_surface, const Sample_set& samples,
                                           const Transformation_cloud& cloud, const std::vector<Cluster>& clusters,
                                           const NamedParameters& np, Detection_statistics& stats)
{
  const Extraction_parameters parameters = Extraction_parameters::of(np, "extract_symmetries");
  stats = statistics_before_extraction(samples, cloud, clusters, parameters, np);
  // (the extraction reports its progress in [0.7, 1], its part of the pipeline's)
  const std::function<bool(double)> callback = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
  Progress progress(callback ? std::function<bool(double)>([callback](double x) {
                      return callback((std::min)(1., (std::max)(0., (x - 0.7) / 0.3)));
                    })
                             : callback);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Symmetry_record> found = extract_modes<ConcurrencyTag>(
      make_surface(samples, stats.noise_sets_tolerance, progress), samples, cloud, clusters,
      Pluggable<NamedParameters>::metric(np), parameters, np, progress, stats);
  stats.timings_ms[3] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  progress.report(1.);
  return found;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

extracts the symmetries of the triangle mesh `mesh` from the modes of its
voting cloud: the last stage of `detect_symmetries()`, which documents what
it does (region growing, refinement, the tests that keep a mode, the
merging of duplicates and the composition of maps of copies). Call it after
`sample_surface()`, `pair_samples()` and `cluster_transformations()` on
`mesh`, with the same named parameters: the stages and `detect_symmetries()`
then give the same symmetries. The symmetries are written sorted by votes,
as `Symmetry<Geom_traits, face_descriptor>` objects (see
`detect_symmetries()`).

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result does not depend on it.
\tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles
\tparam OutputIterator an output iterator accepting
`Symmetry<Geom_traits, boost::graph_traits<PolygonMesh>::face_descriptor>`

\param mesh the input of the stages
\param samples the output of `sample_surface()` on `mesh`
\param cloud the output of `pair_samples()` on `samples`
\param clusters the output of `cluster_transformations()` on `cloud`
\param out where the symmetries go
\param np optional named parameters among:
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
\cgalParamNBegin{parameters::lie_algebra_map}
  \cgalParamDescription{the map whose `exp` maps the modes back to transformations: that of `pair_samples()`}
  \cgalParamType{a model of `LieAlgebraMap`}
  \cgalParamDefault{`Sim3_log_map<>`}
\cgalParamNEnd
\cgalParamNBegin{parameters::metric}
  \cgalParamDescription{the distance between votes: that of `cluster_transformations()` (copies of a part that no map of copies reaches get their own votes clustered with it)}
  \cgalParamType{a model of `AdjointInvariantMetric`}
  \cgalParamDefault{`Adjoint_invariant_metric<>(1\, 1\, 1\, 0.02)`}
\cgalParamNEnd
\cgalParamNBegin{parameters::kernel_size_ratio}
  \cgalParamDescription{that of `cluster_transformations()`: the kernel size is measured again with it (and `random_seed`)\, for the same reason}
  \cgalParamType{`double`}
  \cgalParamDefault{0.02}
\cgalParamNEnd
\cgalParamNBegin{parameters::number_of_seeds}
  \cgalParamDescription{that of `cluster_transformations()`: the seeds of those lone copies are in proportion}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{2000}
\cgalParamNEnd
\cgalParamNBegin{random_seed}
  \cgalParamDescription{that of `cluster_transformations()`}
  \cgalParamType{`unsigned int`}
  \cgalParamDefault{0}
\cgalParamNEnd
\cgalParamNBegin{parameters::rigid_only}
  \cgalParamDescription{whether the refinement keeps the scale at 1}
  \cgalParamType{`bool`}
  \cgalParamDefault{`false`}
\cgalParamNEnd
\cgalParamNBegin{parameters::minimum_area_ratio}
  \cgalParamDescription{smallest region kept\, over the total area; when it is not given\, a map of whole components onto others (a copy) is kept at any size}
  \cgalParamType{`double`}
  \cgalParamDefault{0.02}
\cgalParamNEnd
\cgalParamNBegin{parameters::maximum_number_of_symmetries}
  \cgalParamDescription{most symmetries reported\, voted and composed}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{1000}
\cgalParamNEnd
\cgalParamNBegin{parameters::distance_tolerance_ratio}
  \cgalParamDescription{the distance within which a mapped point counts as on the surface of a clean input\, over the input's scale}
  \cgalParamType{`double`}
  \cgalParamDefault{0.01}
\cgalParamNEnd
\cgalParamNBegin{parameters::noise_tolerance_factor}
  \cgalParamDescription{the noise levels added in quadrature to that distance (see \ref SD_noise)}
  \cgalParamType{`double`}
  \cgalParamDefault{3}
\cgalParamNEnd
\cgalParamNBegin{parameters::statistics}
  \cgalParamDescription{receives what the stages measured: the samples'\, the cloud's and the clusters' counts\, the kernel size\, the tolerance\, and the extraction's time (the others are 0)}
  \cgalParamType{`Detection_statistics*`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalParamNBegin{callback}
  \cgalParamDescription{called with the progress in [0\, 1]; returning `false` cancels: the symmetries extracted until then are written (as for `detect_symmetries()`)}
  \cgalParamType{`std::function<bool(double)>`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalNamedParamsEnd

\pre `minimum_area_ratio` in [0, 1], `distance_tolerance_ratio` in (0, 1], `noise_tolerance_factor` in [0, 100].
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PolygonMesh, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<!internal::is_point_range<PolygonMesh>::value, int> = 0
#endif
          >
OutputIterator extract_symmetries(const PolygonMesh& mesh, const Sample_set& samples, const Transformation_cloud& cloud,
                                  const std::vector<Cluster>& clusters, OutputIterator out,
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename GetGeomTraits<PolygonMesh, NamedParameters>::type Geom_traits;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  auto make_surface = [&](const Sample_set& sampled, bool noisy, internal::Progress& progress) {
    return internal::mesh_surface<ConcurrencyTag>(mesh, np, sampled.noise.level, noisy, progress);
  };
  Detection_statistics stats;
  std::vector<internal::Symmetry_record> found =
      internal::extract_stage<ConcurrencyTag>(make_surface, samples, cloud, clusters, np, stats);
  const std::vector<face_descriptor> elements(faces(mesh).begin(), faces(mesh).end());
  return internal::publish<Geom_traits, face_descriptor>(
      std::move(found), [&](std::size_t i) { return elements[i]; }, std::move(stats), out, np);
}

/*!
\ingroup PkgSymmetryDetectionRef

extracts the symmetries of a point set with oriented normals from the modes
of its voting cloud: as `extract_symmetries()` for a mesh, on the surface
`detect_symmetries()` uses for a point set; the regions hold points (see
`detect_symmetries()` for a point set).

\param points the input of the stages
\param samples, cloud, clusters the outputs of `sample_surface()`, `pair_samples()` and `cluster_transformations()`
\param out where the symmetries go, as `Symmetry<Geom_traits, Index>`
\param np `point_map`, `normal_map` and `geom_traits` (as for `detect_symmetries()`), and the named
parameters of `extract_symmetries()` for a mesh
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<internal::is_point_range<PointRange>::value, int> = 0
#endif
          >
OutputIterator extract_symmetries(const PointRange& points, const Sample_set& samples, const Transformation_cloud& cloud,
                                  const std::vector<Cluster>& clusters, OutputIterator out,
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits Geom_traits;
  typedef typename internal::Point_descriptor<PointRange>::type point_descriptor;
  auto make_surface = [&](const Sample_set& sampled, bool noisy, internal::Progress& progress) {
    return internal::point_set_surface<ConcurrencyTag>(points, np, sampled.noise.level, noisy, progress);
  };
  Detection_statistics stats;
  std::vector<internal::Symmetry_record> found =
      internal::extract_stage<ConcurrencyTag>(make_surface, samples, cloud, clusters, np, stats);
  const internal::Point_descriptor<PointRange> element(points);
  return internal::publish<Geom_traits, point_descriptor>(std::move(found), element, std::move(stats), out, np);
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_EXTRACT_SYMMETRIES_H
