/*!
\ingroup PkgSymmetryDetectionConcepts
\cgalConcept

Finds k-orbits (linear subspaces of dimension k = 1 to 3 through the origin)
in a weighted set of log-vectors, one after another, each with its inliers and
their coefficients, until every point belongs to one.

\cgalHasModel `CGAL::Symmetry_detection::Orbit_ransac`
*/
class OrbitRansac
{
public:
  /// a model of `AdjointInvariantMetric`
  typedef unspecified_type Metric;
  /// `SymmetryTraits::Log_vector`
  typedef unspecified_type Log_vector;
  /// `SymmetryTraits::Orbit_basis`
  typedef unspecified_type Orbit_basis;

  /// a subspace: `basis` (7 x k), `inliers` (indices of points),
  /// `coefficients` (one vector of size k per inlier) and `weight` (their total weight)
  typedef unspecified_type Subspace;

  /// a search with `metric`, inliers within `threshold` (squared units of the metric), subspaces of
  /// dimension 1 to `maximum_dimension`, and `seed` for its random choices (`detect_orbits()` constructs it so)
  OrbitRansac(const Metric& metric, double threshold, int maximum_dimension, unsigned int seed);
  /// the inlier distance, in the metric's squared units
  double threshold() const;

  /// writes the subspaces found in `points` (weights `weights`, all 1 when empty) to `out`, best first
  template <class OutputIterator>
  OutputIterator detect(const std::vector<Log_vector>& points, const std::vector<double>& weights,
                        OutputIterator out) const;

  /// the points among those with `active` true (all when empty) within `threshold()` of the span of `basis`
  Subspace inliers(const std::vector<Log_vector>& points, const std::vector<double>& weights,
                   const std::vector<bool>& active, const Orbit_basis& basis) const;

  /// the distance from `p` to the span of `basis`, and the coefficients of its nearest point
  double distance(const Log_vector& p, const Orbit_basis& basis, Eigen::VectorXd& coefficients) const;
};
