/*!
\ingroup PkgSymmetryDetectionConcepts
\cgalConcept

A map from similarities to 7-vectors, the domain in which transformations vote,
and back. The 7 slots are \f$ (\omega, u, s) \f$: rotation (3), translation (3)
and log-scale (1), so that every `AdjointInvariantMetric` applies.

\cgalHasModel `CGAL::Symmetry_detection::Sim3_log_map`
\cgalHasModel `CGAL::Symmetry_detection::Euler_angle_map`
*/
class LieAlgebraMap
{
public:
  /// `SymmetryTraits::Log_vector`
  typedef unspecified_type Log_vector;
  /// `SymmetryTraits::Matrix_4`
  typedef unspecified_type Matrix_4;
  /// `SymmetryTraits::Aff_transformation_3`
  typedef unspecified_type Aff_transformation_3;

  /// `true` if the powers of a transformation lie on a line through the origin
  static constexpr bool is_orbit_linear = unspecified;

  /// the 7-vector of the similarity `a`; throws `std::invalid_argument` if `a` is not one with a positive determinant
  Log_vector log(const Matrix_4& a) const;
  /// the 7-vector of the similarity `a`
  Log_vector log(const Aff_transformation_3& a) const;
  /// the similarity of the 7-vector `l`: `exp(log(a)) == a`
  Matrix_4 exp(const Log_vector& l) const;
};
