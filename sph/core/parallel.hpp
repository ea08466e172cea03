#pragma once
// Loops over fewer elements than this run on one thread: below it, starting a parallel region
// costs more than the loop (and a lot more when the cores are shared).
#include <cstddef>

namespace wec::sph {
inline constexpr std::ptrdiff_t kParallelMin = 4096;
}  // namespace wec::sph
