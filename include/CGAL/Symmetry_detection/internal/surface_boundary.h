// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_BOUNDARY_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_BOUNDARY_H

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// The boundary of a triangle surface: the edges that exactly one triangle
// has, edges being compared by the positions of their ends (so the shared
// edges of a triangle soup, or of a mesh made manifold by splitting, are
// inner edges). A symmetry maps the boundary onto itself: where the area a
// transformation maps cannot tell (a flat sheet turned by a few degrees still
// covers most of itself), the boundary does.
class Surface_boundary
{
public:
  typedef CGAL::Simple_cartesian<double> Kernel;

  Surface_boundary() = default;

  // `mesh`: a `CGAL::Surface_mesh` of triangles, without removed elements.
  // Only its border edges can be on the boundary: each is kept unless
  // another border edge, or an inner edge (two triangles), has its ends at
  // the same positions. Nothing but the border edges is stored.
  template <class Mesh>
  explicit Surface_boundary(const Mesh& mesh)
  {
    std::vector<typename Mesh::Halfedge_index> border_halfedges;
    for(auto h : mesh.halfedges())
      if(mesh.is_border(h) && !mesh.is_border(mesh.opposite(h)))
        border_halfedges.push_back(h);
    if(border_halfedges.empty()) // a closed surface: no vertex positions to sort
      return;
    const std::vector<std::size_t> id = position_ids(mesh);
    typedef std::pair<std::size_t, std::size_t> Key;
    auto key = [&](typename Mesh::Halfedge_index h) {
      const std::size_t a = id[mesh.source(h)], b = id[mesh.target(h)];
      return Key((std::min)(a, b), (std::max)(a, b));
    };
    std::vector<std::pair<Key, typename Mesh::Halfedge_index> > border;
    for(auto h : border_halfedges)
      border.emplace_back(key(h), h);
    std::sort(border.begin(), border.end());
    // triangles at each border edge's positions: 1 per border edge, 2 per inner edge
    std::vector<std::size_t> triangles(border.size(), 0);
    auto find = [&](const Key& k) {
      return std::lower_bound(border.begin(), border.end(), k,
                              [](const auto& entry, const Key& x) { return entry.first < x; }) - border.begin();
    };
    for(std::size_t i = 0; i < border.size(); ++i) // counted on the first of each run of equal keys
      ++triangles[static_cast<std::size_t>(find(border[i].first))];
    if(!border.empty())
      for(auto e : mesh.edges()) {
        const auto h = mesh.halfedge(e);
        if(mesh.is_border(h) || mesh.is_border(mesh.opposite(h)))
          continue;
        const std::size_t i = static_cast<std::size_t>(find(key(h)));
        if(i < border.size() && border[i].first == key(h))
          triangles[i] += 2;
      }
    for(std::size_t i = 0; i < border.size(); ++i) {
      const Key& k = border[i].first;
      if(k.first != k.second && triangles[i] == 1) // alone: the rest of a run has 0
        m_segments.emplace_back(mesh.point(mesh.source(border[i].second)), mesh.point(mesh.target(border[i].second)));
    }
    for(const Kernel::Segment_3& s : m_segments)
      m_length += std::sqrt(s.squared_length());
    if(!m_segments.empty()) {
      m_tree = std::make_unique<Tree>(m_segments.begin(), m_segments.end());
      m_tree->accelerate_distance_queries();
    }
  }

  std::size_t size() const { return m_segments.size(); }
  double total_length() const { return m_length; }
  double length(std::size_t i) const { return std::sqrt(m_segments[i].squared_length()); }
  Eigen::Vector3d midpoint(std::size_t i) const
  {
    const Kernel::Point_3 m = CGAL::midpoint(m_segments[i].source(), m_segments[i].target());
    return Eigen::Vector3d(m.x(), m.y(), m.z());
  }
  // distance from p to the nearest boundary edge (infinite without a boundary)
  double distance(const Eigen::Vector3d& p) const
  {
    if(!m_tree)
      return std::numeric_limits<double>::infinity();
    return std::sqrt(m_tree->squared_distance(Kernel::Point_3(p.x(), p.y(), p.z())));
  }

private:
  // for each vertex, the smallest index of a vertex at the same position
  template <class Mesh>
  static std::vector<std::size_t> position_ids(const Mesh& mesh)
  {
    std::vector<std::size_t> order(mesh.number_of_vertices()), id(order.size());
    for(std::size_t v = 0; v < order.size(); ++v)
      order[v] = v;
    auto point = [&](std::size_t v) { return mesh.point(typename Mesh::Vertex_index(static_cast<typename Mesh::size_type>(v))); };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return point(a) < point(b) || (point(a) == point(b) && a < b);
    });
    for(std::size_t k = 0; k < order.size(); ++k)
      id[order[k]] = k > 0 && point(order[k]) == point(order[k - 1]) ? id[order[k - 1]] : order[k];
    return id;
  }

  typedef std::vector<Kernel::Segment_3>::const_iterator Iterator;
  typedef CGAL::AABB_segment_primitive<Kernel, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> > Tree;

  std::vector<Kernel::Segment_3> m_segments;
  double m_length = 0;
  std::unique_ptr<Tree> m_tree; // over m_segments, whose buffer a move keeps
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_BOUNDARY_H
