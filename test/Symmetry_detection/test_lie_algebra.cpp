// Tests of the exact core: SIM(3) log/exp, the adjoint, the metrics and the
// point-to-orbit distance. Property style: thousands of seeded random elements
// plus explicit edge cases (identity, tiny angles, angles at and near pi,
// extreme scales, large translations).

// the core alone (the whole package takes minutes to compile)
#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/Orbit_projection.h>
#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/Weighted_euclidean_metric.h>
#include <CGAL/Symmetry_detection/adjoint.h>

#include "expect_precondition.h"
#include "test_util.h"

#include <unsupported/Eigen/MatrixFunctions>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
using sd_test::Random;
using sd_test::Vector7;
using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;

namespace {

const SD::Sim3_log_map<> lie;

// Edge cases of the issue: identity, angle 1e-8, pi - 1e-9, exactly pi,
// scales 1e-3 and 1e3, translations up to 1e3; plus random ones.
std::vector<Matrix4d> sample_similarities(unsigned seed, int n_random, bool with_pi = true)
{
  Random rnd(seed);
  std::vector<Matrix4d> out;
  const double angles[] = {0., 1e-12, 1e-8, 1e-4, 0.5, 2., M_PI - 1e-3, M_PI - 1e-9, M_PI};
  const double scales[] = {1., 1e-3, 1e3, 1. + 1e-9, 0.5};
  const double translations[] = {0., 1e-6, 1., 1e3};
  for(double a : angles) {
    if(!with_pi && a > M_PI - 1e-6)
      continue;
    for(double w : scales)
      for(double t : translations) {
        const Vector3d direction = rnd.unit_vector(); // one draw per statement: see sd_test::Random
        out.push_back(sd_test::similarity(w, rnd.rotation(a), direction * t));
      }
  }
  for(int i = 0; i < n_random; ++i) {
    const Vector3d t = rnd.in_ball(1e3);
    const Matrix3d R = rnd.rotation();
    out.push_back(sd_test::similarity(std::exp(rnd.uniform(-std::log(1e3), std::log(1e3))), R, t));
  }
  return out;
}

double relative_error(const Matrix4d& a, const Matrix4d& b) { return (a - b).norm() / (1. + b.norm()); }

} // namespace

TEST(Sim3LogMap, IdentityIsZero)
{
  EXPECT_EQ(lie.log(Matrix4d::Identity()), Vector7::Zero());
  EXPECT_EQ(lie.exp(Vector7::Zero()), Matrix4d::Identity());
}

TEST(Sim3LogMap, AgreesWithGeneralMatrixLogarithm)
{
  // Exactly at pi the real logarithm is not unique and Eigen's is ill
  // conditioned near it: those are covered by the round-trip tests.
  int checked = 0;
  for(const Matrix4d& a : sample_similarities(1, 3000, /*with_pi=*/false)) {
    const Vector7 l = lie.log(a);
    const Matrix4d L = a.log();
    Vector7 ref;
    ref << L(2, 1), L(0, 2), L(1, 0), L(0, 3), L(1, 3), L(2, 3), L.topLeftCorner<3, 3>().trace() / 3.;
    ASSERT_LE((l - ref).norm(), 1e-9 * (1. + ref.norm())) << "matrix\n" << a << "\nlog " << l.transpose()
                                                         << "\nref " << ref.transpose();
    // the log matrix is (hat(omega) + s I, u): nothing else.
    ASSERT_LE((L.topLeftCorner<3, 3>() - SD::internal::hat(l.head<3>()) - l[6] * Matrix3d::Identity()).norm(),
              1e-9 * (1. + L.norm()));
    ++checked;
  }
  EXPECT_GT(checked, 3000);
}

TEST(Sim3LogMap, ExpOfLogIsIdentityMap)
{
  for(const Matrix4d& a : sample_similarities(2, 3000))
    ASSERT_LE(relative_error(lie.exp(lie.log(a)), a), 1e-12) << a;
}

