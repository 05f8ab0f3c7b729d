// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nearest-point distances to the support sampling for the patch test of
// pair_samples(), answered from a uniform grid where the query is near the
// surface (the common case: the patch points of a good alignment).

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_SUPPORT_GRID_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_SUPPORT_GRID_H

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
// point found within h there is the nearest point.
class Support_grid
{
public:
  Support_grid(const std::vector<Eigen::Vector3d>& points, double h)
  {
    if(points.empty())
      return;
    Eigen::Vector3d upper = m_min = points.front();
    for(const Eigen::Vector3d& p : points) {
      m_min = m_min.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
    const Eigen::Vector3d extent = upper - m_min;
    const double max_cells = double(1 << 21);
    m_h = (std::max)(h, std::cbrt(((extent / h).array() + 1.).prod() / max_cells) * h);
    if(!(m_h > 0))
      m_h = 1;
    for(int i = 0; i < 3; ++i)
      m_n[i] = static_cast<std::int64_t>(std::floor(extent[i] / m_h)) + 1;
    std::vector<std::uint32_t> cell_of(points.size());
    m_start.assign(static_cast<std::size_t>(m_n[0] * m_n[1] * m_n[2]) + 1, 0);
    for(std::size_t k = 0; k < points.size(); ++k) {
      cell_of[k] = static_cast<std::uint32_t>(cell(points[k]));
      ++m_start[cell_of[k] + 1];
    }
    for(std::size_t c = 1; c < m_start.size(); ++c)
      m_start[c] += m_start[c - 1];
    m_points.resize(points.size());
    std::vector<std::uint32_t> next(m_start.begin(), m_start.end() - 1);
    for(std::size_t k = 0; k < points.size(); ++k)
      m_points[next[cell_of[k]]++] = points[k];
  }

  double cell_size() const { return m_h; }

  // The squared distance from q to the nearest point if it is within h;
  // otherwise a value above h^2 (not the distance).
  double squared_distance_within_cell_size(const Eigen::Vector3d& q) const
  {
    const double far = std::numeric_limits<double>::infinity();
    if(m_points.empty())
      return far;
    std::int64_t index[3];
    for(int i = 0; i < 3; ++i) {
      const double x = std::floor((q[i] - m_min[i]) / m_h);
      if(!(x >= -1. && x <= double(m_n[i]))) // beyond the grid by more than a cell (or NaN)
        return far;
      index[i] = static_cast<std::int64_t>(x);
    }
    // the query's cell first, then the others nearer than the best so far
    // (squared distance from q to the slab of cell index + o along each axis)
    double slab[3][3];
    for(int i = 0; i < 3; ++i) {
      const double lower = m_min[i] + double(index[i]) * m_h;
      slab[i][0] = CGAL::square(q[i] - lower);
      slab[i][1] = 0;
      slab[i][2] = CGAL::square(lower + m_h - q[i]);
    }
    double best = far;
    auto scan = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
      if(x < 0 || y < 0 || z < 0 || x >= m_n[0] || y >= m_n[1] || z >= m_n[2])
        return;
      const std::size_t c = static_cast<std::size_t>((z * m_n[1] + y) * m_n[0] + x);
      for(std::uint32_t k = m_start[c]; k < m_start[c + 1]; ++k) {
        // summed in the order of CGAL's Euclidean_distance, so equal to the k-d tree's
        const Eigen::Vector3d& p = m_points[k];
        const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
        best = (std::min)(best, dx * dx + dy * dy + dz * dz);
      }
    };
    scan(index[0], index[1], index[2]);
    for(int oz = 0; oz < 3; ++oz)
      for(int oy = 0; oy < 3; ++oy)
        for(int ox = 0; ox < 3; ++ox)
          if((ox != 1 || oy != 1 || oz != 1) && slab[0][ox] + slab[1][oy] + slab[2][oz] < best)
            scan(index[0] + ox - 1, index[1] + oy - 1, index[2] + oz - 1);
    return best;
  }

private:
  std::size_t cell(const Eigen::Vector3d& p) const
  {
    std::int64_t index[3];
    for(int i = 0; i < 3; ++i)
      index[i] = (std::min)(m_n[i] - 1, static_cast<std::int64_t>(std::floor((p[i] - m_min[i]) / m_h)));
    return static_cast<std::size_t>((index[2] * m_n[1] + index[1]) * m_n[0] + index[0]);
  }

  Eigen::Vector3d m_min;
  double m_h = 1;
  std::int64_t m_n[3] = {1, 1, 1};
  std::vector<std::uint32_t> m_start;
  std::vector<Eigen::Vector3d> m_points;
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_SUPPORT_GRID_H
