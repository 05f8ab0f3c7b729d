// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_CORNER_POSITIONS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_CORNER_POSITIONS_H

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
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
    struct Entry
    {
      std::array<double, 3> position;
      std::size_t corner;
    };
    std::vector<Entry> sorted;
    sorted.reserve(3 * triangles.size());
    for(std::size_t t = 0; t < triangles.size(); ++t)
      for(std::size_t k = 0; k < 3; ++k)
        sorted.push_back({{triangles[t][k].x(), triangles[t][k].y(), triangles[t][k].z()}, 3 * t + k});
    std::sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) {
      return a.position != b.position ? a.position < b.position : a.corner < b.corner;
    });
    id.assign(sorted.size(), 0);
    corner.reserve(sorted.size());
    for(std::size_t r = 0; r < sorted.size(); ++r) {
      if(r == 0 || sorted[r].position != sorted[r - 1].position)
        start.push_back(r);
      id[sorted[r].corner] = start.size() - 1;
      corner.push_back(sorted[r].corner);
    }
    start.push_back(sorted.size());
  }

  std::size_t size() const { return start.size() - 1; }
  // the first corner (in triangle order) at position i
  std::size_t first(std::size_t i) const { return corner[start[i]]; }
};

/// \endcond

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_CORNER_POSITIONS_H
