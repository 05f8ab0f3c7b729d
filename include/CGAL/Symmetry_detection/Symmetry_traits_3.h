// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SYMMETRY_TRAITS_3_H
#define CGAL_SYMMETRY_DETECTION_SYMMETRY_TRAITS_3_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Aff_transformation_3.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief Geometric and linear-algebra types used by the package, built on a CGAL kernel.

Geometry (points, vectors, affine transformations) stays in the kernel's
types at the interface; the Lie-algebra computations use `double`
Eigen matrices, to which the kernel's number type is converted with
`CGAL::to_double()`.

\tparam GeomTraits a model of `Kernel` whose `FT` is convertible to `double`.

\cgalModels `SymmetryTraits`
*/
template <class GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
class Symmetry_traits_3
{
public:
  /// \name Kernel types
  /// @{

  /// the kernel
  typedef GeomTraits Geom_traits;
  /// number type
  typedef typename GeomTraits::FT FT;
  /// point type
  typedef typename GeomTraits::Point_3 Point_3;
  /// vector type
  typedef typename GeomTraits::Vector_3 Vector_3;
  /// affine transformation type
  typedef typename GeomTraits::Aff_transformation_3 Aff_transformation_3;
  /// @}

  /// \name Linear-algebra types
  /// @{

  /// a point \f$ (\omega, u, s) \f$ of the Lie algebra sim(3)
  typedef Eigen::Matrix<double, 7, 1> Log_vector;
  /// A homogeneous 4x4 transformation matrix, acting on column vectors.
  typedef Eigen::Matrix4d Matrix_4;
  /// a 3x3 matrix
  typedef Eigen::Matrix3d Matrix_3;
  /// a 3-vector of doubles
  typedef Eigen::Vector3d Vector_3d;
  /// A 7 x k basis of a k-orbit, one generator log-vector per column.
  typedef Eigen::Matrix<double, 7, Eigen::Dynamic> Orbit_basis;
  /// @}

  /// \name Conversions
  /// @{

  /// the coordinates of `p`
  static Vector_3d to_eigen(const Point_3& p)
  {
    return Vector_3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  /// the coordinates of `v`
  static Vector_3d to_eigen(const Vector_3& v)
  {
    return Vector_3d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
  }
  /// the point of coordinates `v`
  static Point_3 to_point(const Vector_3d& v) { return Point_3(v.x(), v.y(), v.z()); }
  /// the vector of coordinates `v`
  static Vector_3 to_vector(const Vector_3d& v) { return Vector_3(v.x(), v.y(), v.z()); }

  /// the 4x4 matrix of `a` (last row `0 0 0 1`).
  static Matrix_4 to_matrix(const Aff_transformation_3& a)
  {
    Matrix_4 m = Matrix_4::Identity();
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 4; ++j)
        m(i, j) = CGAL::to_double(a.m(i, j));
    return m;
  }
  /// the affine transformation of the top three rows of `m`.
  static Aff_transformation_3 to_aff_transformation(const Matrix_4& m)
  {
    return Aff_transformation_3(m(0, 0), m(0, 1), m(0, 2), m(0, 3),
                                m(1, 0), m(1, 1), m(1, 2), m(1, 3),
                                m(2, 0), m(2, 1), m(2, 2), m(2, 3));
  }
  /// @}
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SYMMETRY_TRAITS_3_H
