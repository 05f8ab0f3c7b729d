// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_CELLS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_CELLS_H

#include <CGAL/Symmetry_detection/internal/extract_symmetry.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <limits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// A large surface (Surface_index or Point_set_index) seen through cells of
// about the same number of connected elements, so that growing a region
// tests one element per cell: the extraction of a mode costs the number of
// cells, not of faces. It has the interface of the surface it coarsens: a
// cell's centroid is that of its element nearest to the cells' mean (a point
// of the surface), its normal the area-weighted mean of its elements', its
// area theirs; queries (closest(), near_face()) are answered by the fine
// surface and name the cell of the element found. Cells do not cross a
// crease (neighbours whose normals differ by more than 30 degrees) nor a
// gap, so a cell's normal holds for all of it. `resolve()` turns a region of
// cells back into one of elements.
template <class Surface>
class Surface_cells
{
public:
  // cells of about `fine.number_of_faces() / maximum_cells` elements
  Surface_cells(const Surface& fine, std::size_t maximum_cells) : m_fine(fine)
  {
    const std::size_t n = fine.number_of_faces();
    const std::size_t size = (std::max<std::size_t>)(1, (n + maximum_cells - 1) / (std::max<std::size_t>)(1, maximum_cells));
    partition(size);
    describe_cells();
    connect_cells();
  }

  const Surface& fine() const { return m_fine; }
  std::size_t number_of_faces() const { return m_start.size() - 1; }
  const Eigen::Vector3d& centroid(std::size_t c) const { return m_centroids[c]; }
  // a cell is many elements: its centroids tell enough
  void add_inner_points(std::size_t, std::vector<Eigen::Vector3d>&) const {}
  bool may_map_in_part(std::size_t, double) const { return false; }
  const Eigen::Vector3d& normal(std::size_t c) const { return m_normals[c]; }
  double area(std::size_t c) const { return m_areas[c]; }
  double total_area() const { return m_fine.total_area(); }
  const Surface_boundary& boundary() const { return m_fine.boundary(); }
  Eigen::Matrix3d second_moment(const Eigen::Vector3d& c) const { return m_fine.second_moment(c); }
  // the cell of an element of the fine surface (a sample's face)
  std::size_t element_of(std::size_t face) const { return m_cell[m_fine.element_of(face)]; }

  std::pair<Eigen::Vector3d, std::size_t> closest(const Eigen::Vector3d& p) const
  {
    const auto hit = m_fine.closest(p);
    return {hit.first, m_cell[hit.second]};
  }

  std::pair<double, std::size_t> near_face(const Eigen::Vector3d& p,
                                           double bound = std::numeric_limits<double>::infinity()) const
  {
    const auto hit = m_fine.near_face(p, bound);
    return {hit.first, m_cell[hit.second]};
  }
  // that of the fine surface, whose elements near_face() sees
  bool beyond(const Eigen::Vector3d& p, double bound) const { return m_fine.beyond(p, bound); }

  template <class F>
  void for_each_neighbor(std::size_t c, F&& visit) const
  {
    for(std::size_t k = m_neighbor_start[c]; k < m_neighbor_start[c + 1]; ++k)
      visit(m_neighbors[k]);
  }

