// STREAM-like memory bandwidth of this machine (copy, scale, add, triad on arrays much larger than
// the caches), for the pair-loop bandwidth bound in docs/PERFORMANCE.md. Bytes are counted as
// STREAM does (reads + writes, no write-allocate traffic); the best of `repeats` passes is kept.
// Build and run: bash tools/bench/stream_bandwidth.sh
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 20'000'000;  // 160 MB each
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 10;
  std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {  // first touch by the threads that use the pages
    a[i] = 1.0;
    b[i] = 2.0;
    c[i] = 0.0;
  }
  const double s = 3.0;
  struct Kernel {
    const char* name;
    double bytes_per_element;
  };
  const Kernel kernels[4] = {{"copy", 16}, {"scale", 16}, {"add", 24}, {"triad", 24}};
  double best[4] = {1e30, 1e30, 1e30, 1e30};
  for (int r = 0; r < repeats; ++r) {
    for (int k = 0; k < 4; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      switch (k) {
        case 0:
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) c[i] = a[i];
          break;
        case 1:
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) b[i] = s * c[i];
          break;
        case 2:
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) c[i] = a[i] + b[i];
          break;
        default:
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
          break;
      }
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      best[k] = std::min(best[k], dt);
    }
  }
  std::printf("threads %d, %zu doubles per array, best of %d\n", omp_get_max_threads(), n, repeats);
  for (int k = 0; k < 4; ++k) {
    std::printf("%-6s %8.2f GB/s\n", kernels[k].name,
                kernels[k].bytes_per_element * static_cast<double>(n) / best[k] / 1e9);
  }
  std::printf("check %g\n", a[n / 2] + b[n / 3] + c[n / 5]);  // keeps the loops alive
  return 0;
}
