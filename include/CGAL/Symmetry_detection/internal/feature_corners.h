// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_FEATURE_CORNERS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_FEATURE_CORNERS_H

#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/internal/corner_positions.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// Samples at the corners of sharp edges, where flat parts (which carry no
// curvature frame) still fix a frame: the vertices where three or more sharp
// edges meet, or two at an angle (a sheet's corner). An edge is sharp when
// its two triangles' normals differ by more than `sharp_angle`, or when it
// has one triangle (a boundary) or more than two; edges and vertices are
// compared by position, so that a triangle soup is handled like a mesh.
//
// Each corner gives one sample per sharp edge there: its normal comes from
// the corner's sharp edges (`corner_axis()`), `d_max` is the edge's
// direction in the plane normal to it, so that the frame, hence the
// transformation of a pair, is exact (no fit, no sign choice). The corners
// come in the order of the triangles (which moving the input keeps), at most
// `max_samples` samples, evenly strided.
class Feature_corners
{
public:
  Feature_corners(const std::vector<std::array<Eigen::Vector3d, 3> >& triangles, const Corner_positions& positions,
                  const std::vector<Eigen::Vector3d>& normals, double sharp_angle)
    : m_triangles(triangles), m_positions(positions), m_normals(normals), m_cos_sharp(std::cos(sharp_angle)),
      m_cos_smooth(std::cos(sharp_angle / 3))
  {
    find_sharp_edges();
  }

  // Two passes over the corners, so that memory stays bounded where they
  // are many (a soup of a million triangles has three million): the first
  // counts each corner's samples, the second keeps the strided ones.
  std::vector<Sample> samples(std::size_t max_samples) const
  {
    std::vector<Sample> kept, scratch;
    if(m_sharp.empty() || max_samples == 0)
      return kept;
    std::vector<std::size_t> counts; // per visited position, in visiting order
    std::size_t total = 0;
    for_each_position([&](std::size_t v, std::size_t triangle) {
      scratch.clear();
      add_corner(v, triangle, scratch);
      counts.push_back(scratch.size());
      total += scratch.size();
    });
    // the samples of ranks i * total / n, i < n (all of them if fewer than max_samples)
    const std::size_t n = (std::min)(total, max_samples);
    if(n == 0) // sharp edges, no corner
      return kept;
    auto rank = [&](std::size_t i) { return i * total / n; };
    std::size_t next = 0, first = 0, k = 0;
    for_each_position([&](std::size_t v, std::size_t triangle) {
      const std::size_t count = counts[k++];
      if(next < n && rank(next) < first + count) {
        scratch.clear();
        add_corner(v, triangle, scratch);
        for(; next < n && rank(next) < first + count; ++next)
          kept.push_back(scratch[rank(next) - first]);
      }
      first += count;
    });
    return kept;
  }

private:
  typedef std::pair<std::size_t, std::size_t> Edge; // position ids

  const Eigen::Vector3d& corner(std::size_t i) const { return m_triangles[i / 3][i % 3]; }
  const Eigen::Vector3d& position(std::size_t v) const { return corner(m_positions.first(v)); }

  // calls f(position id, its first triangle) once per position, in the
  // order of the triangles' corners
  template <class F>
  void for_each_position(const F& f) const
  {
    const std::vector<std::size_t>& id = m_positions.id;
    std::vector<bool> done(m_positions.size(), false);
    for(std::size_t i = 0; i < id.size(); ++i)
      if(!done[id[i]]) {
        done[id[i]] = true;
        f(id[i], i / 3);
      }
  }

  // sharp edges, both ways, sorted by their first end; each edge is met
  // from its first triangle, its others found among the triangles at the
  // end that has fewer (no sort of all the sides, and a fan's hub is not
  // walked once per spoke)
  void find_sharp_edges()
  {
    m_blurred.assign(m_positions.size(), false);
    std::vector<std::size_t> incident;
    for(std::size_t t = 0; t < m_triangles.size(); ++t) {
      if(m_normals[t].squaredNorm() == 0)
        continue; // degenerate: the side of nothing
      for(std::size_t k = 0; k < 3; ++k) {
        const std::size_t a = m_positions.id[3 * t + k], b = m_positions.id[3 * t + (k + 1) % 3];
        triangles_at(a, b, incident);
        if(incident.front() != t)
          continue;
        const double cosine = incident.size() != 2 ? -1. : m_normals[incident[0]].dot(m_normals[incident[1]]);
        if(cosine < m_cos_sharp) {
          m_sharp.emplace_back(a, b);
          m_sharp.emplace_back(b, a);
        } else if(cosine < m_cos_smooth) {
          m_blurred[a] = m_blurred[b] = true;
        }
      }
    }
    std::sort(m_sharp.begin(), m_sharp.end());
  }

