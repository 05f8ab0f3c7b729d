// Orbit detection: Orbit_ransac on synthetic log-vectors, and detect_orbits()
// on procedural scenes with exact ground truth (rings, rows, grids, a gear, a
// surface of revolution, a helix), also under random similarities.

#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include "results.h"
#include "scenes.h"
#include "expect_precondition.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <numeric>

namespace SD = CGAL::Symmetry_detection;
namespace SDP = CGAL::Symmetry_detection::parameters;
using sd_test::Mesh;
typedef CGAL::Parallel_if_available_tag Par;
typedef Eigen::Matrix<double, 7, 1> Log;

namespace {

struct Result
{
  std::vector<sd_test::Orbit> orbits;
  std::vector<sd_test::Symmetry> symmetries;
};

Result detect(const Mesh& m, unsigned seed = 0)
{
  Result r;
  SD::detect_symmetries<Par>(m, std::back_inserter(r.symmetries), SDP::random_seed(seed));
  SD::detect_orbits(r.symmetries, std::back_inserter(r.orbits), SDP::random_seed(seed));
  return r;
}

// copies of a small asymmetric blob (coarse, to keep the tests fast)
const Mesh& small_blob()
{
  static const Mesh b = sd_test::blob(61, 96, 48, 20);
  return b;
}

Eigen::Matrix4d base_placement(sd_test::Random& rnd, const Eigen::Vector3d& c, const Eigen::Vector3d& axis)
{
  return sd_test::rigid(rnd.rotation(), c + axis.unitOrthogonal() * 4.);
}

// angle between two axes, either orientation
double axis_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::acos(std::min(1., std::abs(a.normalized().dot(b.normalized()))));
}

const double degree = M_PI / 180.;

void expect_ring(const Result& r, int n, const Eigen::Vector3d& axis, const Eigen::Vector3d& c)
{
  ASSERT_FALSE(r.orbits.empty()) << "ring of " << n;
  const sd_test::Orbit& o = r.orbits.front();
  EXPECT_EQ(o.kind(), SD::Orbit_kind::rotational);
  EXPECT_FALSE(o.is_continuous());
  EXPECT_EQ(o.order(), static_cast<std::size_t>(n));
  EXPECT_LT(axis_angle(sd_test::axis_direction(o), axis), degree);
  // the axis passes through c: distance of c to the orbit's axis line
  const Eigen::Vector3d d = sd_test::axis_direction(o).normalized();
  const Eigen::Vector3d off = (c - sd_test::axis_point(o)) - (c - sd_test::axis_point(o)).dot(d) * d;
  EXPECT_LT(off.norm(), 0.02 * 4.);
  // the generator is a rotation by 2 pi k / n with gcd(k, n) = 1, and G^n = I
  const double k = o.angle() * n / (2 * M_PI);
  EXPECT_NEAR(k, std::round(k), 0.05);
  EXPECT_EQ(std::gcd(static_cast<int>(std::lround(k)), n), 1);
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
  for(int i = 0; i < n; ++i)
    P = P * o.generator_matrices().front();
  EXPECT_LT((P - Eigen::Matrix4d::Identity()).norm(), 1e-6);
  // members are rotations of the ring
  EXPECT_GE(o.members().size(), 1u);
  for(std::size_t m : o.members()) {
    ASSERT_LT(m, r.symmetries.size());
    EXPECT_TRUE(r.symmetries[m].kind() == SD::Symmetry_kind::rotation || r.symmetries[m].kind() == SD::Symmetry_kind::screw);
  }
}

} // namespace

// ---- Orbit_ransac on synthetic points -------------------------------------------

