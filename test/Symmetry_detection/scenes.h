// Procedural test meshes with exact ground truth.
#ifndef CGAL_SYMMETRY_DETECTION_TEST_SCENES_H
#define CGAL_SYMMETRY_DETECTION_TEST_SCENES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <random>
#include <utility>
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

// An asymmetric blob: a unit sphere with random smooth bumps (no symmetry;
// with few bumps, the bare pieces of sphere between them are partially
// symmetric to each other, so `bumps` large covers them all).
inline Mesh blob(unsigned seed, int nu = 128, int nv = 64, int n_bumps = 20)
{
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.1, 0.3);
  std::vector<std::pair<Eigen::Vector3d, double> > bumps;
  for(int k = 0; k < n_bumps; ++k)
    bumps.emplace_back(Eigen::Vector3d(normal(gen), normal(gen), normal(gen)).normalized(),
                       uniform(gen) * (k % 2 ? 1. : -0.6));
  Mesh m = sphere(1., nu, nv);
  for(auto v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    const Eigen::Vector3d x = Eigen::Vector3d(p.x(), p.y(), p.z()).normalized();
    double r = 1.;
    for(const auto& b : bumps)
      r += b.second * std::exp(-(x - b.first).squaredNorm() / 0.12);
    m.point(v) = K::Point_3(r * x.x(), r * x.y(), r * x.z());
  }
  return m;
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
    std::vector<Mesh::Vertex_index> map(t.number_of_vertices());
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

} // namespace sd_test

#endif
