// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_DISTINCT_POSITIONS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_DISTINCT_POSITIONS_H

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

/// \cond SKIP_IN_MANUAL

// The indices in [0, n) of the first of each set of equal positions
// (`position(i)`, an Eigen::Vector3d), in increasing order. CGAL's k-d trees
// grow one level for each copy of a point, whatever their splitter (5,000
// copies of one point: depth 5,000), and they are built recursively: many
// coincident points (a scan's repeated points, a soup's repeated triangles,
// draws on a degenerate face) overflow the stack. A fuzzed STL file gave
// the pairing's support 10,664 repeated points, a tree 10,678 levels deep,
// and a stack overflow under AddressSanitizer; without them, 21 levels. The
// package's trees hold each position once.
template <class Position>
std::vector<std::size_t> distinct_positions(std::size_t n, const Position& position)
{
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  auto less = [&](std::size_t a, std::size_t b) {
    const Eigen::Vector3d &p = position(a), &q = position(b);
    if(p.x() != q.x())
      return p.x() < q.x();
    if(p.y() != q.y())
      return p.y() < q.y();
    if(p.z() != q.z())
      return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<char> first(n, 0);
  for(std::size_t r = 0; r < n; ++r)
    first[order[r]] = r == 0 || position(order[r]) != position(order[r - 1]);
  std::vector<std::size_t> kept;
  for(std::size_t i = 0; i < n; ++i)
    if(first[i])
      kept.push_back(i);
  return kept;
}

/// \endcond

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_DISTINCT_POSITIONS_H