  // The elements of the fine surface that T maps onto it within `tolerance`
  // (as grow_region()), from a region of cells: those of the cells whose
  // neighbours are all in the region without a test, those of the other
  // cells of the region tested, and the region grown from the latter over
  // the elements (its border is then that of grow_region() on the fine
  // surface). Sorted.
  std::vector<std::size_t> resolve(const Eigen::Matrix4d& T, const std::vector<std::size_t>& cells, double tolerance) const
  {
    std::vector<char> in(number_of_faces(), 0);
    for(std::size_t c : cells)
      in[c] = 1;
    const Eigen::Matrix3d normal_map = Eigen::Matrix3d(T.topLeftCorner<3, 3>()).inverse().transpose();
    std::vector<char> state(m_fine.number_of_faces(), 0); // 0 unseen, 1 in, 2 out
    std::vector<std::size_t> region, queue;
    auto test = [&](std::size_t f) {
      if(state[f])
        return;
      state[f] = maps_onto(m_fine, T, normal_map, f, tolerance) ? 1 : 2;
      if(state[f] == 1) {
        region.push_back(f);
        queue.push_back(f);
      }
    };
    for(std::size_t c : cells) {
      bool interior = true;
      for_each_neighbor(c, [&](std::size_t d) { interior = interior && in[d]; });
      for(std::size_t k = m_start[c]; k < m_start[c + 1]; ++k) {
        const std::size_t f = m_elements[k];
        if(!interior)
          test(f);
        else if(!state[f]) {
          state[f] = 1;
          region.push_back(f);
        }
      }
    }
    for(std::size_t k = 0; k < queue.size(); ++k)
      m_fine.for_each_neighbor(queue[k], test);
    std::sort(region.begin(), region.end());
    return region;
  }

private:
  // Greedy breadth-first cells of `size` elements, in element order.
  void partition(std::size_t size)
  {
    const std::size_t n = m_fine.number_of_faces(), none = static_cast<std::size_t>(-1);
    m_cell.assign(n, none);
    m_elements.reserve(n);
    m_start.assign(1, 0);
    for(std::size_t seed = 0; seed < n; ++seed) {
      if(m_cell[seed] != none)
        continue;
      const std::size_t c = m_start.size() - 1, first = m_elements.size();
      m_cell[seed] = c;
      m_elements.push_back(seed);
      for(std::size_t k = first; k < m_elements.size() && m_elements.size() - first < size; ++k) {
        const std::size_t f = m_elements[k];
        m_fine.for_each_neighbor(f, [&](std::size_t g) {
          if(m_cell[g] == none && m_elements.size() - first < size &&
             m_fine.normal(g).dot(m_fine.normal(f)) > 0.866) {
            m_cell[g] = c;
            m_elements.push_back(g);
          }
        });
      }
      m_start.push_back(m_elements.size());
    }
  }

  void describe_cells()
  {
    const std::size_t n = number_of_faces();
    m_centroids.resize(n);
    m_normals.resize(n);
    m_areas.assign(n, 0.);
    for(std::size_t c = 0; c < n; ++c) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
      for(std::size_t k = m_start[c]; k < m_start[c + 1]; ++k) {
        const std::size_t f = m_elements[k];
        const double a = m_fine.area(f);
        m_areas[c] += a;
        mean += a * m_fine.centroid(f);
        normal += a * m_fine.normal(f);
      }
      const std::size_t first = m_elements[m_start[c]];
      mean = m_areas[c] > 0 ? Eigen::Vector3d(mean / m_areas[c]) : m_fine.centroid(first);
      std::size_t nearest = first;
      for(std::size_t k = m_start[c]; k < m_start[c + 1]; ++k)
        if((m_fine.centroid(m_elements[k]) - mean).squaredNorm() < (m_fine.centroid(nearest) - mean).squaredNorm())
          nearest = m_elements[k];
      m_centroids[c] = m_fine.centroid(nearest);
      m_normals[c] = normal.norm() > 0 ? Eigen::Vector3d(normal.normalized()) : m_fine.normal(first);
    }
  }

  // adjacency of the cells, from that of their elements (compressed rows)
  void connect_cells()
  {
    const std::size_t n = number_of_faces();
    m_neighbor_start.assign(1, 0);
    std::vector<std::size_t> row;
    for(std::size_t c = 0; c < n; ++c) {
      row.clear();
      for(std::size_t k = m_start[c]; k < m_start[c + 1]; ++k)
        m_fine.for_each_neighbor(m_elements[k], [&](std::size_t g) {
          if(m_cell[g] != c)
            row.push_back(m_cell[g]);
        });
      std::sort(row.begin(), row.end());
      row.erase(std::unique(row.begin(), row.end()), row.end());
      m_neighbors.insert(m_neighbors.end(), row.begin(), row.end());
      m_neighbor_start.push_back(m_neighbors.size());
    }
  }

  const Surface& m_fine;
  std::vector<std::size_t> m_cell;     // of each element
  std::vector<std::size_t> m_elements; // of the cells, cell after cell
  std::vector<std::size_t> m_start;    // of each cell in m_elements, and the end
  std::vector<std::size_t> m_neighbors, m_neighbor_start;
  std::vector<Eigen::Vector3d> m_centroids, m_normals;
  std::vector<double> m_areas;
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_CELLS_H
