// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_FIND_SYMMETRY_GROUP_H
#define CGAL_SYMMETRY_DETECTION_FIND_SYMMETRY_GROUP_H

#include <CGAL/Symmetry_detection/Symmetry_group.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/internal/point_group.h>
#include <CGAL/Symmetry_detection/internal/random.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>
#include <CGAL/Symmetry_detection/internal/progress.h>

#include <CGAL/for_each.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The symmetries that may belong to the point group of the whole input:
// isometries with a fixed point whose region covers `global_area` of it,
// the screws and glide reflections that slide by less than `tolerance`
// included (a slide within the tolerance is no evidence against a rotation
// or a reflection; when the kinds were read at the origin, every rotation of
// a noisy 18-tooth gear placed far from it was such a screw, and the group
// was taken from the inertia axes alone).
inline std::vector<std::size_t> global_candidates(const std::vector<Symmetry_record>& symmetries, double global_area,
                                                  double tolerance)
{
  std::vector<std::size_t> candidates;
  for(std::size_t k = 0; k < symmetries.size(); ++k) {
    const Symmetry_record& s = symmetries[k];
    const bool slight_slide = (s.kind == Symmetry_kind::screw || s.kind == Symmetry_kind::glide_reflection) &&
                              s.vector.norm() < tolerance;
    const bool point_fixing = s.kind == Symmetry_kind::rotation || s.kind == Symmetry_kind::reflection ||
                              s.kind == Symmetry_kind::rotoreflection || s.kind == Symmetry_kind::point_reflection ||
                              slight_slide;
    if(point_fixing && s.area_rel >= global_area)
      candidates.push_back(k);
  }
  return candidates;
}

// The point the candidates all fix (least squares on A c + b = c), the
// worst one dropped while one misses it by more than `tolerance`. Among the
// points of an underdetermined system (one axis, one plane), the one nearest
// to `centroid`.
inline Eigen::Vector3d common_fixed_point(const std::vector<Symmetry_record>& symmetries, std::vector<std::size_t>& candidates,
                                          double tolerance, const Eigen::Vector3d& centroid)
{
  for(;;) {
    Eigen::Matrix3d M = 1e-6 * Eigen::Matrix3d::Identity();
    Eigen::Vector3d r = 1e-6 * centroid;
    for(std::size_t k : candidates) {
      const Eigen::Matrix3d D = Eigen::Matrix3d::Identity() - symmetries[k].matrix.topLeftCorner<3, 3>();
      M += D.transpose() * D;
      r += D.transpose() * symmetries[k].matrix.topRightCorner<3, 1>();
    }
    const Eigen::Vector3d c = M.ldlt().solve(r);
    std::size_t worst = 0;
    double worst_miss = 0;
    for(std::size_t i = 0; i < candidates.size(); ++i) {
      const double miss = ((symmetries[candidates[i]].matrix * c.homogeneous()).head<3>() - c).norm();
      if(miss > worst_miss) {
        worst_miss = miss;
        worst = i;
      }
    }
    if(worst_miss <= tolerance || candidates.empty())
      return c;
    candidates.erase(candidates.begin() + worst);
  }
}

// The isometry x -> c + Q (x - c).
inline Eigen::Matrix4d about_point(const Eigen::Matrix3d& Q, const Eigen::Vector3d& c)
{
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Q;
  T.topRightCorner<3, 1>() = c - Q * c;
  return T;
}

// What the symmetry-group search works with: the surface, subsets of its
// elements (one at random in each run of a stride) and of its boundary
// edges to test transformations on, and the detection's tolerance.
template <class Surface>
struct Group_context
{
  const Surface& surface;
  std::vector<std::size_t> probes, coarse_probes, boundary_probes; // coarse: every 8th probe
  double probe_area = 0, coarse_probe_area = 0, boundary_probe_length = 0;
  double tolerance, global_area;
  // Under noise that sets the tolerance, the detection keeps a mode only
  // when its error is within 1.4 times the lowest (the noise floor: see
  // extract_symmetries()); an element of the group is held to the same
  // limit (a noisy egg-shaped gear maps 99.5% of itself across its
  // equator, at 2.8 times the floor). Infinite on a clean input.
  double error_limit = std::numeric_limits<double>::infinity();
  bool has_error_limit() const { return error_limit < std::numeric_limits<double>::infinity(); }
  // The `callback` of the search, asked at each test or measure of a
  // transformation (holds(), mapped_area_ratio(), mapping_error()), the
  // unit of its work, and at each face of a composed element's region:
  // once it has refused, every test fails at once and the search ends in a
  // few milliseconds (its result unused). Asked in holds() alone, it waited
  // up to 0.65 s on pinion.off, while the candidates' scores were taken.
  Progress* progress = nullptr;
  bool go_on() const { return progress == nullptr || (*progress)(0.); }

  // `scale`: the input's length scale (`Detection_statistics::scale`);
  // `seed`: of the probes' choice
  Group_context(const Surface& s, double tol, double area, double scale, unsigned int seed)
    : surface(s), tolerance(tol), global_area(area)
  {
    // one face drawn at random from each run of `stride` (seeded): a face
    // every `stride` would fall on a few columns of a structured mesh (a
    // ring of 8 blobs of 288 triangles a row: 9 of them, where a mirror
    // mapped 85% of the probes and 61% of the surface)
    const std::size_t n = surface.number_of_faces(), stride = (std::max<std::size_t>)(1, n / 2000);
    Random_generator random(seed);
    for(std::size_t start = 0; start < n; start += stride) {
      const std::size_t f = start + static_cast<std::size_t>(random.index((std::min)(stride, n - start)));
      probes.push_back(f);
      probe_area += surface.area(f);
    }
    for(std::size_t k = 0; k < probes.size(); k += 8) {
      coarse_probes.push_back(probes[k]);
      coarse_probe_area += surface.area(probes[k]);
    }
    // The boundary is tested where it is part of the shape (its length times
    // the scale at least a quarter of the area: a sheet has 1.4 to 1.6, an
    // open box 0.5), not where it is a few holes in a closed scan (a hole of
    // a tenth of a sphere's radius: 0.05), which need not be symmetric.
    const Surface_boundary& boundary = surface.boundary();
    if(boundary.total_length() * scale < 0.25 * surface.total_area())
      return;
    for(std::size_t e = 0; e < boundary.size(); e += (std::max<std::size_t>)(1, boundary.size() / 2000)) {
      boundary_probes.push_back(e);
      boundary_probe_length += boundary.length(e);
    }
  }

