// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_SYMMETRY_RECORD_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_SYMMETRY_RECORD_H

#include <CGAL/Symmetry_detection/Symmetry_kind.h>
#include <CGAL/Symmetry_detection/internal/lie_algebra.h>
#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// A symmetry as the stages compute it, in double coordinates of the input,
// its region as positions in the order of the input's faces (points): what
// the public `Symmetry` holds and presents in the kernel's types.
struct Symmetry_record
{
  Symmetry_kind kind = Symmetry_kind::similarity; // its kind
  // the 4x4 matrix acting on homogeneous points of the input: q = A [p; 1]
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  // log-vector (omega, u, s) of `matrix` in the input's units (for an
  // orientation-reversing `matrix`, of the detection's reference reflection times `matrix`)
  Eigen::Matrix<double, 7, 1> log = Eigen::Matrix<double, 7, 1>::Zero();
  double scale = 1;            // the uniform scale of `matrix`
  std::size_t votes = 0;       // votes of its cluster (both orientations)
  std::vector<std::size_t> region_faces; // indices of the faces where it holds
  double region_area = 0;      // area of the region
  double area_rel = 0;         // region area over the total area
  double rms_error = 0;        // RMS distance from the mapped region to the surface (the denoised one where the noise sets the tolerance)
  double rms_error_rel = 0;    // `rms_error` over the bounding-box diagonal
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();     // rotations, screws, rotoreflections
  Eigen::Vector3d axis_direction = Eigen::Vector3d::Zero(); // unit; rotations, screws, rotoreflections
  double angle = 0;            // rotation angle in radians, in [0, pi]
  Eigen::Vector3d plane_point = Eigen::Vector3d::Zero();    // reflections and glide reflections
  Eigen::Vector3d plane_normal = Eigen::Vector3d::Zero();   // unit
  // translations: the vector; screws and glide reflections: the translation along the axis or plane;
  // point reflections: the centre
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  bool has_axis = false;  // whether the axis fields apply
  bool has_plane = false; // whether the plane fields apply
  // whether a product of other symmetries (`detect_symmetries()`, through the parts they share;
  // `find_symmetry_group()`, also from a principal axis of the inertia) found it, not the votes
  bool composed = false;
};

// the mean of `points` (the origin if there are none): where a symmetry is classified
inline Vector3 mean_point(const std::vector<Vector3>& points)
{
  Vector3 sum = Vector3::Zero();
  for(const Vector3& p : points)
    sum += p;
  return points.empty() ? sum : Vector3(sum / static_cast<double>(points.size()));
}

// Fills kind, scale, angle, axis, plane and vector of `s` from s.matrix.
// `length` is the input's scale: slides below 1e-2 length are zero.
// `center` is a point of what s maps (its region's centroid, or the
// input's). A rigid s is read as the isometry of its kind nearest to it
// that moves `center` as s.matrix does: the scale and turn left in a
// refined matrix, within the limits below, move a point at a distance d by
// that error times d, and the origin may lie far from the input (a mirror
// of a noisy gear 22 of its diagonals from the origin, its linear part
// within 0.02 rad of a reflection: a glide by 26 tolerances read at the
// origin, by 0.03 at its region; its rotations were all screws).
inline void classify(Symmetry_record& s, double length, const Vector3& center)
{
  const Matrix3 L = s.matrix.topLeftCorner<3, 3>();
  const Vector3 b = s.matrix.topRightCorner<3, 1>();
  const Vector3 image = L * center + b;
  const double det = L.determinant();
  const double w = std::cbrt(std::abs(det));
  s.scale = w;
  if(!s.matrix.allFinite() || !center.allFinite() || !(w > 0) || !std::isfinite(w)) {
    // (no axis, plane or fixed point to read: the SVD below is undefined on
    // a non-finite matrix in Eigen 3.4; the stages reject such matrices)
    s.kind = Symmetry_kind::similarity;
    return;
  }
  const Matrix3 Q = L / w;
  const double small_length = 1e-2 * length, small_angle = 2e-2;
  const bool scaled = std::abs(std::log(w)) > 1e-2;
  auto fixed_point = [&](const Matrix3& I_minus_Q, const Vector3& rhs) {
    Eigen::JacobiSVD<Matrix3> svd(I_minus_Q, Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd.setThreshold(1e-6);
    return Vector3(svd.solve(rhs));
  };
  // the translation of the isometry of linear part R that moves `center` to its image
  auto translation_with = [&](const Matrix3& R) { return Vector3(image - R * center); };
  const Matrix3 I = Matrix3::Identity();
  if(det > 0) {
    const Vector3 omega = so3_log(Q);
    s.angle = omega.norm();
    if(s.angle > small_angle) {
      s.axis_direction = omega / s.angle;
      const Vector3 t = scaled ? b : translation_with(Q);
      const double along = t.dot(s.axis_direction);
      s.axis_point = fixed_point(scaled ? Matrix3(I - L) : Matrix3(I - Q), t - along * s.axis_direction);
      s.vector = along * s.axis_direction;
      s.has_axis = true;
      s.kind = scaled ? Symmetry_kind::similarity
                      : (std::abs(along) < small_length ? Symmetry_kind::rotation : Symmetry_kind::screw);
    } else {
      s.vector = scaled ? b : Vector3(image - center);
      s.kind = scaled ? Symmetry_kind::similarity : Symmetry_kind::translation;
    }
    return;
  }
  // orientation reversing: Q = -S with S a rotation by psi about m
  const Vector3 omega = so3_log(Matrix3(-Q));
  const double psi = omega.norm();
  if(psi < small_angle) { // Q = -I
    s.vector = scaled ? fixed_point(I - L, b) : Vector3(0.5 * (image + center));
    s.kind = scaled ? Symmetry_kind::similarity : Symmetry_kind::point_reflection;
    return;
  }
  const Vector3 m = omega / psi;
  if(CGAL_PI - psi < small_angle) { // a reflection through the plane orthogonal to m
    const Vector3 t = scaled ? b : translation_with(Matrix3(I - 2. * m * m.transpose()));
    const double bn = t.dot(m);
    const Vector3 tangential = t - bn * m;
    s.plane_normal = m;
    s.plane_point = 0.5 * bn * m;
    s.vector = tangential;
    s.has_plane = true;
    s.kind = scaled ? Symmetry_kind::similarity
                    : (tangential.norm() < small_length ? Symmetry_kind::reflection : Symmetry_kind::glide_reflection);
    return;
  }
  s.axis_direction = m;
  s.angle = CGAL_PI - psi;
  s.axis_point = scaled ? fixed_point(I - L, b) : fixed_point(I - Q, translation_with(Q));
  s.has_axis = true;
  s.kind = scaled ? Symmetry_kind::similarity : Symmetry_kind::rotoreflection;
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_SYMMETRY_RECORD_H