TEST(Sim3LogMap, LogOfExpIsIdentityMap)
{
  Random rnd(3);
  for(int i = 0; i < 3000; ++i) {
    Vector7 l;
    const double angle = rnd.uniform(0, M_PI - 1e-6); // one draw per statement: see sd_test::Random
    l << rnd.unit_vector() * angle, rnd.in_ball(1e3), rnd.uniform(-7, 7);
    ASSERT_LE((lie.log(lie.exp(l)) - l).norm(), 1e-9 * (1 + l.norm())) << l.transpose();
  }
}

TEST(Sim3LogMap, LogOfInverseIsMinusLog)
{
  for(const Matrix4d& a : sample_similarities(4, 3000)) {
    const Vector7 l = lie.log(a);
    const Matrix4d inv = a.inverse();
    if(l.head<3>().norm() < M_PI - 1e-7) {
      ASSERT_LE((lie.log(inv) + l).norm(), 1e-9 * (1 + l.norm())) << a;
    } else {
      // at pi the axis sign is a convention; -log(a) still is a logarithm of a^-1.
      ASSERT_LE(relative_error(lie.exp(-l), inv), 1e-12) << a;
    }
  }
}

TEST(Sim3LogMap, AngleNearPiKeepsAxis)
{
  Random rnd(5);
  for(int i = 0; i < 1000; ++i) {
    const Vector3d axis = rnd.unit_vector();
    for(double eps : {0., 1e-12, 1e-9, 1e-6}) {
      const double angle = M_PI - eps;
      const Matrix4d a = sd_test::rigid(Eigen::AngleAxisd(angle, axis).toRotationMatrix(), Vector3d::Zero());
      const Vector3d omega = lie.log(a).head<3>();
      EXPECT_NEAR(omega.norm(), angle, 1e-9);
      EXPECT_NEAR(std::abs(omega.normalized().dot(axis)), 1., 1e-9);
      if(eps >= 1e-9) { // away from exactly pi the sign of the axis is determined
        EXPECT_GT(omega.dot(axis), 0.);
      }
    }
  }
}

// (this program is built with CGAL_DEBUG: its preconditions are CGAL's, as
// in a debug build; the other tests see them as a release build does)
TEST(Sim3LogMap, RejectsNonSimilarities)
{
  ASSERT_TRUE(CGAL_PRECONDITIONS_ENABLED);
  Matrix4d reflection = Matrix4d::Identity();
  reflection(0, 0) = -1;
  sd_test::expect_precondition([&] { lie.log(reflection); }, "Sim3 log: orientation-reversing matrix");
  Matrix4d shear = Matrix4d::Identity();
  shear(0, 1) = 0.3;
  sd_test::expect_precondition([&] { lie.log(shear); }, "Sim3 log: 3x3 block is not a uniform scale times a rotation");
  Matrix4d singular = Matrix4d::Identity();
  singular(2, 2) = 0;
  sd_test::expect_precondition([&] { lie.log(singular); }, "Sim3 log: singular matrix");
  Matrix4d nan = Matrix4d::Identity();
  nan(1, 3) = std::nan("");
  sd_test::expect_precondition([&] { lie.log(nan); }, "Sim3 log: matrix has non-finite entries");
  Matrix4d projective = Matrix4d::Identity();
  projective(3, 0) = 1;
  sd_test::expect_precondition([&] { lie.log(projective); }, "Sim3 log: last row must be (0 0 0 1)");
  sd_test::expect_precondition([&] { SD::adjoint_matrix(reflection); }, "Sim3 log: orientation-reversing matrix");
}

TEST(Sim3LogMap, AcceptsCgalTransformations)
{
  typedef SD::Symmetry_traits_3<> Traits;
  Random rnd(6);
  const Matrix4d a = sd_test::similarity(2.5, rnd.rotation(), Vector3d(1, 2, 3));
  const Traits::Aff_transformation_3 aff = Traits::to_aff_transformation(a);
  EXPECT_LE((lie.log(aff) - lie.log(a)).norm(), 1e-15);
  EXPECT_LE((Traits::to_matrix(aff) - a).norm(), 0.);
  const Traits::Point_3 p(0.5, -1, 2);
  const Vector3d q = (a * Eigen::Vector4d(0.5, -1, 2, 1)).head<3>();
  EXPECT_LE((Traits::to_eigen(aff.transform(p)) - q).norm(), 1e-14);
}

