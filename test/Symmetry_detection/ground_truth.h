// Scenes with exact ground truth (copies, rings, mirror pairs, gears), their
// noisy versions, and the scoring of detected symmetries against the truth:
// shared by the tests and the benchmarks, independent of the package.
#ifndef CGAL_SYMMETRY_DETECTION_TEST_GROUND_TRUTH_H
#define CGAL_SYMMETRY_DETECTION_TEST_GROUND_TRUTH_H

#include "scenes.h"
#include "test_util.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <Eigen/Core>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

namespace sd_test {

inline std::vector<Eigen::Vector3d> points_of(const Mesh& m)
{
  std::vector<Eigen::Vector3d> out;
  for(auto v : m.vertices())
    out.emplace_back(m.point(v).x(), m.point(v).y(), m.point(v).z());
  return out;
}

inline double diagonal(const Mesh& m)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for(const Eigen::Vector3d& p : points_of(m)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

inline double mean_edge_length(const Mesh& m)
{
  double sum = 0;
  for(auto e : m.edges()) {
    const K::Point_3 &a = m.point(m.vertex(e, 0)), &b = m.point(m.vertex(e, 1));
    sum += std::sqrt(CGAL::squared_distance(a, b));
  }
  return m.number_of_edges() ? sum / m.number_of_edges() : 0.;
}

// m with isotropic Gaussian noise of standard deviation `edges` mean edge
// lengths added to every vertex coordinate (seeded).
inline Mesh with_noise(const Mesh& m, double edges, unsigned seed)
{
  Mesh out = m;
  if(edges <= 0)
    return out;
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal(0., edges * mean_edge_length(m));
  for(auto v : out.vertices()) {
    const K::Point_3& p = out.point(v);
    const Eigen::Vector3d d = random_vector(normal, gen);
    out.point(v) = K::Point_3(p.x() + d.x(), p.y() + d.y(), p.z() + d.z());
  }
  return out;
}

// Mean distance between A p and T p over the points p (T or T^-1: a symmetry
// and its inverse are the same; for T^-1 the points are mapped first).
inline double point_error(const Eigen::Matrix4d& A, const Eigen::Matrix4d& T, const std::vector<Eigen::Vector3d>& points)
{
  double direct = 0, inverse = 0;
  const Eigen::Matrix4d A_inv = A.inverse();
  for(const Eigen::Vector3d& p : points) {
    direct += ((A - T) * p.homogeneous()).head<3>().norm();
    inverse += ((A_inv - T) * p.homogeneous()).head<3>().norm();
  }
  return std::min(direct, inverse) / points.size();
}

// A true symmetry and the points it is measured on (the part it maps).
struct Truth
{
  Eigen::Matrix4d matrix;
  std::vector<Eigen::Vector3d> source;
};

// A scene and its distinct true symmetries (up to inverse).
struct Scene
{
  Mesh mesh;
  std::vector<Truth> truth;

  void add_truth(const Eigen::Matrix4d& T, const std::vector<Eigen::Vector3d>& source)
  {
    for(const Truth& t : truth)
      if((t.matrix - T).norm() < 1e-6 * (1. + T.norm()) || (t.matrix.inverse() - T).norm() < 1e-6 * (1. + T.norm()))
        return;
    truth.push_back({T, source});
  }
  // the same scene moved by the similarity F (the truth conjugated)
  Scene transformed_by(const Eigen::Matrix4d& F) const
  {
    Scene s;
    s.mesh = transformed(mesh, F);
    for(const Truth& t : truth) {
      Truth u{F * t.matrix * F.inverse(), {}};
      for(const Eigen::Vector3d& p : t.source)
        u.source.push_back((F * p.homogeneous()).head<3>());
      s.truth.push_back(u);
    }
    return s;
  }
  Scene with_noise(double edges, unsigned seed) const
  {
    Scene s = *this;
    s.mesh = sd_test::with_noise(mesh, edges, seed);
    return s;
  }
};

// copies of `shape` at the placements; the truth is every P_b P_a^-1
inline Scene copies_scene(const Mesh& shape, const std::vector<Eigen::Matrix4d>& placements)
{
  Scene s;
  s.mesh = copies(shape, placements);
  for(std::size_t a = 0; a < placements.size(); ++a)
    for(std::size_t b = a + 1; b < placements.size(); ++b)
      s.add_truth(placements[b] * placements[a].inverse(), points_of(transformed(shape, placements[a])));
  return s;
}

// n copies 4 apart, randomly turned, at random scales in [1 / max_scale, max_scale]
inline std::vector<Eigen::Matrix4d> random_placements(unsigned seed, int n, double max_scale = 1.)
{
  Random rnd(seed);
  std::vector<Eigen::Matrix4d> out;
  for(int k = 0; k < n; ++k) {
    const double z = rnd.uniform(-2, 2), y = rnd.uniform(-2, 2);
    const Eigen::Matrix3d R = rnd.rotation();
    const double w = max_scale > 1. ? std::exp(rnd.uniform(-std::log(max_scale), std::log(max_scale))) : 1.;
    out.push_back(similarity(w, R, Eigen::Vector3d(4. * k, y, z)));
  }
  return out;
}

// n copies of a blob about a random axis (rotations by 360 k / n degrees)
inline Scene ring_scene(unsigned seed, int n)
{
  Random rnd(seed);
  const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(10.);
  const Eigen::Matrix4d base = rigid(rnd.rotation(), c + axis.unitOrthogonal() * 4.);
  return copies_scene(blob(seed + 1), powers(screw(axis, c, 2 * M_PI / n, 0), n, base));
}

// A necklace (the paper's Sec. 5.3 scene): n copies of one link, an
// anisotropically stretched blob (no near-symmetry of its own), 2.6 apart on
// a wavy circle and each turned at random: n (n - 1) / 2 distinct partial
// symmetries, one per pair of links. With two kinds, links alternate between
// two different blobs, and only links of one kind map onto each other.
inline Scene necklace_scene(unsigned seed, int n, int kinds = 1)
{
  Random rnd(seed);
  Eigen::Matrix4d stretch = Eigen::Matrix4d::Identity(), other = Eigen::Matrix4d::Identity();
  stretch(0, 0) = 1.6;
  stretch(2, 2) = 0.65;
  other(1, 1) = 1.4;
  other(2, 2) = 0.75;
  const double R = n * 2.6 / (2 * M_PI);
  const Mesh links[2] = {transformed(blob(seed - 4, 48, 24), stretch), transformed(blob(seed - 3, 48, 24), other)};
  std::vector<Eigen::Matrix4d> placements[2];
  for(int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    placements[kinds > 1 ? k % 2 : 0].push_back(
        rigid(rnd.rotation(), Eigen::Vector3d(R * std::cos(a), R * std::sin(a), 0.3 * std::sin(3 * a))));
  }
  Scene s = copies_scene(links[0], placements[0]);
  if(kinds > 1) {
    const Scene t = copies_scene(links[1], placements[1]);
    s.mesh.join(t.mesh);
    s.truth.insert(s.truth.end(), t.truth.begin(), t.truth.end());
  }
  return s;
}

// a blob and its mirror image through a random plane (one reflection)
inline Scene mirror_scene(unsigned seed)
{
  Random rnd(seed);
  const Eigen::Vector3d n = rnd.unit_vector();
  Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
  reflection.topLeftCorner<3, 3>() -= 2. * n * n.transpose();
  reflection.topRightCorner<3, 1>() = 2. * 1.8 * n;
  const Mesh shape = transformed(blob(seed + 1), rigid(rnd.rotation(), Eigen::Vector3d::Zero()));
  Mesh mirrored = transformed(shape, reflection);
  CGAL::Polygon_mesh_processing::reverse_face_orientations(mirrored);
  Scene s;
  s.mesh = shape;
  s.mesh.join(mirrored);
  s.add_truth(reflection, points_of(shape));
  return s;
}

// the procedural gear with `teeth` saw teeth about z (rotations by 360 k / teeth)
inline Scene gear_scene(int teeth)
{
  Scene s;
  s.mesh = gear(teeth);
  const std::vector<Eigen::Vector3d> all = points_of(s.mesh);
  for(int k = 1; k < teeth; ++k)
    s.add_truth(screw(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 2 * M_PI * k / teeth, 0), all);
  return s;
}

// Recall and precision of the detected transformations against the truth: a
// truth is found when some detected matrix is within `tolerance` of the
// scene's diagonal (mean point error on its source); precision is over the
// |truth| most-voted results (those that match some truth).
struct Score
{
  std::size_t found = 0, truths = 0, correct_top = 0, top = 0;
  double recall() const { return truths ? double(found) / truths : 1.; }
  double precision() const { return top ? double(correct_top) / top : 1.; }
};

inline Score score(const std::vector<Eigen::Matrix4d>& detected, const Scene& scene, double tolerance = 0.01)
{
  const double limit = tolerance * diagonal(scene.mesh);
  Score s;
  s.truths = scene.truth.size();
  s.top = std::min(detected.size(), scene.truth.size());
  std::vector<char> correct(detected.size(), 0);
  for(const Truth& t : scene.truth) {
    bool hit = false;
    for(std::size_t k = 0; k < detected.size(); ++k)
      if(point_error(detected[k], t.matrix, t.source) < limit)
        hit = (correct[k] = 1);
    s.found += hit ? 1 : 0;
  }
  for(std::size_t k = 0; k < s.top; ++k)
    s.correct_top += correct[k];
  return s;
}

} // namespace sd_test

#endif
