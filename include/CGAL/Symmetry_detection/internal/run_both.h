// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Two independent tasks, run concurrently (TBB) unless the concurrency tag
// is sequential.

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_RUN_BOTH_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_RUN_BOTH_H

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_invoke.h>
#endif

#include <type_traits>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

template <class ConcurrencyTag, class F, class G>
void run_both(const F& f, const G& g)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(!std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value) {
    tbb::parallel_invoke(f, g);
    return;
  }
#endif
  f();
  g();
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_RUN_BOTH_H
