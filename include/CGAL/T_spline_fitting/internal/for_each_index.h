// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs independent per-item work over 0..n-1 (and two independent jobs), with TBB when the
// concurrency tag asks for it and TBB is linked, sequentially otherwise. The work must write item
// i's result into slot i only, so that the caller can reduce the slots in index order and get the
// same bits either way.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FOR_EACH_INDEX_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FOR_EACH_INDEX_H

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#endif

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

template <typename ConcurrencyTag, typename Function>
void for_each_index(std::size_t n, const Function& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i)
        f(i);
    });
    return;
  }
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable");
#endif
  for(std::size_t i = 0; i < n; ++i)
    f(i);
}

/// Runs `first` and `second`, at the same time when parallel; they must not share mutable state.
template <typename ConcurrencyTag, typename First, typename Second>
void invoke_both(const First& first, const Second& second)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_invoke(first, second);
    return;
  }
#endif
  first();
  second();
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FOR_EACH_INDEX_H
