// Small OpenMP helpers for the per-step scans over all particles, which must not stay serial
// next to a parallel pair loop (Amdahl: a few per cent serial caps two threads well below 2x).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>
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

// Sums of K numbers over [0, n): add(i, sums) adds particle i's; the same answer on any thread
// count (fixed chunks, summed in their order).
template <std::size_t K, class Add>
std::array<double, K> chunked_sums(std::size_t n, Add add) {
  constexpr std::size_t kChunk = 1024;
  const long chunks = static_cast<long>((n + kChunk - 1) / kChunk);
  std::vector<std::array<double, K>> part(static_cast<std::size_t>(chunks));
#pragma omp parallel for schedule(static)
  for (long c = 0; c < chunks; ++c) {
    std::array<double, K> s{};
    const std::size_t i0 = static_cast<std::size_t>(c) * kChunk, i1 = std::min(n, i0 + kChunk);
    for (std::size_t i = i0; i < i1; ++i) add(i, s);
    part[static_cast<std::size_t>(c)] = s;
  }
  std::array<double, K> total{};
  for (const auto& s : part)
    for (std::size_t k = 0; k < K; ++k) total[k] += s[k];
  return total;
}

}  // namespace geosph
