// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_ORBIT_KIND_H
#define CGAL_SYMMETRY_DETECTION_ORBIT_KIND_H

#include <string>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

The kinds of orbit, by the geometry of their generators.
*/
enum class Orbit_kind
{
  rotational,    ///< powers of a rotation about one axis (a ring of copies, a gear, a surface of revolution)
  translational, ///< multiples of one translation (a row of copies)
  helical,       ///< powers of a screw motion (a helix of copies)
  scaling,       ///< powers of a similarity with a scale other than 1 (a spiral)
  lattice        ///< integer combinations of two or three translations (a grid of copies)
};

/// returns the name used in the JSON output ("rotational", "translational", ...).
inline std::string to_string(Orbit_kind kind)
{
  switch(kind) {
  case Orbit_kind::rotational: return "rotational";
  case Orbit_kind::translational: return "translational";
  case Orbit_kind::helical: return "helical";
  case Orbit_kind::scaling: return "scaling";
  default: return "lattice";
  }
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_ORBIT_KIND_H