TEST(Sim3LogMap, PowersOfAScrewAreCollinear)
{
  Random rnd(7);
  for(int i = 0; i < 500; ++i) {
    // a screw (s = 0) and a dilating screw (s != 0) about a random axis.
    const double angle = rnd.uniform(0.01, 0.6);
    const Vector3d t = rnd.in_ball(10); // one draw per statement: see sd_test::Random
    const Matrix3d R = rnd.rotation(angle);
    const Matrix4d g = sd_test::similarity(i % 2 ? 1. : std::exp(rnd.uniform(-0.3, 0.3)), R, t);
    const Vector7 lg = lie.log(g);
    Matrix4d gk = Matrix4d::Identity();
    for(int k = 1; k * angle < M_PI - 1e-6; ++k) {
      gk = gk * g;
      ASSERT_LE((lie.log(gk) - k * lg).norm(), 1e-9 * (1 + k * lg.norm())) << "k=" << k;
    }
  }
}

TEST(Sim3LogMap, RotationAboutOffsetAxis)
{
  // log of a rotation about an axis through c is (omega, c x omega, 0).
  Random rnd(8);
  for(int i = 0; i < 1000; ++i) {
    const double angle = rnd.uniform(0, M_PI - 1e-3); // one draw per statement: see sd_test::Random
    const Vector3d omega = rnd.unit_vector() * angle;
    const Vector3d c = rnd.in_ball(100);
    const Matrix3d R = SD::internal::so3_exp(omega);
    const Matrix4d a = sd_test::rigid(R, c - R * c);
    Vector7 expected;
    expected << omega, c.cross(omega), 0;
    ASSERT_LE((lie.log(a) - expected).norm(), 1e-9 * (1 + expected.norm()));
  }
}

TEST(Adjoint, ConjugationIsLinearInLogSpace)
{
  Random rnd(9);
  const std::vector<Matrix4d> ts = sample_similarities(10, 2000, /*with_pi=*/false);
  for(std::size_t i = 0; i < ts.size(); ++i) {
    // rigid frames (eq. 3), and similarity frames (u scales with lambda).
    const double lambda = i % 3 == 0 ? std::exp(rnd.uniform(-5, 5)) : 1.;
    const Vector3d t = rnd.in_ball(1e3); // one draw per statement: see sd_test::Random
    const Matrix4d f = sd_test::similarity(lambda, rnd.rotation(), t / lambda);
    const Vector7 lhs = lie.log(f * ts[i] * f.inverse());
    const Vector7 rhs = SD::adjoint(f, lie.log(ts[i]));
    ASSERT_LE((lhs - rhs).norm(), 1e-8 * (1 + rhs.norm())) << "case " << i;
  }
}

TEST(Adjoint, UniformScalingScalesU)
{
  Random rnd(11);
  const Vector7 l = lie.log(sd_test::random_similarity(rnd, 1.3, 5));
  const double lambda = 42.;
  Matrix4d f = Matrix4d::Identity();
  f.topLeftCorner<3, 3>() *= lambda;
  Vector7 expected = l;
  expected.segment<3>(3) *= lambda;
  EXPECT_LE((SD::adjoint(f, l) - expected).norm(), 1e-12 * expected.norm());
}

// ---- metrics -------------------------------------------------------------

namespace {

std::vector<Vector7> random_deltas(unsigned seed, int n, bool zero_scale)
{
  Random rnd(seed);
  std::vector<Vector7> out;
  for(int i = 0; i < n; ++i) {
    Vector7 d;
    const double magnitude = std::pow(10., rnd.uniform(-4, 0.5));
    d << rnd.unit_vector() * magnitude, rnd.in_ball(std::pow(10., rnd.uniform(-3, 2))),
        zero_scale ? 0. : rnd.uniform(-1, 1);
    out.push_back(d);
  }
  Vector7 pure_translation;
  pure_translation << 0, 0, 0, 1, -2, 0.5, 0;
  out.push_back(pure_translation);
  out.push_back(Vector7::Zero());
  return out;
}

} // namespace

