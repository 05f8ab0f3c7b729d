// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_EXTRACTION_CONTEXT_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_EXTRACTION_CONTEXT_H

#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/internal/symmetry_record.h>
#include <CGAL/Symmetry_detection/internal/extract_symmetry.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// Whether the mean of |D p| over the points is below `limit`. It is at least
// |D mean(p)| (D is affine), which rejects most at the cost of one point.
inline bool moves_less_than(const Eigen::Matrix4d& D, const std::vector<Eigen::Vector3d>& points,
                            const Eigen::Vector3d& mean, double limit)
{
  if(points.empty() || (D * mean.homogeneous()).head<3>().norm() >= limit)
    return false;
  double d = 0;
  for(const Eigen::Vector3d& p : points)
    d += (D * p.homogeneous()).head<3>().norm();
  return d < limit * static_cast<double>(points.size());
}

// What the extraction of a symmetry from a transformation and a region needs
// of the input, and the two tests every extracted (or composed) symmetry
// passes: `measure()` keeps a true symmetry with its fields filled, and
// `same()` tells two transformations (or one and the other's inverse) apart.
template <class Surface>
struct Extraction_context
{
  const Surface& surface;
  double tolerance = 0;     // distance within which a point counts as mapped
  double tolerance_ratio = 0; // its part that grows with a length (the input's scale, or a region's)
  double noise_tolerance = 0; // its part that follows the noise
  double scale = 0;         // the input's invariant length scale
  double minimum_area = 0;  // smallest region kept, over the total area
  bool copies_at_any_size = true; // whether a map of whole copies is kept below it
  double diagonal = 0;      // of the bounding box
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity(); // the reference reflection of the logs
  std::vector<Eigen::Vector3d> probes; // points to compare transformations on
  Eigen::Vector3d probe_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d lower = Eigen::Vector3d::Zero(), upper = Eigen::Vector3d::Zero(); // the support's bounding box

