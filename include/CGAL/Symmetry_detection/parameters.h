// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_PARAMETERS_H
#define CGAL_SYMMETRY_DETECTION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
enum umbilic_ratio_t { umbilic_ratio };
enum number_of_neighbors_t { number_of_neighbors };
enum flatness_threshold_t { flatness_threshold };
enum sharp_angle_t { sharp_angle };
enum rigid_only_t { rigid_only };
enum reflections_t { reflections };
enum curvature_tolerance_t { curvature_tolerance };
enum alignment_tolerance_t { alignment_tolerance };
enum maximum_number_of_votes_t { maximum_number_of_votes };
enum kernel_size_ratio_t { kernel_size_ratio };
enum number_of_seeds_t { number_of_seeds };
enum minimum_area_ratio_t { minimum_area_ratio };
enum distance_tolerance_ratio_t { distance_tolerance_ratio };
enum noise_tolerance_factor_t { noise_tolerance_factor };
enum maximum_number_of_symmetries_t { maximum_number_of_symmetries };
enum global_area_ratio_t { global_area_ratio };
enum statistics_t { statistics };
enum lie_algebra_map_t { lie_algebra_map };
enum metric_t { metric };
enum normalize_input_t { normalize_input };
} // namespace internal_np
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

Named parameters of the package. CGAL 5.5 has no hook to add names to
`CGAL::parameters`, so the package's own names are free functions here that
take an optional pack to extend: the parameters of CGAL itself are reached
through it, e.g.
`parameters::umbilic_ratio(0.8, CGAL::parameters::random_seed(7).number_of_samples(1000))`.
The functions of `CGAL::parameters` are also available in this namespace.
*/
namespace parameters {

using namespace CGAL::parameters;

/// The default values of the package's parameters, in one place (the
/// command-line program reports them from here).
namespace defaults {
constexpr std::size_t number_of_samples = 2000;   ///< `number_of_samples`
constexpr std::size_t number_of_neighbors = 32;   ///< `number_of_neighbors`
constexpr double umbilic_ratio = 0.75;            ///< `umbilic_ratio`
constexpr double flatness_threshold = 0.05;       ///< `flatness_threshold`
constexpr double sharp_angle = 30;                ///< `sharp_angle` (degrees)
constexpr double curvature_tolerance = 0.15;      ///< `curvature_tolerance`
constexpr double alignment_tolerance = 1.0;       ///< `alignment_tolerance`
constexpr std::size_t maximum_number_of_votes = 1000000; ///< `maximum_number_of_votes`
constexpr double kernel_size_ratio = 0.02;        ///< `kernel_size_ratio`
constexpr std::size_t number_of_seeds = 2000;     ///< `number_of_seeds`
/// regulariser \f$ \varepsilon \f$ of the metric `detect_symmetries()` clusters with (radians)
constexpr double clustering_epsilon = 0.02;
/// weight \f$ \gamma \f$ of the log-scale in the metric `detect_symmetries()` clusters with
constexpr double clustering_gamma = 1.0;
constexpr double minimum_area_ratio = 0.02;       ///< `minimum_area_ratio`
constexpr double distance_tolerance_ratio = 0.01; ///< `distance_tolerance_ratio`
constexpr double noise_tolerance_factor = 3;      ///< `noise_tolerance_factor`
constexpr std::size_t maximum_number_of_symmetries = 1000; ///< `maximum_number_of_symmetries`
constexpr double global_area_ratio = 0.85;        ///< `global_area_ratio`
} // namespace defaults

/// \cond SKIP_IN_MANUAL
#define CGAL_SYMMETRY_DETECTION_PARAMETER(NAME)                                                        \
  template <class T, class T2 = bool, class Tag2 = CGAL::internal_np::all_default_t,                   \
            class Base2 = CGAL::internal_np::No_property>                                              \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t, CGAL::Named_function_parameters<T2, Tag2, Base2> > \
  NAME(const T& value, const CGAL::Named_function_parameters<T2, Tag2, Base2>& base =                  \
                           CGAL::Named_function_parameters<T2, Tag2, Base2>())                         \
  {                                                                                                    \
    return {value, base};                                                                              \
  }
/// \endcond

/// ratio \f$ |k_{min}| / |k_{max}| \f$ above which a sample is umbilic (pruned). Default 0.75.
CGAL_SYMMETRY_DETECTION_PARAMETER(umbilic_ratio)
/// number of nearest surface points used to fit the local jet at a sample
/// (the smallest neighbourhood: noisy inputs get more, see `sample_surface()`). Default 32.
CGAL_SYMMETRY_DETECTION_PARAMETER(number_of_neighbors)
/// samples whose largest \f$ |k| \f$ times the input's scale is below this are flat (pruned). Default 0.05.
CGAL_SYMMETRY_DETECTION_PARAMETER(flatness_threshold)
/// angle, in degrees, by which the normals of an edge's two faces must differ
/// for the edge to be sharp (its ends may then carry corner samples). Default 30.
CGAL_SYMMETRY_DETECTION_PARAMETER(sharp_angle)

/// restrict the detection to rigid motions (scale 1). Default `false` (similarities).
CGAL_SYMMETRY_DETECTION_PARAMETER(rigid_only)
/// also detect reflections, through a mirrored copy of the input. Default `true`.
CGAL_SYMMETRY_DETECTION_PARAMETER(reflections)
/// relative difference of principal curvatures accepted between two paired samples. Default 0.15.
CGAL_SYMMETRY_DETECTION_PARAMETER(curvature_tolerance)
/// mean distance, in support spacings, accepted between a mapped patch and the surface. Default 1.
CGAL_SYMMETRY_DETECTION_PARAMETER(alignment_tolerance)
/// about the most votes of surface pairs: when a pilot of the sources foretells more, a seeded uniform
/// draw of the pairs is aligned (`pair_samples()`). Default 1,000,000.
CGAL_SYMMETRY_DETECTION_PARAMETER(maximum_number_of_votes)
/// mean-shift kernel size as a fraction of the mean distance between random transformations. Default 0.02.
CGAL_SYMMETRY_DETECTION_PARAMETER(kernel_size_ratio)
/// number of mean-shift seeds (all transformations when fewer). Default 2000.
CGAL_SYMMETRY_DETECTION_PARAMETER(number_of_seeds)

/// smallest symmetric region reported, as a fraction of the total area. Default 0.02, for all but the
/// maps of whole components onto others (copies), which are then reported at any size.
CGAL_SYMMETRY_DETECTION_PARAMETER(minimum_area_ratio)
/// distance from the surface within which a mapped point counts as mapped, on a clean input, as a
/// fraction of the input's scale (`detect_symmetries()`; the group stage takes the tolerance measured
/// then, `Detection_statistics::tolerance`). Default 0.01.
CGAL_SYMMETRY_DETECTION_PARAMETER(distance_tolerance_ratio)
/// noise levels (`Sample_set::Noise::level`) added in quadrature to the distance tolerance: the tolerance
/// is \f$ \sqrt{(r s)^2 + (f \nu)^2} \f$ for the ratio \f$ r \f$, the scale \f$ s \f$, this factor
/// \f$ f \f$ and the noise level \f$ \nu \f$; the noise sets the tolerance when \f$ f \nu > r s / 2 \f$
/// (see \ref SD_noise). Default 3.
CGAL_SYMMETRY_DETECTION_PARAMETER(noise_tolerance_factor)
/// most symmetries reported, voted and composed (`detect_symmetries()`). Default 1000.
CGAL_SYMMETRY_DETECTION_PARAMETER(maximum_number_of_symmetries)
/// smallest region of an element of the point group (`find_symmetry_group()`), over the total area. Default 0.85.
CGAL_SYMMETRY_DETECTION_PARAMETER(global_area_ratio)

/// a `Detection_statistics*` that receives what `detect_symmetries()` measured (also when it is
/// cancelled: the stages reached). Default none.
CGAL_SYMMETRY_DETECTION_PARAMETER(statistics)

/// the map of transformations to the voting domain, a model of `LieAlgebraMap` (e.g. `Euler_angle_map`,
/// the \f$ \mathbb{R}^7 \f$ baseline). Default `Sim3_log_map<>`.
CGAL_SYMMETRY_DETECTION_PARAMETER(lie_algebra_map)
/// the distance between votes, a model of `AdjointInvariantMetric` (e.g. `Weighted_euclidean_metric`, the
/// baseline). Default `Adjoint_invariant_metric<>(1, 1, defaults::clustering_gamma, defaults::clustering_epsilon)`.
CGAL_SYMMETRY_DETECTION_PARAMETER(metric)
/// whether the votes are taken in normalised coordinates (the samples' centroid at the origin, the
/// input's scale 1), which makes any metric invariant under moving and scaling the input; with `false`
/// they are taken in the input's own coordinates, where the adjoint-invariant metric is invariant under
/// rigid motions (as its regulariser goes to 0) but the clustering's seeding is not (see \ref SD_plugging).
/// Default `true`.
CGAL_SYMMETRY_DETECTION_PARAMETER(normalize_input)

#undef CGAL_SYMMETRY_DETECTION_PARAMETER

} // namespace parameters
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_PARAMETERS_H
