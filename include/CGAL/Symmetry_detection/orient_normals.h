// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_ORIENT_NORMALS_H
#define CGAL_SYMMETRY_DETECTION_ORIENT_NORMALS_H

#include <CGAL/Symmetry_detection/internal/distinct_positions.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <Eigen/Core>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The points of a range, with their normals, by position, and a k-d tree of
// them that answers with positions.
class Oriented_points
{
public:
  typedef CGAL::Simple_cartesian<double> Kernel;
  typedef Kernel::Point_3 Point;
  typedef Kernel::Vector_3 Vector;
  typedef std::tuple<Point, std::size_t> Entry;
  typedef CGAL::Search_traits_adapter<Entry, CGAL::Nth_of_tuple_property_map<0, Entry>, CGAL::Search_traits_3<Kernel> >
      Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;

  std::vector<Point> points;
  std::vector<Vector> normals;

  void build()
  {
    std::vector<Entry> entries;
    entries.reserve(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      entries.emplace_back(points[i], i);
    tree_.insert(entries.begin(), entries.end());
    tree_.build();
  }

  // the positions of the k nearest points to point i, i itself included
  template <class Output>
  void nearest(std::size_t i, unsigned int k, Output out) const
  {
    Search search(tree_, points[i], k, 0, true);
    for(const auto& neighbor : search)
      *out++ = std::get<1>(neighbor.first);
  }

private:
  typename Search::Tree tree_;
};

// Calls use(i, the k nearest points to point i) for every point, in order;
// the searches run in blocks, in parallel when `ConcurrencyTag` asks.
template <class ConcurrencyTag, class Use>
void for_each_neighborhood(const Oriented_points& set, unsigned int k, Use use)
{
  const std::size_t n = set.points.size(), block = 4096;
  std::vector<std::vector<std::size_t> > neighbors(block);
  std::vector<std::size_t> slots;
  for(std::size_t begin = 0; begin < n; begin += block) {
    const std::size_t end = (std::min)(n, begin + block);
    slots.resize(end - begin);
    std::iota(slots.begin(), slots.end(), std::size_t(0));
    CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t s) {
      neighbors[s].clear();
      set.nearest(begin + s, k, std::back_inserter(neighbors[s]));
      return true;
    });
    for(std::size_t i = begin; i < end; ++i)
      use(i, neighbors[i - begin]);
  }
}

// The connected components of the graph that joins each point to its k
// nearest neighbours (that of `CGAL::mst_orient_normals()`), numbered by
// decreasing size (ties by their first point), so the numbering does not
// depend on anything but the points' order.
template <class ConcurrencyTag>
std::vector<std::size_t> knn_components(const Oriented_points& set, unsigned int k, std::size_t& count)
{
  const std::size_t n = set.points.size();
  boost::disjoint_sets_with_storage<> sets(n);
  for_each_neighborhood<ConcurrencyTag>(set, k + 1, [&](std::size_t i, const std::vector<std::size_t>& neighbors) {
    for(std::size_t j : neighbors)
      sets.union_set(i, j);
  });
  std::vector<std::size_t> root(n), size(n, 0), first(n, n);
  for(std::size_t i = 0; i < n; ++i) {
    root[i] = sets.find_set(i);
    ++size[root[i]];
    first[root[i]] = (std::min)(first[root[i]], i);
  }
  std::vector<std::size_t> roots;
  for(std::size_t i = 0; i < n; ++i)
    if(root[i] == i)
      roots.push_back(i);
  std::sort(roots.begin(), roots.end(), [&](std::size_t a, std::size_t b) {
    return size[a] != size[b] ? size[a] > size[b] : first[a] < first[b];
  });
  std::vector<std::size_t> number(n);
  for(std::size_t c = 0; c < roots.size(); ++c)
    number[roots[c]] = c;
  std::vector<std::size_t> component(n);
  for(std::size_t i = 0; i < n; ++i)
    component[i] = number[root[i]];
  count = roots.size();
  return component;
}

