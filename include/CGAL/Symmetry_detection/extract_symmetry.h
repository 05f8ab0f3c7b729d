// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_EXTRACT_SYMMETRY_H
#define CGAL_SYMMETRY_DETECTION_EXTRACT_SYMMETRY_H

#include <CGAL/Symmetry_detection/Symmetry.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Geometry>

#include <boost/tuple/tuple.hpp>

#include <algorithm>
#include <deque>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The input surface as the extraction needs it: a double-precision copy with
// face adjacency, centroids, normals and areas, and an AABB tree.
class Surface_index
{
public:
  typedef CGAL::Simple_cartesian<double> Kernel;
  typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> > Tree;
  typedef boost::tuple<Kernel::Point_3, std::size_t> Centroid_entry;
  typedef CGAL::Search_traits_adapter<Centroid_entry, CGAL::Nth_of_tuple_property_map<0, Centroid_entry>,
                                      CGAL::Search_traits_3<Kernel> > Centroid_traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Centroid_traits> Centroid_search;

  template <class PolygonMesh, class VertexPointMap>
  Surface_index(const PolygonMesh& input, VertexPointMap vpm)
  {
    typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor Input_vertex;
    std::map<Input_vertex, Mesh::Vertex_index> map;
    for(auto v : vertices(input)) {
      const auto& p = get(vpm, v);
      map[v] = m_mesh.add_vertex(
          Kernel::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
    }
    for(auto f : faces(input)) {
      std::vector<Mesh::Vertex_index> face;
      for(auto v : vertices_around_face(halfedge(f, input), input))
        face.push_back(map[v]);
      if(m_mesh.add_face(face) == Mesh::null_face()) // non-manifold there: keep the triangle, unconnected
        m_mesh.add_face(m_mesh.add_vertex(m_mesh.point(face[0])), m_mesh.add_vertex(m_mesh.point(face[1])),
                        m_mesh.add_vertex(m_mesh.point(face[2])));
    }
    for(auto f : m_mesh.faces()) {
      Eigen::Vector3d p[3];
      int k = 0;
      for(auto v : m_mesh.vertices_around_face(m_mesh.halfedge(f))) {
        const auto& q = m_mesh.point(v);
        p[k++] = Eigen::Vector3d(q.x(), q.y(), q.z());
      }
      const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
      m_centroids.push_back((p[0] + p[1] + p[2]) / 3.);
      m_areas.push_back(0.5 * cross.norm());
      m_normals.push_back(cross.norm() > 0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::Zero());
      m_total_area += m_areas.back();
    }
    m_tree.insert(faces(m_mesh).first, faces(m_mesh).second, m_mesh);
    m_tree.build();
    m_tree.accelerate_distance_queries();
    std::vector<Centroid_entry> entries;
    for(std::size_t f = 0; f < m_centroids.size(); ++f)
      entries.emplace_back(Kernel::Point_3(m_centroids[f].x(), m_centroids[f].y(), m_centroids[f].z()), f);
    m_centroid_tree.insert(entries.begin(), entries.end());
    m_centroid_tree.build();
  }

  std::size_t number_of_faces() const { return m_centroids.size(); }
  const Eigen::Vector3d& centroid(std::size_t f) const { return m_centroids[f]; }
  const Eigen::Vector3d& normal(std::size_t f) const { return m_normals[f]; }
  double area(std::size_t f) const { return m_areas[f]; }
  double total_area() const { return m_total_area; }

  // closest point on the surface and the index of its face
  std::pair<Eigen::Vector3d, std::size_t> closest(const Eigen::Vector3d& p) const
  {
    const auto hit = m_tree.closest_point_and_primitive(Kernel::Point_3(p.x(), p.y(), p.z()));
    return {Eigen::Vector3d(hit.first.x(), hit.first.y(), hit.first.z()), static_cast<std::size_t>(hit.second.idx())};
  }

  // the face whose centroid is nearest to p, and the distance from p to its
  // plane: the distance to the surface up to O(h^2 k) for faces of size h, at
  // a fraction of the cost of an exact closest-point query
  std::pair<double, std::size_t> near_face(const Eigen::Vector3d& p) const
  {
    Centroid_search search(m_centroid_tree, Kernel::Point_3(p.x(), p.y(), p.z()), 1);
    const std::size_t f = boost::get<1>(search.begin()->first);
    const double along = (p - m_centroids[f]).dot(m_normals[f]);
    const double across2 = (std::max)(0., search.begin()->second - along * along);
    // beyond the face (a coarse mesh, or an edge): the centroid distance bounds it
    return {across2 <= m_areas[f] ? std::abs(along) : std::sqrt(search.begin()->second), f};
  }

  template <class F>
  void for_each_neighbor(std::size_t f, F&& visit) const
  {
    for(auto h : m_mesh.halfedges_around_face(m_mesh.halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(f))))) {
      const auto g = m_mesh.face(m_mesh.opposite(h));
      if(g != Mesh::null_face())
        visit(static_cast<std::size_t>(g));
    }
  }

