// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_COMPONENT_DENSITY_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_COMPONENT_DENSITY_H

#include <CGAL/Symmetry_detection/internal/corner_positions.h>

#include <Eigen/Core>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

/// \cond SKIP_IN_MANUAL

// The largest factor by which a component's sampling density is raised for
// its area alone: the scale ratio between copies that the area compensates.
constexpr double maximum_density_boost = 4.;

// The connected components of a set of triangles, two triangles being
// connected when they share a vertex position (so that a triangle soup, an
// STL file, is as connected as the surface it describes). Returns a
// component index per triangle, numbered in order of first triangle.
inline std::vector<std::size_t> triangle_components(const Corner_positions& positions)
{
  const std::size_t n = positions.id.size() / 3;
  boost::disjoint_sets_with_storage<> sets(n);
  for(std::size_t i = 0; i < positions.size(); ++i)
    for(std::size_t r = positions.start[i] + 1; r < positions.start[i + 1]; ++r)
      sets.union_set(positions.corner[r] / 3, positions.corner[r - 1] / 3);
  std::vector<std::size_t> component(n), number(n, n);
  std::size_t count = 0;
  for(std::size_t t = 0; t < n; ++t) {
    const std::size_t root = sets.find_set(t);
    if(number[root] == n)
      number[root] = count++;
    component[t] = number[root];
  }
  return component;
}

// Each component's sampling density, relative to uniform in area, from its
// area and its number of triangles (see triangle_densities()).
inline std::vector<double> component_densities(const std::vector<double>& area, const std::vector<double>& triangles)
{
  const std::size_t n = area.size();
  std::vector<double> density(n, 1.);
  if(n == 0)
    return density;
  const std::size_t largest = static_cast<std::size_t>(std::max_element(area.begin(), area.end()) - area.begin());
  const double a_max = area[largest], fineness_max = triangles[largest] / a_max;
  // the samples that the tessellation adds, as area times added density
  std::vector<double> added(n, 0.);
  double total_added = 0.;
  for(std::size_t c = 0; c < n; ++c) {
    if(!(area[c] > 0))
      continue;
    density[c] = (std::min)(maximum_density_boost, std::sqrt(a_max / area[c]));
    const double by_triangles = (std::min)(a_max / area[c], triangles[c] / area[c] / fineness_max);
    if(by_triangles > density[c]) {
      added[c] = (by_triangles - density[c]) * area[c];
      total_added += added[c];
    }
  }
  // together at most the largest component's samples
  const double share = total_added > a_max ? a_max / total_added : 1.;
  for(std::size_t c = 0; c < n; ++c)
    if(added[c] > 0)
      density[c] += share * added[c] / area[c];
  return density;
}

// The sampling density of each triangle, relative to uniform in area.
// - A component of area A gets sqrt(A_max / A), at most
//   maximum_density_boost (A_max the largest component's): a copy at half
//   the size gets half, not a quarter, of the samples of the original, and
//   votes between copies of different sizes do not starve; debris and
//   fragments gain at most the boost; copies of one size are sampled as
//   before.
// - A component tessellated more finely than the largest one (a copy of a
//   mesh scaled down keeps its triangles) gets the density of its
//   triangles, up to as many samples as the largest one: its votes are then
//   as accurate, relative to its size, as the original's. A copy 13 times
//   smaller than another had 29 samples for the other's 1,617, too few for
//   any vote to land near a true one.
// - What the triangles add takes together at most as many samples as the
//   largest component gets, so that small finely tessellated parts (the
//   screws of a CAD assembly) leave it at least half of theirs.
inline std::vector<double> triangle_densities(const std::vector<std::size_t>& component, const std::vector<double>& areas)
{
  std::size_t n_components = 0;
  for(std::size_t c : component)
    n_components = (std::max)(n_components, c + 1);
  std::vector<double> component_area(n_components, 0.), triangles(n_components, 0.);
  for(std::size_t t = 0; t < component.size(); ++t) {
    component_area[component[t]] += areas[t];
    triangles[component[t]] += 1.;
  }
  const std::vector<double> density = component_densities(component_area, triangles);
  std::vector<double> result(component.size());
  for(std::size_t t = 0; t < component.size(); ++t)
    result[t] = density[component[t]];
  return result;
}

/// \endcond

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_COMPONENT_DENSITY_H