  // Only a surface with a boundary can map onto itself with its orientation
  // reversed (a flat sheet turned over: its front onto its back); a closed
  // one keeps its outside out.
  bool may_reverse() const { return !boundary_probes.empty(); }

  // the fraction of the probes' area that T maps onto the surface, with the
  // orientation kept, or reversed (`reverse`)
  double mapped_area_ratio(const Eigen::Matrix4d& T, bool reverse) const
  {
    if(!go_on())
      return 0.;
    const Eigen::Matrix3d normal_map = normals_under(T, reverse);
    double mapped = 0;
    for(std::size_t f : probes)
      mapped += maps_onto(surface, T, normal_map, f, tolerance) ? surface.area(f) : 0.;
    return probe_area > 0 ? mapped / probe_area : 0.;
  }

  // the larger of the two
  double mapped_area_ratio(const Eigen::Matrix4d& T) const
  {
    const double kept = mapped_area_ratio(T, false);
    return may_reverse() ? (std::max)(kept, mapped_area_ratio(T, true)) : kept;
  }

  // Whether T is a symmetry of the whole surface: it maps at least
  // `global_area` of the probes' area onto the surface (orientation kept or
  // reversed) and half of the boundary's length onto the boundary (a
  // near-symmetry of a sheet maps almost none of it, while a true symmetry
  // of a real part may map less than the area: the blade of CGAL's data
  // set, 60%, its rim being tessellated unevenly), within the error limit.
  // Each test stops as soon as it cannot pass: most candidates of a search
  // fail early, and the coarse probes are tested first, less demanding (by
  // 10 points of area, 4 standard deviations of their share at 85% for 2000
  // probes, and by 25% of error, over which their mean spreads by a few
  // percent), which rejects most at an eighth of the cost.
  bool holds(const Eigen::Matrix4d& T) const
  {
    if(!go_on())
      return false;
    const bool limited = has_error_limit();
    if(limited && !mean_error_at_most(T, 1.25 * error_limit, coarse_probes))
      return false;
    // The boundary first: a near-symmetry of a sheet maps most of its area
    // and little of its boundary. Most of the 3600 directions that
    // search_circle() tests in the plane of CGAL's plane.off (a square of
    // 1600 faces) pass the area test: its group took 3.2 s, 0.2 s so.
    if(!maps_boundary_at_least(T, 0.5))
      return false;
    auto maps_area = [&](bool reverse) {
      return maps_area_at_least(T, global_area - 0.1, reverse, coarse_probes, coarse_probe_area) &&
             maps_area_at_least(T, global_area, reverse, probes, probe_area);
    };
    return (maps_area(false) || (may_reverse() && maps_area(true))) &&
           (!limited || mean_error_at_most(T, error_limit, probes));
  }

  // whether the mean of `capped_error()` over `among` is at most `limit`
  bool mean_error_at_most(const Eigen::Matrix4d& T, double limit, const std::vector<std::size_t>& among) const
  {
    const double budget = limit * static_cast<double>(among.size());
    double sum = 0;
    for(std::size_t f : among)
      if((sum += capped_error(T, f)) > budget)
        return false;
    return !among.empty();
  }

  // the distance from face f's centroid mapped by T to the surface, capped at the tolerance
  double capped_error(const Eigen::Matrix4d& T, std::size_t f) const
  {
    const Eigen::Vector3d q = (T * surface.centroid(f).homogeneous()).template head<3>();
    return surface.beyond(q, tolerance) ? tolerance : (std::min)(tolerance, surface.near_face(q, tolerance).first);
  }

  // the mean distance from the probes mapped by T to the surface, each
  // capped at the tolerance: which of two transformations that map as much
  // of the surface is the more precise
  double mapping_error(const Eigen::Matrix4d& T) const
  {
    if(!go_on())
      return tolerance;
    double sum = 0;
    for(std::size_t f : probes)
      sum += capped_error(T, f);
    return probes.empty() ? tolerance : sum / static_cast<double>(probes.size());
  }

  // whether the orientation that T maps more of the surface with is the reversed one
  bool reverses(const Eigen::Matrix4d& T) const
  {
    return may_reverse() && mapped_area_ratio(T, true) > mapped_area_ratio(T, false);
  }

  // how normals map under T: by L^-T, negated when the orientation is reversed
  Eigen::Matrix3d normals_under(const Eigen::Matrix4d& T, bool reverse) const
  {
    const Eigen::Matrix3d normal_map = Eigen::Matrix3d(T.topLeftCorner<3, 3>()).inverse().transpose();
    return reverse ? Eigen::Matrix3d(-normal_map) : normal_map;
  }

  bool maps_area_at_least(const Eigen::Matrix4d& T, double ratio, bool reverse, const std::vector<std::size_t>& among,
                          double among_area) const
  {
    const Eigen::Matrix3d normal_map = normals_under(T, reverse);
    double missed = 0;
    for(std::size_t f : among)
      if(!maps_onto(surface, T, normal_map, f, tolerance) && (missed += surface.area(f)) > (1 - ratio) * among_area)
        return false;
    return among_area > 0;
  }

