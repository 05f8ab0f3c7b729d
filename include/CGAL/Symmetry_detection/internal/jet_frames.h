// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_JET_FRAMES_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_JET_FRAMES_H

// The part of sampling that meshes and point sets share: the sampling
// parameters, and the Monge jet fit of each drawn sample on its nearest
// support points, with the checks CGAL skips under NDEBUG, and the pruning.

#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/parameters.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

typedef CGAL::Simple_cartesian<double> Jet_kernel;
typedef Jet_kernel::Point_3 Jet_point;
typedef CGAL::Orthogonal_k_neighbor_search<CGAL::Search_traits_3<Jet_kernel> > Jet_search;
typedef Jet_search::Tree Jet_tree;

inline Jet_point to_jet_point(const Eigen::Vector3d& p) { return Jet_point(p.x(), p.y(), p.z()); }

struct Sampling_parameters
{
  std::size_t n_samples, n_neighbors, degree_fitting, degree_monge;
  unsigned int seed;
  double umbilic_ratio, flatness;

  template <class NamedParameters>
  explicit Sampling_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    n_samples = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_samples), parameters::defaults::number_of_samples);
    seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
    n_neighbors = choose_parameter(get_parameter(np, internal_np::number_of_neighbors), parameters::defaults::number_of_neighbors);
    degree_fitting = choose_parameter(get_parameter(np, CGAL::internal_np::degree_fitting), 2);
    degree_monge = choose_parameter(get_parameter(np, CGAL::internal_np::degree_monge), 2);
    umbilic_ratio = choose_parameter(get_parameter(np, internal_np::umbilic_ratio), parameters::defaults::umbilic_ratio);
    flatness = choose_parameter(get_parameter(np, internal_np::flatness_threshold), parameters::defaults::flatness_threshold);
    if(n_samples == 0)
      throw std::invalid_argument("sample_surface: number_of_samples must be positive");
    if(degree_monge < 1 || degree_fitting < degree_monge || degree_fitting > 4)
      throw std::invalid_argument("sample_surface: need 1 <= degree_monge <= degree_fitting <= 4");
    if(n_neighbors < min_points() + 1)
      throw std::invalid_argument("sample_surface: number_of_neighbors is too small for the jet degree");
    if(!(umbilic_ratio > 0 && umbilic_ratio <= 1) || !(flatness >= 0))
      throw std::invalid_argument("sample_surface: umbilic_ratio must be in (0, 1], flatness_threshold >= 0");
  }
  std::size_t min_points() const { return (degree_fitting + 1) * (degree_fitting + 2) / 2; }
  // support points for the jet fits: k nearest of them cover a disk whose
  // radius is proportional to sqrt(area / count), whatever the input's density
  std::size_t support_size() const { return (std::max<std::size_t>)(30000, 8 * n_samples); }
};

// Fits a jet at each drawn sample on its nearest support points, orients it
// like `orientation[i]` (the input's normal there), and keeps the samples
// that are neither flat, umbilic nor degenerate in `result` (whose scale
// must be set), in drawing order.
template <class ConcurrencyTag>
void fit_frames(std::vector<Sample>& drawn, const std::vector<Eigen::Vector3d>& orientation, const Jet_tree& tree,
                const Sampling_parameters& p, Sample_set& result)
{
  enum Status { KEPT, UMBILIC, FLAT, DEGENERATE };
  std::vector<int> status(drawn.size(), DEGENERATE);
  std::vector<std::size_t> indices(drawn.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  typedef CGAL::Monge_via_jet_fitting<Jet_kernel> Monge_fitting;
  CGAL::for_each<ConcurrencyTag>(indices, [&](std::size_t i) {
    Sample& s = drawn[i];
    const Jet_point query = to_jet_point(s.point);
    std::vector<Jet_point> points;
    points.reserve(p.n_neighbors + 1);
    points.push_back(query); // the fitting origin must come first
    Jet_search search(tree, query, static_cast<unsigned int>(p.n_neighbors));
    for(const auto& neighbor : search)
      if(neighbor.second > 0)
        points.push_back(neighbor.first);
    if(points.size() < p.min_points() + 1 || !(orientation[i].squaredNorm() > 0))
      return true;
    Monge_fitting fitting;
    typename Monge_fitting::Monge_form form = fitting(points.begin(), points.end(), p.degree_fitting, p.degree_monge);
    const double condition = fitting.condition_number();
    if(!std::isfinite(condition) || condition > 1e12)
      return true;
    const Eigen::Vector3d& fn = orientation[i];
    form.comply_wrt_given_normal(Jet_kernel::Vector_3(fn.x(), fn.y(), fn.z()));
    auto to_eigen = [](const Jet_kernel::Vector_3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
    s.normal = to_eigen(form.normal_direction());
    s.d_max = to_eigen(form.maximal_principal_direction());
    s.d_min = to_eigen(form.minimal_principal_direction());
    s.k_max = form.principal_curvatures(0);
    s.k_min = form.principal_curvatures(1);
    if(!(std::isfinite(s.k_max) && std::isfinite(s.k_min) && s.normal.allFinite() && s.d_max.allFinite()))
      return true;
    const double big = (std::max)(std::abs(s.k_max), std::abs(s.k_min));
    const double small = (std::min)(std::abs(s.k_max), std::abs(s.k_min));
    if(big * result.scale < p.flatness)
      status[i] = FLAT;
    else if(small > p.umbilic_ratio * big)
      status[i] = UMBILIC;
    else
      status[i] = KEPT;
    return true;
  });
  for(std::size_t i = 0; i < drawn.size(); ++i) {
    switch(status[i]) {
    case KEPT: result.samples.push_back(drawn[i]); break;
    case UMBILIC: ++result.pruned_umbilic; break;
    case FLAT: ++result.pruned_flat; break;
    default: ++result.pruned_degenerate;
    }
  }
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_JET_FRAMES_H
