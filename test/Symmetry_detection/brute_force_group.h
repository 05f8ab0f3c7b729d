// The point group of a mesh by brute force, independent of the package: the
// ground truth of the tests and benchmarks on real meshes.
//
// A global isometry of a surface leaves its area centroid and its inertia
// tensor invariant, so it fixes the centroid, and each mirror normal and
// rotation axis is an eigenvector of the tensor: one of the three when the
// eigenvalues differ, any direction of a degenerate eigenspace otherwise.
// The candidates are those directions (a fine circle for a double
// eigenvalue, a fine sphere for a triple one); each candidate isometry is
// refined and kept if it maps the vertices onto the surface (AABB tree).
#ifndef CGAL_SYMMETRY_DETECTION_TEST_BRUTE_FORCE_GROUP_H
#define CGAL_SYMMETRY_DETECTION_TEST_BRUTE_FORCE_GROUP_H

#include "ground_truth.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace sd_test {

struct Brute_force_group
{
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> planes;                // unit normals of the mirror planes through the center
  std::vector<std::pair<Eigen::Vector3d, int> > axes; // rotation axes through the center and their orders
  bool inversion = false;
};

class Brute_force_group_finder
{
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > > Tree;

public:
  // `tolerance`: the distance to the surface within which a mapped vertex
  // counts, over the bounding-box diagonal; `fraction`: the vertices that must.
  explicit Brute_force_group_finder(const Mesh& m, double tolerance = 2e-3, double fraction = 0.95)
    : m_tree(faces(m).first, faces(m).second, m), m_fraction(fraction)
  {
    const std::vector<Eigen::Vector3d> all = points_of(m);
    for(std::size_t k = 0; k < all.size(); k += std::max<std::size_t>(1, all.size() / 400))
      m_points.push_back(all[k]);
    m_tolerance = tolerance * diagonal(m);
    moments(m);
  }

  Brute_force_group find() const
  {
    Brute_force_group g;
    g.center = m_center;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m_inertia);
    const Eigen::Vector3d l = eigen.eigenvalues();
    const Eigen::Matrix3d e = eigen.eigenvectors();
    const bool low = l[1] - l[0] < 0.02 * l[2], high = l[2] - l[1] < 0.02 * l[2];
    std::vector<Eigen::Vector3d> directions{e.col(0), e.col(1), e.col(2)};
    int unique = -1; // the eigenvector of a single eigenvalue when the two others are equal
    if(low && high)
      for(int k = 0; k < 20000; ++k) { // Fibonacci half sphere, 1.4 degree spacing
        const double z = 1 - (k + 0.5) / 20000., r = std::sqrt(1 - z * z), phi = k * M_PI * (3 - std::sqrt(5.));
        directions.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
      }
    else if(low || high) {
      unique = low ? 2 : 0;
      const Eigen::Vector3d a = e.col(low ? 0 : 1), b = e.col(low ? 1 : 2);
      for(int k = 0; k < 720; ++k)
        directions.push_back(std::cos(k * M_PI / 720) * a + std::sin(k * M_PI / 720) * b);
    }
    const double coarse = (low && high) ? 0.015 : 0.004; // grid error times the radius, over the diagonal
    // within 2 degrees of a verified one (the planes of D_n, n <= 60, are 3 degrees apart at least)
    auto known = [](const std::vector<Eigen::Vector3d>& set, const Eigen::Vector3d& d) {
      for(const Eigen::Vector3d& x : set)
        if(std::abs(x.dot(d)) > std::cos(2 * M_PI / 180))
          return true;
      return false;
    };
    // verified[n]: the directions about which the rotation by 2 pi / n holds (n = 0: mirror normals)
    std::vector<std::vector<Eigen::Vector3d> > verified(61);
    for(std::size_t i = 0; i < directions.size(); ++i) {
      // orders: 2 about any axis; higher ones about the single eigenvector,
      // or about any axis of a spherical tensor (polyhedral groups: 3, 4, 5)
      const int highest = (int(i) == unique) ? 60 : (low && high) ? 5 : 2;
      for(int n = 0; n <= highest; n += n == 0 ? 2 : 1) {
        Eigen::Vector3d refined;
        if(!known(verified[n], directions[i]) && candidate(directions[i], n, coarse, refined) &&
           holds(isometry(refined, n)) && !known(verified[n], refined))
          verified[n].push_back(refined);
      }
    }
    g.planes = verified[0];
    // an axis has the largest order verified about it
    for(int n = 60; n >= 2; --n)
      for(const Eigen::Vector3d& d : verified[n]) {
        bool seen = false;
        for(const auto& a : g.axes)
          seen = seen || std::abs(a.first.dot(d)) > std::cos(M_PI / 180);
        if(!seen)
          g.axes.emplace_back(d, n);
      }
    g.inversion = holds(about(-Eigen::Matrix3d::Identity()));
    return g;
  }

  // the fraction of the (strided) vertices T maps within the tolerance of the surface
  double mapped_fraction(const Eigen::Matrix4d& T, double tolerance) const
  {
    std::size_t ok = 0;
    for(const Eigen::Vector3d& p : m_points)
      ok += distance(T, p) <= tolerance ? 1 : 0;
    return double(ok) / m_points.size();
  }

  bool holds(const Eigen::Matrix4d& T) const { return mapped_fraction(T, m_tolerance) >= m_fraction; }

