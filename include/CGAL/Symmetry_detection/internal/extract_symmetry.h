// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_EXTRACT_SYMMETRY_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_EXTRACT_SYMMETRY_H

#include <CGAL/Symmetry_detection/internal/symmetry_record.h>
#include <CGAL/Symmetry_detection/internal/distinct_positions.h>
#include <CGAL/Symmetry_detection/internal/point_grid.h>
#include <CGAL/Symmetry_detection/internal/progress.h>
#include <CGAL/Symmetry_detection/internal/run_both.h>
#include <CGAL/Symmetry_detection/internal/surface_boundary.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Intersections_3/Bbox_3_Sphere_3.h>
#include <CGAL/Intersections_3/Sphere_3_Triangle_3.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/for_each.h>
#include <CGAL/property_map.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <boost/tuple/tuple.hpp>

#include <algorithm>
#include <array>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The normals and centroids of a surface (Surface_index or Point_set_index)
// averaged, weighted by area, over the elements reachable from each one
// within `radius` of it, over the surface (not across a gap: the other side
// of a thin part stays apart). A connected patch's vector area telescopes to
// its boundary, so the noise of a mesh's inner vertices cancels out; the
// mean centroid carries 1/sqrt(n) of the noise of n elements.
struct Smoothed_elements
{
  std::vector<Eigen::Vector3d> normals, centroids;
};

template <class Surface>
Smoothed_elements smoothed_elements(const Surface& surface, double radius)
{
  const std::size_t n = surface.number_of_faces();
  Smoothed_elements smoothed{std::vector<Eigen::Vector3d>(n), std::vector<Eigen::Vector3d>(n)};
  std::vector<std::size_t> seen(n, n), queue;
  for(std::size_t f = 0; f < n; ++f) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    double area = 0;
    queue.assign(1, f);
    seen[f] = f;
    for(std::size_t k = 0; k < queue.size(); ++k) {
      const std::size_t g = queue[k];
      sum += surface.area(g) * surface.normal(g);
      moment += surface.area(g) * surface.centroid(g);
      area += surface.area(g);
      surface.for_each_neighbor(g, [&](std::size_t h) {
        if(seen[h] != f && (surface.centroid(h) - surface.centroid(f)).squaredNorm() <= radius * radius) {
          seen[h] = f;
          queue.push_back(h);
        }
      });
    }
    smoothed.normals[f] = sum.norm() > 0 ? Eigen::Vector3d(sum.normalized()) : surface.normal(f);
    smoothed.centroids[f] = area > 0 ? Eigen::Vector3d(moment / area) : surface.centroid(f);
  }
  return smoothed;
}