TEST(OrbitRansac, FindsLinesAndAPlaneAmongOutliers)
{
  sd_test::Random rnd(70);
  std::vector<Log> points;
  std::vector<double> weights;
  Log line = Log::Zero();
  line.head<3>() = rnd.unit_vector() * 0.4;
  line.segment<3>(3) = rnd.unit_vector() * 0.2;
  for(int k = 1; k <= 4; ++k) // a line of 4 rotations, with a little noise
  {
    Log p = k * line;
    p.head<3>() += rnd.unit_vector() * 1e-3;
    points.push_back(p);
    weights.push_back(10);
  }
  Log a = Log::Zero(), b = Log::Zero();
  a.segment<3>(3) = Eigen::Vector3d(0.5, 0, 0);
  b.segment<3>(3) = Eigen::Vector3d(0.1, 0.6, 0);
  for(int i = 0; i <= 2; ++i)
    for(int j = -1; j <= 1; ++j)
      if(i > 0 || j > 0) {
        points.push_back(i * a + j * b);
        weights.push_back(5);
      }
  for(int k = 0; k < 5; ++k) { // outliers
    Log p;
    for(int i = 0; i < 7; ++i)
      p[i] = rnd.uniform(-2, 2);
    p[6] = 0;
    points.push_back(p);
    weights.push_back(1);
  }
  const SD::Adjoint_invariant_metric<> metric(1, 1, 10, 0.02);
  const SD::Orbit_ransac<> ransac(metric, 1e-3);
  std::vector<SD::Orbit_ransac<>::Subspace> found;
  ransac.detect(points, weights, std::back_inserter(found));
  ASSERT_GE(found.size(), 2u);
  // the plane (7 points, weight 35) first, then the line (4 points, weight 40)?
  // weights decide: the line has 40, the plane 35
  EXPECT_EQ(found[0].basis.cols(), 1);
  EXPECT_EQ(found[0].inliers, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(found[1].basis.cols(), 2);
  EXPECT_EQ(found[1].inliers.size(), 7u);
  // every point is in exactly one subspace
  std::vector<int> seen(points.size(), 0);
  for(const auto& s : found)
    for(std::size_t i : s.inliers)
      ++seen[i];
  for(int s : seen)
    EXPECT_EQ(s, 1);
  sd_test::expect_precondition([&] { SD::Orbit_ransac<>(metric, 0.); },
                               "Orbit_ransac: the threshold must be positive and finite");
  sd_test::expect_precondition([&] { SD::Orbit_ransac<>(metric, 1., 4); },
                               "Orbit_ransac: the maximum dimension must be 1, 2 or 3");
  sd_test::expect_precondition([&] { ransac.detect(points, std::vector<double>(2, 1.), std::back_inserter(found)); },
                               "Orbit_ransac: one weight per point");
}

// ---- end to end ------------------------------------------------------------------

TEST(DetectOrbits, RingsOfSixEightAndTwelve)
{
  sd_test::Random rnd(71);
  for(int n : {6, 8, 12}) {
    const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(10.);
    const Mesh ring = sd_test::copies(small_blob(), sd_test::powers(sd_test::screw(axis, c, 2 * M_PI / n, 0), n,
                                                                    base_placement(rnd, c, axis)));
    const Result r = detect(ring);
    expect_ring(r, n, axis, c);
    EXPECT_EQ(r.orbits.size(), 1u) << "ring of " << n;
  }
}

TEST(DetectOrbits, RowOfSixAndFourByThreeGrid)
{
  sd_test::Random rnd(72);
  const Eigen::Vector3d step(3, 0.5, 0.2);
  const Mesh row = sd_test::copies(small_blob(), sd_test::powers(sd_test::translation(step), 6,
                                                                 sd_test::rigid(rnd.rotation(), Eigen::Vector3d(1, 2, 3))));
  const Result r = detect(row);
  ASSERT_FALSE(r.orbits.empty());
  EXPECT_EQ(r.orbits.front().kind(), SD::Orbit_kind::translational);
  EXPECT_FALSE(r.orbits.front().is_continuous());
  const Eigen::Vector3d found = sd_test::step(r.orbits.front());
  EXPECT_LT(std::min((found - step).norm(), (found + step).norm()), 0.005 * step.norm());
  EXPECT_EQ(r.orbits.front().order(), 6u) << "order counts the instances";
  EXPECT_EQ(r.orbits.size(), 1u);

  const Eigen::Vector3d a(3, 0, 0.3), b(0.5, 3.2, 0);
  const Mesh grid = sd_test::copies(small_blob(), sd_test::grid(a, b, 4, 3, sd_test::rigid(rnd.rotation(), Eigen::Vector3d::Zero())));
  const Result g = detect(grid);
  ASSERT_FALSE(g.orbits.empty());
  const sd_test::Orbit& o = g.orbits.front();
  EXPECT_EQ(o.kind(), SD::Orbit_kind::lattice);
  ASSERT_EQ(o.dimension(), 2u);
  EXPECT_EQ(o.order(), 12u) << "order counts the instances";
  // the generators span the true lattice: each is an integer combination of
  // (a, b) and vice versa (unimodular change of basis)
  Eigen::Matrix<double, 3, 2> truth, found_basis;
  truth << a, b;
  found_basis << o.generator_matrices()[0].topRightCorner<3, 1>(), o.generator_matrices()[1].topRightCorner<3, 1>();
  const Eigen::Matrix2d X = truth.colPivHouseholderQr().solve(found_basis);
  EXPECT_LT((truth * X - found_basis).norm(), 0.01 * a.norm());
  for(int i = 0; i < 2; ++i)
    for(int j = 0; j < 2; ++j)
      EXPECT_NEAR(X(i, j), std::round(X(i, j)), 0.02);
  EXPECT_NEAR(std::abs(X.determinant()), 1., 0.05);
}

TEST(DetectOrbits, GearOfEighteenTeethUnderRandomSimilarities)
{
  const Mesh gear = sd_test::gear(18, 216, 48);
  const Result r = detect(gear);
  expect_ring(r, 18, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  sd_test::Random rnd(73);
  const double scales[] = {1e-3, 0.2, 1., 30., 1e3};
  for(double w : scales) {
    const Eigen::Matrix3d R = rnd.rotation();
    const Eigen::Vector3d t = rnd.in_ball(100. * 2.5);
    const Eigen::Matrix4d F = sd_test::similarity(w, R, t);
    const Result moved = detect(sd_test::transformed(gear, F));
    ASSERT_FALSE(moved.orbits.empty()) << "scale " << w;
    const sd_test::Orbit& o = moved.orbits.front();
    EXPECT_EQ(o.kind(), SD::Orbit_kind::rotational) << "scale " << w;
    EXPECT_EQ(o.order(), 18u) << "scale " << w;
    EXPECT_LT(axis_angle(sd_test::axis_direction(o), R * Eigen::Vector3d::UnitZ()), degree) << "scale " << w;
    const Eigen::Vector3d c = (F * Eigen::Vector4d(0, 0, 0, 1)).head<3>();
    const Eigen::Vector3d d = sd_test::axis_direction(o).normalized();
    const Eigen::Vector3d off = (c - sd_test::axis_point(o)) - (c - sd_test::axis_point(o)).dot(d) * d;
    EXPECT_LT(off.norm(), 0.01 * w) << "scale " << w;
  }
}

TEST(DetectOrbits, SurfaceOfRevolutionIsContinuous)
{
  const Mesh v = sd_test::vase(96, 48);
  sd_test::Random rnd(74);
  const Eigen::Matrix3d R = rnd.rotation();
  for(const Eigen::Matrix4d& F : {Eigen::Matrix4d(Eigen::Matrix4d::Identity()), sd_test::similarity(7., R, Eigen::Vector3d(3, -2, 5))}) {
    const Result r = detect(sd_test::transformed(v, F));
    ASSERT_FALSE(r.orbits.empty());
    const sd_test::Orbit& o = r.orbits.front();
    EXPECT_EQ(o.kind(), SD::Orbit_kind::rotational);
    EXPECT_TRUE(o.is_continuous());
    EXPECT_EQ(o.order(), 0u);
    EXPECT_LT(axis_angle(sd_test::axis_direction(o), F.topLeftCorner<3, 3>() * Eigen::Vector3d::UnitZ()), degree);
    EXPECT_GE(o.members().size(), 3u);
  }
}

TEST(DetectOrbits, HelixOfCopies)
{
  sd_test::Random rnd(75);
  const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(5.);
  const double angle = 0.7, pitch = 1.5;
  const Mesh helix = sd_test::copies(small_blob(), sd_test::powers(sd_test::screw(axis, c, angle, pitch), 6,
                                                                   base_placement(rnd, c, axis)));
  const Result r = detect(helix);
  ASSERT_FALSE(r.orbits.empty());
  const sd_test::Orbit& o = r.orbits.front();
  EXPECT_EQ(o.kind(), SD::Orbit_kind::helical);
  EXPECT_FALSE(o.is_continuous());
  EXPECT_NEAR(o.angle(), angle, degree);
  EXPECT_LT(axis_angle(sd_test::axis_direction(o), axis), degree);
  EXPECT_NEAR(std::abs(sd_test::step(o).dot(axis)), pitch, 0.005 * pitch);
  EXPECT_EQ(o.order(), 6u) << "order counts the instances";
}

TEST(DetectOrbits, SpiralOfScaledCopiesIsAScalingOrbit)
{
  // five copies, each the previous one turned by 50 degrees about an axis
  // and scaled by 1.25 about a point of it: a scaling orbit of 5 instances
  // whose generator is that similarity (or its inverse), as placed and under
  // a random similarity
  sd_test::Random rnd(76);
  const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(5.);
  const double angle = 50 * degree, w = 1.25;
  Eigen::Matrix4d G = sd_test::screw(axis, c, angle, 0.);
  G.topLeftCorner<3, 3>() *= w;
  G.topRightCorner<3, 1>() = c - w * Eigen::AngleAxisd(angle, axis).toRotationMatrix() * c;
  const Mesh spiral = sd_test::copies(small_blob(), sd_test::powers(G, 5, base_placement(rnd, c, axis)));
  for(int trial = 0; trial < 2; ++trial) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 1000.);
    const Result r = detect(sd_test::transformed(spiral, F));
    const sd_test::Orbit* scaling = nullptr;
    for(const sd_test::Orbit& o : r.orbits)
      if(!scaling && o.kind() == SD::Orbit_kind::scaling)
        scaling = &o;
    ASSERT_NE(scaling, nullptr) << r.orbits.size() << " orbits, trial " << trial;
    EXPECT_FALSE(scaling->is_continuous());
    EXPECT_EQ(scaling->dimension(), 1u);
    EXPECT_EQ(scaling->order(), 5u) << "order counts the instances, trial " << trial;
    const Eigen::Matrix4d g = scaling->generator_matrices().front();
    const double found = std::cbrt(g.topLeftCorner<3, 3>().determinant());
    EXPECT_NEAR(std::max(found, 1. / found), w, 0.02 * w) << "trial " << trial;
    EXPECT_NEAR(scaling->angle(), angle, degree) << "trial " << trial;
    const Eigen::Matrix4d truth = F * G * F.inverse();
    EXPECT_LT(std::min((g - truth).norm(), (g.inverse() - truth).norm()), 0.02 * truth.norm()) << "trial " << trial;
  }
}

