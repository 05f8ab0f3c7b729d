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

// The largest factor by which a component's sampling density is raised: the
// scale ratio between copies that the sampling compensates.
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

// The sampling density of each triangle, relative to uniform in area: a
// component of area A gets sqrt(A_max / A), at most maximum_density_boost
// (A_max the largest component's). A copy at half the size then gets half,
// not a quarter, of the samples of the original, and votes between copies of
// different sizes do not starve; debris and fragments gain at most the
// boost; copies of one size are sampled as before.
inline std::vector<double> triangle_densities(const std::vector<std::size_t>& component, const std::vector<double>& areas)
{
  std::size_t n_components = 0;
  for(std::size_t c : component)
    n_components = (std::max)(n_components, c + 1);
  std::vector<double> component_area(n_components, 0.);
  for(std::size_t t = 0; t < component.size(); ++t)
    component_area[component[t]] += areas[t];
  const double largest = n_components == 0 ? 0. : *std::max_element(component_area.begin(), component_area.end());
  std::vector<double> density(component.size(), 1.);
  for(std::size_t t = 0; t < component.size(); ++t) {
    const double a = component_area[component[t]];
    density[t] = a > 0 ? (std::min)(maximum_density_boost, std::sqrt(largest / a)) : 1.;
  }
  return density;
}

/// \endcond

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_COMPONENT_DENSITY_H
