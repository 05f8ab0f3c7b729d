// The two voting spaces the paper compares, with its parameters
// (alpha = beta = 1, gamma = 10, epsilon = 1e-6): the Lie algebra sim(3) with
// the adjoint-invariant distance, and the R^7 of Mitra et al. 2006 (Euler
// angles, translation, log-scale) with the weighted Euclidean distance. Both
// are used in the input's own coordinates (parameters::normalize_input(false)),
// as the paper does, so that any invariance comes from the space alone.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_VOTING_SPACES_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_VOTING_SPACES_H

#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/Euler_angle_map.h>
#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/Weighted_euclidean_metric.h>
#include <CGAL/Symmetry_detection/pair_samples.h>

#include <Eigen/Core>

#include <random>
#include <string>
#include <vector>

namespace reproduction {

typedef Eigen::Matrix<double, 7, 1> Vector7;

template <class Map, class Metric>
struct Voting_space
{
  std::string name, color;
  Map map;
  Metric metric;

  Vector7 log(const Eigen::Matrix4d& A) const { return map.log(A); }
  // the root of the metric's (squared) distance
  double distance(const Vector7& a, const Vector7& b) const { return std::sqrt(metric.distance(a, b)); }
  // the votes of `cloud` mapped to this space (the cloud's votes are in the
  // input's coordinates: its normalization is the identity)
  CGAL::Symmetry_detection::Transformation_cloud mapped(const CGAL::Symmetry_detection::Transformation_cloud& cloud) const
  {
    CGAL::Symmetry_detection::Transformation_cloud out = cloud;
    for(CGAL::Symmetry_detection::Transformation& t : out.transformations)
      t.log = map.log(t.matrix);
    return out;
  }
};

typedef Voting_space<CGAL::Symmetry_detection::Sim3_log_map<>, CGAL::Symmetry_detection::Adjoint_invariant_metric<> >
    Lie_algebra_space;
typedef Voting_space<CGAL::Symmetry_detection::Euler_angle_map<>, CGAL::Symmetry_detection::Weighted_euclidean_metric<> >
    R7_space;

inline Lie_algebra_space lie_algebra_space()
{
  return {"Lie algebra", "#1f5fa8", {}, CGAL::Symmetry_detection::Adjoint_invariant_metric<>(1, 1, 10, 1e-6)};
}

inline R7_space r7_space()
{
  return {"R^7", "#c0392b", {}, CGAL::Symmetry_detection::Weighted_euclidean_metric<>(1, 1, 10)};
}

// Calls f on each space, the Lie algebra first.
template <class F>
void for_each_space(const F& f)
{
  f(lie_algebra_space());
  f(r7_space());
}

// The mean distance between `pairs` random pairs of the logs (seeded): the
// unit h of the paper's kernel-size calibration.
template <class Space>
double mean_distance(const Space& space, const std::vector<Vector7>& logs, unsigned seed, int pairs = 4000)
{
  if(logs.empty())
    return 0;
  std::mt19937_64 gen(seed);
  std::uniform_int_distribution<std::size_t> pick(0, logs.size() - 1);
  double sum = 0;
  for(int k = 0; k < pairs; ++k) {
    const std::size_t b = pick(gen), a = pick(gen); // one draw per statement (GCC's order): see sd_test::Random
    sum += space.distance(logs[a], logs[b]);
  }
  return sum / pairs;
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_VOTING_SPACES_H
