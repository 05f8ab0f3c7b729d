// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_JET_FRAMES_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_JET_FRAMES_H

// The part of sampling that meshes and point sets share: the sampling
// parameters, and the Monge jet fit of each drawn sample on its nearest
// support points, with the checks CGAL skips under NDEBUG, and the pruning.

#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/internal/progress.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
  double umbilic_ratio, flatness, sharp_angle;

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
    sharp_angle = choose_parameter(get_parameter(np, internal_np::sharp_angle), parameters::defaults::sharp_angle);
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(n_samples > 0, "sample_surface: number_of_samples must be positive");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(degree_monge >= 1 && degree_monge <= degree_fitting && degree_fitting <= 4,
        "sample_surface: need 1 <= degree_monge <= degree_fitting <= 4");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(n_neighbors >= min_points() + 1,
        "sample_surface: number_of_neighbors is too small for the jet degree");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(umbilic_ratio > 0 && umbilic_ratio <= 1 && flatness >= 0,
        "sample_surface: umbilic_ratio must be in (0, 1], flatness_threshold >= 0");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(sharp_angle > 0 && sharp_angle < 180,
        "sample_surface: sharp_angle must be in (0, 180) degrees");
  }
  std::size_t min_points() const { return (degree_fitting + 1) * (degree_fitting + 2) / 2; }
  // support points for the jet fits: k nearest of them cover a disk whose
  // radius is proportional to sqrt(area / count), whatever the input's density
  std::size_t support_size() const { return (std::max<std::size_t>)(30000, 8 * n_samples); }
};

// The jet fit at one sample on its `n` nearest support points: the frame
// and curvatures (oriented like `orientation`, the input's normal there), the
// RMS residual of the neighbours to the fitted quadric and the squared radius
// of the neighbourhood, or `ok == false` when the fit is degenerate.
struct Jet_fit
{
  Sample sample;
  double residual = 0, radius2 = 0;
  std::size_t n = 0;
  bool ok = false;

  // the standard error of a curvature fitted on n points uniform in a disk
  // of radius r with noise `residual` along the normal: 8 residual / (r^2 sqrt(n))
  double curvature_error() const { return 8. * residual / (radius2 * std::sqrt(double(n))); }
};

// A fit's residual, 0 when it is within the rounding of coordinates of
// magnitude `magnitude` (1e-12 of them): an exactly planar part fits with a
// residual of about 1e-17 of its coordinates, and comparing such residuals
// (is one a quarter, a half larger?) is a coin flip that the input's
// placement decides. A cube took 64 or 256 points per fit, and 483 or 887
// samples, depending on where it was.
inline double exact_if_rounding(double residual, double magnitude)
{
  return residual <= 1e-12 * magnitude ? 0. : residual;
}