// Orients each component on its own by `CGAL::mst_orient_normals()` (its
// highest point upward, right for a closed surface). The points it leaves
// unreached (its graph breaks distance ties otherwise than
// `knn_components()`) become a new component, oriented in turn; returns,
// per point, whether it was oriented (all, but for a failure of the MST).
inline std::vector<bool> orient_each_component(Oriented_points& set, std::vector<std::size_t>& component,
                                               std::size_t& count, unsigned int k)
{
  typedef std::tuple<Oriented_points::Point, Oriented_points::Vector, std::size_t> Item;
  std::vector<std::vector<Item> > parts(count);
  for(std::size_t i = 0; i < set.points.size(); ++i)
    parts[component[i]].emplace_back(set.points[i], set.normals[i], i);
  std::vector<bool> oriented(set.points.size(), false);
  const auto np = CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Item>())
                      .normal_map(CGAL::Nth_of_tuple_property_map<1, Item>());
  for(std::size_t c = 0; c < parts.size(); ++c) {
    std::vector<Item> part = std::move(parts[c]);
    const auto end = CGAL::mst_orient_normals(part, k, np);
    for(auto it = part.begin(); it != end; ++it) {
      set.normals[std::get<2>(*it)] = std::get<1>(*it);
      oriented[std::get<2>(*it)] = true;
    }
    if(end != part.end() && end != part.begin()) {
      for(auto it = end; it != part.end(); ++it)
        component[std::get<2>(*it)] = parts.size();
      parts.emplace_back(end, part.end());
    }
  }
  count = parts.size();
  return oriented;
}

// How the normals of each pair of components that continue each other
// agree: the sum of n_p . n_q over the pairs of oriented points p, q of
// different components within 2k nearest neighbours of each other whose
// offset lies within 30 degrees of p's tangent plane. Facing surfaces (two
// objects side by side) are offset along their normals and do not count.
template <class ConcurrencyTag>
std::map<std::pair<std::size_t, std::size_t>, double> component_contacts(const Oriented_points& set,
                                                                       const std::vector<std::size_t>& component,
                                                                       const std::vector<bool>& oriented, unsigned int k)
{
  std::map<std::pair<std::size_t, std::size_t>, double> agreement;
  for_each_neighborhood<ConcurrencyTag>(set, 2 * k + 1, [&](std::size_t i, const std::vector<std::size_t>& neighbors) {
    if(!oriented[i])
      return;
    for(std::size_t j : neighbors) {
      if(component[j] == component[i] || !oriented[j])
        continue;
      const Oriented_points::Vector offset = set.points[j] - set.points[i];
      if(std::abs(offset * set.normals[i]) > 0.5 * std::sqrt(offset.squared_length()))
        continue;
      agreement[std::minmax(component[i], component[j])] += set.normals[i] * set.normals[j];
    }
  });
  return agreement;
}

