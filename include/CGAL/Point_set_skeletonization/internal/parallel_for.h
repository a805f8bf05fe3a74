// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PARALLEL_FOR_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PARALLEL_FOR_H

// Index loops run through CGAL::for_each with the concurrency tag. Each iteration writes
// only into its own slot, so that the result does not depend on the tag.

#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <boost/iterator/counting_iterator.hpp>
#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_group.h>
#include <tbb/parallel_sort.h>
#endif

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

// whether the tag runs the helpers below on several threads (the parallel tag, with TBB)
template <class ConcurrencyTag>
constexpr bool runs_in_parallel()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  return false;
#endif
}

template <class ConcurrencyTag, class Function>
void parallel_for(std::size_t n, const Function& f)
{
  if(n == 0) return;
  auto range = boost::make_iterator_range(boost::counting_iterator<std::size_t>(0),
                                          boost::counting_iterator<std::size_t>(n));
  CGAL::for_each<ConcurrencyTag>(range, [&](std::size_t i) -> bool { f(i); return true; });
}

// Sorts [first, last) by `less`, in parallel with the parallel tag. `less` must be a strict
// total order (no two elements equivalent), so that the result does not depend on the
// algorithm.
template <class ConcurrencyTag, class Iterator, class Less>
void sort_totally(Iterator first, Iterator last, const Less& less)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(runs_in_parallel<ConcurrencyTag>())
  {
    tbb::parallel_sort(first, last, less);
    return;
  }
#endif
  std::sort(first, last, less);
}

// Runs `f` and `g`, at the same time with the parallel tag, one after the other otherwise.
// `f` runs on the calling thread (whose allocator arena the rest of the run uses); `g` on
// the others, and a parallel loop inside `g` takes the calling thread too once `f` is done.
template <class ConcurrencyTag, class F, class G>
void run_concurrently(const F& f, const G& g)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(runs_in_parallel<ConcurrencyTag>())
  {
    tbb::task_group others;
    others.run([&] { g(); });
    try { f(); }
    catch(...) { others.cancel(); others.wait(); throw; }
    others.wait();
    return;
  }
#endif
  f();
  g();
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PARALLEL_FOR_H
