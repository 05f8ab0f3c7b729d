// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SYMMETRY_KIND_H
#define CGAL_SYMMETRY_DETECTION_SYMMETRY_KIND_H

#include <string>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

The kinds of symmetry, by the geometry of the transformation.
*/
enum class Symmetry_kind
{
  reflection,       ///< through a plane
  rotation,         ///< about an axis
  translation,      ///< by a vector
  screw,            ///< rotation about an axis and translation along it
  glide_reflection, ///< reflection and translation parallel to the plane
  rotoreflection,   ///< rotation about an axis and reflection through the plane orthogonal to it
  point_reflection, ///< through a point
  similarity        ///< a uniform scale other than 1 (with a rotation or reflection)
};

/// returns the name used in the JSON output ("reflection", "rotation", ...).
inline std::string to_string(Symmetry_kind kind)
{
  switch(kind) {
  case Symmetry_kind::reflection: return "reflection";
  case Symmetry_kind::rotation: return "rotation";
  case Symmetry_kind::translation: return "translation";
  case Symmetry_kind::screw: return "screw";
  case Symmetry_kind::glide_reflection: return "glide_reflection";
  case Symmetry_kind::rotoreflection: return "rotoreflection";
  case Symmetry_kind::point_reflection: return "point_reflection";
  default: return "similarity";
  }
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SYMMETRY_KIND_H
