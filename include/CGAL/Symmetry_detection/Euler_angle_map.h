// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_EULER_ANGLE_MAP_H
#define CGAL_SYMMETRY_DETECTION_EULER_ANGLE_MAP_H

#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/internal/lie_algebra.h>

#include <cmath>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief The \f$ \mathbb{R}^7 \f$ transformation space of Mitra, Guibas and Pauly (2006),
the baseline that the Lie-algebra map improves on.

A similarity \f$ A = \begin{pmatrix} wR & b \\ 0 & 1 \end{pmatrix} \f$ is
mapped to \f$ (c, \beta, a, b_x, b_y, b_z, \ln w) \f$ where
\f$ R = R_z(a) R_y(\beta) R_x(c) \f$ (roll, pitch, yaw; pitch in
\f$ [-\pi/2, \pi/2] \f$) and \f$ b \f$ is the translation column of `A`.
The same slots as `Sim3_log_map` are used, so both maps work with either metric.

This map is not linear along orbits, has a singularity at pitch
\f$ \pm\pi/2 \f$ (gimbal lock: the yaw is then set to 0) and its
translation changes with the placement of the input: it is provided for
comparisons, as in the paper's Sec. 5.2.

\tparam Traits a model of `SymmetryTraits`.

\cgalModels `LieAlgebraMap`
*/
template <class Traits = Symmetry_traits_3<> >
class Euler_angle_map
{
public:
  /// `Traits::Log_vector`
  typedef typename Traits::Log_vector Log_vector;
  /// `Traits::Matrix_4`
  typedef typename Traits::Matrix_4 Matrix_4;
  /// `Traits::Aff_transformation_3`
  typedef typename Traits::Aff_transformation_3 Aff_transformation_3;

  /// Orbits are not linear in this space.
  static constexpr bool is_orbit_linear = false;

  /// returns the 7-vector of `a`. \pre as for `Sim3_log_map::log()`, and violated the same way.
  Log_vector log(const Matrix_4& a) const
  {
    double w;
    internal::Matrix3 R;
    internal::Vector3 t;
    internal::split_similarity(a, w, R, t);
    const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
    const double pitch = std::atan2(-R(2, 0), cos_pitch);
    double yaw = 0, roll;
    if(cos_pitch > 1e-12) {
      yaw = std::atan2(R(1, 0), R(0, 0));
      roll = std::atan2(R(2, 1), R(2, 2));
    } else {
      roll = std::atan2(-R(1, 2), R(1, 1)); // gimbal lock: yaw folded into roll
    }
    Log_vector l;
    l << roll, pitch, yaw, a(0, 3), a(1, 3), a(2, 3), std::log(w);
    return l;
  }

  /// returns the similarity of the 7-vector `l`.
  Matrix_4 exp(const Log_vector& l) const
  {
    const internal::Matrix3 R = (Eigen::AngleAxisd(l[2], internal::Vector3::UnitZ()) *
                                 Eigen::AngleAxisd(l[1], internal::Vector3::UnitY()) *
                                 Eigen::AngleAxisd(l[0], internal::Vector3::UnitX())).toRotationMatrix();
    Matrix_4 a = Matrix_4::Identity();
    a.template topLeftCorner<3, 3>() = std::exp(l[6]) * R;
    a.template topRightCorner<3, 1>() = l.template segment<3>(3);
    return a;
  }

  /// returns the 7-vector of `a`.
  Log_vector log(const Aff_transformation_3& a) const { return log(Traits::to_matrix(a)); }
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_EULER_ANGLE_MAP_H
