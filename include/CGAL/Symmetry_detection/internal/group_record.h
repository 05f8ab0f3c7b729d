// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_GROUP_RECORD_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_GROUP_RECORD_H

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// A point group as the group stage computes it, in double coordinates of the
// input: what the public `Symmetry_group` holds and presents in the kernel's
// types (its accessors document the fields).
struct Group_record
{
  struct Element
  {
    Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity(); // x -> c + Q (x - c)
    std::size_t symmetry = 0;                             // index into the symmetries
    bool inverse = false;                                 // the inverse of that symmetry
  };
  std::string name = "C1";                          // Schoenflies symbol
  std::size_t order = 1;                            // elements, the identity included
  bool continuous = false;
  Eigen::Vector3d center = Eigen::Vector3d::Zero(); // the point every element fixes
  std::vector<std::size_t> generators;              // indices into the symmetries
  std::vector<Element> elements;                    // all but the identity
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_GROUP_RECORD_H