TEST(AdjointInvariantMetric, InvariantUnderRigidChangeOfFrame)
{
  // eq. 9 is exactly invariant: with epsilon -> 0 the agreement is to 1e-9.
  const SD::Adjoint_invariant_metric<> exact(1, 1, 10, 0.);
  // eq. 10 with the published epsilon: the regulariser changes by at most
  // beta (2X + eps|t|) eps |t| (see the class documentation).
  const SD::Adjoint_invariant_metric<> metric;
  Random rnd(12);
  for(const Vector7& d : random_deltas(13, 5000, true)) {
    const Vector3d t = rnd.in_ball(1e3);
    const Matrix4d f = sd_test::rigid(rnd.rotation(), t);
    const Vector7 fd = SD::adjoint(f, d);
    ASSERT_LE(std::abs(exact.norm(fd) - exact.norm(d)), 1e-9 * (exact.norm(d) + 1e-300)) << d.transpose();
    const double X = std::sqrt(metric.norm(d));
    const double bound = metric.beta() * (2 * X + metric.epsilon() * t.norm()) * metric.epsilon() * t.norm();
    ASSERT_LE(std::abs(metric.norm(fd) - metric.norm(d)), bound + 1e-9 * metric.norm(d)) << d.transpose();
  }
}

TEST(AdjointInvariantMetric, PureTranslationsExactlyInvariantForAnyEpsilon)
{
  // at omega = 0 (and s = 0) the adjoint only rotates u, and eq. 10 is beta |u|^2.
  const SD::Adjoint_invariant_metric<> metric(1, 1, 10, 1e-3);
  Random rnd(14);
  for(int i = 0; i < 1000; ++i) {
    Vector7 d;
    d << 0, 0, 0, rnd.in_ball(10), 0;
    const Vector7 fd = SD::adjoint(sd_test::random_similarity(rnd, 1., 1e3), d);
    ASSERT_NEAR(metric.norm(fd), metric.norm(d), 1e-12 * metric.norm(d));
  }
  Vector7 d;
  d << 0, 0, 0, 3, 4, 0, 0.1;
  EXPECT_DOUBLE_EQ(metric.norm(d), 25. + 10. * 0.01);
}

TEST(WeightedEuclideanMetric, IsNotInvariant)
{
  // A rotation by 1 rad about z seen from a frame moved by 10 along x: the
  // invariant metric does not notice, the Euclidean one sees |u| = 10.
  const SD::Weighted_euclidean_metric<> euclidean;
  const SD::Adjoint_invariant_metric<> invariant;
  Vector7 d;
  d << 0, 0, 1, 0, 0, 0, 0;
  const Vector7 fd = SD::adjoint(sd_test::rigid(Matrix3d::Identity(), Vector3d(10, 0, 0)), d);
  EXPECT_NEAR(euclidean.norm(d), 1., 1e-15);
  EXPECT_NEAR(euclidean.norm(fd), 101., 1e-12);
  EXPECT_NEAR(invariant.norm(fd), invariant.norm(d), 1e-9);
  // and on random cases it changes by more than 10% most of the time.
  Random rnd(15);
  int changed = 0, total = 0;
  for(const Vector7& r : random_deltas(16, 2000, true)) {
    if(r.head<3>().norm() < 1e-2)
      continue;
    const Vector7 rf = SD::adjoint(sd_test::random_similarity(rnd, 1., 100), r);
    changed += std::abs(euclidean.norm(rf) - euclidean.norm(r)) > 0.1 * euclidean.norm(r);
    ++total;
  }
  EXPECT_GT(changed, 0.8 * total);
}