// The input surface as the extraction needs it: a double-precision copy with
// face adjacency, centroids, normals and areas, an AABB tree, and a k-d tree
// and two grids of the centroids (nearest_centroid(), beyond()). The
// extraction sees a surface as elements (faces here, points in
// Point_set_index) with a centroid, a normal, an area and neighbours, and
// two queries: closest() and near_face().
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

  // `smoothing_radius`: the normal of a face is the area-weighted mean of
  // those of the faces whose centroid is that close (noisy meshes; 0: its
  // own). `denoise`: so is its centroid, and the surface is these smoothed
  // planes (closest(), near_face()): under noise that sets the tolerance, a
  // true symmetry then maps within a fraction of the noise, an accidental
  // one keeps its systematic error, and refinement is not pulled by the noise.
  // The AABB tree is built concurrently with the rest (`ConcurrencyTag`).
  // Once `progress` (if given) says the work is cancelled, the steps left
  // are skipped: the index is then incomplete, and must not be used.
  template <class PolygonMesh, class VertexPointMap, class ConcurrencyTag = CGAL::Sequential_tag>
  Surface_index(const PolygonMesh& input, VertexPointMap vpm, double smoothing_radius = 0, bool denoise = false,
                ConcurrencyTag = ConcurrencyTag(), Progress* progress = nullptr)
  {
    // (a million faces take a second in all)
    auto go_on = [progress] { return !progress || (*progress)(0.); };
    copy(input, vpm);
    if(!go_on())
      return;
    add_faces();
    if(!go_on())
      return;
    run_both<ConcurrencyTag>(
        [&] {
          m_tree.insert(faces(m_mesh).first, faces(m_mesh).second, m_mesh);
          m_tree.build();
          m_tree.do_not_accelerate_distance_queries(); // closest() gives the hints
        },
        [&] {
          m_boundary = Surface_boundary(m_mesh);
          if(!go_on())
            return;
          if(smoothing_radius > 0) {
            Smoothed_elements smoothed = smoothed_elements(*this, smoothing_radius);
            m_normals = std::move(smoothed.normals);
            if(denoise) {
              m_centroids = std::move(smoothed.centroids);
              m_denoise_radius = smoothing_radius;
            }
          }
          if(!go_on())
            return;
          // (the first face of each centroid: see distinct_positions())
          std::vector<Centroid_entry> entries;
          for(std::size_t f : distinct_positions(m_centroids.size(), [&](std::size_t f) { return m_centroids[f]; }))
            entries.emplace_back(Kernel::Point_3(m_centroids[f].x(), m_centroids[f].y(), m_centroids[f].z()), f);
          m_centroid_tree.insert(entries.begin(), entries.end());
          m_centroid_tree.build();
          if(!go_on())
            return;
          const double size = 2. * std::sqrt(typical_area());
          if(size > 0)
            m_centroid_grid = Point_grid(m_centroids, size, 64);
          for(std::size_t f = 0; f < m_centroids.size(); ++f)
            for(const Eigen::Vector3d& q : corners(f))
              m_reach = (std::max)(m_reach, (q - m_centroids[f]).norm());
          if(margin() > 0)
            m_occupancy = Point_grid(m_centroids, 2. * margin());
        });
  }

  std::size_t number_of_faces() const { return m_centroids.size(); }
  const Eigen::Vector3d& centroid(std::size_t f) const { return m_centroids[f]; }
  // appends three points of face f, halfway from its centroid to its
  // corners (on its smoothed plane, about its smoothed centroid, if denoised)
  void add_inner_points(std::size_t f, std::vector<Eigen::Vector3d>& out) const
  {
    const std::array<Eigen::Vector3d, 3> p = corners(f);
    const Eigen::Vector3d g = p[0] / 3. + p[1] / 3. + p[2] / 3., &n = m_normals[f];
    for(const Eigen::Vector3d& q : p) {
      const Eigen::Vector3d half = 0.5 * (q - g);
      if(m_denoise_radius > 0)
        out.push_back(m_centroids[f] + half - half.dot(n) * n);
      else
        out.push_back(g + half);
    }
  }
  // Whether face f may map in part only at `tolerance` where its centroid
  // maps: it is more than (4 tolerances)^2 of area (a coarse CAD mesh). Not
  // on a denoised surface: its smoothed plane holds near the centroid only
  // (CGAL's boeing.off, noisy by the faceting of its wings, kept 41% of its
  // mirror with the plane's inner points tested, 98% without).
  bool may_map_in_part(std::size_t f, double tolerance) const
  {
    return m_denoise_radius == 0 && m_areas[f] > 16. * tolerance * tolerance;
  }
  const Eigen::Vector3d& normal(std::size_t f) const { return m_normals[f]; }
  double area(std::size_t f) const { return m_areas[f]; }
  double total_area() const { return m_total_area; }
  const Surface_boundary& boundary() const { return m_boundary; }
  // the element of a face of the input (a sample's face): faces are copied in order
  std::size_t element_of(std::size_t face) const { return face; }

  // the second moment of the surface about c, exact on each triangle: that of
  // its centroid plus sum (v_i - g)(v_i - g)^T / 12 (a coarse mesh's centroids
  // alone would not show the symmetry of its inertia)
  Eigen::Matrix3d second_moment(const Eigen::Vector3d& c) const
  {
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for(std::size_t f = 0; f < m_areas.size(); ++f) {
      const std::array<Eigen::Vector3d, 3> p = corners(f);
      const Eigen::Vector3d g = (p[0] + p[1] + p[2]) / 3.; // the triangle's own (not a denoised) centroid
      Eigen::Matrix3d spread = (g - c) * (g - c).transpose();
      for(const Eigen::Vector3d& q : p)
        spread += (q - g) * (q - g).transpose() / 12.;
      M += m_areas[f] * spread;
    }
    return M;
  }

  // closest point on the surface and the index of its face; on a denoised
  // surface, the projection of p on the smoothed plane of that face, plus
  // the miss beside the face of a point beyond the surface's border (a
  // lateral miss of less than 3 noise levels is the noise's tilt of the face)
  std::pair<Eigen::Vector3d, std::size_t> closest(const Eigen::Vector3d& p) const
  {
    const Kernel::Point_3 query(p.x(), p.y(), p.z());
    const auto hit = m_tree.closest_point_and_primitive(query, hint(query));
    const std::size_t f = static_cast<std::size_t>(hit.second.idx());
    const Eigen::Vector3d q(hit.first.x(), hit.first.y(), hit.first.z());
    if(!(m_denoise_radius > 0))
      return {q, f};
    const Eigen::Vector3d& n = m_normals[f];
    const Eigen::Vector3d beside = (p - q) - (p - q).dot(n) * n;
    const Eigen::Vector3d on_plane = p - (p - m_centroids[f]).dot(n) * n;
    return {beside.norm() > 0.3 * m_denoise_radius ? Eigen::Vector3d(on_plane - beside) : on_plane, f};
  }

  // Whether near_face(p) is surely beyond `bound`: no centroid is within
  // bound + margin() of p (see near_face()). Most points that a
  // transformation maps off the surface are far from it, and the occupancy
  // of coarse cells tells it without a tree query.
  bool beyond(const Eigen::Vector3d& p, double bound) const
  {
    return margin() > 0 && m_occupancy.cell_size() >= bound + margin() && m_occupancy.empty_within_cell_size(p);
  }

  // The distance from p to a face near the one whose centroid is nearest
  // to p, and that face, at a fraction of the cost of an exact
  // closest-point query: never below the distance to the surface, and
  // within `bound` wherever the surface is. The plane of the face of
  // nearest centroid alone answered 0 beyond the edge of a large triangle,
  // where a CAD part turns or ends (CGAL's u.off claimed 47% of its area
  // under a rotoreflection that maps 35%). Being over a face is no answer
  // either when that face is beyond the bound: a point on a cap of CGAL's
  // P.off lies over a wall a sixth of its thickness away, whose centroid is
  // the nearest. So: the distance to that face if p lies over it within
  // the bound; else the nearest of it and its neighbours, if within the
  // bound or if the surface cannot be (the centroid's distance less the
  // faces' reach bounds it from below, and no face may meet the ball of the
  // bound: meets_ball()); else the distance to the surface (closest()). A
  // denoised surface is its smoothed planes
  // (near_smoothed_plane()).
  std::pair<double, std::size_t> near_face(const Eigen::Vector3d& p,
                                           double bound = std::numeric_limits<double>::infinity()) const
  {
    double d2;
    const std::size_t f = nearest_centroid(p, d2);
    if(m_denoise_radius > 0)
      return near_smoothed_plane(p, f, d2, bound);
    double over;
    if(over_face(p, f, over) && over <= bound)
      return {over, f};
    std::pair<double, std::size_t> near(squared_distance_to_face(p, f), f);
    for_each_neighbor(f, [&](std::size_t g) {
      const double e2 = squared_distance_to_face(p, g);
      if(e2 < near.first)
        near = {e2, g};
    });
    near.first = std::sqrt(near.first);
    if(near.first <= bound || std::sqrt(d2) - m_reach > bound || !meets_ball(p, bound))
      return near;
    const auto hit = closest(p);
    return {(hit.first - p).norm(), hit.second};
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
  // the copy of each input vertex, in a dynamic property (an array for
  // CGAL's meshes: a std::map cost 1.2 s on a million vertices)
  template <class PolygonMesh, class VertexPointMap>
  void copy(const PolygonMesh& input, VertexPointMap vpm)
  {
    auto map = get(CGAL::dynamic_vertex_property_t<Mesh::Vertex_index>(), input);
    m_mesh.reserve(static_cast<Mesh::size_type>(num_vertices(input)), static_cast<Mesh::size_type>(num_edges(input)),
                   static_cast<Mesh::size_type>(num_faces(input)));
    for(auto v : vertices(input)) {
      const auto& p = get(vpm, v);
      put(map, v, m_mesh.add_vertex(
          Kernel::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()))));
    }
    std::vector<Mesh::Vertex_index> face;
    for(auto f : faces(input)) {
      face.clear();
      for(auto v : vertices_around_face(halfedge(f, input), input))
        face.push_back(get(map, v));
      if(m_mesh.add_face(face) == Mesh::null_face()) // non-manifold there: keep the triangle, unconnected
        m_mesh.add_face(m_mesh.add_vertex(m_mesh.point(face[0])), m_mesh.add_vertex(m_mesh.point(face[1])),
                        m_mesh.add_vertex(m_mesh.point(face[2])));
    }
  }

  // whether p lies over face f (its projection on the face's plane is in
  // the triangle), and then its distance to that plane
  bool over_face(const Eigen::Vector3d& p, std::size_t f, double& distance) const
  {
    const std::array<Eigen::Vector3d, 3> c = corners(f);
    const Eigen::Vector3d n = (c[1] - c[0]).cross(c[2] - c[0]);
    for(int i = 0; i < 3; ++i)
      if(n.dot((c[(i + 1) % 3] - c[i]).cross(p - c[i])) < 0)
        return false;
    const double norm = n.norm();
    if(!(norm > 0))
      return false;
    distance = std::abs(n.dot(p - c[0])) / norm;
    return true;
  }

  // Whether a face meets the ball of radius `bound` about p, where the
  // centroid of every face is farther than the bound (a face within the
  // bound then crosses the ball's sphere, which the AABB tree tells
  // exploring the ball only). closest() explores the ball up to the nearest
  // face: most points that an approximate transformation maps near the
  // surface of a coarse CAD part are beyond the bound, and on CGAL's
  // pinion.off their closest points were a quarter of the group stage.
  bool meets_ball(const Eigen::Vector3d& p, double bound) const
  {
    return m_tree.do_intersect(Kernel::Sphere_3(Kernel::Point_3(p.x(), p.y(), p.z()), bound * bound));
  }

  double squared_distance_to_face(const Eigen::Vector3d& p, std::size_t f) const
  {
    const std::array<Eigen::Vector3d, 3> c = corners(f);
    const auto point = [](const Eigen::Vector3d& q) { return Kernel::Point_3(q.x(), q.y(), q.z()); };
    return CGAL::squared_distance(point(p), Kernel::Triangle_3(point(c[0]), point(c[1]), point(c[2])));
  }

  // near_face() on a denoised surface: the distance from p to the smoothed
  // plane of face f (its smoothed centroid d2 away) where p lies within that
  // face's area of the centroid; a face of area A whose centroid is d away
  // gives at least sqrt(max(0, d^2 - A)). Beyond it, the centroid's distance
  // or, as for the faces, the surface's (closest()).
  std::pair<double, std::size_t> near_smoothed_plane(const Eigen::Vector3d& p, std::size_t f, double d2,
                                                     double bound) const
  {
    const double along = (p - m_centroids[f]).dot(m_normals[f]);
    const double across2 = (std::max)(0., d2 - along * along);
    if(across2 <= m_areas[f])
      return {std::abs(along), f};
    const double d = std::sqrt(d2);
    if(d <= bound || d - m_reach > bound)
      return {d, f};
    const auto hit = closest(p);
    return {(hit.first - p).norm(), hit.second};
  }

  // the corners of face f
  std::array<Eigen::Vector3d, 3> corners(std::size_t f) const
  {
    std::array<Eigen::Vector3d, 3> p;
    int k = 0;
    for(auto v : m_mesh.vertices_around_face(m_mesh.halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(f))))) {
      const auto& q = m_mesh.point(v);
      p[k++] = Eigen::Vector3d(q.x(), q.y(), q.z());
    }
    return p;
  }

  // how far from every centroid a point that near_face() puts within a
  // bound b may be, less b: the faces' reach (a point of the surface is that
  // close to its face's centroid), or the square root of the largest area
  // (a denoised surface's smoothed planes, sqrt(b^2 + A) <= b + sqrt(A))
  double margin() const { return (std::max)(m_reach, std::sqrt(m_max_area)); }

  // each face's centroid, unit normal and area
  void add_faces()
  {
    const std::size_t n = m_mesh.number_of_faces();
    m_centroids.reserve(n);
    m_normals.reserve(n);
    m_areas.reserve(n);
    for(std::size_t f = 0; f < n; ++f) {
      const std::array<Eigen::Vector3d, 3> p = corners(f);
      const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
      m_centroids.push_back((p[0] + p[1] + p[2]) / 3.);
      m_areas.push_back(0.5 * cross.norm());
      m_normals.push_back(cross.norm() > 0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::Zero());
      m_total_area += m_areas.back();
      m_max_area = (std::max)(m_max_area, m_areas.back());
    }
  }

  // The AABB tree's search starts at the face whose (smoothed) centroid is
  // nearest, from that face's own centroid (a hint must lie on its face);
  // the closest point it finds is exact.
  Tree::Point_and_primitive_id hint(const Kernel::Point_3& query) const
  {
    double d2;
    const std::size_t f = nearest_centroid(Eigen::Vector3d(query.x(), query.y(), query.z()), d2);
    const std::array<Eigen::Vector3d, 3> p = corners(f);
    const Eigen::Vector3d g = (p[0] + p[1] + p[2]) / 3.;
    return Tree::Point_and_primitive_id(Kernel::Point_3(g.x(), g.y(), g.z()), Mesh::Face_index(static_cast<Mesh::size_type>(f)));
  }

  // the face whose (smoothed) centroid is nearest to p, and its squared
  // distance: from the grid near the surface, from the tree elsewhere
  std::size_t nearest_centroid(const Eigen::Vector3d& p, double& d2) const
  {
    std::size_t f;
    d2 = m_centroid_grid.nearest_within_cell_size(p, f);
    if(f < m_centroids.size())
      return f;
    Centroid_search search(m_centroid_tree, Kernel::Point_3(p.x(), p.y(), p.z()), 1);
    d2 = search.begin()->second;
    return boost::get<1>(search.begin()->first);
  }

  // The centroid grid's cells hold a few centroids each where the faces are
  // of the median area (or the mean one, if most are degenerate); where the
  // faces are much smaller, the tree answers (cells of more than 64).
  double typical_area() const
  {
    if(m_areas.empty())
      return 0.;
    std::vector<double> areas(m_areas);
    std::nth_element(areas.begin(), areas.begin() + areas.size() / 2, areas.end());
    return areas[areas.size() / 2] > 0 ? areas[areas.size() / 2] : m_total_area / static_cast<double>(areas.size());
  }

  Mesh m_mesh;
  Tree m_tree;
  Centroid_search::Tree m_centroid_tree;
  Point_grid m_centroid_grid, m_occupancy; // cells of a few median faces, and of twice margin()
  Surface_boundary m_boundary;
  std::vector<Eigen::Vector3d> m_centroids, m_normals;
  std::vector<double> m_areas;
  double m_total_area = 0, m_max_area = 0;
  double m_reach = 0; // the largest distance from a face's (smoothed) centroid to its corners
  double m_denoise_radius = 0; // 0: the surface is its faces
};

