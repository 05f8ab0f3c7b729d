// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SIM3_LOG_MAP_H
#define CGAL_SYMMETRY_DETECTION_SIM3_LOG_MAP_H

#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/internal/lie_algebra.h>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief The logarithmic map of the similarity group SIM(3) (Shi et al. 2016, Sec. 2.1).

A similarity \f$ A = \begin{pmatrix} wR & wt \\ 0 & 1 \end{pmatrix} \f$
(\f$ R \in SO(3) \f$, \f$ w > 0 \f$) is mapped to the 7-vector
\f$ (\omega, u, s) \f$ of its matrix logarithm
\f$ \log A = \begin{pmatrix} [\omega]_\times + s I & u \\ 0 & 0 \end{pmatrix} \f$:
\f$ \omega \f$ is the rotation vector (angle in \f$ [0, \pi] \f$),
\f$ s = \ln w \f$, and \f$ u = V(\omega, s)^{-1} w t \f$ with
\f$ V = \int_0^1 e^{\tau ([\omega]_\times + s I)} d\tau \f$.

Properties: `exp(log(A)) == A`; `log(A.inverse()) == -log(A)` (for angles
below \f$ \pi \f$; at exactly \f$ \pi \f$ the axis sign is a convention);
the powers of a transformation lie on a line through the origin
(`log(A^k) == k log(A)` while \f$ k\theta < \pi \f$), which is what makes
orbits linear subspaces.

Accuracy: the rotation vector is computed through a unit quaternion with
\f$ \theta = 2\,\mathrm{atan2}(|v|, |w|) \f$, so it keeps full relative
precision near angle 0 and \f$ \pi \f$; \f$ V \f$ is integrated by
Gauss-Legendre quadrature, free of the cancellations of its closed form.
Agreement with a general matrix logarithm is tested to \f$ 10^{-9} \f$.

\tparam Traits a model of `SymmetryTraits`.

\cgalModels `LieAlgebraMap`
*/
template <class Traits = Symmetry_traits_3<> >
class Sim3_log_map
{
public:
  /// `Traits::Log_vector`
  typedef typename Traits::Log_vector Log_vector;
  /// `Traits::Matrix_4`
  typedef typename Traits::Matrix_4 Matrix_4;
  /// `Traits::Aff_transformation_3`
  typedef typename Traits::Aff_transformation_3 Aff_transformation_3;

  /// The map is linear along one-parameter subgroups: orbits are linear subspaces.
  static constexpr bool is_orbit_linear = true;

  /*!
  returns the 7-vector \f$ (\omega, u, s) \f$ of `a`.
  \pre `a` has finite entries, its last row is (0 0 0 1), and its 3x3 block is a
  positive scale times a rotation (relative tolerance \f$ 10^{-6} \f$; a
  reflection has no real logarithm).
  \throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
  precondition failure in a debug build (see \ref SD_invalid_input).
  */
  Log_vector log(const Matrix_4& a) const { return internal::sim3_log(a); }

  /// returns the similarity whose logarithm is `l`.
  Matrix_4 exp(const Log_vector& l) const { return internal::sim3_exp(l); }

  /// \copydoc log(const Matrix_4&) const
  Log_vector log(const Aff_transformation_3& a) const { return log(Traits::to_matrix(a)); }
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SIM3_LOG_MAP_H
