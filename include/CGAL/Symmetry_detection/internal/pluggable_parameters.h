// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_PLUGGABLE_PARAMETERS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_PLUGGABLE_PARAMETERS_H

#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/Detection_statistics.h>
#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/parameters.h>

#include <Eigen/Core>

#include <type_traits>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// The metric the stages cluster with unless the named parameters give one.
// Votes carry about 0.1 rad of frame noise: with the paper's tiny epsilon, a
// noisy vote of a translation is a small rotation whose translation across
// its axis does not count, and translations would not separate. The input
// is centred and scaled first, so only rotations of the frame remain, and
// under those the metric is invariant for any epsilon. The log-scale of a
// vote (a ratio of curvatures) is about as noisy as its rotation (0.1), so
// gamma = 1 weighs them alike: with gamma = 10 the votes of a similarity
// spread over three kernel sizes along s and form no mode.
inline Adjoint_invariant_metric<> default_metric()
{
  return Adjoint_invariant_metric<>(1., 1., parameters::defaults::clustering_gamma,
                                    parameters::defaults::clustering_epsilon);
}

// The map, metric and normalisation that the named parameters `np` plug
// into the stages (parameters::lie_algebra_map, metric, normalize_input),
// with what their concepts promise checked where the types are known.
template <class NamedParameters>
struct Pluggable
{
  typedef typename CGAL::internal_np::Lookup_named_param_def<internal_np::lie_algebra_map_t, NamedParameters,
                                                             Sim3_log_map<> >::type Lie_algebra_map;
  typedef typename CGAL::internal_np::Lookup_named_param_def<internal_np::metric_t, NamedParameters,
                                                             Adjoint_invariant_metric<> >::type Metric;
  static_assert(std::is_same<typename Lie_algebra_map::Log_vector, Eigen::Matrix<double, 7, 1> >::value,
                "parameters::lie_algebra_map: a LieAlgebraMap maps to 7-vectors (omega, u, s) of double");
  static_assert(std::is_same<typename Metric::Log_vector, typename Lie_algebra_map::Log_vector>::value,
                "parameters::metric: the metric must measure the log-vectors of the LieAlgebraMap");

  static Lie_algebra_map lie_algebra_map(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::lie_algebra_map),
                                              Sim3_log_map<>());
  }
  static Metric metric(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::metric), default_metric());
  }
  static bool normalize_input(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::normalize_input), true);
  }
  // where the `statistics` named parameter points (null if absent)
  static Detection_statistics* statistics(const NamedParameters& np)
  {
    return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::statistics),
                                              static_cast<Detection_statistics*>(nullptr));
  }
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_PLUGGABLE_PARAMETERS_H
