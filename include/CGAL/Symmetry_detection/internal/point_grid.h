// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nearest points of a point set near a surface (the support sampling in the
// patch test of pair_samples(), face centroids in Surface_index), answered
// from a uniform grid where the query is near the points (the common case:
// the patch points of a good alignment, the mapped centroids of a region);
// the caller asks its k-d tree otherwise.

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_POINT_GRID_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_POINT_GRID_H

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// Points bucketed in cubic cells of side h (at most 2^21 cells: h grows on
// large extents), each cell's points contiguous. A query scans its own cell,
// then those of the 26 around it that could hold a nearer point. A point
// outside those 27 cells is farther than h from the query, so a nearest
// point found within h there is the nearest point. A query that would scan
// a cell of more than `crowded` points is not answered (bounded work where
// the points are much denser than h).
class Point_grid
{
public:
  // `nearest_within_cell_size()`'s index when no point is within h, and
  // when the query was not answered (`crowded`)
  static constexpr std::size_t none = (std::numeric_limits<std::size_t>::max)(), unknown = none - 1;

  Point_grid() = default;
  Point_grid(const std::vector<Eigen::Vector3d>& points, double h, std::size_t crowded = none)
    : m_crowded(crowded)
  {
    if(points.empty())
      return;
    Eigen::Vector3d upper = m_min = points.front();
    for(const Eigen::Vector3d& p : points) {
      m_min = m_min.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
    const Eigen::Vector3d extent = upper - m_min;
    m_h = cell_size_for(extent, h);
    for(int i = 0; i < 3; ++i)
      m_n[i] = m_h < std::numeric_limits<double>::infinity()
                   ? static_cast<std::int64_t>(std::floor(extent[i] / m_h)) + 1
                   : 1;
    std::vector<std::uint32_t> cell_of(points.size());
    m_start.assign(static_cast<std::size_t>(m_n[0] * m_n[1] * m_n[2]) + 1, 0);
    for(std::size_t k = 0; k < points.size(); ++k) {
      cell_of[k] = static_cast<std::uint32_t>(cell(points[k]));
      ++m_start[cell_of[k] + 1];
    }
    for(std::size_t c = 1; c < m_start.size(); ++c)
      m_start[c] += m_start[c - 1];
    m_points.resize(points.size());
    m_ids.resize(points.size());
    std::vector<std::uint32_t> next(m_start.begin(), m_start.end() - 1);
    for(std::size_t k = 0; k < points.size(); ++k) {
      m_ids[next[cell_of[k]]] = static_cast<std::uint32_t>(k);
      m_points[next[cell_of[k]]++] = points[k];
    }
  }

  double cell_size() const { return m_h; }

  // The squared distance from q to the nearest point if it is within h;
  // otherwise a value above h^2 (not the distance).
  double squared_distance_within_cell_size(const Eigen::Vector3d& q) const
  {
    std::size_t index;
    return nearest_within_cell_size(q, index);
  }

  // The same, and the index of that point (in the order given; the first in
  // the grid's order among equidistant ones), or `none`; infinity and
  // `unknown` for a query not answered (`crowded`, or an empty grid).
  double nearest_within_cell_size(const Eigen::Vector3d& q, std::size_t& index) const
  {
    const double far = std::numeric_limits<double>::infinity();
    index = none;
    if(m_points.empty()) { // a grid of nothing answers nothing
      index = unknown;
      return far;
    }
    std::int64_t at[3];
    for(int i = 0; i < 3; ++i) {
      const double x = std::floor((q[i] - m_min[i]) / m_h);
      if(!(x >= -1. && x <= double(m_n[i]))) // beyond the grid by more than a cell (or NaN)
        return far;
      at[i] = static_cast<std::int64_t>(x);
    }
    // the query's cell first, then the others nearer than the best so far
    // (squared distance from q to the slab of cell index + o along each axis)
    double slab[3][3];
    for(int i = 0; i < 3; ++i) {
      const double lower = m_min[i] + double(at[i]) * m_h;
      slab[i][0] = CGAL::square(q[i] - lower);
      slab[i][1] = 0;
      slab[i][2] = CGAL::square(lower + m_h - q[i]);
    }
    double best = far;
    std::uint32_t best_slot = 0;
    bool crowded = false;
    auto scan = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
      if(crowded || x < 0 || y < 0 || z < 0 || x >= m_n[0] || y >= m_n[1] || z >= m_n[2])
        return;
      const std::size_t c = static_cast<std::size_t>((z * m_n[1] + y) * m_n[0] + x);
      if(m_start[c + 1] - m_start[c] > m_crowded) {
        crowded = true;
        return;
      }
      for(std::uint32_t k = m_start[c]; k < m_start[c + 1]; ++k) {
        // summed in the order of CGAL's Euclidean_distance, so equal to the k-d tree's
        const Eigen::Vector3d& p = m_points[k];
        const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
        const double d = dx * dx + dy * dy + dz * dz;
        if(d < best) {
          best = d;
          best_slot = k;
        }
      }
    };
    scan(at[0], at[1], at[2]);
    for(int oz = 0; oz < 3; ++oz)
      for(int oy = 0; oy < 3; ++oy)
        for(int ox = 0; ox < 3; ++ox)
          if((ox != 1 || oy != 1 || oz != 1) && slab[0][ox] + slab[1][oy] + slab[2][oz] < best)
            scan(at[0] + ox - 1, at[1] + oy - 1, at[2] + oz - 1);
    if(crowded) {
      index = unknown;
      return far;
    }
    if(best <= m_h * m_h)
      index = m_ids[best_slot];
    return best;
  }