TEST(Metrics, LowerBoundAndInverseAwareSymmetry)
{
  const SD::Adjoint_invariant_metric<> invariant;
  const SD::Weighted_euclidean_metric<> euclidean;
  const std::vector<Vector7> ds = random_deltas(17, 3000, false);
  for(std::size_t i = 0; i + 1 < ds.size(); ++i) {
    const Vector7& a = ds[i];
    const Vector7& b = ds[i + 1];
    ASSERT_LE(invariant.lower_bound(a), invariant.norm(a) * (1 + 1e-15));
    ASSERT_LE(euclidean.lower_bound(a), euclidean.norm(a) * (1 + 1e-15));
    const double d = invariant.inverse_aware_distance(a, b);
    ASSERT_EQ(d, invariant.inverse_aware_distance(-a, b));
    ASSERT_EQ(d, invariant.inverse_aware_distance(a, -b));
    ASSERT_EQ(d, invariant.inverse_aware_distance(b, a));
    ASSERT_LE(d, invariant.distance(a, b));
    ASSERT_GE(invariant.norm(a), 0.);
  }
  // a rotation by pi - e and by -(pi - e) about one axis are close.
  Vector7 p, q;
  p << 0, 0, M_PI - 1e-3, 0, 0, 0, 0;
  q << 0, 0, -(M_PI - 1e-3), 0, 0, 0, 0;
  EXPECT_LT(invariant.inverse_aware_distance(p, q), 1e-5);
  EXPECT_GT(invariant.distance(p, q), 39.);
}

TEST(Metrics, RejectBadWeights)
{
  sd_test::expect_precondition([] { SD::Adjoint_invariant_metric<>(0, 1, 1); },
                               "Adjoint_invariant_metric: alpha, beta, gamma must be positive and finite");
  sd_test::expect_precondition([] { SD::Adjoint_invariant_metric<>(1, 1, 1, -1); },
                               "Adjoint_invariant_metric: epsilon must be non-negative and finite");
  sd_test::expect_precondition([] { SD::Weighted_euclidean_metric<>(1, std::nan(""), 1); },
                               "Weighted_euclidean_metric: alpha, beta, gamma must be positive and finite");
}

// ---- point-to-orbit distance ---------------------------------------------

namespace {

typedef SD::Symmetry_traits_3<>::Orbit_basis Basis;

// A random orbit: k commuting generators (METHOD Sec. 3), as log-vectors.
// k = 1: a rotation, a translation, a screw or (with_scaling) a spiral about
// a random axis; k = 2: two translations, or a rotation and a translation along
// its axis (cylinder); k = 3: three translations. Invariance holds for rigid
// orbits only: eq. 8 drops the s t term of the adjoint.
Basis random_orbit(Random& rnd, int k, bool with_scaling = false)
{
  const Vector3d axis = rnd.unit_vector();
  const Vector3d center = rnd.in_ball(5);
  Vector7 rotation, translation, scaling;
  rotation << axis, center.cross(axis), 0;
  translation << 0, 0, 0, axis, 0;
  scaling << 0, 0, 0, -center * 0.2, 0.2;
  const int variant = static_cast<int>(rnd.uniform(0, with_scaling ? 4 : 3));
  Basis g(7, k);
  if(k == 1) {
    const Vector7 choices[4] = {rotation, translation, rotation * 0.5 + translation, rotation + scaling};
    g.col(0) = choices[variant];
  } else if(k == 3 || variant == 0) {
    for(int c = 0; c < k; ++c)
      g.col(c) << 0, 0, 0, rnd.unit_vector(), 0;
  } else {
    g.col(0) = rotation;
    g.col(1) = translation;
  }
  return g;
}

// Brute force for eq. 13: Levenberg-Marquardt on (t, r) from many random starts.
struct Orbit_objective
{
  typedef double Scalar;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  typedef Eigen::VectorXd InputType;
  typedef Eigen::VectorXd ValueType;
  typedef Eigen::MatrixXd JacobianType;
  Vector7 p;
  Basis G;
  Vector7 sqrt_w;
  int inputs() const { return 3 + static_cast<int>(G.cols()); }
  int values() const { return 7; }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& fvec) const
  {
    const Vector3d t = x.head<3>();
    Vector7 d = p - G * x.tail(G.cols());
    d.segment<3>(3) += t.cross(Vector3d(d.head<3>()));
    fvec = sqrt_w.cwiseProduct(d);
    return 0;
  }
};