  // the non-degenerate triangles with corners at positions a and b, in order
  void triangles_at(std::size_t a, std::size_t b, std::vector<std::size_t>& out) const
  {
    out.clear();
    if(m_positions.start[a + 1] - m_positions.start[a] > m_positions.start[b + 1] - m_positions.start[b])
      std::swap(a, b);
    for(std::size_t r = m_positions.start[a]; r < m_positions.start[a + 1]; ++r) {
      const std::size_t t = m_positions.corner[r] / 3;
      if(m_normals[t].squaredNorm() == 0)
        continue;
      for(std::size_t k = 0; k < 3; ++k)
        if(m_positions.id[3 * t + k] == b) {
          out.push_back(t);
          break;
        }
    }
  }

  // at position v, the normals of its triangles weighted by their angle
  // there (whatever the tessellation), and the sum of those angles; only
  // asked at corners, so that a smooth mesh pays nothing for them
  void vertex_normal(std::size_t v, Eigen::Vector3d& normal_sum, double& angle_sum) const
  {
    normal_sum.setZero();
    angle_sum = 0;
    for(std::size_t r = m_positions.start[v]; r < m_positions.start[v + 1]; ++r) {
      const std::size_t t = m_positions.corner[r] / 3, k = m_positions.corner[r] % 3;
      if(m_normals[t].squaredNorm() == 0)
        continue;
      const Eigen::Vector3d& p = m_triangles[t][k];
      const Eigen::Vector3d u = m_triangles[t][(k + 1) % 3] - p, w = m_triangles[t][(k + 2) % 3] - p;
      const double angle = std::atan2(u.cross(w).norm(), u.dot(w));
      normal_sum += angle * m_normals[t];
      angle_sum += angle;
    }
  }

  // one sample per sharp edge at v if v is a corner: three sharp edges or
  // more, or two that turn by more than 20 degrees (a polygon's corner, not a
  // finely tessellated curve). Its other edges must be smooth (normals within
  // a third of the sharp angle): on a coarse mesh of an organic shape edges
  // of every angle meet, and a corner there is the tessellation's, not the
  // shape's. Its normal must be well defined (the angle-weighted normals of
  // a thin part's two sides cancel).
  void add_corner(std::size_t v, std::size_t triangle, std::vector<Sample>& out) const
  {
    const Eigen::Vector3d& p = position(v);
    std::vector<std::pair<std::size_t, std::size_t> > ends; // first triangle corner there, position id
    for(auto e = std::lower_bound(m_sharp.begin(), m_sharp.end(), Edge(v, 0)); e != m_sharp.end() && e->first == v; ++e)
      ends.emplace_back(m_positions.first(e->second), e->second);
    std::sort(ends.begin(), ends.end()); // in the order of the triangles, which moving the input keeps
    std::vector<Eigen::Vector3d> edges;
    for(const auto& end : ends)
      edges.push_back((position(end.second) - p).normalized());
    const bool corner = edges.size() >= 3 || (edges.size() == 2 && edges[0].dot(edges[1]) > -std::cos(0.35));
    if(!corner || m_blurred[v])
      return;
    Eigen::Vector3d normal_sum;
    double angle_sum;
    vertex_normal(v, normal_sum, angle_sum);
    if(!(normal_sum.norm() >= 0.2 * angle_sum))
      return;
    const Eigen::Vector3d n = corner_axis(edges, normal_sum);
    for(const Eigen::Vector3d& e : edges) {
      const Eigen::Vector3d d = e - e.dot(n) * n;
      if(!(d.norm() > 0.1))
        continue; // an edge along the normal fixes no direction across it
      Sample s;
      s.point = p;
      s.normal = n;
      s.d_max = d.normalized();
      s.d_min = n.cross(s.d_max);
      s.face = triangle;
      s.corner.sharp_edges = edges.size();
      s.corner.edge_angle = std::acos((std::max)(-1., (std::min)(1., e.dot(n))));
      s.corner.cone_angle = angle_sum;
      out.push_back(s);
    }
  }

  // The corner's normal, from its sharp edges only: the faces' normals
  // depend on how a curved face is tessellated near the corner (0.1 degree
  // on pinion.off's teeth), its edges do not. Away from the mean of the
  // edges' directions where it stands out, or normal to the first two edges
  // at an angle (a sheet's corner); oriented as the faces.
  static Eigen::Vector3d corner_axis(const std::vector<Eigen::Vector3d>& edges, const Eigen::Vector3d& faces)
  {
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    for(const Eigen::Vector3d& e : edges)
      axis -= e;
    if(edges.size() < 3 || !(axis.norm() > 0.3)) {
      for(std::size_t k = 1; k < edges.size(); ++k)
        if(edges[0].cross(edges[k]).norm() > 0.3) {
          axis = edges[0].cross(edges[k]);
          break;
        }
    }
    if(!(axis.norm() > 0.1))
      return faces.normalized();
    return (axis.dot(faces) < 0 ? -axis : axis).normalized();
  }

  const std::vector<std::array<Eigen::Vector3d, 3> >& m_triangles;
  const Corner_positions& m_positions;
  const std::vector<Eigen::Vector3d>& m_normals;
  double m_cos_sharp, m_cos_smooth;
  std::vector<Edge> m_sharp;
  std::vector<bool> m_blurred; // at an edge neither sharp nor smooth
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_FEATURE_CORNERS_H