// A point set with oriented normals as the extraction needs it (the
// interface of Surface_index): each point is an element, standing for the
// disk that holds its 8 nearest neighbours, which are its neighbours; the
// surface near a point is its tangent plane.
class Point_set_index
{
public:
  typedef CGAL::Simple_cartesian<double> Kernel;
  typedef boost::tuple<Kernel::Point_3, std::size_t> Entry;
  typedef CGAL::Search_traits_adapter<Entry, CGAL::Nth_of_tuple_property_map<0, Entry>, CGAL::Search_traits_3<Kernel> > Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  static constexpr unsigned int k = 8;

  // `smoothing_radius` and `denoise` as for Surface_index (noisy scans: the
  // points are then the smoothed ones, their neighbours and areas those of
  // the input's)
  template <class ConcurrencyTag>
  Point_set_index(std::vector<Eigen::Vector3d> points, std::vector<Eigen::Vector3d> normals, ConcurrencyTag,
                  double smoothing_radius = 0, bool denoise = false, Progress* progress = nullptr)
    : m_points(std::move(points)), m_normals(std::move(normals)), m_areas(m_points.size(), 0.),
      m_neighbors(m_points.size() * k, m_points.size())
  {
    // (the first of the points at each position: see distinct_positions())
    std::vector<Entry> entries;
    for(std::size_t i : distinct_positions(m_points.size(), [&](std::size_t i) { return m_points[i]; }))
      entries.emplace_back(to_point(m_points[i]), i);
    m_tree.insert(entries.begin(), entries.end());
    m_tree.build();
    const unsigned int n = static_cast<unsigned int>((std::min<std::size_t>)(k, m_points.size() - 1));
    std::vector<std::size_t> slots(m_points.size());
    for(std::size_t i = 0; i < slots.size(); ++i)
      slots[i] = i;
    if(n > 0)
      CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t i) {
        if(progress && !(*progress)(0.))
          return false; // (incomplete: must not be used)
        Search search(m_tree, to_point(m_points[i]), n + 1);
        double r2 = 0;
        std::size_t j = 0;
        for(const auto& neighbor : search) {
          const std::size_t id = boost::get<1>(neighbor.first);
          r2 = (std::max)(r2, neighbor.second);
          if(id != i && j < k)
            m_neighbors[i * k + j++] = id;
        }
        m_areas[i] = CGAL_PI * r2 / n;
        return true;
      });
    for(double a : m_areas)
      m_total_area += a;
    if(smoothing_radius > 0 && !(progress && progress->cancelled())) {
      Smoothed_elements smoothed = smoothed_elements(*this, smoothing_radius);
      m_normals = std::move(smoothed.normals);
      if(denoise) {
        // the nearest element is found among the smoothed points, whose
        // planes closest() answers with: the nearest input point's smoothed
        // point is off by the smoothing's shift, the same way all around a
        // shape (measured: the rotations of a noisy saw-toothed gear biased
        // by 0.5 degree, one way)
        m_points = std::move(smoothed.centroids);
        entries.clear();
        for(std::size_t i : distinct_positions(m_points.size(), [&](std::size_t i) { return m_points[i]; }))
          entries.emplace_back(to_point(m_points[i]), i);
        m_tree.clear();
        m_tree.insert(entries.begin(), entries.end());
        m_tree.build();
      }
    }
  }

  std::size_t number_of_faces() const { return m_points.size(); }
  const Eigen::Vector3d& centroid(std::size_t f) const { return m_points[f]; }
  // a point has no inside
  void add_inner_points(std::size_t, std::vector<Eigen::Vector3d>&) const {}
  bool may_map_in_part(std::size_t, double) const { return false; }
  const Eigen::Vector3d& normal(std::size_t f) const { return m_normals[f]; }
  double area(std::size_t f) const { return m_areas[f]; }
  double total_area() const { return m_total_area; }
  // a point set has no boundary that its points tell
  const Surface_boundary& boundary() const { return m_boundary; }
  // the element of an input point (a sample's "face")
  std::size_t element_of(std::size_t point) const { return point; }

  // the second moment of the points' areas about c
  Eigen::Matrix3d second_moment(const Eigen::Vector3d& c) const
  {
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for(std::size_t i = 0; i < m_points.size(); ++i)
      M += m_areas[i] * (m_points[i] - c) * (m_points[i] - c).transpose();
    return M;
  }

  // (no shortcut: near_face() tells)
  bool beyond(const Eigen::Vector3d&, double) const { return false; }

  // the projection of p on the tangent plane of its nearest point (the point
  // itself beyond that point's disk), and that point
  std::pair<Eigen::Vector3d, std::size_t> closest(const Eigen::Vector3d& p) const
  {
    const std::size_t f = nearest(p);
    const double along = (p - m_points[f]).dot(m_normals[f]);
    const double across2 = (p - m_points[f]).squaredNorm() - along * along;
    return {across2 <= m_areas[f] ? Eigen::Vector3d(p - along * m_normals[f]) : m_points[f], f};
  }

  std::pair<double, std::size_t> near_face(const Eigen::Vector3d& p,
                                           double = std::numeric_limits<double>::infinity()) const
  {
    const auto hit = closest(p);
    return {(hit.first - p).norm(), hit.second};
  }

  template <class F>
  void for_each_neighbor(std::size_t f, F&& visit) const
  {
    for(std::size_t j = 0; j < k; ++j)
      if(m_neighbors[f * k + j] < m_points.size())
        visit(m_neighbors[f * k + j]);
  }