  bool maps_boundary_at_least(const Eigen::Matrix4d& T, double ratio) const
  {
    const Surface_boundary& boundary = surface.boundary();
    double missed = 0;
    for(std::size_t e : boundary_probes) {
      const Eigen::Vector3d q = (T * boundary.midpoint(e).homogeneous()).template head<3>();
      if(boundary.distance(q) > tolerance && (missed += boundary.length(e)) > (1 - ratio) * boundary_probe_length)
        return false;
    }
    return true;
  }

  Eigen::Vector3d area_centroid() const
  {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(std::size_t f = 0; f < surface.number_of_faces(); ++f)
      c += surface.area(f) * surface.centroid(f);
    return c / surface.total_area();
  }
};

// The index of the symmetry that is T (or its inverse, `inverse`), or
// `symmetries.size()`: of the same kind (T classified at `center`), and the
// same within twice the tolerance on average over the probes, as the
// detection merges duplicates; `apart`: that average.
template <class Surface>
std::size_t matching_symmetry(const Group_context<Surface>& context, const std::vector<Symmetry_record>& symmetries,
                              const Eigen::Matrix4d& T, double scale, const Eigen::Vector3d& center,
                              bool& inverse, double& apart)
{
  const Eigen::Matrix4d T_inv = T.inverse();
  Symmetry_record kind_of_T;
  kind_of_T.matrix = T;
  classify(kind_of_T, scale, center);
  const std::size_t stride = (std::max<std::size_t>)(1, context.probes.size() / 200);
  for(std::size_t k = 0; k < symmetries.size(); ++k) {
    const Eigen::Matrix4d& A = symmetries[k].matrix;
    if(symmetries[k].kind != kind_of_T.kind)
      continue;
    double d = 0, d_inv = 0;
    std::size_t n = 0;
    for(std::size_t i = 0; i < context.probes.size(); i += stride, ++n) {
      const Eigen::Vector4d p = context.surface.centroid(context.probes[i]).homogeneous();
      d += ((A - T) * p).template head<3>().norm();
      d_inv += ((A - T_inv) * p).template head<3>().norm();
    }
    if((std::min)(d, d_inv) < 2. * context.tolerance * n) {
      inverse = d_inv < d;
      apart = (std::min)(d, d_inv) / static_cast<double>(n);
      return k;
    }
  }
  return symmetries.size();
}

// A symmetry for the group element T, which no vote found: its region is
// every element T maps onto the surface (it is global), measured as in the
// detection.
template <class ConcurrencyTag, class Surface>
Symmetry_record composed_symmetry(const Group_context<Surface>& context, const Eigen::Matrix4d& T,
                           const Detection_statistics& statistics)
{
  const Surface& surface = context.surface;
  const Eigen::Matrix3d normal_map = context.normals_under(T, context.reverses(T));
  std::vector<std::size_t> all(surface.number_of_faces());
  std::iota(all.begin(), all.end(), std::size_t(0));
  std::vector<char> mapped(all.size(), 0);
  CGAL::for_each<ConcurrencyTag>(all, [&](std::size_t f) {
    mapped[f] = maps_onto(surface, T, normal_map, f, context.tolerance) ? 1 : 0;
    return context.go_on(); // (the result is then dropped)
  });
  Symmetry_record s;
  s.matrix = T;
  s.composed = true;
  for(std::size_t f : all)
    if(mapped[f])
      s.region_faces.push_back(f);
  s.region_area = area_of(surface, s.region_faces);
  s.area_rel = s.region_area / surface.total_area();
  const std::vector<Eigen::Vector3d> points = region_points(surface, s.region_faces);
  const std::vector<double> errors = distances(surface, T, points);
  double sum = 0;
  for(double e : errors)
    sum += e * e;
  s.rms_error = errors.empty() ? 0. : std::sqrt(sum / errors.size());
  s.rms_error_rel = statistics.bbox_diagonal > 0 ? s.rms_error / statistics.bbox_diagonal : 0.;
  classify(s, statistics.scale, mean_point(points));
  const bool improper = T.topLeftCorner<3, 3>().determinant() < 0;
  s.log = Sim3_log_map<>().log(improper ? Eigen::Matrix4d(statistics.reference_reflection * T) : T);
  return s;
}

// The principal axis of `elements` (about c), if it holds for every angle:
// a rotation by an irrational fraction of its step maps the surface too.
template <class Surface>
std::optional<Eigen::Vector3d> continuous_axis(const Group_context<Surface>& context,
                                               const std::vector<Eigen::Matrix3d>& elements, const Eigen::Vector3d& c)
{
  const std::vector<Rotation_axis> axes = rotation_axes(elements);
  const Rotation_axis* principal = nullptr;
  for(const Rotation_axis& a : axes)
    if(!principal || a.order > principal->order)
      principal = &a;
  if(!principal)
    return std::nullopt;
  const double angle = 2 * CGAL_PI * 0.381966 / principal->order; // golden section of the step
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, principal->direction).toRotationMatrix();
  if(!context.holds(about_point(R, c)))
    return std::nullopt;
  return principal->direction;
}

// `elements` of a group that turns continuously about `axis` (through c),
// with a mirror through the axis, a 2-fold axis across it and the mirror
// across it if they map the surface. With every turn about the axis, one
// such mirror (2-fold axis) maps it if any does, whatever its direction;
// but the finite part of the group is capped, and may have no room for it
// beside the turns found (a torus: 128 elements of C64h, named Cinfh
// instead of Dinfh), or hold another choice of generators (CGAL's
// pipe.off: 126 elements of C63v, named Cinfv instead of Dinfh).
template <class Surface>
std::vector<Eigen::Matrix3d> with_elements_across(const Group_context<Surface>& context,
                                                  std::vector<Eigen::Matrix3d> elements, const Eigen::Vector3d& c,
                                                  const Eigen::Vector3d& axis)
{
  const Eigen::Vector3d across = axis.unitOrthogonal();
  const Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity() - 2 * across * across.transpose();
  const Eigen::Matrix3d half_turn = Eigen::AngleAxisd(CGAL_PI, across).toRotationMatrix();
  const Eigen::Matrix3d mirror_across = Eigen::Matrix3d::Identity() - 2 * axis * axis.transpose();
  for(const Eigen::Matrix3d& Q : {mirror, half_turn, mirror_across})
    if(context.holds(about_point(Q, c)))
      elements.push_back(Q);
  return elements;
}

