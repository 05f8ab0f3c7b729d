/*!
\ingroup PkgSymmetryDetectionConcepts
\cgalConcept

A (squared) distance on 7-vectors of the transformation domain, its cheap lower
bound, its inverse-aware form and the distance from a point to a k-orbit.
Models that are not adjoint invariant (baselines) say so with
`is_adjoint_invariant == false`.

\cgalHasModel `CGAL::Symmetry_detection::Adjoint_invariant_metric`
\cgalHasModel `CGAL::Symmetry_detection::Weighted_euclidean_metric`
*/
class AdjointInvariantMetric
{
public:
  /// `SymmetryTraits::Log_vector`
  typedef unspecified_type Log_vector;
  /// `SymmetryTraits::Orbit_basis`
  typedef unspecified_type Orbit_basis;

  /// `true` if `norm(adjoint(F, d)) == norm(d)` for rigid `F` (up to regularisation)
  static constexpr bool is_adjoint_invariant = unspecified;

  /// the weights of the rotation, translation and log-scale parts
  double alpha() const;
  /// \copydoc alpha()
  double beta() const;
  /// \copydoc alpha()
  double gamma() const;

  /// the squared norm of `d`
  double norm(const Log_vector& d) const;
  /// `norm(a - b)`
  double distance(const Log_vector& a, const Log_vector& b) const;
  /// `min(norm(a - b), norm(a + b))`: a transformation and its inverse are the same symmetry
  double inverse_aware_distance(const Log_vector& a, const Log_vector& b) const;
  /// a value `<= norm(d)` that is cheap to compute (used for culling)
  double lower_bound(const Log_vector& d) const;
  /// the distance from `p` to the span of the columns of `basis`, and the coefficients of the closest point
  CGAL::Symmetry_detection::Orbit_projection orbit_distance(const Log_vector& p, const Orbit_basis& basis) const;
};
