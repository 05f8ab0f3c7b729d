// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_ADJOINT_INVARIANT_METRIC_H
#define CGAL_SYMMETRY_DETECTION_ADJOINT_INVARIANT_METRIC_H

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

\brief The regularised adjoint-invariant distance of Shi et al. 2016 (eq. 10, 13, 14).

For \f$ \delta = (\omega, u, s) \f$, with \f$ \bar\omega = \omega / (|\omega| + \varepsilon) \f$:
\f[ |\delta|_A = \alpha |\omega|^2
   + \beta \left((1 - |\bar\omega|)\,|u| + |\bar\omega| \langle \bar\omega, u\rangle\right)^2
   + \gamma s^2 . \f]
It is the smallest weighted Euclidean norm of \f$ Ad_F \delta \f$ over all
rigid changes of frame \f$ F \f$ (eq. 7 to 9), regularised at
\f$ \omega = 0 \f$. It is a *squared* quantity. For \f$ s = 0 \f$ it is
invariant under `adjoint()` up to the regularisation: the change is at most
\f$ \beta(2X + \varepsilon |t_F|)\,\varepsilon |t_F| \f$ where \f$ X \f$ is the
middle term's root; exactly invariant at \f$ \omega = 0 \f$ and as
\f$ \varepsilon \to 0 \f$.
Lengths (`u`) must be expressed in units of an invariant scale of the input
for the result to be scale invariant.

\tparam Traits a model of `SymmetryTraits`.

\cgalModels `AdjointInvariantMetric`
*/
template <class Traits = Symmetry_traits_3<> >
class Adjoint_invariant_metric
{
public:
  /// `Traits::Log_vector`
  typedef typename Traits::Log_vector Log_vector;
  /// `Traits::Orbit_basis`
  typedef typename Traits::Orbit_basis Orbit_basis;

  /// whether `norm()` is invariant under `adjoint()` by a rigid motion
  static constexpr bool is_adjoint_invariant = true;

  /*!
  \param alpha weight of the rotation part (default 1)
  \param beta weight of the translation part (default 1)
  \param gamma weight of the log-scale part (default 10)
  \param epsilon regulariser of \f$ \bar\omega \f$ (default \f$ 10^{-6} \f$; the paper finds any value in \f$ [10^{-6}, 10^{-3}] \f$ works)
  \pre the weights are positive and finite, `epsilon` is non-negative and finite.
  \throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
  precondition failure in a debug build (see \ref SD_invalid_input).
  */
  explicit Adjoint_invariant_metric(double alpha = 1, double beta = 1, double gamma = 10, double epsilon = 1e-6)
    : m_weights{alpha, beta, gamma}, m_epsilon(epsilon)
  {
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(alpha > 0 && beta > 0 && gamma > 0 && std::isfinite(alpha + beta + gamma),
        "Adjoint_invariant_metric: alpha, beta, gamma must be positive and finite");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(epsilon >= 0 && std::isfinite(epsilon),
        "Adjoint_invariant_metric: epsilon must be non-negative and finite");
  }

  /// weight of the rotation part
  double alpha() const { return m_weights.alpha; }
  /// weight of the translation part
  double beta() const { return m_weights.beta; }
  /// weight of the log-scale part
  double gamma() const { return m_weights.gamma; }
  /// regulariser of \f$ \bar\omega \f$
  double epsilon() const { return m_epsilon; }

  /// returns \f$ |d|_A \f$ (eq. 10). At \f$ \omega = 0 \f$ exactly it is \f$ \beta|u|^2 + \gamma s^2 \f$ for any \f$ \varepsilon \f$.
  double norm(const Log_vector& d) const
  {
    const internal::Vector3 omega = d.template head<3>();
    const internal::Vector3 u = d.template segment<3>(3);
    const double n = omega.norm();
    double mid;
    if(n == 0.) {
      mid = u.norm();
    } else {
      const internal::Vector3 obar = omega / (n + m_epsilon);
      const double nb = obar.norm();
      mid = (1. - nb) * u.norm() + nb * obar.dot(u);
    }
    return m_weights.alpha * n * n + m_weights.beta * mid * mid + m_weights.gamma * d[6] * d[6];
  }

  /// returns `norm(a - b)`.
  double distance(const Log_vector& a, const Log_vector& b) const { return norm(a - b); }

  /// returns \f$ \min(|a - b|_A, |a + b|_A) \f$ (eq. 14): a transformation and its inverse vote together.
  double inverse_aware_distance(const Log_vector& a, const Log_vector& b) const
  {
    return (std::min)(norm(a - b), norm(a + b));
  }

  /// returns \f$ \alpha|\omega|^2 + \gamma s^2 \le |d|_A \f$, a cheap bound for culling.
  double lower_bound(const Log_vector& d) const
  {
    return m_weights.alpha * d.template head<3>().squaredNorm() + m_weights.gamma * d[6] * d[6];
  }

  /*!
  returns the distance from `p` to the orbit spanned by the columns of `basis` (eq. 13):
  \f$ \min_{F, r} |Ad_F p - Ad_F\, G r|_E^2 \f$, minimised by alternating least
  squares in the translation of \f$ F \f$ and \f$ r \f$ (its rotation is
  irrelevant), from \f$ r = 0 \f$, until the gradient vanishes; the reported
  `distance` is then \f$ |p - G r|_A \f$ (eq. 10).
  */
  Orbit_projection orbit_distance(const Log_vector& p, const Orbit_basis& basis) const
  {
    Orbit_projection result = internal::alternate_orbit_projection(p, basis, m_weights);
    result.distance = norm(p - basis * result.coefficients);
    return result;
  }

private:
  internal::Metric_weights m_weights;
  double m_epsilon;
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_ADJOINT_INVARIANT_METRIC_H