private:
  static Kernel::Point_3 to_point(const Eigen::Vector3d& p) { return Kernel::Point_3(p.x(), p.y(), p.z()); }
  std::size_t nearest(const Eigen::Vector3d& p) const
  {
    Search search(m_tree, to_point(p), 1);
    return boost::get<1>(search.begin()->first);
  }

  std::vector<Eigen::Vector3d> m_points, m_normals;
  std::vector<double> m_areas;
  std::vector<std::size_t> m_neighbors; // k per point, m_points.size() where absent
  Search::Tree m_tree;
  Surface_boundary m_boundary;
  double m_total_area = 0;
};

// Whether T maps the centroid of element f within `tolerance` of the surface
// (`near_face()`), with its normal (mapped by `normal_map`, the inverse
// transpose of T's linear part) agreeing with the surface's there; and the
// points inside a face that may map in part only (`may_map_in_part()`)
// within twice the tolerance. The centroid stands for a face a few
// tolerances across; a larger one (coarse CAD meshes) may map in part
// only: the regions of CGAL's P.off, an extruded letter, and u.off took in
// whole faces of which only the centroid maps (3 of each claimed 5 to 16%
// of the area more than maps at 7 points of each face, against an AABB
// tree), and lost exact partial symmetries to refinement on them. The
// points halfway to the corners are allowed twice the tolerance: an
// approximate symmetry's error grows across a large face (the second
// mirror of CGAL's double-torus-example.off, within 4.6e-3 of the
// diagonal at 2.65e-3 of tolerance, was lost at the tolerance; at twice
// it, 6 near-symmetries of hole.off that map 88% of it claim all of it,
// as they did before this test).
template <class Surface>
bool maps_onto(const Surface& surface, const Eigen::Matrix4d& T, const Eigen::Matrix3d& normal_map, std::size_t f,
               double tolerance)
{
  const Eigen::Vector3d normal = (normal_map * surface.normal(f)).normalized();
  auto maps = [&](const Eigen::Vector3d& p, double within) {
    const Eigen::Vector3d q = (T * p.homogeneous()).head<3>();
    if(surface.beyond(q, within))
      return false;
    const auto hit = surface.near_face(q, within);
    return hit.first <= within && normal.dot(surface.normal(hit.second)) > 0.5;
  };
  if(!maps(surface.centroid(f), tolerance))
    return false;
  if(!surface.may_map_in_part(f, tolerance))
    return true;
  std::vector<Eigen::Vector3d> inner;
  surface.add_inner_points(f, inner);
  return std::all_of(inner.begin(), inner.end(), [&](const Eigen::Vector3d& p) { return maps(p, 2. * tolerance); });
}

