// Procedural test meshes with exact ground truth.
#ifndef CGAL_SYMMETRY_DETECTION_TEST_SCENES_H
#define CGAL_SYMMETRY_DETECTION_TEST_SCENES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include "test_util.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <utility>
#include <algorithm>
#include <vector>

namespace sd_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

// A closed parametric surface on a (u, v) grid, periodic in both (torus-like)
// or in u only with poles (sphere-like, when closed_v is false).
inline Mesh parametric_torus(int nu, int nv, const std::function<Eigen::Vector3d(double, double)>& f)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v(nu * nv);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const Eigen::Vector3d p = f(2 * M_PI * i / nu, 2 * M_PI * j / nv);
      v[i * nv + j] = m.add_vertex(K::Point_3(p.x(), p.y(), p.z()));
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const int i1 = (i + 1) % nu, j1 = (j + 1) % nv;
      m.add_face(v[i * nv + j], v[i1 * nv + j], v[i1 * nv + j1]);
      m.add_face(v[i * nv + j], v[i1 * nv + j1], v[i * nv + j1]);
    }
  return m;
}

// Torus of major radius R and minor radius r about z, outward normals.
inline Mesh torus(double R, double r, int nu = 160, int nv = 80)
{
  return parametric_torus(nu, nv, [=](double u, double v) {
    return Eigen::Vector3d((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  });
}

// UV sphere of radius r, outward normals.
inline Mesh sphere(double r, int nu = 96, int nv = 48)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> ring;
  const Mesh::Vertex_index south = m.add_vertex(K::Point_3(0, 0, -r));
  for(int j = 1; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const double phi = -M_PI / 2 + M_PI * j / nv, theta = 2 * M_PI * i / nu;
      ring.push_back(m.add_vertex(K::Point_3(r * std::cos(phi) * std::cos(theta), r * std::cos(phi) * std::sin(theta),
                                             r * std::sin(phi))));
    }
  const Mesh::Vertex_index north = m.add_vertex(K::Point_3(0, 0, r));
  auto at = [&](int j, int i) { return ring[(j - 1) * nu + (i % nu)]; };
  for(int i = 0; i < nu; ++i) {
    m.add_face(south, at(1, i + 1), at(1, i));
    m.add_face(north, at(nv - 1, i), at(nv - 1, i + 1));
  }
  for(int j = 1; j < nv - 1; ++j)
    for(int i = 0; i < nu; ++i) {
      m.add_face(at(j, i), at(j, i + 1), at(j + 1, i + 1));
      m.add_face(at(j, i), at(j + 1, i + 1), at(j + 1, i));
    }
  return m;
}

// A unit sphere displaced along its radius by smooth bumps (direction,
// height), its z then scaled by `z_scale`.
inline Mesh bumped_sphere(const std::vector<std::pair<Eigen::Vector3d, double> >& bumps, int nu, int nv,
                          double z_scale = 1.)
{
  Mesh m = sphere(1., nu, nv);
  for(auto v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    const Eigen::Vector3d x = Eigen::Vector3d(p.x(), p.y(), p.z()).normalized();
    double r = 1.;
    for(const auto& b : bumps)
      r += b.second * std::exp(-(x - b.first).squaredNorm() / 0.12);
    m.point(v) = K::Point_3(r * x.x(), r * x.y(), z_scale * r * x.z());
  }
  return m;
}

// An asymmetric blob: a unit sphere with random smooth bumps (no symmetry;
// with few bumps, the bare pieces of sphere between them are partially
// symmetric to each other, so `bumps` large covers them all).
inline Mesh blob(unsigned seed, int nu = 128, int nv = 64, int n_bumps = 20)
{
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.1, 0.3);
  std::vector<std::pair<Eigen::Vector3d, double> > bumps;
  for(int k = 0; k < n_bumps; ++k) {
    const double h = uniform(gen) * (k % 2 ? 1. : -0.6); // one draw per statement: see sd_test::Random
    bumps.emplace_back(random_vector(normal, gen).normalized(), h);
  }
  return bumped_sphere(bumps, nu, nv);
}

// A bilateral blob: the bumps of blob() in mirror pairs through z = 0, and
// flattened along z, so that its mirror plane is normal to its least
// principal axis (as for many animals: the plane the detector's mirrored copy
// is taken through).
inline Mesh bilateral_blob(unsigned seed)
{
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.1, 0.3);
  std::vector<std::pair<Eigen::Vector3d, double> > bumps;
  for(int k = 0; k < 10; ++k) {
    const Eigen::Vector3d b = random_vector(normal, gen).normalized();
    const double h = uniform(gen) * (k % 2 ? 1. : -0.6);
    bumps.emplace_back(b, h);
    bumps.emplace_back(Eigen::Vector3d(b.x(), b.y(), -b.z()), h);
  }
  return bumped_sphere(bumps, 128, 64, 0.6);
}

// Applies x -> A x to every vertex (A a 4x4 similarity).
inline Mesh transformed(const Mesh& in, const Eigen::Matrix4d& A)
{
  Mesh m = in;
  for(auto v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    const Eigen::Vector4d q = A * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.);
    m.point(v) = K::Point_3(q.x(), q.y(), q.z());
  }
  return m;
}