// The mirror normals and 2-fold axes in the plane of the unit vectors a
// and b (a degenerate eigenspace of the inertia, where any direction may be
// one) that map the surface, by a search in steps of 0.1 degree: each run
// of consecutive directions that map it gives its middle one. Past its
// first 16 directions, a run (a near-continuous family: a surface of
// revolution, a noisy gear) is taken to be unbroken, followed by doubling
// steps and its end found by bisection: about 2 log2(n) tests for n
// directions, where testing each cost 8 s on a noisy gear.
template <class Surface>
void search_circle(const Group_context<Surface>& context, const Eigen::Vector3d& c, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, std::vector<Eigen::Matrix3d>& offered)
{
  const int steps = 1800, verified = 16;
  auto direction = [&](double k) { return Eigen::Vector3d(std::cos(k * CGAL_PI / steps) * a + std::sin(k * CGAL_PI / steps) * b); };
  auto mirror = [](const Eigen::Vector3d& n) { return Eigen::Matrix3d(Eigen::Matrix3d::Identity() - 2 * n * n.transpose()); };
  auto half_turn = [](const Eigen::Vector3d& n) { return Eigen::Matrix3d(Eigen::AngleAxisd(CGAL_PI, n).toRotationMatrix()); };
  for(int type = 0; type < 2; ++type) {
    auto isometry = [&](double k) { return type == 0 ? mirror(direction(k)) : half_turn(direction(k)); };
    std::vector<signed char> maps(steps, -1); // -1: not tested yet
    auto test = [&](int k) { // k in [0, 2 steps): direction(k + steps) = -direction(k), the same isometry
      signed char& m = maps[k % steps];
      if(m < 0)
        m = context.holds(about_point(isometry(k % steps), c)) ? 1 : 0;
      return m == 1;
    };
    // the last direction of the run from k (which maps) before `limit`
    auto run_end = [&](int k, int limit) {
      int end = k;
      for(; end + 1 < limit && end - k < verified; ++end)
        if(!test(end + 1))
          return end;
      int fail = limit; // the first direction known not to map (or the limit)
      for(int step = 2; end + 1 < fail; step *= 2) {
        const int next = (std::min)(end + step, fail - 1);
        if(!test(next)) {
          fail = next;
          break;
        }
        end = next;
      }
      while(fail - end > 1) {
        const int middle = (end + fail) / 2;
        if(test(middle))
          end = middle;
        else
          fail = middle;
      }
      return end;
    };
    int start = 0; // a direction that does not map, from which runs are followed
    while(start < steps && test(start))
      start = run_end(start, steps) + 1;
    if(start >= steps)
      continue; // every direction maps: none stands out
    std::vector<std::pair<int, int> > runs;
    for(int k = start + 1; k < start + steps;) {
      if(!test(k)) {
        ++k;
        continue;
      }
      const int end = run_end(k, start + steps);
      runs.emplace_back(k % steps, end - (k - k % steps));
      k = end + 1;
    }
    std::sort(runs.begin(), runs.end()); // in the order of their first direction
    for(const auto& run : runs) {
      const Eigen::Vector3d n = direction(0.5 * (run.first + run.second));
      offered.push_back(type == 0 ? mirror(n) : half_turn(n));
    }
  }
}

// Isometries about c the votes may have missed: a symmetry of the whole
// surface maps its inertia tensor (about the centroid c) to itself, so each
// eigenvector of a single eigenvalue is a mirror normal or a rotation axis
// if any is, and the inversion always is a candidate. Along such an axis,
// when the two other eigenvalues are equal (an axial tensor), rotations of
// orders 3 to 12 are candidates too, and so are the mirror normals and
// 2-fold axes that a search of the two equal eigenvalues' plane finds.
template <class Surface>
std::vector<Eigen::Matrix3d> principal_candidates(const Group_context<Surface>& context, const Eigen::Vector3d& c)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(context.surface.second_moment(c));
  const Eigen::Vector3d l = eigen.eigenvalues();
  const double equal = 0.02 * l[2];
  std::vector<Eigen::Matrix3d> offered{-Eigen::Matrix3d::Identity()};
  for(int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    if(std::abs(l[k] - l[a]) < equal || std::abs(l[k] - l[b]) < equal)
      continue;
    const Eigen::Vector3d d = eigen.eigenvectors().col(k);
    offered.push_back(Eigen::Matrix3d::Identity() - 2 * d * d.transpose());
    offered.push_back(Eigen::AngleAxisd(CGAL_PI, d).toRotationMatrix());
    if(std::abs(l[a] - l[b]) < equal) {
      for(int n = 3; n <= 12; ++n)
        offered.push_back(Eigen::AngleAxisd(2 * CGAL_PI / n, d).toRotationMatrix());
      search_circle(context, c, eigen.eigenvectors().col(a), eigen.eigenvectors().col(b), offered);
    }
  }
  return offered;
}

// The group about c generated by `offered` (orthogonal matrices), by
// decreasing area mapped: one that maps the surface and is not yet in the group joins the
// generators if the group it generates with them is finite and each new
// element maps the surface too. The offered elements then replace their
// products (of those that are the same element, the one that maps the most
// of the surface), and the group is made exact near them: errors of the
// measured ones average out over the group.
struct Generated_group
{
  std::vector<Eigen::Matrix3d> elements{Eigen::Matrix3d::Identity()};
  std::vector<Eigen::Matrix3d> generators;
};