  // The tolerance is hypot(ratio * length, noise_term).
  Extraction_context(const Surface& s, const std::vector<Eigen::Vector3d>& support, double ratio, double noise_term,
                     double length, double min_area, bool copies_any_size, const Eigen::Matrix4d& reflection)
      : surface(s), tolerance(std::hypot(ratio * length, noise_term)), tolerance_ratio(ratio),
        noise_tolerance(noise_term), scale(length), minimum_area(min_area), copies_at_any_size(copies_any_size),
        mirror(reflection)
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for(const Eigen::Vector3d& p : support) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    diagonal = support.empty() ? 0. : (hi - lo).norm();
    if(!support.empty()) {
      lower = lo;
      upper = hi;
    }
    // about 200 points, evenly strided over the support
    for(std::size_t k = 0; k < support.size(); k += (std::max<std::size_t>)(1, support.size() / 200))
      probes.push_back(support[k]);
    for(const Eigen::Vector3d& p : probes)
      probe_mean += p;
    if(!probes.empty())
      probe_mean /= static_cast<double>(probes.size());
  }

  // whether a and b (or b's inverse) move the probes by less than 2 tolerances
  // apart on average
  bool same(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) const { return same(a, b, b.inverse()); }
  bool same(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const Eigen::Matrix4d& b_inverse) const
  {
    return moves_less_than(a - b, probes, probe_mean, 2. * tolerance) ||
           moves_less_than(a - b_inverse, probes, probe_mean, 2. * tolerance);
  }

  // Whether T moves no point of the support's bounding box by 0.05 scale:
  // |T p - p| is convex in p, so no more inside it (nor much more just
  // outside, where a face may reach), and measure() would reject T whatever
  // its region. Refinement may pull a weak mode to the identity, which maps
  // the whole surface: it is rejected before that region is grown.
  bool near_identity(const Eigen::Matrix4d& T) const
  {
    for(int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p((corner & 1) ? upper.x() : lower.x(), (corner & 2) ? upper.y() : lower.y(),
                              (corner & 4) ? upper.z() : lower.z());
      if(((T * p.homogeneous()).head<3>() - p).norm() >= 0.05 * scale)
        return false;
    }
    return true;
  }

  // The tolerance at the size of what T maps `points` onto (their RMS
  // distance to their centroid `c`, times T's scale `w`), where that is
  // smaller than the input's: a map between two small parts far apart is
  // judged as a map between them alone would be, rather than at a tolerance
  // that may be a quarter of their size (where a rough turn of one blob
  // onto another fits). It is at least the spacing of the region's faces
  // (`spacing`, times w): two tessellations of one shape differ by their
  // faceting, a fraction of an edge, however small the part.
  double region_tolerance(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& c, double w,
                          double spacing) const
  {
    double sum = 0;
    for(const Eigen::Vector3d& p : points)
      sum += (p - c).squaredNorm();
    const double spread = points.empty() ? 0. : w * std::sqrt(sum / static_cast<double>(points.size()));
    return (std::min)(tolerance, (std::max)(w * spacing, std::hypot(tolerance_ratio * spread, noise_tolerance)));
  }

  // Fills `s` from T and its region, and whether it is a symmetry: it moves
  // its region (refinement may pull a weak mode to the identity, which holds
  // everywhere), the smaller of the region and its image covers
  // `minimum_area` (a similarity that shrinks a region onto a spot fits it
  // trivially), unless T maps whole copies (`whole_copies`: whole components
  // onto others, a copy of a part, at any size if `copies_at_any_size`), its errors are not those of
  // an accidental fit, and, for a similarity, its region fixes the scale
  // (`fixes_scale()`).
  bool measure(const Eigen::Matrix4d& T, const std::vector<std::size_t>& region, Symmetry_record& s,
               bool whole_copies = false) const
  {
    const std::vector<Eigen::Vector3d> points = region_points(surface, region);
    double moved = 0;
    for(const Eigen::Vector3d& p : points)
      moved += ((T * p.homogeneous()).head<3>() - p).norm();
    if(points.empty() || moved < 0.1 * scale * static_cast<double>(points.size()))
      return false;
    s.matrix = T;
    s.region_faces = region;
    s.region_area = area_of(surface, region);
    s.area_rel = s.region_area / surface.total_area();
    const double w2 = std::pow(std::abs(T.topLeftCorner<3, 3>().determinant()), 2. / 3.);
    if(s.area_rel * (std::min)(1., w2) < minimum_area && !(whole_copies && copies_at_any_size))
      return false;
    const std::vector<double> errors = distances(surface, T, points);
    const Eigen::Vector3d center = mean_point(points);
    const double spacing = std::sqrt(s.region_area / static_cast<double>(region.size())); // (of faces or points)
    const double band = region_tolerance(points, center, std::sqrt(w2), spacing);
    double sum = 0;
    std::size_t close = 0;
    for(double e : errors) {
      sum += e * e;
      close += e <= 0.5 * band ? 1 : 0;
    }
    s.rms_error = errors.empty() ? 0. : std::sqrt(sum / errors.size());
    // An accidental partial symmetry (two parts that happen to cross within
    // the tolerance) spreads its errors over the band: RMS about half of it,
    // and only 45-77% of the region within half of it. A true one, even
    // under noise of a third of the band, keeps 80% there.
    if(s.rms_error > 0.3 * band && close < 0.8 * errors.size())
      return false;
    s.rms_error_rel = diagonal > 0 ? s.rms_error / diagonal : 0.;
    classify(s, scale, center);
    if(s.kind == Symmetry_kind::similarity && !fixes_scale(surface, T, points, 0.1))
      return false;
    const bool improper = T.topLeftCorner<3, 3>().determinant() < 0;
    s.log = Sim3_log_map<>().log(improper ? Eigen::Matrix4d(mirror * T) : T);
    return true;
  }
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_EXTRACTION_CONTEXT_H