// total area of the elements
template <class Surface>
double area_of(const Surface& surface, const std::vector<std::size_t>& elements)
{
  double a = 0;
  for(std::size_t f : elements)
    a += surface.area(f);
  return a;
}

// Faces reachable from the seeds whose centroid T maps within `tolerance` of
// the surface (`Surface_index::near_face()`), with the mapped normal agreeing
// with the surface's there.
template <class Surface>
std::vector<std::size_t> grow_region(const Surface& surface, const Eigen::Matrix4d& T,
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
    const bool ok = maps_onto(surface, T, normal_map, f, tolerance);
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
// strided) to refine T and measure its error on; on a region of at most 500
// faces also the points inside each face that the surface gives
// (`add_inner_points()`). The centroids of a regular polytope's faces lie on
// the sphere the faces touch: a rotation about its centre moves them along
// their faces to first order, so that neither refinement nor the error sees
// the rotation's error (0.1 to 0.2 degree left on CGAL's octahedron.off).
template <class Surface>
std::vector<Eigen::Vector3d> region_points(const Surface& surface, const std::vector<std::size_t>& region)
{
  std::vector<Eigen::Vector3d> points;
  const std::size_t stride = (std::max<std::size_t>)(1, region.size() / 2000);
  for(std::size_t k = 0; k < region.size(); k += stride)
    points.push_back(surface.centroid(region[k]));
  if(region.size() <= 500)
    for(std::size_t f : region)
      surface.add_inner_points(f, points);
  return points;
}

// at most about n of the points, evenly strided (refinement converges on a
// few hundred as well as on all of them, at a fraction of the cost)
inline std::vector<Eigen::Vector3d> subset(const std::vector<Eigen::Vector3d>& points, std::size_t n)
{
  std::vector<Eigen::Vector3d> out;
  for(std::size_t k = 0; k < points.size(); k += (std::max<std::size_t>)(1, points.size() / n))
    out.push_back(points[k]);
  return out;
}

// The linearised alignment of T p (p among `points`, after `reflection` for
// orientation-reversing T) to the surface: Gauss-Newton normal equations
// H x = -g in x = (rotation * L, translation, log-scale * L) about the
// centroid c of the mapped points, L their RMS distance to it (all columns in
// length units). Point-to-plane residuals, plus point-to-point ones of weight
// `w_point` (0 for none).
struct Alignment_system
{
  Eigen::Matrix<double, 7, 7> H = Eigen::Matrix<double, 7, 7>::Zero();
  Eigen::Matrix<double, 7, 1> g = Eigen::Matrix<double, 7, 1>::Zero();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double L = 0;

  // the motion x, applied on the left of the transformation
  Eigen::Matrix4d step(const Eigen::Matrix<double, 7, 1>& x) const
  {
    const Eigen::Vector3d delta = x.head<3>() / L, tau = x.segment<3>(3);
    Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
    S.topLeftCorner<3, 3>() = std::exp(x[6] / L) *
        Eigen::AngleAxisd(delta.norm(), delta.norm() > 0 ? Eigen::Vector3d(delta.normalized()) : Eigen::Vector3d::UnitX()).toRotationMatrix();
    S.topRightCorner<3, 1>() = c + tau - S.topLeftCorner<3, 3>() * c;
    return S;
  }
};

template <class Surface>
Alignment_system linearise(const Surface& surface, const Eigen::Matrix4d& T, const std::vector<Eigen::Vector3d>& points,
                           double w_point)
{
  Alignment_system a;
  std::vector<Eigen::Vector3d> m(points.size());
  for(std::size_t k = 0; k < points.size(); ++k) {
    m[k] = (T * points[k].homogeneous()).head<3>();
    a.c += m[k];
  }
  a.c /= static_cast<double>(points.size());
  double L2 = 0;
  for(const Eigen::Vector3d& x : m)
    L2 += (x - a.c).squaredNorm();
  a.L = std::sqrt(L2 / points.size()) + 1e-300;
  auto add = [&](const Eigen::Matrix<double, 7, 1>& J, double r, double w) {
    a.H += w * J * J.transpose();
    a.g += w * J * r;
  };
  for(std::size_t k = 0; k < points.size(); ++k) {
    const auto hit = surface.closest(m[k]);
    const Eigen::Vector3d& normal = surface.normal(hit.second);
    const Eigen::Vector3d d = m[k] - a.c, e = m[k] - hit.first;
    Eigen::Matrix<double, 7, 1> J;
    J << d.cross(normal) / a.L, normal, d.dot(normal) / a.L;
    add(J, e.dot(normal), 1.);
    if(w_point > 0)
      for(int axis = 0; axis < 3; ++axis) { // point to point, each coordinate
        const Eigen::Vector3d u = Eigen::Vector3d::Unit(axis);
        J << d.cross(u) / a.L, u, d.dot(u) / a.L;
        add(J, e[axis], w_point * w_point);
      }
  }
  return a;
}

// ICP: T <- argmin of the point-to-plane distances of T p to the surface
// (plus a tenth of the point-to-point ones, which hold the sliding directions
// of a plane or a surface of revolution) over proper similarities (or rigid
// motions) composed on the left of T, so that a reflection stays one.
// Each step solves the problem linearised about T (Gauss-Newton,
// regularised); point-to-plane converges in a few steps where point-to-point
// slides slowly.
template <class Surface>
Eigen::Matrix4d refine(const Surface& surface, Eigen::Matrix4d T, const std::vector<Eigen::Vector3d>& points,
                       bool with_scale, int iterations)
{
  if(points.size() < 4)
    return T;
  const int n = with_scale ? 7 : 6;
  for(int it = 0; it < iterations; ++it) {
    const Alignment_system a = linearise(surface, T, points, 0.1);
    const double lambda = 1e-9 * a.H.trace() + 1e-300;
    const Eigen::MatrixXd Hn = a.H.topLeftCorner(n, n) + lambda * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd x = Hn.ldlt().solve(Eigen::VectorXd(-a.g.head(n)));
    if(!x.allFinite())
      break;
    Eigen::Matrix<double, 7, 1> x7 = Eigen::Matrix<double, 7, 1>::Zero();
    x7.head(n) = x;
    T = a.step(x7) * T;
    if(x.norm() < 1e-10 * a.L)
      break;
  }
  return T;
}

// The motion that the point-to-plane alignment of T on `points` does not
// resist (the slide along an extrusion, the turn of a surface of
// revolution): the unit eigenvector of the smallest eigenvalue of H, when it
// is below `ratio` of the mean one; with the system it belongs to.
template <class Surface>
bool weak_motion(const Surface& surface, const Eigen::Matrix4d& T, const std::vector<Eigen::Vector3d>& points,
                 bool with_scale, double ratio, Alignment_system& system, Eigen::Matrix<double, 7, 1>& motion)
{
  if(points.size() < 8)
    return false;
  system = linearise(surface, T, points, 0.);
  const int n = with_scale ? 7 : 6;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Eigen::MatrixXd(system.H.topLeftCorner(n, n)));
  if(eigen.info() != Eigen::Success || !(eigen.eigenvalues()[0] < ratio * eigen.eigenvalues().sum() / n))
    return false;
  motion.setZero();
  motion.head(n) = eigen.eigenvectors().col(0);
  return true;
}