// Q about c refined by a few steps of rigid ICP on (about 200 of) the
// probes it maps: a principal axis of an unevenly tessellated surface may be
// a degree off, enough to map less than a true symmetry does. Its linear
// part (the group is about c).
template <class Surface>
Eigen::Matrix3d refined(const Group_context<Surface>& context, const Eigen::Matrix3d& Q, const Eigen::Vector3d& c)
{
  const Eigen::Matrix4d T = about_point(Q, c);
  const Eigen::Matrix3d normal_map = context.normals_under(T, context.reverses(T));
  std::vector<Eigen::Vector3d> points;
  const std::size_t stride = (std::max<std::size_t>)(1, context.probes.size() / 200);
  for(std::size_t k = 0; k < context.probes.size(); k += stride)
    if(maps_onto(context.surface, T, normal_map, context.probes[k], context.tolerance))
      points.push_back(context.surface.centroid(context.probes[k]));
  const Eigen::Matrix4d R = refine(context.surface, T, points, false, 3);
  return nearest_orthogonal(R.topLeftCorner<3, 3>());
}

// Q (about c) with its angle snapped to a 2 pi k / n (`snapped_angles()`),
// or Q if none is near. Of several, the one that maps the coarse probes
// with the least error, or a lower n within 10% of it: the lowest n within
// reach need not be the turn. On an 18-tooth gear at 1 mean edge of noise
// it took a measured 76.50 and 41.30 degrees for 7/33 and 3/26 of a turn,
// and the group was named Cinfv. Noisy angles may be more than 0.01 rad
// off (that gear's 20 degrees measured 18.72), so under noise that sets the
// tolerance the reach is 0.02 rad.
template <class Surface>
Eigen::Matrix3d snapped(const Group_context<Surface>& context, const Eigen::Matrix3d& Q, const Eigen::Vector3d& c)
{
  const std::vector<Eigen::Matrix3d> options = snapped_angles(Q, context.has_error_limit() ? 0.02 : 0.01);
  if(options.size() < 2)
    return options.empty() ? Q : options.front();
  std::vector<double> error(options.size(), 0.);
  for(std::size_t i = 0; i < options.size(); ++i)
    for(std::size_t f : context.coarse_probes)
      error[i] += context.capped_error(about_point(options[i], c), f);
  const double best = *std::min_element(error.begin(), error.end());
  std::size_t pick = 0;
  while(error[pick] > 1.1 * best)
    ++pick;
  return options[pick];
}

template <class Surface>
Generated_group generate_group(const Group_context<Surface>& context, const std::vector<Eigen::Matrix3d>& offered,
                               const Eigen::Vector3d& c)
{
  const std::size_t cap = 240;
  // of candidates that are the same element, the one that maps the most of
  // the surface stands for them all (a vote's plane may be degrees off), and
  // of those that map about as much (within 1%: all of a coarse mesh), the
  // most precise
  std::vector<double> score(offered.size()), error(offered.size());
  for(std::size_t i = 0; i < offered.size(); ++i) {
    score[i] = context.mapped_area_ratio(about_point(offered[i], c));
    error[i] = context.mapping_error(about_point(offered[i], c));
  }
  auto better = [&](std::size_t i, std::size_t j) {
    return std::abs(score[i] - score[j]) > 0.01 ? score[i] > score[j] : error[i] < error[j];
  };
  auto best_like = [&](const Eigen::Matrix3d& Q) {
    std::size_t best = offered.size();
    for(std::size_t j = 0; j < offered.size(); ++j)
      if((offered[j] - Q).norm() < point_group_tolerance && (best == offered.size() || better(j, best)))
        best = j;
    return best;
  };
  // the ones that map the most of the surface first (the surest), in the
  // order offered among equals
  std::vector<std::size_t> order(offered.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return score[i] > score[j]; });
  Generated_group group;
  for(std::size_t i : order) {
    if(score[i] < context.global_area)
      continue;
    const Eigen::Matrix3d& measured = offered[best_like(offered[i])];
    if(contains(group.elements, measured)) // (before the cost of snapping it)
      continue;
    const Eigen::Matrix3d Q = snapped(context, measured, c);
    if(contains(group.elements, Q))
      continue;
    std::vector<Eigen::Matrix3d> trial = group.elements, trial_generators = group.generators;
    trial_generators.push_back(Q);
    if(!close_group(trial, trial_generators, cap))
      continue;
    bool holds = true;
    for(std::size_t e = group.elements.size(); e < trial.size() && holds; ++e)
      holds = context.holds(about_point(trial[e], c));
    if(!holds)
      continue;
    group.elements = std::move(trial);
    group.generators = std::move(trial_generators);
  }
  for(std::size_t e = 1; e < group.elements.size(); ++e) {
    const Eigen::Matrix3d& E = group.elements[e];
    const std::size_t direct = best_like(E), inverse = best_like(E.transpose());
    if(inverse < offered.size() && (direct == offered.size() || better(inverse, direct)))
      group.elements[e] = offered[inverse].transpose();
    else if(direct < offered.size())
      group.elements[e] = offered[direct];
  }
  make_exact_group(group.elements);
  return group;
}

// The group about c from the candidate symmetries that fix c (within the
// tolerance), in vote order, then the principal candidates (each also
// refined, when it maps half of the surface).
template <class Surface>
Generated_group generate_group(const Group_context<Surface>& context, const std::vector<Symmetry_record>& symmetries,
                               const std::vector<std::size_t>& candidates, const Eigen::Vector3d& c)
{
  std::vector<Eigen::Matrix3d> offered;
  for(std::size_t k : candidates)
    if(((symmetries[k].matrix * c.homogeneous()).head<3>() - c).norm() <= context.tolerance)
      offered.push_back(nearest_orthogonal(symmetries[k].matrix.topLeftCorner<3, 3>()));
  for(const Eigen::Matrix3d& Q : principal_candidates(context, c)) {
    offered.push_back(Q);
    if(context.mapped_area_ratio(about_point(Q, c)) >= 0.5) // worth refining
      offered.push_back(refined(context, Q, c));
  }
  return generate_group(context, offered, c);
}