TEST(DetectOrbits, RingAndRowSideBySideDoNotMix)
{
  sd_test::Random rnd(76);
  const Eigen::Vector3d axis(0, 0, 1), c(0, 0, 0);
  Mesh scene = sd_test::copies(small_blob(), sd_test::powers(sd_test::screw(axis, c, M_PI / 3, 0), 6, base_placement(rnd, c, axis)));
  const std::size_t ring_faces = scene.number_of_faces();
  const Mesh other = sd_test::blob(62, 96, 48, 20);
  scene.join(sd_test::copies(other, sd_test::powers(sd_test::translation(Eigen::Vector3d(0, 3, 0)), 5,
                                                    sd_test::rigid(rnd.rotation(), Eigen::Vector3d(15, 0, 0)))));
  (void)ring_faces;
  const Result r = detect(scene);
  bool ring = false, row = false;
  for(const sd_test::Orbit& o : r.orbits) {
    if(o.kind() == SD::Orbit_kind::rotational && o.order() == 6)
      ring = true;
    if(o.kind() == SD::Orbit_kind::translational && std::abs(std::abs(sd_test::step(o).y()) - 3.) < 0.015)
      row = true;
    // no orbit mixes rotations and translations
    for(std::size_t m : o.members())
      EXPECT_EQ(r.symmetries[m].kind() == SD::Symmetry_kind::translation,
                r.symmetries[o.members().front()].kind() == SD::Symmetry_kind::translation);
  }
  std::string found;
  for(const sd_test::Orbit& o : r.orbits)
    found += SD::to_string(o.kind()) + " order " + std::to_string(o.order()) + ", ";
  for(const sd_test::Symmetry& s : r.symmetries)
    found += "\n  " + SD::to_string(s.kind()) + " " + std::to_string(s.angle() * 180 / M_PI) + " deg, votes " +
             std::to_string(s.votes()) + ", rms " + std::to_string(s.rms_error()) + ", area " + std::to_string(s.area_ratio());
  EXPECT_TRUE(ring) << found;
  EXPECT_TRUE(row) << found;
}

