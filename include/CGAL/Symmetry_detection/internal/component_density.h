// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_COMPONENT_DENSITY_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_COMPONENT_DENSITY_H

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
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
inline std::vector<std::size_t> triangle_components(const std::vector<std::array<Eigen::Vector3d, 3> >& corners)
{
  const std::size_t n = corners.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  // corners sorted by position: equal positions are consecutive
  struct Corner { std::array<double, 3> position; std::size_t triangle; };
  std::vector<Corner> sorted;
  sorted.reserve(3 * n);
  for(std::size_t t = 0; t < n; ++t)
    for(const Eigen::Vector3d& p : corners[t])
      sorted.push_back({{p.x(), p.y(), p.z()}, t});
  std::sort(sorted.begin(), sorted.end(), [](const Corner& a, const Corner& b) { return a.position < b.position; });
  for(std::size_t k = 1; k < sorted.size(); ++k)
    if(sorted[k].position == sorted[k - 1].position)
      parent[find(sorted[k].triangle)] = find(sorted[k - 1].triangle);
  std::vector<std::size_t> component(n), number(n, n);
  std::size_t count = 0;
  for(std::size_t t = 0; t < n; ++t) {
    const std::size_t root = find(t);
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