// Whether the symmetry of index k is among those `exact` replaces.
inline bool snapped(const std::vector<std::pair<std::size_t, Symmetry_record> >& exact, std::size_t k)
{
  for(const auto& entry : exact)
    if(entry.first == k)
      return true;
  return false;
}

// The detected symmetry s as the element of the group it is (or the
// inverse of it), measured as a composed element is, with the votes of s
// (taken when they move the probes by over a tenth of the tolerance apart:
// less changes nothing a person or a score at 1% of the diagonal sees):
// the element is exact (a fraction of a turn, about axes that the whole
// group fixes, averaged over it), while the refinement of s under noise
// keeps the noise's error (a gear under 1 mean edge of noise: a rotation by
// 79.26 degrees for 80, 1.02% of the diagonal off; the probes' mean error
// of the element within 1.24 times that of the voted one, for each of its
// 25 rotations and reflections found).
template <class ConcurrencyTag, class Surface>
Symmetry_record as_element(const Group_context<Surface>& context, const Symmetry_record& s,
                           const Group_record::Element& element, const Detection_statistics& statistics)
{
  Symmetry_record exact = composed_symmetry<ConcurrencyTag>(
      context, element.inverse ? Eigen::Matrix4d(element.matrix.inverse()) : element.matrix, statistics);
  exact.votes = s.votes;
  exact.composed = s.composed;
  return exact;
}

// The lowest mapping error of the candidates (infinite if there is none).
template <class Surface>
double noise_floor(const Group_context<Surface>& context, const std::vector<Symmetry_record>& symmetries,
                   const std::vector<std::size_t>& candidates)
{
  double floor = std::numeric_limits<double>::infinity();
  for(std::size_t k : candidates)
    floor = (std::min)(floor, context.mapping_error(symmetries[k].matrix));
  return floor;
}

// The `random_seed` of np (0 if absent).
template <class NamedParameters>
unsigned int random_seed(const NamedParameters& np)
{
  return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::random_seed), 0u);
}

// The `global_area_ratio` of np, once the statistics are known to be those of a detection.
template <class NamedParameters>
double global_area_ratio(const Detection_statistics& statistics, const NamedParameters& np)
{
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(statistics.tolerance > 0,
      "find_symmetry_group: the statistics of detect_symmetries() are needed (no tolerance)");
  const double ratio = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::global_area_ratio), parameters::defaults::global_area_ratio);
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(ratio > 0 && ratio <= 1,
                                           "find_symmetry_group: global_area_ratio must be in (0, 1]");
  return ratio;
}

// (once `progress` says the work is cancelled: `C1` with no element, and
// `symmetries` as given; `replaced`: the indices of the given symmetries
// that became their elements, `as_element()`)
template <class ConcurrencyTag, class Surface>
Group_record find_symmetry_group(const Surface& surface, std::vector<Symmetry_record>& symmetries,
                                   const Detection_statistics& statistics, double global_area, unsigned int seed,
                                   Progress& progress, std::vector<std::size_t>& replaced)
{
  if(progress.cancelled()) // (`surface` may be incomplete)
    return Group_record();
  Group_context<Surface> context(surface, statistics.tolerance, global_area, statistics.scale, seed);
  context.progress = &progress;
  const std::size_t given = symmetries.size();
  Group_record group;
  const std::vector<std::size_t> candidates = global_candidates(symmetries, global_area, statistics.tolerance);
  if(statistics.noise_sets_tolerance)
    context.error_limit = 1.4 * noise_floor(context, symmetries, candidates);
  // A symmetry of the whole surface fixes its area centroid: the group is
  // generated about it first (the point the candidates fix is not precise
  // where they slide along large flat faces), then about that point if it
  // is elsewhere (regions of 85%), or if there is an error limit (a noisy
  // surface's area centroid may be off its axis by a fraction of the
  // tolerance: a noisy ring of 8 then errs by 1.5 times the floor at
  // 180 degrees), and gives a larger group.
  group.center = context.area_centroid();
  Generated_group generated = generate_group(context, symmetries, candidates, group.center);
  std::vector<std::size_t> consistent = candidates;
  const Eigen::Vector3d fixed = common_fixed_point(symmetries, consistent, statistics.tolerance, group.center);
  if((fixed - group.center).norm() > statistics.tolerance || context.has_error_limit()) {
    Generated_group other = generate_group(context, symmetries, consistent, fixed);
    if(other.elements.size() > generated.elements.size()) {
      generated = std::move(other);
      group.center = fixed;
    }
  }
  const std::vector<Eigen::Matrix3d>& elements = generated.elements;
  group.order = elements.size();
  const std::optional<Eigen::Vector3d> axis = continuous_axis(context, elements, group.center);
  group.continuous = bool(axis);
  group.name = axis ? continuous_group_name(with_elements_across(context, elements, group.center, *axis), *axis)
                    : schoenflies_name(elements);
  // every element but the identity, with the symmetry that is it (or its
  // inverse); those no vote found become symmetries of their own, unless
  // the group is continuous (its finite part found is arbitrary)
  std::vector<std::size_t> symmetry_of(elements.size(), symmetries.size());
  std::vector<std::pair<std::size_t, Symmetry_record> > exact; // detected symmetries as their elements
  for(std::size_t e = 1; e < elements.size(); ++e) {
    Group_record::Element element;
    element.matrix = about_point(elements[e], group.center);
    double apart = 0;
    element.symmetry = matching_symmetry(context, symmetries, element.matrix, statistics.scale, group.center,
                                         element.inverse, apart);
    if(element.symmetry == symmetries.size()) {
      if(group.continuous)
        continue;
      symmetries.push_back(composed_symmetry<ConcurrencyTag>(context, element.matrix, statistics));
    } else if(!group.continuous && element.symmetry < given && apart > 0.1 * context.tolerance &&
              !snapped(exact, element.symmetry))
      exact.emplace_back(element.symmetry, as_element<ConcurrencyTag>(context, symmetries[element.symmetry], element,
                                                                      statistics));
    symmetry_of[e] = element.symmetry;
    group.elements.push_back(element);
  }
  for(const Eigen::Matrix3d& g : generated.generators) {
    const std::size_t e = nearest_element(elements, g);
    if(symmetry_of[e] < symmetries.size())
      group.generators.push_back(symmetry_of[e]);
  }
  if(!progress.report(1.)) {
    symmetries.erase(symmetries.begin() + static_cast<std::ptrdiff_t>(given), symmetries.end());
    return Group_record();
  }
  for(auto& [k, s] : exact) {
    symmetries[k] = std::move(s);
    replaced.push_back(k);
  }
  return group;
}