// Whether the alignment of T on `points` resists a change of scale: its
// least resistance to a unit change of log-scale, the other motions free
// (1 / (H^-1)_ss, in the length units of H), is at least `ratio` of H's mean
// eigenvalue. A flat region shrunk within its plane, or a cone about its
// apex, lies on the surface at any scale near T's (and on flat and gently
// curved parts the curvature ratio that gives the votes their scale is
// noise): measured, 1e-9 to 0.03 of the mean on such similarities of CGAL's
// blade.off, patch-13.off and pyramid.off, at least 3 on scaled copies of a
// curved part.
template <class Surface>
bool fixes_scale(const Surface& surface, const Eigen::Matrix4d& T, const std::vector<Eigen::Vector3d>& points,
                 double ratio)
{
  if(points.size() < 8)
    return true;
  const Alignment_system a = linearise(surface, T, points, 0.);
  const double mean = a.H.trace() / 7.;
  const Eigen::Matrix<double, 7, 7> H = a.H + 1e-9 * mean * Eigen::Matrix<double, 7, 7>::Identity();
  const Eigen::Matrix<double, 7, 1> x = H.ldlt().solve(Eigen::Matrix<double, 7, 1>::Unit(6));
  return !(1. < ratio * mean * x[6]); // 1 / x[6] < ratio * mean, x[6] > 0
}

