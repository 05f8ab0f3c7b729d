// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SYMMETRY_GROUP_H
#define CGAL_SYMMETRY_DETECTION_SYMMETRY_GROUP_H

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief The point group of a whole input: its global isometries, closed
under composition (`find_symmetry_group()`).
*/
struct Symmetry_group
{
  /// \brief An element of the group other than the identity.
  struct Element
  {
    /// the isometry, \f$ x \mapsto c + Q (x - c) \f$ about `Symmetry_group::center`, as a 4x4 matrix
    Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
    std::size_t symmetry = 0; ///< index of the symmetry that is this element (or its inverse)
    bool inverse = false;     ///< whether the element is the inverse of that symmetry
  };

  /// Schoenflies symbol: `C1` (no symmetry), `Cs`, `Ci`, `Cn`, `Cnv`, `Cnh`, `S2n`, `Dn`, `Dnh`, `Dnd`,
  /// `T`, `Td`, `Th`, `O`, `Oh`, `I`, `Ih`; for a continuous group `Cinf`, `Cinfv`, `Cinfh`, `Dinf` or `Dinfh`
  std::string name = "C1";
  /// number of elements, the identity included (of the finite part found, if `continuous`)
  std::size_t order = 1;
  /// whether the principal axis holds for every angle (a surface of revolution)
  bool continuous = false;
  Eigen::Vector3d center = Eigen::Vector3d::Zero(); ///< the point every element fixes (`C1`: the area centroid, or zero if nothing was detected)
  std::vector<std::size_t> generators; ///< indices of the symmetries that generate the group
  std::vector<Element> elements;       ///< every element but the identity (if `continuous`, those among the symmetries)
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SYMMETRY_GROUP_H