TEST(DetectOrbits, AsymmetricShapeHasNoOrbit)
{
  for(unsigned seed : {50u, 51u}) {
    const Result r = detect(sd_test::blob(seed, 160, 80, 80));
    EXPECT_TRUE(r.orbits.empty()) << "seed " << seed << ": " << r.orbits.size() << " orbits, first "
                                  << (r.orbits.empty() ? "" : SD::to_string(r.orbits.front().kind()));
  }
}

// Orbit_ransac, counting the searches it runs
struct Counting_ransac : SD::Orbit_ransac<>
{
  static int searches;
  Counting_ransac(const Metric& metric, double threshold, int maximum_dimension, unsigned int seed)
    : SD::Orbit_ransac<>(metric, threshold, maximum_dimension, seed)
  {}
  template <class OutputIterator>
  OutputIterator detect(const std::vector<Log_vector>& points, const std::vector<double>& weights,
                        OutputIterator out) const
  {
    ++searches;
    return SD::Orbit_ransac<>::detect(points, weights, out);
  }
};
int Counting_ransac::searches = 0;

TEST(DetectOrbits, TheRansacIsATemplateParameter)
{
  // a model of OrbitRansac plugged into detect_orbits(): it runs the
  // searches (one per kind of symmetry) and finds the ring's orbit of order 6
  sd_test::Random rnd(78);
  const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(3.);
  const Mesh ring = sd_test::copies(small_blob(), sd_test::powers(sd_test::screw(axis, c, M_PI / 3, 0), 6, base_placement(rnd, c, axis)));
  std::vector<sd_test::Symmetry> symmetries;
  SD::detect_symmetries<Par>(ring, std::back_inserter(symmetries), SDP::random_seed(3));
  std::vector<sd_test::Orbit> plain, counted;
  SD::detect_orbits(symmetries, std::back_inserter(plain));
  SD::detect_orbits<Counting_ransac>(symmetries, std::back_inserter(counted));
  EXPECT_EQ(Counting_ransac::searches, 3);
  ASSERT_EQ(plain.size(), counted.size());
  ASSERT_FALSE(counted.empty());
  EXPECT_EQ(counted.front().order(), 6u);
  EXPECT_EQ(counted.front().members(), plain.front().members());
}

