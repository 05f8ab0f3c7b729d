// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_COMPONENTS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_COMPONENTS_H

#include <CGAL/Symmetry_detection/internal/extract_symmetry.h>

#include <Eigen/Core>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

/// \cond SKIP_IN_MANUAL

// The connected components of a surface's elements, through the neighbours
// that region growing follows (`for_each_neighbor()`, taken both ways: a
// point set's nearest neighbours are not mutual): the parts of a CAD model
// made of separate patches, the copies of a scene, the pieces of a scan.
// Components are numbered in order of their first element, and list their
// elements in increasing order.
class Surface_components
{
public:
  template <class Surface>
  explicit Surface_components(const Surface& surface)
  {
    const std::size_t n = surface.number_of_faces();
    boost::disjoint_sets_with_storage<> sets(n);
    for(std::size_t f = 0; f < n; ++f)
      surface.for_each_neighbor(f, [&](std::size_t g) { sets.union_set(f, g); });
    m_component.assign(n, 0);
    std::vector<std::size_t> number(n, none);
    for(std::size_t f = 0; f < n; ++f) {
      std::size_t& c = number[sets.find_set(f)];
      if(c == none) {
        c = m_elements.size();
        m_elements.emplace_back();
      }
      m_component[f] = c;
      m_elements[c].push_back(f);
    }
  }

  std::size_t size() const { return m_elements.size(); }
  std::size_t component(std::size_t element) const { return m_component[element]; }
  const std::vector<std::size_t>& elements(std::size_t c) const { return m_elements[c]; }

private:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> m_component;
  std::vector<std::vector<std::size_t> > m_elements;
};

// Adds to `region` (grown from seeds, sorted) the elements that T maps onto
// the surface (`maps_onto()`) in each component that the region does not
// reach, when they are at least half of its area: growing follows the
// surface's connections, so the separate patches of a CAD model that no vote
// landed on (CGAL's boeing.off, 122 of them, whose mirror plane then mapped
// 85% of the area, at the global threshold, all of it mapping) stayed out;
// a component must map as a whole, so that a few elements that happen to
// land on the surface do not join. Each component is first tested on at most 8 of its elements, evenly
// strided, of which half must map: the components of other copies, which T
// moves off the surface, cost a few tests each.
template <class Surface>
void add_unreached_components(const Surface& surface, const Surface_components& components, const Eigen::Matrix4d& T,
                              std::vector<std::size_t>& region, double tolerance)
{
  if(components.size() < 2 || region.empty())
    return;
  std::vector<char> reached(components.size(), 0);
  for(std::size_t f : region)
    reached[components.component(f)] = 1;
  const Eigen::Matrix3d normal_map = Eigen::Matrix3d(T.topLeftCorner<3, 3>()).inverse().transpose();
  auto maps = [&](std::size_t f) { return maps_onto(surface, T, normal_map, f, tolerance); };
  const std::size_t before = region.size();
  for(std::size_t c = 0; c < components.size(); ++c) {
    if(reached[c])
      continue;
    const std::vector<std::size_t>& elements = components.elements(c);
    const std::size_t stride = (std::max<std::size_t>)(1, elements.size() / 8);
    std::size_t tested = 0, mapped = 0;
    for(std::size_t k = 0; k < elements.size(); k += stride, ++tested)
      mapped += maps(elements[k]) ? 1 : 0;
    if(2 * mapped < tested)
      continue;
    std::vector<std::size_t> joining;
    double area = 0, joining_area = 0;
    for(std::size_t f : elements) {
      area += surface.area(f);
      if(maps(f)) {
        joining.push_back(f);
        joining_area += surface.area(f);
      }
    }
    if(2. * joining_area >= area)
      region.insert(region.end(), joining.begin(), joining.end());
  }
  if(region.size() > before)
    std::sort(region.begin(), region.end());
}

/// \endcond

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_SURFACE_COMPONENTS_H
