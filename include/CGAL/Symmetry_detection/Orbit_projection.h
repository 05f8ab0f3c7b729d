// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_ORBIT_PROJECTION_H
#define CGAL_SYMMETRY_DETECTION_ORBIT_PROJECTION_H

#include <Eigen/Core>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief The result of projecting a log-vector `p` onto a k-orbit with basis `G` (7 x k).
*/
struct Orbit_projection
{
  /// distance from `p` to the orbit, in the metric's (squared) units.
  double distance = 0;
  /// the coefficients `r` (size k) of the closest orbit element `G r`.
  Eigen::VectorXd coefficients;
  /// translation of the optimal change of frame (zero for a non-invariant metric).
  Eigen::Vector3d frame_translation = Eigen::Vector3d::Zero();
  /// value of the minimised weighted Euclidean objective \f$ |Ad_F (p - G r)|_E^2 \f$.
  double objective = 0;
  /// number of alternations performed.
  int iterations = 0;
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_ORBIT_PROJECTION_H