inline Jet_fit fit_jet(const Sample& drawn, const Eigen::Vector3d& orientation, const Jet_tree& tree, std::size_t n,
                       const Sampling_parameters& p)
{
  typedef CGAL::Monge_via_jet_fitting<Jet_kernel> Monge_fitting;
  Jet_fit fit;
  fit.sample = drawn;
  Sample& s = fit.sample;
  const Jet_point query = to_jet_point(s.point);
  std::vector<Jet_point> points;
  points.reserve(n + 1);
  points.push_back(query); // the fitting origin must come first
  Jet_search search(tree, query, static_cast<unsigned int>(n));
  for(const auto& neighbor : search)
    if(neighbor.second > 0) {
      points.push_back(neighbor.first);
      fit.radius2 = (std::max)(fit.radius2, neighbor.second);
    }
  fit.n = points.size();
  if(points.size() < p.min_points() + 1 || !(orientation.squaredNorm() > 0))
    return fit;
  Monge_fitting fitting;
  typename Monge_fitting::Monge_form form = fitting(points.begin(), points.end(), p.degree_fitting, p.degree_monge);
  const double condition = fitting.condition_number();
  if(!std::isfinite(condition) || condition > 1e12)
    return fit;
  form.comply_wrt_given_normal(Jet_kernel::Vector_3(orientation.x(), orientation.y(), orientation.z()));
  auto to_eigen = [](const Jet_kernel::Vector_3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
  s.normal = to_eigen(form.normal_direction());
  s.d_max = to_eigen(form.maximal_principal_direction());
  s.d_min = to_eigen(form.minimal_principal_direction());
  s.k_max = form.principal_curvatures(0);
  s.k_min = form.principal_curvatures(1);
  if(!(std::isfinite(s.k_max) && std::isfinite(s.k_min) && s.normal.allFinite() && s.d_max.allFinite()))
    return fit;
  // residual to z = (k_max x^2 + k_min y^2) / 2 in the Monge frame, with the
  // least-squares correction for the coefficients the fit absorbed
  const Jet_point& o = form.origin();
  const Eigen::Vector3d origin(o.x(), o.y(), o.z());
  double sum = 0;
  for(const Jet_point& q : points) {
    const Eigen::Vector3d v = Eigen::Vector3d(q.x(), q.y(), q.z()) - origin;
    const double x = v.dot(s.d_max), y = v.dot(s.d_min);
    sum += std::pow(v.dot(s.normal) - 0.5 * (s.k_max * x * x + s.k_min * y * y), 2);
  }
  const double dof = (std::max)(1., double(points.size()) - double(p.min_points()));
  fit.residual = exact_if_rounding(std::sqrt(sum / dof), s.point.cwiseAbs().maxCoeff() + std::sqrt(fit.radius2));
  fit.ok = true;
  return fit;
}

// The median of v (the upper one of an even count), 0 if v is empty.
inline double median_of(std::vector<double> v)
{
  if(v.empty())
    return 0.;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The noise a fit shows: its residual on n points if that grows by less than
// a quarter on 2n (noise-dominated), else 0 (the shape's departure).
inline double noise_of_fits(double residual_n, double residual_2n)
{
  return residual_2n <= 1.25 * residual_n ? residual_n : 0.;
}

// The noise of the surface and the neighbourhood that withstands it.
//
// The residual of a jet fit is noise plus the shape's departure from a
// quadric, which grows with the neighbourhood (as r^3 on a smooth part, as r
// across a crease), whereas noise does not: a sample whose residual grows by
// less than a quarter from n to 2n points is noise-dominated and its residual
// on n points is its noise, another one's noise is taken as 0 (its residual
// is the shape's). The level is the median over (at most 256 evenly strided)
// drawn samples, so a clean surface with creases has none, or a mesh's
// `least_level` if that is larger (the noise that `vertex_noise()` measures
// at the input's vertices or points, scaled to the samples).
//
// Noise makes the curvatures of a small fit meaningless, so the
// neighbourhood doubles (from `number_of_neighbors`, to at most 1024 points
// and 1/32 of the support) while the median curvature error of a fit,
// relative to its curvature, exceeds 5%, and the median residual stays that
// of noise: one that grows by half over a doubling is the shape departing
// from a quadric (a tooth, a crease), which a larger fit would blur, and
// one of 0 is an exact surface (see exact_if_rounding()).
//
// Points that fill a volume are no surface, and their spread is no noise:
// their residuals grow like the radius, as across a crease, but by 2^(1/3)
// over a doubling, on which the quarter above is a coin flip. Where no level
// measured has a median residual below 0.3 of its median radius (a volume's
// are about 0.35, the quadric absorbing some of a ball's r/sqrt(5); a noisy
// surface's fall with the neighbourhood, below 0.2 for the test scenes with
// two mean edges of noise), the level is 0, `least_level` too.
// All of it is a function of the surface, not of its placement or scale.
// The fits are independent: parallel when `ConcurrencyTag` asks.
template <class ConcurrencyTag>
Sample_set::Noise measure_noise(const std::vector<Sample>& drawn, const std::vector<Eigen::Vector3d>& orientation,
                                const Jet_tree& tree, std::size_t support_size, const Sampling_parameters& p,
                                double scale, double least_level = 0., Progress* progress = nullptr)
{
  std::vector<std::size_t> subset;
  for(std::size_t i = 0; i < drawn.size(); i += (std::max<std::size_t>)(1, drawn.size() / 256))
    subset.push_back(i);
  auto median = median_of;
  struct Level
  {
    std::size_t n;
    std::vector<double> residuals; // per subset sample, NaN where the fit failed
    double residual, curvature_error, relative;
    bool ok;
  };
  double least_spread = std::numeric_limits<double>::infinity(); // of all levels' median residual / radius
  auto measure = [&](std::size_t n) {
    Level level{n, std::vector<double>(subset.size(), std::nan("")), 0., 0., 0., false};
    std::vector<double> relative, residual, error;
    std::vector<Jet_fit> fits(subset.size());
    std::vector<std::size_t> slots(subset.size());
    std::iota(slots.begin(), slots.end(), std::size_t(0));
    CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t k) {
      if(progress && !(*progress)(0.2))
        return false;
      fits[k] = fit_jet(drawn[subset[k]], orientation[subset[k]], tree, n, p);
      return true;
    });
    for(std::size_t k = 0; k < subset.size(); ++k) {
      const Jet_fit& fit = fits[k];
      if(!fit.ok)
        continue;
      residual.push_back(level.residuals[k] = fit.residual);
      const double curvature = std::hypot(fit.sample.k_max, fit.sample.k_min);
      if(curvature * scale >= p.flatness) {
        relative.push_back(fit.curvature_error() / curvature);
        error.push_back(fit.curvature_error());
      }
    }
    if(residual.empty())
      return level;
    level.residual = median(residual);
    std::vector<double> radii2;
    for(const Jet_fit& fit : fits)
      if(fit.ok)
        radii2.push_back(fit.radius2);
    const double radius = std::sqrt(median(radii2));
    if(radius > 0)
      least_spread = (std::min)(least_spread, level.residual / radius);
    level.ok = !relative.empty();
    if(level.ok) {
      level.curvature_error = median(error);
      level.relative = median(relative);
    }
    return level;
  };
  const std::size_t largest = (std::min<std::size_t>)(1024, support_size / 32);
  Level level = measure(p.n_neighbors);
  Level next = measure(2 * p.n_neighbors);
  Sample_set::Noise noise;
  std::vector<double> sample_noise;
  for(std::size_t k = 0; k < subset.size(); ++k)
    if(!std::isnan(level.residuals[k]) && !std::isnan(next.residuals[k]))
      sample_noise.push_back(noise_of_fits(level.residuals[k], next.residuals[k]));
  noise.level = median(sample_noise);
  noise.level = (std::max)(noise.level, least_level);
  // the part of a fit's curvature error that is noise (the rest is the
  // shape's, the same on symmetric parts)
  auto curvature_noise = [&](const Level& l) {
    return l.residual > 0 ? l.curvature_error * (std::min)(1., noise.level / l.residual) : 0.;
  };
  noise.number_of_neighbors = p.n_neighbors;
  noise.curvature_error = curvature_noise(level);
  // (an exact median fit, 0, has no noise to average out: flat parts of a
  // CAD model keep the smallest fits)
  while(level.ok && level.residual > 0 && level.relative > 0.05 && next.n <= largest &&
        !(progress && progress->cancelled())) {
    if(!next.ok || next.residual > 1.5 * level.residual)
      break;
    level = std::move(next);
    noise.number_of_neighbors = level.n;
    noise.curvature_error = curvature_noise(level);
    if(2 * level.n <= largest)
      next = measure(2 * level.n);
    else
      break;
  }
  if(least_spread > 0.3) { // a volume (see above)
    noise.level = 0.;
    noise.curvature_error = 0.;
  }
  return noise;
}