// The sides of an extrusion or a gear do not hold a slide along the axis of
// a rotation (in the plane of a reflection), which refinement may then keep:
// a screw (glide reflection) T becomes the rotation (reflection) without it
// when that grows a region at least as large from the seeds (the end faces
// hold it); it is then refined on that region, which may be much larger than
// the one the slide was refined on (pinion.off's rotation by 144 degrees:
// 46 faces, and its axis left 2.4 mrad off), and the region regrown.
// `length` is the input's scale (for the classification).
template <class Surface>
void drop_axial_slide(const Surface& surface, Eigen::Matrix4d& T, std::vector<std::size_t>& region,
                      const std::vector<std::size_t>& seeds, double tolerance, double length, bool with_scale)
{
  Symmetry_record probe;
  probe.matrix = T;
  classify(probe, length, mean_point(region_points(surface, region)));
  if(probe.kind != Symmetry_kind::screw && probe.kind != Symmetry_kind::glide_reflection)
    return;
  Eigen::Matrix4d simpler = T;
  simpler.topRightCorner<3, 1>() -= probe.vector;
  std::vector<std::size_t> other = grow_region(surface, simpler, seeds, tolerance);
  if(area_of(surface, other) >= area_of(surface, region)) {
    T = refine(surface, simpler, region_points(surface, other), with_scale, 5);
    region = grow_region(surface, T, seeds, tolerance);
  }
}

