// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_DETECT_SYMMETRIES_H
#define CGAL_SYMMETRY_DETECTION_DETECT_SYMMETRIES_H

#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/extract_symmetries.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/sample_surface.h>
#include <CGAL/Symmetry_detection/internal/mode_extraction.h>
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

// The pipeline, for meshes and point sets alike: `sample(callback)` returns
// the Sample_set, `make_surface(samples, noisy, progress)` the surface the extraction
// works on (Surface_index or Point_set_index, denoised if `noisy`). Puts the
// symmetries in `found` (if cancelled, those extracted until then) and
// returns what was measured.
template <class ConcurrencyTag, class Sampler, class SurfaceMaker, class NamedParameters>
Detection_statistics detect_symmetries(Sampler sample, SurfaceMaker make_surface, std::vector<Symmetry_record>& found,
                                       const NamedParameters& np)
{
  typedef std::chrono::steady_clock Clock;
  // (checked before any work; the other parameters are checked by the stages that read them, first)
  const Extraction_parameters parameters = Extraction_parameters::of(np, "detect_symmetries");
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
  stats.noise_sets_tolerance = parameters.noise_sets_tolerance(samples);
  if(!progress.report(0.2))
    return stats;
  const Transformation_cloud cloud = pair_samples<ConcurrencyTag>(samples, np.callback(progress.part(0.2, 0.5)));
  auto t2 = Clock::now();
  stats.timings_ms[1] = ms(t1, t2);
  stats.pairs = cloud.pairs_tested;
  stats.pairs_thinned = cloud.pairs_thinned;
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

  found = extract_modes<ConcurrencyTag>(make_surface(samples, stats.noise_sets_tolerance, progress), samples, cloud, clusters,
                                        Pluggable<NamedParameters>::metric(np), parameters, np, progress, stats);
  stats.timings_ms[3] = ms(t3, Clock::now());
  progress.report(1.);
  return stats;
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

Chains `sample_surface()`, `pair_samples()`, `cluster_transformations()` and
`extract_symmetries()`, which extracts the modes by decreasing votes, in chunks of 8: the 30
most-voted ones, and further ones as long as one of the last 8 chunks found
a new map of whole connected components onto others (copies of a part), or
until `maximum_number_of_symmetries` are found; a mode that a found symmetry
already is (on that symmetry's region, for a map of copies) adds its votes
to it and is not extracted, and a mode that maps less than a quarter
of `minimum_area_ratio` from its votes' faces within 3 tolerances (and
no whole copy, see below) is rejected before any refinement. For each
extracted mode, the symmetric region is grown
over the faces from those of the mode's votes (faces whose centroid the
transformation maps within the tolerance onto the surface, with
agreeing normals, and a face of more than 16 tolerances squared also its
points halfway from the centroid to its corners, within twice the
tolerance, unless the surface is denoised; the tolerance is 1% of the input's scale
(`distance_tolerance_ratio`) and 3 times its noise level
(`noise_tolerance_factor` times `Sample_set::Noise::level`), added in quadrature, and the normals
of a noisy mesh are averaged over the connected faces within 10 noise levels;
a mesh of more than 65,536 faces is grown over cells of connected faces, one
face tested per cell, and the regions of the symmetries found are resolved
to faces at the end, testing those of the cells at their border), the transformation is refined on it (ICP on about 500 of its faces, keeping a
reflection a reflection) and the region regrown; a screw (glide reflection)
whose rotation (reflection) alone holds on a region at least as large becomes
that rotation (reflection), refined on that region, since refinement cannot fix a slide that only
small parts of the region resist (the end faces of a gear); the RMS error and area are
measured there. Symmetries whose region (or its image, if smaller) covers
less than `minimum_area_ratio` of the surface are dropped, unless they map whole connected
components (80% of their area) onto other whole components and `minimum_area_ratio` is not given:
a copy of a part then counts at any size (three copies at scales drawn in [1/4, 4] may have one of a
fraction of a percent of the area). So are accidental partial symmetries: those
whose RMS error exceeds 30% of the tolerance while less than 80% of their
region maps within half of it (parts that merely cross each other within
the tolerance spread their errors over it), the tolerance being here that
of the region's image where it is smaller (`distance_tolerance_ratio`
times the image's RMS distance to its centroid, and the noise's term, but
at least the spacing of its faces: small parts far apart are judged as
they would be alone), and, when the noise accounts
for much of the tolerance (3 noise levels above half of 1% of the scale:
`Detection_statistics::noise_sets_tolerance`), those whose RMS error exceeds 1.4 times the lowest of all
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
of copies are found, a connected component that none of them reaches (of any size, or of
`minimum_area_ratio` at least when it is given; its pairs got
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
  \cgalParamDescription{the tolerance of a clean input over its scale (the distance within which a mapped point counts as on the surface)}
  \cgalParamType{`double`}
  \cgalParamDefault{0.01}
\cgalParamNEnd
\cgalParamNBegin{parameters::noise_tolerance_factor}
  \cgalParamDescription{the noise levels added in quadrature to it (see \ref SD_noise)}
  \cgalParamType{`double`}
  \cgalParamDefault{3}
\cgalParamNEnd
\cgalNamedParamsEnd

\pre the preconditions of `sample_surface()` (for meshes), of `pair_samples()` and
of `cluster_transformations()` on their parameters, `minimum_area_ratio` in [0, 1],
`distance_tolerance_ratio` in (0, 1] and `noise_tolerance_factor` in [0, 100].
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
  auto sample = [&](const std::function<bool(double)>& callback) {
    return sample_surface<ConcurrencyTag>(mesh, np.callback(callback));
  };
  auto make_surface = [&](const Sample_set& samples, bool noisy, internal::Progress& progress) {
    return internal::mesh_surface<ConcurrencyTag>(mesh, np, samples.noise.level, noisy, progress);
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
and of `cluster_transformations()` on their parameters, `minimum_area_ratio` in [0, 1],
`distance_tolerance_ratio` in (0, 1] and `noise_tolerance_factor` in [0, 100].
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
  auto make_surface = [&](const Sample_set& samples, bool noisy, internal::Progress& progress) {
    return internal::point_set_surface<ConcurrencyTag>(points, np, samples.noise.level, noisy, progress);
  };
  std::vector<internal::Symmetry_record> found;
  Detection_statistics stats = internal::detect_symmetries<ConcurrencyTag>(sample, make_surface, found, np);
  const internal::Point_descriptor<PointRange> element(points);
  return internal::publish<Geom_traits, point_descriptor>(std::move(found), element, std::move(stats), out, np);
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_DETECT_SYMMETRIES_H
