// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_RECORD_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_RECORD_H

#include <CGAL/Symmetry_detection/Orbit_kind.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// An orbit as the orbit stage computes it, in double coordinates of the
// input: what the public `Orbit` holds and presents in the kernel's types
// (its accessors document the fields).
struct Orbit_record
{
  Orbit_kind kind = Orbit_kind::rotational;
  std::size_t dimension = 1;                                 // number of generators
  std::vector<Eigen::Matrix4d> generators;                   // 4x4 matrices on homogeneous points
  std::vector<Eigen::Matrix<double, 7, 1> > generator_logs;  // their log-vectors, input units
  std::size_t order = 0;                                     // instances on the input; 0 if continuous
  bool continuous = false;
  std::vector<std::size_t> members;                          // indices into the symmetries
  std::vector<std::vector<int> > coefficients;               // per member, on the generators
  std::size_t votes = 0;                                     // sum of the members' votes
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();      // rotational and helical orbits
  Eigen::Vector3d axis_direction = Eigen::Vector3d::Zero();  // unit
  double angle = 0;                                          // of the first generator, radians
  Eigen::Vector3d step = Eigen::Vector3d::Zero();            // of the first generator
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_RECORD_H
