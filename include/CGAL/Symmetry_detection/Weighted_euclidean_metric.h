// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_WEIGHTED_EUCLIDEAN_METRIC_H
#define CGAL_SYMMETRY_DETECTION_WEIGHTED_EUCLIDEAN_METRIC_H

#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/Orbit_projection.h>
#include <CGAL/Symmetry_detection/internal/orbit_distance.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <algorithm>
#include <stdexcept>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief The weighted Euclidean norm \f$ \alpha|\omega|^2 + \beta|u|^2 + \gamma s^2 \f$ (Shi et al. 2016, Sec. 3.3).

This is the baseline that the adjoint-invariant metric improves on: it is
**not** invariant under a change of frame of the input (moving the input
changes `u`), so clustering with it depends on where the input is placed.
Provided for comparisons; squared, like `Adjoint_invariant_metric`.

\tparam Traits a model of `SymmetryTraits`.

\cgalModels `AdjointInvariantMetric`
*/
template <class Traits = Symmetry_traits_3<> >
class Weighted_euclidean_metric
{
public:
  /// `Traits::Log_vector`
  typedef typename Traits::Log_vector Log_vector;
  /// `Traits::Orbit_basis`
  typedef typename Traits::Orbit_basis Orbit_basis;

  /// whether `norm()` is invariant under `adjoint()` by a rigid motion
  static constexpr bool is_adjoint_invariant = false;

  /// \pre the weights are positive and finite.
  /// \throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
  /// precondition failure in a debug build (see \ref SD_invalid_input).
  explicit Weighted_euclidean_metric(double alpha = 1, double beta = 1, double gamma = 10)
    : m_weights{alpha, beta, gamma}
  {
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(alpha > 0 && beta > 0 && gamma > 0 && std::isfinite(alpha + beta + gamma),
        "Weighted_euclidean_metric: alpha, beta, gamma must be positive and finite");
  }

  /// weight of the rotation part
  double alpha() const { return m_weights.alpha; }
  /// weight of the translation part
  double beta() const { return m_weights.beta; }
  /// weight of the log-scale part
  double gamma() const { return m_weights.gamma; }

  /// returns \f$ \alpha|\omega|^2 + \beta|u|^2 + \gamma s^2 \f$.
  double norm(const Log_vector& d) const { return d.cwiseProduct(m_weights.diagonal()).dot(d); }
  /// returns `norm(a - b)`.
  double distance(const Log_vector& a, const Log_vector& b) const { return norm(a - b); }
  /// returns \f$ \min(|a - b|, |a + b|) \f$.
  double inverse_aware_distance(const Log_vector& a, const Log_vector& b) const
  {
    return (std::min)(norm(a - b), norm(a + b));
  }
  /// returns \f$ \alpha|\omega|^2 + \gamma s^2 \f$.
  double lower_bound(const Log_vector& d) const
  {
    return m_weights.alpha * d.template head<3>().squaredNorm() + m_weights.gamma * d[6] * d[6];
  }

  /// returns \f$ \min_r |p - G r|^2 \f$ (eq. 12), in closed form.
  Orbit_projection orbit_distance(const Log_vector& p, const Orbit_basis& basis) const
  {
    Orbit_projection result;
    result.coefficients = internal::weighted_least_squares(basis, p, m_weights.diagonal());
    result.distance = result.objective = norm(p - basis * result.coefficients);
    result.iterations = 1;
    return result;
  }

private:
  internal::Metric_weights m_weights;
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_WEIGHTED_EUCLIDEAN_METRIC_H