// Whether to flip each component: a maximum spanning forest of the
// components on |agreement| (the largest unreached component roots the next
// tree and keeps its orientation), each component taking the sign of its
// strongest link to the tree.
inline std::vector<bool> components_to_flip(const std::map<std::pair<std::size_t, std::size_t>, double>& agreement,
                                            std::size_t count)
{
  std::vector<std::vector<std::pair<std::size_t, double> > > links(count);
  for(const auto& link : agreement) {
    links[link.first.first].emplace_back(link.first.second, link.second);
    links[link.first.second].emplace_back(link.first.first, link.second);
  }
  std::vector<int> sign(count, 0); // 0: not reached yet
  typedef std::tuple<double, std::size_t, int> Candidate; // |agreement|, component, sign
  for(std::size_t root = 0; root < count; ++root) {
    if(sign[root] != 0)
      continue;
    std::priority_queue<Candidate> front;
    front.emplace(0., root, 1);
    while(!front.empty()) {
      const auto [strength, c, s] = front.top();
      front.pop();
      (void)strength;
      if(sign[c] != 0)
        continue;
      sign[c] = s;
      for(const auto& [d, a] : links[c])
        if(sign[d] == 0)
          front.emplace(std::abs(a), d, a >= 0 ? s : -s);
    }
  }
  std::vector<bool> flip(count);
  for(std::size_t c = 0; c < count; ++c)
    flip[c] = sign[c] < 0;
  return flip;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

orients the unoriented normals of a point set (e.g. from
`CGAL::jet_estimate_normals()`) so that `detect_symmetries()` can use them,
also when the set has several parts: a scan of several objects, or of one
object whose sampling leaves gaps.

`CGAL::mst_orient_normals()` orients only the points that the graph of the
`k` nearest neighbours connects to the highest point, so on a scene of
separate objects it orients one of them. This function orients each
connected component of that graph with `CGAL::mst_orient_normals()` (from
its own highest point, upward: outward on a closed surface), then makes the
components that continue each other agree: two components agree if, over
their points within \f$ 2k \f$ nearest neighbours of each other and offset
along the surface (within 30 degrees of the tangent plane), the normals'
dot products sum to a positive value. Components are taken in decreasing
size along the strongest such links; separate objects keep their own
orientation.

Points at one position count once (CGAL's k-d trees, built recursively,
grow a level per copy of a point): each copy of a point is oriented as the
first one, its normal turned to agree with that point's.

Like `CGAL::mst_orient_normals()`, it reorders the points so that the
oriented ones come first and returns an iterator to the first point left
unoriented (see the erase-remove idiom): normally none, since every point
is in a component.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`: the neighbour searches of the components
and of their links run in parallel (the orientation of each component by
`CGAL::mst_orient_normals()` does not); the result does not depend on it
\tparam PointRange a model of `Range` with random-access iterators, whose
value type is the key type of `point_map` and `normal_map`
\tparam NamedParameters a sequence of named parameters

\param points the points, with unit normals (their sign ignored)
\param k the number of nearest neighbours (at least 2), e.g. that of the
normal estimation
\param np `point_map` (default: `CGAL::Identity_property_map`) and
`normal_map` (required, read and written), as in `CGAL::mst_orient_normals()`

\return the first point whose normal is left unoriented
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
typename PointRange::iterator orient_normals_per_component(PointRange& points, unsigned int k,
                                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> Helper;
  static_assert(Helper::has_normal_map(), "orient_normals_per_component() needs a normal_map");
  const auto point_map = Helper::get_point_map(points, np);
  const auto normal_map = Helper::get_normal_map(points, np);
  typedef internal::Oriented_points Set;
  const std::size_t n = static_cast<std::size_t>(std::distance(points.begin(), points.end()));
  if(n == 0)
    return points.end();
  k = (std::max)(2u, k);

  // the first point at each position (see distinct_positions()): a copy
  // of a point takes the orientation of its first
  std::vector<Eigen::Vector3d> position(n), normal(n);
  std::size_t i = 0;
  for(const auto& x : points) {
    const auto& p = get(point_map, x);
    const auto& v = get(normal_map, x);
    position[i] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    normal[i++] = Eigen::Vector3d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
  }
  const std::vector<std::size_t> first = internal::first_of_equal_keys<3>(n, [&](std::size_t j) {
    return std::array<double, 3>{{position[j].x(), position[j].y(), position[j].z()}};
  });
  Set set;
  std::vector<std::size_t> slot(n);
  for(std::size_t j = 0; j < n; ++j)
    if(first[j] == j) {
      slot[j] = set.points.size();
      set.points.emplace_back(position[j].x(), position[j].y(), position[j].z());
      set.normals.emplace_back(normal[j].x(), normal[j].y(), normal[j].z());
    }
  set.build();
  std::size_t count = 0;
  std::vector<std::size_t> component = internal::knn_components<ConcurrencyTag>(set, k, count);
  const std::vector<bool> oriented_set = internal::orient_each_component(set, component, count, k);
  std::vector<bool> flip(count, false);
  if(count > 1)
    flip = internal::components_to_flip(internal::component_contacts<ConcurrencyTag>(set, component, oriented_set, k), count);
  std::vector<bool> oriented(n);
  std::vector<Set::Vector> oriented_normal(n);
  for(std::size_t j = 0; j < n; ++j) {
    const std::size_t s = slot[first[j]];
    oriented[j] = oriented_set[s];
    const Set::Vector reference = flip[component[s]] ? -set.normals[s] : set.normals[s];
    const Set::Vector own(normal[j].x(), normal[j].y(), normal[j].z());
    oriented_normal[j] = first[j] == j ? reference : own * reference < 0 ? -own : own;
  }

  // write the normals back, the oriented points first (in their order)
  typedef typename std::iterator_traits<typename PointRange::iterator>::value_type Value;
  typedef typename boost::property_traits<std::remove_const_t<decltype(normal_map)> >::value_type Normal;
  std::vector<Value> values(points.begin(), points.end());
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  const auto unoriented_begin = std::stable_partition(order.begin(), order.end(), [&](std::size_t j) { return oriented[j]; });
  auto out = points.begin();
  for(std::size_t j : order) {
    *out = values[j];
    put(normal_map, *out, Normal(oriented_normal[j].x(), oriented_normal[j].y(), oriented_normal[j].z()));
    ++out;
  }
  return points.begin() + std::distance(order.begin(), unoriented_begin);
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_ORIENT_NORMALS_H
