// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_PRECONDITION_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_PRECONDITION_H

#include <CGAL/assertions.h>

#include <stdexcept>
#include <string>

/// \cond SKIP_IN_MANUAL

// A precondition of a public function on its input. Where CGAL's
// preconditions are checked (debug builds: no `NDEBUG`, or `CGAL_DEBUG`), a
// violation is CGAL's: `CGAL::precondition_fail()`, by default a
// `CGAL::Precondition_exception` whose `message()` is MSG. Where they are not
// (release builds), it is still never left to undefined behaviour or a
// silent garbage answer: `std::invalid_argument(MSG)`. Both derive from
// `std::logic_error`. EX is evaluated again only once it has failed, and
// must have no side effect.
#define CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(EX, MSG)                                                           \
  do {                                                                                                              \
    if(!(EX)) {                                                                                                     \
      const std::string cgal_symmetry_detection_message(MSG);                                                       \
      CGAL_precondition_msg(EX, cgal_symmetry_detection_message.c_str());                                           \
      throw std::invalid_argument(cgal_symmetry_detection_message);                                                 \
    }                                                                                                               \
  } while(false)

/// \endcond

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_PRECONDITION_H
