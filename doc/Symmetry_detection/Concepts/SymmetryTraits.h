/*!
\ingroup PkgSymmetryDetectionConcepts
\cgalConcept

The geometric and linear-algebra types that the package uses.

\cgalHasModel `CGAL::Symmetry_detection::Symmetry_traits_3`
*/
class SymmetryTraits
{
public:
  /// a model of `Kernel`
  typedef unspecified_type Geom_traits;
  /// the number type, convertible to `double`
  typedef unspecified_type FT;
  /// `Geom_traits::Point_3`
  typedef unspecified_type Point_3;
  /// `Geom_traits::Vector_3`
  typedef unspecified_type Vector_3;
  /// `Geom_traits::Aff_transformation_3`
  typedef unspecified_type Aff_transformation_3;
  /// `Eigen::Matrix<double, 7, 1>`: a point \f$ (\omega, u, s) \f$ of sim(3)
  typedef unspecified_type Log_vector;
  /// `Eigen::Matrix4d`: a homogeneous transformation acting on column vectors
  typedef unspecified_type Matrix_4;
  /// `Eigen::Matrix3d`
  typedef unspecified_type Matrix_3;
  /// `Eigen::Vector3d`
  typedef unspecified_type Vector_3d;
  /// `Eigen::Matrix<double, 7, Eigen::Dynamic>`: the basis of a k-orbit, one generator per column
  typedef unspecified_type Orbit_basis;

  /// the coordinates of `p`
  static Vector_3d to_eigen(const Point_3& p);
  /// the coordinates of `v`
  static Vector_3d to_eigen(const Vector_3& v);
  /// the point of coordinates `v`
  static Point_3 to_point(const Vector_3d& v);
  /// the vector of coordinates `v`
  static Vector_3 to_vector(const Vector_3d& v);
  /// the 4x4 matrix of `a`
  static Matrix_4 to_matrix(const Aff_transformation_3& a);
  /// the affine transformation of the top three rows of `m`
  static Aff_transformation_3 to_aff_transformation(const Matrix_4& m);
};