// Brute force for eq. 13: a dense grid over r of the objective with t
// eliminated (eq. 9), then Levenberg-Marquardt on (t, r) from the 8 best cells.
double brute_force_objective(const Vector7& p, const Basis& G)
{
  const SD::internal::Metric_weights w{1, 1, 10};
  const int k = static_cast<int>(G.cols());
  const double range = 8.;
  const int steps = k == 1 ? 4000 : (k == 2 ? 300 : 50);
  std::vector<std::pair<double, Eigen::VectorXd> > cells;
  Eigen::VectorXi index = Eigen::VectorXi::Zero(k);
  for(;;) {
    Eigen::VectorXd r(k);
    for(int c = 0; c < k; ++c)
      r[c] = -range + 2. * range * index[c] / (steps - 1);
    cells.emplace_back(SD::internal::reduced_objective(p - G * r, w), r);
    int c = 0;
    while(c < k && ++index[c] == steps)
      index[c++] = 0;
    if(c == k)
      break;
  }
  std::partial_sort(cells.begin(), cells.begin() + 8, cells.end(),
                    [](const auto& x, const auto& y) { return x.first < y.first; });
  Orbit_objective f;
  f.p = p;
  f.G = G;
  f.sqrt_w << 1, 1, 1, 1, 1, 1, std::sqrt(10.);
  Eigen::NumericalDiff<Orbit_objective> nd(f);
  double best = cells.front().first;
  for(int i = 0; i < 8; ++i) {
    Eigen::VectorXd x(3 + k);
    const Vector7 d = p - G * cells[i].second;
    // the optimal t for this r: minimum-norm solution of [omega]_x t = u.
    x.head<3>() = d.head<3>().cross(Vector3d(d.segment<3>(3))) / (d.head<3>().squaredNorm() + 1e-300);
    x.tail(k) = cells[i].second;
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Orbit_objective> > lm(nd);
    lm.parameters.xtol = 1e-15;
    lm.parameters.ftol = 1e-15;
    lm.parameters.maxfev = 4000;
    lm.minimize(x);
    Eigen::VectorXd fv(7);
    f(x, fv);
    best = std::min(best, fv.squaredNorm());
  }
  return best;
}

} // namespace

TEST(OrbitDistance, ZeroOnTheSpan)
{
  const SD::Adjoint_invariant_metric<> metric;
  Random rnd(20);
  for(int i = 0; i < 2000; ++i) {
    const int k = 1 + i % 3;
    const Basis G = random_orbit(rnd, k, /*with_scaling=*/true);
    const Eigen::VectorXd r = rnd.coefficients(k, 3.);
    const Vector7 p = G * r;
    const SD::Orbit_projection proj = metric.orbit_distance(p, G);
    ASSERT_LE(proj.distance, 1e-18 * (1 + p.squaredNorm())) << p.transpose();
    ASSERT_LE(proj.objective, 1e-18 * (1 + p.squaredNorm()));
    const SD::Weighted_euclidean_metric<> euclidean;
    ASSERT_LE(euclidean.orbit_distance(p, G).distance, 1e-18 * (1 + p.squaredNorm()));
  }
}