TEST(DetectOrbits, DeterministicForSeedAndThreads)
{
  sd_test::Random rnd(77);
  const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(3.);
  const Mesh ring = sd_test::copies(small_blob(), sd_test::powers(sd_test::screw(axis, c, M_PI / 3, 0), 6, base_placement(rnd, c, axis)));
  std::vector<sd_test::Symmetry> sa, sb;
  SD::detect_symmetries<Par>(ring, std::back_inserter(sa), SDP::random_seed(3));
  SD::detect_symmetries<CGAL::Sequential_tag>(ring, std::back_inserter(sb), SDP::random_seed(3));
  std::vector<sd_test::Orbit> a, b;
  SD::detect_orbits(sa, std::back_inserter(a), SDP::random_seed(3));
  SD::detect_orbits(sb, std::back_inserter(b), SDP::random_seed(3));
  ASSERT_EQ(a.size(), b.size());
  for(std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].generator_matrices().front(), b[k].generator_matrices().front());
    EXPECT_EQ(a[k].members(), b[k].members());
  }
}

TEST(DetectOrbits, CallbackCancelsAtTheStartOrTheEndAndWritesNothing)
{
  // a ring of six: the callback is asked with fractions that never decrease,
  // from 0 up to 1 (those between depend on the time taken); a callback that
  // never refuses gives the orbits of no callback, and refusing at its first
  // call or at its last (the report of 1) writes no orbit and is not asked again
  sd_test::Random rnd(78);
  const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(3.);
  const Mesh ring = sd_test::copies(small_blob(), sd_test::powers(sd_test::screw(axis, c, M_PI / 3, 0), 6, base_placement(rnd, c, axis)));
  std::vector<sd_test::Symmetry> symmetries;
  SD::detect_symmetries<Par>(ring, std::back_inserter(symmetries));
  std::vector<sd_test::Orbit> plain;
  SD::detect_orbits(symmetries, std::back_inserter(plain));
  ASSERT_FALSE(plain.empty());
  auto run = [&](const std::function<bool(double)>& answer, std::vector<double>& seen) {
    std::vector<sd_test::Orbit> orbits;
    const std::function<bool(double)> callback = [&](double x) {
      seen.push_back(x);
      return answer(x);
    };
    SD::detect_orbits(symmetries, std::back_inserter(orbits), SDP::callback(callback));
    return orbits;
  };
  std::vector<double> all;
  const std::vector<sd_test::Orbit> full = run([](double) { return true; }, all);
  ASSERT_EQ(full.size(), plain.size());
  for(std::size_t k = 0; k < full.size(); ++k)
    EXPECT_EQ(full[k].members(), plain[k].members());
  ASSERT_GE(all.size(), 2u);
  EXPECT_EQ(all.front(), 0.);
  EXPECT_TRUE(std::is_sorted(all.begin(), all.end()));
  EXPECT_EQ(all.back(), 1.);
  std::vector<double> first, last;
  EXPECT_TRUE(run([](double) { return false; }, first).empty());
  EXPECT_EQ(first.size(), 1u);
  EXPECT_TRUE(run([](double x) { return x < 1.; }, last).empty());
  EXPECT_EQ(last.back(), 1.);
  EXPECT_EQ(std::count(last.begin(), last.end(), 1.), 1);
}