private:
  Mesh m_mesh;
  Tree m_tree;
  Centroid_search::Tree m_centroid_tree;
  std::vector<Eigen::Vector3d> m_centroids, m_normals;
  std::vector<double> m_areas;
  double m_total_area = 0;
};

// Faces reachable from the seeds whose centroid T maps within `tolerance` of
// the surface (`Surface_index::near_face()`), with the mapped normal agreeing
// with the surface's there.
inline std::vector<std::size_t> grow_region(const Surface_index& surface, const Eigen::Matrix4d& T,
                                            const std::vector<std::size_t>& seeds, double tolerance)
{
  // normals map by L^-T: on a consistently oriented surface the image of an
  // outward normal is the outward normal there, reflection or not
  const Eigen::Matrix3d normal_map = Eigen::Matrix3d(T.topLeftCorner<3, 3>()).inverse().transpose();
  std::vector<char> state(surface.number_of_faces(), 0); // 0 unseen, 1 in, 2 out
  std::deque<std::size_t> queue;
  std::vector<std::size_t> region;
  auto test = [&](std::size_t f) {
    if(state[f])
      return;
    const Eigen::Vector3d q = (T * surface.centroid(f).homogeneous()).head<3>();
    const auto hit = surface.near_face(q);
    const Eigen::Vector3d n = (normal_map * surface.normal(f)).normalized();
    const bool ok = hit.first <= tolerance && n.dot(surface.normal(hit.second)) > 0.5;
    state[f] = ok ? 1 : 2;
    if(ok) {
      region.push_back(f);
      queue.push_back(f);
    }
  };
  for(std::size_t f : seeds)
    test(f);
  while(!queue.empty()) {
    const std::size_t f = queue.front();
    queue.pop_front();
    surface.for_each_neighbor(f, test);
  }
  std::sort(region.begin(), region.end());
  return region;
}

// Points of the region (face centroids, at most ~2000 of them, evenly
// strided) to refine T and measure its error on.
inline std::vector<Eigen::Vector3d> region_points(const Surface_index& surface, const std::vector<std::size_t>& region)
{
  std::vector<Eigen::Vector3d> points;
  const std::size_t stride = (std::max<std::size_t>)(1, region.size() / 2000);
  for(std::size_t k = 0; k < region.size(); k += stride)
    points.push_back(surface.centroid(region[k]));
  return points;
}