TEST(OrbitDistance, InvariantUnderChangeOfFrame)
{
  const SD::Adjoint_invariant_metric<> metric;
  const SD::Weighted_euclidean_metric<> euclidean;
  Random rnd(21);
  int euclidean_changed = 0;
  const int n = 1500;
  for(int i = 0; i < n; ++i) {
    const int k = 1 + i % 3;
    const Basis G = random_orbit(rnd, k);
    const bool cylinder = k == 2 && G.col(0).head<3>().norm() > 0;
    Vector7 p;
    if(i % 2 || cylinder) { // near the orbit, as RANSAC's inliers
      p = G * rnd.coefficients(k, 2.);
      p.head<6>() += rnd.coefficients(6, 0.05);
    } else {
      p << rnd.in_ball(2), rnd.in_ball(5), 0;
    }
    const Matrix4d f = sd_test::random_similarity(rnd, 1., 100);
    const Eigen::Matrix<double, 7, 7> ad = SD::adjoint_matrix(f);
    const SD::Orbit_projection a = metric.orbit_distance(p, G);
    const SD::Orbit_projection b = metric.orbit_distance(ad * p, ad * G);
    // the cylinder's valley is flat along r_2 (CylinderOrbitIsDegenerate): its
    // end point, and so its value, depends on the path to about 1e-6.
    const double tolerance = cylinder ? 1e-4 : 1e-6;
    // plus rounding: the moved frame has translations up to 100, so terms of
    // size 100 |p| cancel in the residual.
    const double rounding = 1e-11 * (1. + p.squaredNorm());
    ASSERT_NEAR(a.objective, b.objective, tolerance * a.objective + rounding) << "case " << i << " " << p.transpose();
    // eq. 10's regulariser moves by at most beta (2X + eps|t|) eps|t|, |t| <= 100.
    const double regulariser = 2. * std::sqrt(a.distance) * metric.epsilon() * 100. + 1e-8;
    ASSERT_NEAR(a.distance, b.distance, tolerance * a.distance + regulariser + rounding);
    const double e0 = euclidean.orbit_distance(p, G).distance, e1 = euclidean.orbit_distance(ad * p, ad * G).distance;
    euclidean_changed += std::abs(e0 - e1) > 0.1 * e0;
  }
  EXPECT_GT(euclidean_changed, n / 2);
}

TEST(OrbitDistance, AgreesWithBruteForceMinimisation)
{
  const SD::Adjoint_invariant_metric<> metric;
  Random rnd(22);
  int tested = 0;
  for(int i = 0; tested < 240; ++i) {
    const int k = 1 + i % 3;
    const Basis G = random_orbit(rnd, k, /*with_scaling=*/k == 1);
    if(k == 2 && G.col(0).head<3>().norm() > 0)
      continue; // the cylinder is degenerate: see CylinderOrbitIsDegenerate
    Vector7 p;
    p << rnd.in_ball(2), rnd.in_ball(5), rnd.uniform(-0.2, 0.2);
    if(i % 2) { // near the orbit
      p = G * rnd.coefficients(k, 2.);
      p.head<6>() += rnd.coefficients(6, 0.05);
    }
    const SD::Orbit_projection proj = metric.orbit_distance(p, G);
    const double brute = brute_force_objective(p, G);
    ASSERT_NEAR(proj.objective, brute, 1e-6 * (1 + brute)) << "case " << i << " k " << k << " p " << p.transpose();
    ASSERT_LT(proj.iterations, 100);
    ++tested;
  }
}

TEST(OrbitDistance, CylinderOrbitIsDegenerate)
{
  // A rotation and a translation along its axis: the translation coefficient
  // can cancel <omega_d/|omega_d|, u_d> everywhere but on one plane, so the
  // infimum of eq. 13 is the rotation and scale residual alone and is only
  // approached as r_2 -> infinity. The projection returns instead the local
  // minimum next to the point's own coefficients: below the objective there,
  // above the infimum.
  const SD::Adjoint_invariant_metric<> metric;
  const SD::internal::Metric_weights w{1, 1, 10};
  Random rnd(23);
  for(int i = 0; i < 500; ++i) {
    const Vector3d axis = rnd.unit_vector(), center = rnd.in_ball(5);
    Basis G(7, 2);
    G.col(0) << axis, center.cross(axis), 0;
    G.col(1) << 0, 0, 0, axis, 0;
    const Eigen::VectorXd r = rnd.coefficients(2, 2.);
    Vector7 p = G * r;
    p.head<6>() += rnd.coefficients(6, 0.05);
    const SD::Orbit_projection proj = metric.orbit_distance(p, G);
    const Vector3d omega_perp = p.head<3>() - p.head<3>().dot(axis) * axis;
    ASSERT_GE(proj.objective, omega_perp.squaredNorm() * (1 - 1e-9));
    ASSERT_LE(proj.objective, SD::internal::reduced_objective(p - G * r, w) * (1 + 1e-9));
    ASSERT_NEAR(proj.coefficients[0], r[0], 0.5); // the rotation coefficient is determined; r_2 is not
  }
}
