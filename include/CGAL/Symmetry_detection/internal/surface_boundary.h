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
#include <array>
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

  explicit Surface_boundary(const std::vector<std::array<Eigen::Vector3d, 3> >& triangles)
  {
    // an edge as the lexicographically ordered coordinates of its ends
    typedef std::array<double, 6> Edge;
    std::vector<Edge> edges;
    edges.reserve(3 * triangles.size());
    for(const auto& t : triangles)
      for(int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& a = t[k];
        const Eigen::Vector3d& b = t[(k + 1) % 3];
        const bool a_first = std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
        const Eigen::Vector3d& p = a_first ? a : b;
        const Eigen::Vector3d& q = a_first ? b : a;
        edges.push_back({p.x(), p.y(), p.z(), q.x(), q.y(), q.z()});
      }
    std::sort(edges.begin(), edges.end());
    for(std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while(j < edges.size() && edges[j] == edges[i])
        ++j;
      const Edge& e = edges[i];
      const Kernel::Point_3 p(e[0], e[1], e[2]), q(e[3], e[4], e[5]);
      if(j - i == 1 && p != q)
        m_segments.emplace_back(p, q);
      i = j;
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