// ICP: T <- argmin of the point-to-plane distances of T p to the surface
// (plus a tenth of the point-to-point ones, which hold the sliding directions
// of a plane or a surface of revolution) over proper similarities (or rigid
// motions), applied after `reflection` for orientation-reversing T. Each step
// solves the problem linearised about T (Gauss-Newton, regularised);
// point-to-plane converges in a few steps where point-to-point slides slowly.
inline Eigen::Matrix4d refine(const Surface_index& surface, Eigen::Matrix4d T, const std::vector<Eigen::Vector3d>& points,
                              const Eigen::Matrix4d& reflection, bool with_scale, int iterations)
{
  if(points.size() < 4)
    return T;
  const bool mirrored = T.topLeftCorner<3, 3>().determinant() < 0;
  std::vector<Eigen::Vector3d> src(points.size());
  for(std::size_t k = 0; k < points.size(); ++k)
    src[k] = mirrored ? Eigen::Vector3d((reflection * points[k].homogeneous()).head<3>()) : points[k];
  Eigen::Matrix4d A = mirrored ? Eigen::Matrix4d(T * reflection) : T; // reflection is its own inverse
  const int n = with_scale ? 7 : 6;
  const double w_point = 0.1;
  for(int it = 0; it < iterations; ++it) {
    std::vector<Eigen::Vector3d> m(src.size()), q(src.size()), normal(src.size());
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(std::size_t k = 0; k < src.size(); ++k) {
      m[k] = (A * src[k].homogeneous()).head<3>();
      c += m[k];
    }
    c /= static_cast<double>(src.size());
    double L2 = 0;
    for(std::size_t k = 0; k < src.size(); ++k) {
      const auto hit = surface.closest(m[k]);
      q[k] = hit.first;
      normal[k] = surface.normal(hit.second);
      L2 += (m[k] - c).squaredNorm();
    }
    const double L = std::sqrt(L2 / src.size()) + 1e-300; // rotation and scale columns in length units
    Eigen::Matrix<double, 7, 7> H = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> g = Eigen::Matrix<double, 7, 1>::Zero();
    auto add = [&](const Eigen::Matrix<double, 7, 1>& J, double r, double w) {
      H += w * J * J.transpose();
      g += w * J * r;
    };
    for(std::size_t k = 0; k < src.size(); ++k) {
      const Eigen::Vector3d d = m[k] - c, e = m[k] - q[k];
      Eigen::Matrix<double, 7, 1> J;
      J << d.cross(normal[k]) / L, normal[k], d.dot(normal[k]) / L;
      add(J, e.dot(normal[k]), 1.);
      for(int axis = 0; axis < 3; ++axis) { // point to point, each coordinate
        const Eigen::Vector3d u = Eigen::Vector3d::Unit(axis);
        J << d.cross(u) / L, u, d.dot(u) / L;
        add(J, e[axis], w_point * w_point);
      }
    }
    const double lambda = 1e-9 * H.trace() + 1e-300;
    const Eigen::MatrixXd Hn = H.topLeftCorner(n, n) + lambda * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd x = Hn.ldlt().solve(Eigen::VectorXd(-g.head(n)));
    if(!x.allFinite())
      break;
    const Eigen::Vector3d delta = x.head<3>() / L, tau = x.segment<3>(3);
    const double sigma = with_scale ? x[6] / L : 0.;
    Eigen::Matrix4d step = Eigen::Matrix4d::Identity();
    step.topLeftCorner<3, 3>() = std::exp(sigma) * Eigen::AngleAxisd(delta.norm(), delta.norm() > 0 ? Eigen::Vector3d(delta.normalized()) : Eigen::Vector3d::UnitX()).toRotationMatrix();
    step.topRightCorner<3, 1>() = c + tau - step.topLeftCorner<3, 3>() * c;
    A = step * A;
    if(x.norm() < 1e-10 * L)
      break;
  }
  return mirrored ? Eigen::Matrix4d(A * reflection) : A;
}

inline double rms_distance(const Surface_index& surface, const Eigen::Matrix4d& T, const std::vector<Eigen::Vector3d>& points)
{
  double sum = 0;
  for(const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = (T * p.homogeneous()).head<3>();
    sum += (surface.closest(q).first - q).squaredNorm();
  }
  return points.empty() ? 0. : std::sqrt(sum / points.size());
}

} // namespace internal
/// \endcond

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_EXTRACT_SYMMETRY_H
