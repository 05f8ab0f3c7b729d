// Shared helpers of the tests: seeded random similarities and rigid motions.
#ifndef CGAL_SYMMETRY_DETECTION_TEST_UTIL_H
#define CGAL_SYMMETRY_DETECTION_TEST_UTIL_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace sd_test {

typedef Eigen::Matrix<double, 7, 1> Vector7;

// Every draw is a statement of its own: the order in which a call's
// arguments or an operator's operands are evaluated is unspecified, and GCC
// (right to left) and Clang (left to right) differ, so one expression with
// two draws made other scenes under each. The order kept is GCC's, which the
// tests were written with.
// A vector of three draws of `d` from `gen`, drawn z first (GCC's order of
// the arguments of Vector3d(d(gen), d(gen), d(gen))).
template <class Distribution, class Engine>
Eigen::Vector3d random_vector(Distribution& d, Engine& gen)
{
  const double z = d(gen), y = d(gen), x = d(gen);
  return Eigen::Vector3d(x, y, z);
}

struct Random
{
  std::mt19937_64 gen;
  explicit Random(unsigned seed) : gen(seed) {}
  double uniform(double a = 0, double b = 1) { return std::uniform_real_distribution<double>(a, b)(gen); }
  Eigen::Vector3d unit_vector()
  {
    std::normal_distribution<double> n;
    return random_vector(n, gen).normalized();
  }
  Eigen::Vector3d in_ball(double r)
  {
    const double radius = std::cbrt(uniform());
    return unit_vector() * r * radius;
  }
  // k coefficients uniform in [-range, range] (not Eigen's Random: it reads std::rand's global state).
  Eigen::VectorXd coefficients(int k, double range)
  {
    Eigen::VectorXd r(k);
    for(int i = 0; i < k; ++i)
      r[i] = uniform(-range, range);
    return r;
  }
  Eigen::Matrix3d rotation(double angle) { return Eigen::AngleAxisd(angle, unit_vector()).toRotationMatrix(); }
  Eigen::Matrix3d rotation() { return rotation(uniform(0, M_PI)); }
};

inline Eigen::Matrix4d similarity(double w, const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity();
  a.topLeftCorner<3, 3>() = w * R;
  a.topRightCorner<3, 1>() = w * t;
  return a;
}

inline Eigen::Matrix4d rigid(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) { return similarity(1, R, t); }

// A similarity of scale w with a random rotation and a translation within
// `reach` (drawn first).
inline Eigen::Matrix4d random_similarity(Random& rnd, double w, double reach)
{
  const Eigen::Vector3d t = rnd.in_ball(reach);
  const Eigen::Matrix3d R = rnd.rotation();
  return similarity(w, R, t);
}

// The same with a scale uniform in [w_min, w_max], drawn last.
inline Eigen::Matrix4d random_similarity(Random& rnd, double w_min, double w_max, double reach)
{
  const Eigen::Vector3d t = rnd.in_ball(reach);
  const Eigen::Matrix3d R = rnd.rotation();
  return similarity(rnd.uniform(w_min, w_max), R, t);
}

// The placement of an invariance test's trial: the identity first, then
// random similarities, of scale 10^u for u uniform in [-decades, decades],
// a random rotation and a translation within `reach`.
inline Eigen::Matrix4d trial_placement(Random& rnd, int trial, double decades, double reach)
{
  if(trial == 0)
    return Eigen::Matrix4d::Identity();
  const Eigen::Vector3d t = rnd.in_ball(reach);
  const Eigen::Matrix3d R = rnd.rotation();
  return similarity(std::pow(10., rnd.uniform(-decades, decades)), R, t);
}

} // namespace sd_test

#endif
