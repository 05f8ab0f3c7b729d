// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_ADJOINT_H
#define CGAL_SYMMETRY_DETECTION_ADJOINT_H

#include <CGAL/Symmetry_detection/internal/lie_algebra.h>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

returns the 7x7 matrix of the adjoint action of the change of frame `f`
on sim(3) log-vectors: `log(f T f^-1) == adjoint_matrix(f) * log(T)`.

`f` is a similarity \f$ \begin{pmatrix} \lambda R_F & t_F \\ 0 & 1 \end{pmatrix} \f$;
then \f$ \omega' = R_F \omega \f$,
\f$ u' = \lambda R_F u + t_F \times R_F \omega - s\, t_F \f$, \f$ s' = s \f$.
For a rigid `f` (\f$ \lambda = 1 \f$) this is the paper's eq. 3.

\pre `f` is a similarity with a positive determinant (as for `Sim3_log_map::log()`).
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
inline Eigen::Matrix<double, 7, 7> adjoint_matrix(const Eigen::Matrix4d& f)
{
  double lambda;
  internal::Matrix3 R;
  internal::Vector3 t_over_lambda;
  internal::split_similarity(f, lambda, R, t_over_lambda);
  const internal::Vector3 t = f.topRightCorner<3, 1>();
  Eigen::Matrix<double, 7, 7> ad = Eigen::Matrix<double, 7, 7>::Zero();
  ad.block<3, 3>(0, 0) = R;
  ad.block<3, 3>(3, 0) = internal::hat(t) * R;
  ad.block<3, 3>(3, 3) = lambda * R;
  ad.block<3, 1>(3, 6) = -t;
  ad(6, 6) = 1.;
  return ad;
}

/// returns `adjoint_matrix(f) * l`, the log-vector of `f T f^-1` when `l` is that of `T`.
inline Eigen::Matrix<double, 7, 1> adjoint(const Eigen::Matrix4d& f, const Eigen::Matrix<double, 7, 1>& l)
{
  return adjoint_matrix(f) * l;
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_ADJOINT_H