// The noise of a mesh's vertices: `measure_noise()`'s two-scale test on jet
// fits to the nearest vertices of each of `queries` (at most 256 of them),
// the median residual of the noise-dominated ones (0 for the others). An
// exactly tessellated surface has its vertices on the smooth shape, so its
// faceting, which points drawn on its faces see as noise, is not; and
// features (teeth, creases) that dominate the fits of a face sampling at low
// noise leave most vertices' fits noise-dominated. Only local fits count:
// on a coarse mesh (a few hundred vertices) 2n vertices span a good part of
// the shape, whose departure from a quadric then barely grows, so a fit
// whose neighbourhood's radius exceeds 20% of the scale counts as 0 (median
// radii: noisy test scenes' vertex fits 5% to 13% of it, clean coarse meshes
// of CGAL's data set 20% to 126%; none of its 138 meshes gets a noise level
// it did not have). `positions` are those of all vertices, once each (a
// triangle soup repeats them). 0 where no fit holds.
template <class ConcurrencyTag>
double vertex_noise(const std::vector<Eigen::Vector3d>& queries, const std::vector<Eigen::Vector3d>& positions,
                    const Sampling_parameters& p, double scale)
{
  const std::size_t n = p.n_neighbors;
  if(positions.size() <= 2 * n)
    return 0.;
  std::vector<Jet_point> points;
  points.reserve(positions.size());
  for(const Eigen::Vector3d& q : positions)
    points.push_back(to_jet_point(q));
  Jet_tree tree(points.begin(), points.end());
  tree.build();
  std::vector<double> noise(queries.size(), -1.); // -1: no fit
  std::vector<std::size_t> slots(queries.size());
  std::iota(slots.begin(), slots.end(), std::size_t(0));
  CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t k) {
    Sample s;
    s.point = queries[k];
    // the orientation only signs the normal, which the residual does not see
    const Jet_fit small = fit_jet(s, Eigen::Vector3d::UnitZ(), tree, n, p);
    const Jet_fit large = fit_jet(s, Eigen::Vector3d::UnitZ(), tree, 2 * n, p);
    const bool local = large.radius2 <= std::pow(0.2 * scale, 2);
    if(small.ok && large.ok)
      noise[k] = local ? noise_of_fits(small.residual, large.residual) : 0.;
    return true;
  });
  noise.erase(std::remove(noise.begin(), noise.end(), -1.), noise.end());
  return median_of(noise);
}

