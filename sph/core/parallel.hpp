#pragma once
// Loops over fewer elements than this run on one thread: below it, starting a parallel region
// costs more than the loop (and a lot more when the cores are shared).
#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wec::sph {
inline constexpr std::ptrdiff_t kParallelMin = 4096;

// The range [first, last) of `n` items that thread t of `threads` takes in a static split: the
// split `#pragma omp for schedule(static)` makes for a loop without chunk size (contiguous, in
// thread order), so a scan over it can use each thread's own partial sum.
inline void static_range(std::size_t n, int t, int threads, std::size_t& first, std::size_t& last) {
  const std::size_t base = n / static_cast<std::size_t>(threads);
  const std::size_t extra = n % static_cast<std::size_t>(threads);
  const std::size_t ut = static_cast<std::size_t>(t);
  first = ut * base + (ut < extra ? ut : extra);
  last = first + base + (ut < extra ? 1 : 0);
}

// In-place inclusive prefix sum of out[1..n] with out[0] kept (offsets: out[k] = out[0] + sum of
// the counts at 1..k), in parallel over static thread ranges. Integer sums: the result is exact
// and does not depend on the thread count.
template <class T>
void inclusive_scan_offsets(std::vector<T>& out) {
  const std::size_t n = out.empty() ? 0 : out.size() - 1;
  if (n < static_cast<std::size_t>(kParallelMin)) {
    for (std::size_t k = 1; k <= n; ++k) out[k] += out[k - 1];
    return;
  }
  std::vector<T> partial;
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
#pragma omp single
    partial.assign(static_cast<std::size_t>(threads) + 1, T{});
    std::size_t first, last;
    static_range(n, t, threads, first, last);
    T sum{};
    for (std::size_t k = first; k < last; ++k) sum += out[k + 1];
    partial[static_cast<std::size_t>(t) + 1] = sum;
#pragma omp barrier
#pragma omp single
    {
      partial[0] = out[0];
      for (int s = 1; s <= threads; ++s) partial[s] += partial[s - 1];
    }
    T running = partial[static_cast<std::size_t>(t)];
    for (std::size_t k = first; k < last; ++k) {
      running += out[k + 1];
      out[k + 1] = running;
    }
  }
}

// The indices k in [0, n) with keep(k), ascending (a stable compaction), into `out`, found in
// parallel over static thread ranges; the same list for any thread count.
template <class Keep>
void select_indices(std::size_t n, Keep&& keep, std::vector<std::uint32_t>& out) {
  if (n < static_cast<std::size_t>(kParallelMin)) {
    out.clear();
    for (std::size_t k = 0; k < n; ++k)
      if (keep(k)) out.push_back(static_cast<std::uint32_t>(k));
    return;
  }
  std::vector<std::size_t> start;
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
#pragma omp single
    start.assign(static_cast<std::size_t>(threads) + 1, 0);
    std::size_t first, last;
    static_range(n, t, threads, first, last);
    std::size_t count = 0;
    for (std::size_t k = first; k < last; ++k) count += keep(k) ? 1 : 0;
    start[static_cast<std::size_t>(t) + 1] = count;
#pragma omp barrier
#pragma omp single
    {
      for (int s = 1; s <= threads; ++s) start[s] += start[s - 1];
      out.resize(start[static_cast<std::size_t>(threads)]);
    }
    std::size_t at = start[static_cast<std::size_t>(t)];
    for (std::size_t k = first; k < last; ++k)
      if (keep(k)) out[at++] = static_cast<std::uint32_t>(k);
  }
}

}  // namespace wec::sph
