// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_CORNER_POSITIONS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_CORNER_POSITIONS_H

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

/// \cond SKIP_IN_MANUAL

// The distinct positions of the corners of a set of triangles (corner
// 3 t + k is corner k of triangle t), so that a triangle soup (an STL file)
// is seen as the surface it describes: the connected components and the
// feature corners both compare vertices by position, and share this one
// sort. Positions are numbered in lexicographic order; what uses them
// depends only on which corners share one.
struct Corner_positions
{
  std::vector<std::size_t> id;     // the position of each corner
  std::vector<std::size_t> corner; // the corners, grouped by position, increasing in each group
  std::vector<std::size_t> start;  // position i has the corners corner[start[i]] to corner[start[i + 1] - 1]

  explicit Corner_positions(const std::vector<std::array<Eigen::Vector3d, 3> >& triangles)
  {
    std::vector<Eigen::Vector3d> points;
    points.reserve(3 * triangles.size());
    for(const std::array<Eigen::Vector3d, 3>& t : triangles)
      points.insert(points.end(), t.begin(), t.end());
    std::vector<std::size_t> vertex(points.size());
    std::iota(vertex.begin(), vertex.end(), std::size_t(0));
    build(vertex, points);
  }

  // The same, corner c being at points[vertex[c]] (a mesh's vertices: half
  // as many as its faces, so a sixth of the corners to sort, which took
  // 0.67 s of a million faces, out of reach of cancellation). Points that
  // are no corner are left out.
  Corner_positions(const std::vector<std::size_t>& vertex, const std::vector<Eigen::Vector3d>& points)
  {
    build(vertex, points);
  }

  std::size_t size() const { return start.size() - 1; }
  // the first corner (in triangle order) at position i
  std::size_t first(std::size_t i) const { return corner[start[i]]; }

private:
  void build(const std::vector<std::size_t>& vertex, const std::vector<Eigen::Vector3d>& points)
  {
    std::vector<char> used(points.size(), 0);
    for(std::size_t v : vertex)
      used[v] = 1;
    struct Entry
    {
      std::array<double, 3> position;
      std::size_t point;
    };
    std::vector<Entry> sorted;
    for(std::size_t v = 0; v < points.size(); ++v)
      if(used[v])
        sorted.push_back({{points[v].x(), points[v].y(), points[v].z()}, v});
    std::sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) {
      return a.position != b.position ? a.position < b.position : a.point < b.point;
    });
    std::vector<std::size_t> position_of(points.size(), 0);
    std::size_t n = 0;
    for(std::size_t r = 0; r < sorted.size(); ++r) {
      if(r > 0 && sorted[r].position != sorted[r - 1].position)
        ++n;
      position_of[sorted[r].point] = n;
    }
    // the corners grouped by position, in corner order (a counting sort)
    id.resize(vertex.size());
    start.assign(sorted.empty() ? 1 : n + 2, 0);
    for(std::size_t c = 0; c < vertex.size(); ++c)
      ++start[(id[c] = position_of[vertex[c]]) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    corner.resize(vertex.size());
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for(std::size_t c = 0; c < vertex.size(); ++c)
      corner[next[id[c]]++] = c;
  }
};

/// \endcond

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_CORNER_POSITIONS_H