// The disjoint union of copies of `shape` placed by the given similarities.
inline Mesh copies(const Mesh& shape, const std::vector<Eigen::Matrix4d>& placements)
{
  Mesh m;
  for(const Eigen::Matrix4d& A : placements) {
    const Mesh t = transformed(shape, A);
    std::vector<Mesh::Vertex_index> map(t.num_vertices()); // indices span removed vertices too (remeshed shapes)
    for(auto v : t.vertices())
      map[v] = m.add_vertex(t.point(v));
    for(auto f : t.faces()) {
      std::vector<Mesh::Vertex_index> face;
      for(auto v : t.vertices_around_face(t.halfedge(f)))
        face.push_back(map[v]);
      m.add_face(face);
    }
  }
  return m;
}

// A prism: the simple polygon `polygon` (counter-clockwise in the xy plane)
// extruded over z in [-width/2, width/2]; closed, outward-oriented,
// triangulated, flat-faced. Its plane z = 0 is a mirror.
inline Mesh prism(const std::vector<std::array<double, 2> >& polygon, double width)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> bottom, top;
  for(const auto& p : polygon) {
    bottom.push_back(m.add_vertex(K::Point_3(p[0], p[1], -width / 2)));
    top.push_back(m.add_vertex(K::Point_3(p[0], p[1], width / 2)));
  }
  m.add_face(top); // counter-clockwise seen from +z
  m.add_face(std::vector<Mesh::Vertex_index>(bottom.rbegin(), bottom.rend()));
  for(std::size_t i = 0; i < polygon.size(); ++i) {
    const std::size_t j = (i + 1) % polygon.size();
    m.add_face(bottom[i], bottom[j], top[j], top[i]);
  }
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  return m;
}

// A flat-faced L bracket: the L of two legs of length `leg` and thickness
// `thickness` in the xy plane (symmetric about x = y), extruded over z in
// [-width/2, width/2]. Its group is C2v: the planes x = y and z = 0, and the
// 2-fold axis where they meet.
inline Mesh bracket(double leg, double thickness, double width)
{
  return prism({{0, 0}, {leg, 0}, {leg, thickness}, {thickness, thickness}, {thickness, leg}, {0, leg}}, width);
}

// A flat-faced CAD part whose only symmetry is its mirror plane z = 0: an L
// of unequal legs with a step.
inline Mesh stepped_bracket()
{
  return prism({{0, 0}, {3, 0}, {3, 0.5}, {1.2, 0.5}, {1.2, 1.1}, {0.5, 1.1}, {0.5, 2}, {0, 2}}, 1.5);
}

// ---- orbit scenes -----------------------------------------------------------

// A closed surface of revolution-like shape: a sphere whose radius at polar
// angle phi (from -pi/2 to pi/2) and azimuth theta is radius(phi, theta).
inline Mesh star_shaped(const std::function<double(double, double)>& radius, int nu = 144, int nv = 72)
{
  Mesh m = sphere(1., nu, nv);
  for(auto v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    const Eigen::Vector3d x(p.x(), p.y(), p.z());
    const double phi = std::asin(std::max(-1., std::min(1., x.z()))), theta = std::atan2(x.y(), x.x());
    const double r = radius(phi, theta);
    m.point(v) = K::Point_3(r * x.x(), r * x.y(), r * x.z());
  }
  return m;
}

// A vase about z: a surface of revolution with an asymmetric profile (no
// mirror plane orthogonal to z).
inline Mesh vase(int nu = 144, int nv = 72)
{
  return star_shaped([](double phi, double) { return 1. + 0.25 * std::sin(2. * phi + 0.6) + 0.1 * std::sin(5. * phi); },
                     nu, nv);
}

// A gear about z with `teeth` asymmetric (saw-like) teeth on an egg-shaped
// body: rotational symmetry of order `teeth` and no other.
inline Mesh gear(int teeth, int nu = 288, int nv = 72)
{
  return star_shaped(
      [teeth](double phi, double theta) {
        const double c = std::cos(phi), x = teeth * theta / (2 * M_PI);
        const double saw = x - std::floor(x); // in [0, 1): a tooth rises slowly and drops fast
        const double tooth = std::pow(std::sin(M_PI * std::pow(saw, 0.6)), 2.);
        return 1. + 0.2 * std::sin(phi) + 0.15 * c * c * tooth;
      },
      nu, nv);
}

// Rotation by `angle` about the line through c with direction a, followed by
// a translation by `pitch` along a.
inline Eigen::Matrix4d screw(const Eigen::Vector3d& a, const Eigen::Vector3d& c, double angle, double pitch)
{
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, a.normalized()).toRotationMatrix();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = c - R * c + pitch * a.normalized();
  return T;
}

inline Eigen::Matrix4d translation(const Eigen::Vector3d& t)
{
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topRightCorner<3, 1>() = t;
  return T;
}

// Placements G^k * base, k = 0..n-1.
inline std::vector<Eigen::Matrix4d> powers(const Eigen::Matrix4d& G, int n, const Eigen::Matrix4d& base)
{
  std::vector<Eigen::Matrix4d> out;
  Eigen::Matrix4d P = base;
  for(int k = 0; k < n; ++k, P = G * P)
    out.push_back(P);
  return out;
}

// Placements a^i b^j * base on an n_a x n_b grid.
inline std::vector<Eigen::Matrix4d> grid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n_a, int n_b,
                                         const Eigen::Matrix4d& base)
{
  std::vector<Eigen::Matrix4d> out;
  for(int i = 0; i < n_a; ++i)
    for(int j = 0; j < n_b; ++j)
      out.push_back(translation(i * a + j * b) * base);
  return out;
}

} // namespace sd_test

#endif