private:
  double distance(const Eigen::Matrix4d& T, const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d q = (T * p.homogeneous()).head<3>();
    return std::sqrt(m_tree.squared_distance(K::Point_3(q.x(), q.y(), q.z())));
  }

  // area centroid and inertia (second moment about it) of the triangles
  void moments(const Mesh& m)
  {
    double area = 0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for(auto f : m.faces()) {
      Eigen::Vector3d v[3];
      int i = 0;
      for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        const K::Point_3& p = m.point(m.target(h));
        if(i < 3)
          v[i] = Eigen::Vector3d(p.x(), p.y(), p.z());
        ++i;
      }
      const double a = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
      const Eigen::Vector3d s = v[0] + v[1] + v[2];
      area += a;
      first += a * s / 3;
      second += a / 12 * (v[0] * v[0].transpose() + v[1] * v[1].transpose() + v[2] * v[2].transpose() + s * s.transpose());
    }
    m_center = first / area;
    m_inertia = second / area - m_center * m_center.transpose();
  }

  Eigen::Matrix4d about(const Eigen::Matrix3d& Q) const { return rigid(Q, m_center - Q * m_center); }
  Eigen::Matrix4d reflection(const Eigen::Vector3d& n) const
  {
    return about(Eigen::Matrix3d::Identity() - 2 * n * n.transpose());
  }
  Eigen::Matrix4d rotation(const Eigen::Vector3d& d, int n) const
  {
    return about(Eigen::AngleAxisd(2 * M_PI / n, d).toRotationMatrix());
  }
  Eigen::Matrix4d isometry(const Eigen::Vector3d& d, int n) const { return n == 0 ? reflection(d) : rotation(d, n); }

  // Whether the reflection (n = 0) or the rotation by 2 pi / n about d maps
  // 90% of the vertices within `coarse` (diagonals) of the surface, with
  // early exit; then d refined by a pattern search on the mean distance
  // (clipped at `coarse`).
  bool candidate(const Eigen::Vector3d& d, int n, double coarse, Eigen::Vector3d& refined) const
  {
    const double cut = coarse / 2e-3 * m_tolerance;
    const Eigen::Matrix4d T0 = isometry(d, n);
    std::size_t misses = 0; // on every tenth point first, then on all
    for(std::size_t k = 0; k < m_points.size(); k += 10)
      if(distance(T0, m_points[k]) > cut && ++misses > m_points.size() / 50)
        return false;
    misses = 0;
    for(const Eigen::Vector3d& p : m_points)
      if(distance(T0, p) > cut && ++misses > m_points.size() / 10)
        return false;
    auto cost = [&](const Eigen::Vector3d& x) { // on every fourth point
      const Eigen::Matrix4d T = isometry(x, n);
      double sum = 0;
      for(std::size_t k = 0; k < m_points.size(); k += 4)
        sum += std::min(distance(T, m_points[k]), cut);
      return sum;
    };
    refined = d;
    double best = cost(d);
    for(double step = 0.5 * coarse; step > 1e-5; step *= 0.5) {
      bool moved = true;
      while(moved) {
        moved = false;
        const Eigen::Vector3d u = refined.unitOrthogonal(), v = refined.cross(u);
        for(const Eigen::Vector3d& t : {u, Eigen::Vector3d(-u), v, Eigen::Vector3d(-v)}) {
          const Eigen::Vector3d x = (refined + step * t).normalized();
          const double c = cost(x);
          if(c < best) {
            best = c;
            refined = x;
            moved = true;
          }
        }
      }
    }
    return true;
  }

  Tree m_tree;
  std::vector<Eigen::Vector3d> m_points;
  Eigen::Vector3d m_center;
  Eigen::Matrix3d m_inertia;
  double m_tolerance, m_fraction;
};

} // namespace sd_test

#endif // CGAL_SYMMETRY_DETECTION_TEST_BRUTE_FORCE_GROUP_H
