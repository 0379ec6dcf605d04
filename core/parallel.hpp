// Small OpenMP helpers for the per-step scans over all particles, which must not stay serial
// next to a parallel pair loop (Amdahl: a few per cent serial caps two threads well below 2x).
#pragma once

#include <algorithm>
#include <cstddef>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace geosph {

// Threads a parallel region will have, and this thread's number in it (1 and 0 without OpenMP).
inline int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}
inline int thread_index() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

// Smallest i in [0, n) with bad(i), or n when there is none; the same answer on any thread count.
template <class Pred>
std::size_t first_index_where(std::size_t n, Pred bad) {
  long first = static_cast<long>(n);
  const long count = static_cast<long>(n);
#pragma omp parallel for schedule(static) reduction(min : first)
  for (long i = 0; i < count; ++i)
    if (i < first && bad(static_cast<std::size_t>(i))) first = std::min(first, i);
  return static_cast<std::size_t>(first);
}

}  // namespace geosph