// A slide that the region does not resist (its point-to-plane system is
// singular along it: the flanks of a gear slide along its axis) may have been
// left in by the votes: the shift along it, by up to 16 tolerances either
// way, that maps the most area of the `probes` wins if it gains 2%; T is then
// refined and the region regrown.
template <class Surface>
void fix_weak_slide(const Surface& surface, Eigen::Matrix4d& T, std::vector<std::size_t>& region,
                    const std::vector<std::size_t>& seeds, const std::vector<std::size_t>& probes, double tolerance,
                    bool with_scale)
{
  Alignment_system system;
  Eigen::Matrix<double, 7, 1> motion;
  if(!weak_motion(surface, T, region_points(surface, region), with_scale, 1e-3, system, motion))
    return;
  auto mapped = [&](const Eigen::Matrix4d& S) {
    const Eigen::Matrix3d normal_map = Eigen::Matrix3d(S.topLeftCorner<3, 3>()).inverse().transpose();
    double a = 0;
    for(std::size_t f : probes)
      a += maps_onto(surface, S, normal_map, f, tolerance) ? surface.area(f) : 0.;
    return a;
  };
  const double here = mapped(T);
  double best = here;
  Eigen::Matrix4d best_T = T;
  for(int k = 1; k <= 16; ++k)
    for(int sign = -1; sign <= 1; sign += 2) {
      const Eigen::Matrix4d S = system.step(Eigen::Matrix<double, 7, 1>(sign * k * tolerance * motion)) * T;
      const double a = mapped(S);
      if(a > best) {
        best = a;
        best_T = S;
      }
    }
  if(best > 1.02 * here) {
    T = best_T;
    region = grow_region(surface, T, seeds, tolerance);
    T = refine(surface, T, region_points(surface, region), with_scale, 5);
    region = grow_region(surface, T, seeds, tolerance);
  }
}

// distances from T p to the surface, for the points p
template <class Surface>
std::vector<double> distances(const Surface& surface, const Eigen::Matrix4d& T, const std::vector<Eigen::Vector3d>& points)
{
  std::vector<double> d;
  d.reserve(points.size());
  for(const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = (T * p.homogeneous()).head<3>();
    d.push_back((surface.closest(q).first - q).norm());
  }
  return d;
}

} // namespace internal
/// \endcond

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_EXTRACT_SYMMETRY_H