// Fits a jet at each drawn sample on its nearest support points (as many as
// `measure_noise()` found), orients it like `orientation[i]` (the input's
// normal there), and keeps the samples that are neither flat, umbilic nor
// degenerate in `result` (whose scale must be set), in drawing order; none
// if `progress` says the work is cancelled.
template <class ConcurrencyTag>
void fit_frames(std::vector<Sample>& drawn, const std::vector<Eigen::Vector3d>& orientation, const Jet_tree& tree,
                const Sampling_parameters& p, Sample_set& result, double least_level = 0., Progress* progress = nullptr)
{
  enum Status { KEPT, UMBILIC, FLAT, DEGENERATE };
  result.noise = measure_noise<ConcurrencyTag>(drawn, orientation, tree, result.support.size(), p, result.scale,
                                               least_level, progress);
  std::vector<int> status(drawn.size(), DEGENERATE);
  std::vector<std::size_t> indices(drawn.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  Progress none(nullptr);
  Progress::Loop fitting(progress ? *progress : none, 0.3, 0.9, drawn.size());
  CGAL::for_each<ConcurrencyTag>(indices, [&](std::size_t i) {
    if(!fitting.step())
      return false;
    const Jet_fit fit = fit_jet(drawn[i], orientation[i], tree, result.noise.number_of_neighbors, p);
    if(!fit.ok)
      return true;
    const Sample& s = drawn[i] = fit.sample;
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
  if(progress && progress->cancelled())
    return;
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