// The group stage on the records of `symmetries`, whose new elements are
// appended to it, the i-th element of the input being `element(i)`.
template <class ConcurrencyTag, class Surface, class GeomTraits, class FaceDescriptor, class ElementOf>
Symmetry_group<GeomTraits> find_symmetry_group(const Surface& surface,
                                               std::vector<Symmetry<GeomTraits, FaceDescriptor> >& symmetries,
                                               const ElementOf& element, const Detection_statistics& statistics,
                                               double global_area, unsigned int seed, Progress& progress)
{
  std::vector<Symmetry_record> records = records_of(symmetries);
  const std::size_t given = records.size();
  std::vector<std::size_t> replaced;
  Group_record group =
      find_symmetry_group<ConcurrencyTag>(surface, records, statistics, global_area, seed, progress, replaced);
  const std::shared_ptr<const Detection_statistics> detection =
      symmetries.empty() ? std::make_shared<const Detection_statistics>(statistics)
                         : Symmetry_access::detection(symmetries.front());
  for(std::size_t k : replaced)
    symmetries[k] = Symmetry_access::make<GeomTraits, FaceDescriptor>(std::move(records[k]), element,
                                                                      Symmetry_access::detection(symmetries[k]));
  for(std::size_t k = given; k < records.size(); ++k)
    symmetries.push_back(Symmetry_access::make<GeomTraits, FaceDescriptor>(std::move(records[k]), element, detection));
  return Symmetry_group<GeomTraits>(std::move(group));
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

finds the point group of the whole triangle mesh `mesh` among its detected
symmetries, completes it by composition, and names it.

The candidates are the detected rotations, reflections, rotoreflections and
point reflections whose region covers at least `global_area_ratio` of the
surface, and the screws and glide reflections among those that slide by
less than the tolerance (a slide within the tolerance is no evidence
against a rotation or a reflection). A symmetry of the whole surface fixes its area centroid, so the
group is generated about it, from the candidates that fix it within the
detection's tolerance; if the point the candidates fix (least squares, a
candidate that misses it by more than the tolerance dropped) is elsewhere,
the group generated about that point is taken when it is larger (regions
of 85% need not fix the centroid; under noise that sets the tolerance, that
point is tried wherever it is, as the area centroid of a noisy surface may
be off its axes by enough to exceed the error limit below). After the candidates come the
isometries the votes may have missed: a global symmetry maps the surface's
inertia tensor about the centroid to itself, so the eigenvectors of single
eigenvalues are tried as mirror normals and 2-fold axes (and as axes of
orders 3 to 12 when the two other eigenvalues are equal, and then the
mirror normals and 2-fold axes in their plane, searched in steps of 0.1
degree), and so is the inversion. The candidates' linear parts are made orthogonal
and their angles snapped to a
\f$ 2\pi k / n \f$ (\f$ n \le 60 \f$) within 0.01 rad (0.02 under noise
that sets the tolerance): of several, the one that maps the surface with the
least mean distance, or one of lower \f$ n \f$ within 10% of it (the lowest
\f$ n \f$ within reach took a noisy gear's 76.50 and 41.30 degrees for 7/33
and 3/26 of a turn). Taken by
decreasing area mapped (then votes), a candidate joins the generators if the group they
generate is finite (at most 240 elements; two elements are the same within
0.1 in Frobenius norm) and every new element of it maps at least
`global_area_ratio` of the surface onto the surface, within the tolerance
(`statistics.tolerance`) and with agreeing normals, as the detection's
regions do. Under noise that sets the tolerance (\ref SD_noise), where a
symmetry's error is the noise floor and the tolerance is loose, an element
must also map the surface's probes within 1.4 times the lowest mean
distance of the candidates (each distance capped at the tolerance), as
the detection keeps only the modes within 1.4 times the lowest error: a
noisy egg-shaped gear maps 99.5% of itself across its equator, at 2.8
times that floor. Where the boundary is part of the shape (edges of one triangle
only, compared by position; its length times `statistics.scale` at least a
quarter of the area: a sheet, an open box, not a few holes of a closed
scan), an element must also map half of the boundary's length within the
tolerance of the boundary (a flat sheet turned by a few degrees maps most of
its area, not its boundary), and it may map the surface with
its normals all reversed instead (a sheet turned over); a composed
element's region is then taken with the orientation that maps more. The
inertia tensor is exact on each triangle, and the group is sought even when
`symmetries` is empty (a flat sheet has no sample). Of the candidates that
are the same element, the one that maps the most of the surface stands for
them, and of those that map about as much (within 1%), the one that maps the
surface's probes closest to it. The measured elements then replace their products, and the
group is made exact near them by averaging over it (Grove, Karcher and
Ruh's correction of an approximate representation), so the errors of the
measured elements average out. Compositions recover the elements whose votes were weak or
missed: each element that neither it nor its inverse is among `symmetries`
is appended to `symmetries`, with `Symmetry::is_composed()` true (found by no
vote: a composition or a principal axis), no votes, and
the faces it maps onto the surface as its region (except for a
continuous group, whose finite part found is arbitrary: only its
elements among `symmetries` are listed). Each element that is among
`symmetries` (it or its inverse) replaces the symmetry it is, when the
two move the probes by over a tenth of the tolerance apart on average:
the symmetry's matrix, kind and region become those of the exact element
(measured as a composed one), and it keeps its votes (under noise a
refined symmetry keeps an error of the noise's size: a gear under 1 mean
edge of noise had its rotation by 80 degrees voted at 79.26, 1.02% of the
diagonal off). Not for a continuous group.

The name is the Schoenflies symbol of the group (`C1`, `Cs`, `Ci`, `Cn`,
`Cnv`, `Cnh`, `S2n`, `Dn`, `Dnh`, `Dnd`, `T`, `Td`, `Th`, `O`, `Oh`,
`I`, `Ih`); when a rotation about the principal axis by an irrational
fraction of its step also maps the surface (a surface of revolution), the
group is continuous: `Cinf`, `Cinfv` (with a mirror plane containing the
axis), `Cinfh` (with one across it, or the inversion), `Dinf` (with a
2-fold axis across it) or `Dinfh` (with two of these three: the third
follows), and its elements are the finite part
found. A mirror plane containing the axis, a 2-fold axis across it and
the mirror plane across it are then also tested directly, through any
direction across the axis (with every turn about the axis, one maps the
surface if any does), since the finite part may have no room for them.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result does not depend on it.
\tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles
\tparam GeomTraits, FaceDescriptor those of the symmetries (`detect_symmetries()` on `mesh`)

\param mesh the input of `detect_symmetries()`
\param symmetries its output, in its order; the composed elements are appended, and those it holds are made exact
\param statistics what `detect_symmetries()` measured (tolerance, noise level, scale)
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParamNBegin{vertex_point_map}
  \cgalParamDescription{the points of `mesh`}
  \cgalParamType{a readable property map}
  \cgalParamDefault{`get(CGAL::vertex_point\, mesh)`}
\cgalParamNEnd
\cgalParamNBegin{parameters::global_area_ratio}
  \cgalParamDescription{smallest region of an element of the group\, over the total area}
  \cgalParamType{`double`}
  \cgalParamDefault{0.85}
\cgalParamNEnd
\cgalParamNBegin{random_seed}
  \cgalParamDescription{seed of the choice of the probe faces}
  \cgalParamType{`unsigned int`}
  \cgalParamDefault{0}
\cgalParamNEnd
\cgalParamNBegin{callback}
  \cgalParamDescription{called with the progress (0 during the search\, 1 at its end; from the threads of the parallel loops\, one at a time\, at most every 20 ms); returning `false` cancels: the function then returns `C1` with no element and leaves `symmetries` as given\, within about 20 ms plus the test of one transformation (a few milliseconds) or\, while the surface is indexed\, one step of that (an AABB tree's construction)}
  \cgalParamType{`std::function<bool(double)>`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalNamedParamsEnd

\returns the group (of `GeomTraits`, the kernel of the symmetries); its elements index `symmetries`; `C1` with no element
after a cancelled detection (empty `symmetries`, no tolerance) or once
`callback` has cancelled.
\pre if there are symmetries, `statistics` are those of their detection (a
positive tolerance); `global_area_ratio` in (0, 1].
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PolygonMesh, class GeomTraits, class FaceDescriptor,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<!internal::is_point_range<PolygonMesh>::value, int> = 0
#endif
          >
Symmetry_group<GeomTraits> find_symmetry_group(const PolygonMesh& mesh,
                                               std::vector<Symmetry<GeomTraits, FaceDescriptor> >& symmetries,
                                               const Detection_statistics& statistics,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  if(symmetries.empty() && !(statistics.tolerance > 0))
    return Symmetry_group<GeomTraits>(); // a cancelled detection
  const double global_area = internal::global_area_ratio(statistics, np);
  internal::Progress progress = internal::Progress::of(np);
  const internal::Surface_index surface = internal::mesh_surface<ConcurrencyTag>(
      mesh, np, statistics.noise_level, statistics.noise_sets_tolerance, progress);
  const std::vector<FaceDescriptor> elements(faces(mesh).begin(), faces(mesh).end());
  return internal::find_symmetry_group<ConcurrencyTag>(surface, symmetries, [&](std::size_t i) { return elements[i]; },
                                                       statistics, global_area, internal::random_seed(np), progress);
}

/*!
\ingroup PkgSymmetryDetectionRef

finds the point group of a point set with oriented normals among its
detected symmetries: as `find_symmetry_group()` for a mesh, on the surface
`detect_symmetries()` uses for a point set (a composed element's region
holds indices of points).

\param points the input of `detect_symmetries()`
\param symmetries its output, in its order; the composed elements are appended, and those it holds are made exact
\param statistics what `detect_symmetries()` measured
\param np `point_map` and `normal_map` (as for `detect_symmetries()`), `parameters::global_area_ratio`, `random_seed` and `callback`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class GeomTraits, class FaceDescriptor,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<internal::is_point_range<PointRange>::value, int> = 0
#endif
          >
Symmetry_group<GeomTraits> find_symmetry_group(const PointRange& points,
                                               std::vector<Symmetry<GeomTraits, FaceDescriptor> >& symmetries,
                                               const Detection_statistics& statistics,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  if(symmetries.empty() && !(statistics.tolerance > 0))
    return Symmetry_group<GeomTraits>(); // a cancelled detection
  const double global_area = internal::global_area_ratio(statistics, np);
  internal::Progress progress = internal::Progress::of(np);
  const internal::Point_set_index surface = internal::point_set_surface<ConcurrencyTag>(
      points, np, statistics.noise_level, statistics.noise_sets_tolerance, progress);
  const internal::Point_descriptor<PointRange> element(points);
  return internal::find_symmetry_group<ConcurrencyTag>(surface, symmetries, element, statistics, global_area,
                                                       internal::random_seed(np), progress);
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_FIND_SYMMETRY_GROUP_H