  // whether no point is within h of q (the 27 cells around it are empty)
  bool empty_within_cell_size(const Eigen::Vector3d& q) const
  {
    if(m_points.empty())
      return true;
    std::int64_t at[3];
    for(int i = 0; i < 3; ++i) {
      const double x = std::floor((q[i] - m_min[i]) / m_h);
      if(!(x >= -1. && x <= double(m_n[i]))) // beyond the grid by more than a cell (or NaN)
        return x == x;
      at[i] = static_cast<std::int64_t>(x);
    }
    for(std::int64_t z = (std::max<std::int64_t>)(0, at[2] - 1); z <= (std::min)(m_n[2] - 1, at[2] + 1); ++z)
      for(std::int64_t y = (std::max<std::int64_t>)(0, at[1] - 1); y <= (std::min)(m_n[1] - 1, at[1] + 1); ++y)
        for(std::int64_t x = (std::max<std::int64_t>)(0, at[0] - 1); x <= (std::min)(m_n[0] - 1, at[0] + 1); ++x) {
          const std::size_t c = static_cast<std::size_t>((z * m_n[1] + y) * m_n[0] + x);
          if(m_start[c + 1] > m_start[c])
            return false;
        }
    return true;
  }

private:
  // h, or larger so that the grid has at most 2^21 cells: by the cube root
  // of the volume ratio, then doubled while too many (a flat or long extent
  // has more cells along its long axes than a cube of the same volume: a
  // fuzzed sliver asked for 10^16). Infinite if no size holds (an extent
  // that is not finite): one cell.
  static double cell_size_for(const Eigen::Vector3d& extent, double h)
  {
    const double max_cells = double(1 << 21);
    auto cells = [&](double size) {
      double n = 1;
      for(int i = 0; i < 3; ++i)
        n *= std::floor(extent[i] / size) + 1.;
      return n;
    };
    double size = h > 0 && h < std::numeric_limits<double>::infinity() ? h : 1.;
    const double volume_ratio = std::cbrt(cells(size) / max_cells);
    if(volume_ratio > 1 && volume_ratio < std::numeric_limits<double>::infinity())
      size *= volume_ratio;
    for(int k = 0; k < 2100 && !(cells(size) <= max_cells); ++k)
      size *= 2;
    return cells(size) <= max_cells ? size : std::numeric_limits<double>::infinity();
  }

  // (clamped before the conversion: a coordinate beyond the grid, or not
  // finite, is in a border cell)
  std::size_t cell(const Eigen::Vector3d& p) const
  {
    std::int64_t index[3];
    for(int i = 0; i < 3; ++i) {
      const double x = std::floor((p[i] - m_min[i]) / m_h);
      index[i] = x >= 0 ? static_cast<std::int64_t>((std::min)(x, double(m_n[i] - 1))) : 0;
    }
    return static_cast<std::size_t>((index[2] * m_n[1] + index[1]) * m_n[0] + index[0]);
  }

  Eigen::Vector3d m_min;
  double m_h = 1;
  std::int64_t m_n[3] = {1, 1, 1};
  std::vector<std::uint32_t> m_start;
  std::vector<Eigen::Vector3d> m_points;
  std::vector<std::uint32_t> m_ids; // of m_points, in the order given
  std::size_t m_crowded = none;
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_POINT_GRID_H
