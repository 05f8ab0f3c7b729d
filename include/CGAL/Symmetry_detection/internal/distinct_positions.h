// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_DISTINCT_POSITIONS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_DISTINCT_POSITIONS_H

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

/// \cond SKIP_IN_MANUAL

// For each i in [0, n), the first j with a key equal to i's (`key(i)`, a
// std::array<double, D>). Equal means the same bits once -0 is read as 0:
// a total order, so that keys that are not numbers (a degenerate input's
// votes) neither break the sort nor escape the grouping.
template <std::size_t D, class Key>
std::vector<std::size_t> first_of_equal_keys(std::size_t n, const Key& key)
{
  typedef std::array<std::uint64_t, D> Bits;
  std::vector<std::pair<Bits, std::size_t> > sorted(n);
  for(std::size_t i = 0; i < n; ++i) {
    const std::array<double, D> x = key(i);
    for(std::size_t d = 0; d < D; ++d) {
      const double v = x[d] == 0 ? 0. : x[d];
      std::memcpy(&sorted[i].first[d], &v, sizeof v);
    }
    sorted[i].second = i;
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> first(n);
  for(std::size_t r = 0; r < n; ++r)
    first[sorted[r].second] = r > 0 && sorted[r].first == sorted[r - 1].first ? first[sorted[r - 1].second] : sorted[r].second;
  return first;
}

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
  const std::vector<std::size_t> first = first_of_equal_keys<3>(n, [&](std::size_t i) {
    const Eigen::Vector3d& p = position(i);
    return std::array<double, 3>{{p.x(), p.y(), p.z()}};
  });
  std::vector<std::size_t> kept;
  for(std::size_t i = 0; i < n; ++i)
    if(first[i] == i)
      kept.push_back(i);
  return kept;
}

/// \endcond

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_DISTINCT_POSITIONS_H
