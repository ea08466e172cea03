#include "sph/core/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "sph/core/particles.hpp"

namespace wec::sph {

template <int Dim>
void build_neighbour_list(const CellList<Dim>& cells, const double* position, const int* kind,
                          const std::uint32_t* fluid_prefix, std::size_t n, double radius,
                          NeighbourList& list) {
  constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
  const double r2max = radius * radius;
  list.radius = radius;
  std::vector<std::size_t>& count = list.begin;  // neighbours of i at [i + 1], summed below
  count.assign(n + 1, 0);
  const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
  // Each thread fills its own buffer for its block of i (static schedule: one contiguous block
  // per thread), writing every candidate and advancing only for a neighbour, so the scan has no
  // unpredictable branch. The blocks are copied into place once the offsets are known.
  auto& buffers = list.thread_buffers;
  std::vector<std::size_t> first_i, end_i, used_by;
#pragma omp parallel if (sn > 256)
  {
    const int t = omp_get_thread_num();
#pragma omp single
    {
      buffers.resize(std::max<std::size_t>(buffers.size(), omp_get_num_threads()));
      first_i.assign(omp_get_num_threads(), n);
      end_i.assign(omp_get_num_threads(), n);
      used_by.assign(omp_get_num_threads(), 0);
    }
    auto& buf = buffers[t];
    std::size_t used = 0;
#pragma omp for schedule(static)
    for (std::ptrdiff_t si = 0; si < sn; ++si) {
      const std::size_t i = static_cast<std::size_t>(si);
      if (first_i[t] == n) first_i[t] = i;
      end_i[t] = i + 1;
      const std::size_t used_before = used;
      const double* xi = position + i * Dim;
      const bool fluid_i = kind[i] == kFluid;
      const auto& cell_i = cells.cell_of_sorted(i);
      bool wet = fluid_i;
      if (!wet)
        cells.for_each_candidate_run(cell_i, [&](std::size_t b, std::size_t e) {
          wet = wet || fluid_prefix[e] > fluid_prefix[b];
        });
      if (wet)
        cells.for_each_candidate_run(cell_i, [&](std::size_t b, std::size_t e) {
          if (buf.size() < used + (e - b)) buf.resize(std::max(2 * buf.size(), used + (e - b)));
          std::uint32_t* out = buf.data();
          for (std::size_t j = std::max(b, i + 1); j < e; ++j) {
            double r2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
              const double dx = xi[d] - position[j * Dim + d];
              r2 += dx * dx;
            }
            out[used] = static_cast<std::uint32_t>(j);
            used += (r2 < r2max) & (fluid_i | (kind[j] == kFluid));
          }
        });
      count[i + 1] = used - used_before;
    }
    used_by[t] = used;  // the buffer keeps its size (only grows): no zero-fill next step
#pragma omp barrier
    // offsets: each thread's block of i starts after the neighbours of the threads before it
#pragma omp single
    {
      std::size_t total = 0;
      for (std::size_t s = 0; s < used_by.size(); ++s) {
        const std::size_t u = used_by[s];
        used_by[s] = total;  // now the start of thread s's block in the index
        total += u;
      }
      list.index.resize(total);
    }
    if (first_i[t] < n) {
      std::size_t running = used_by[t];
      for (std::size_t i = first_i[t]; i < end_i[t]; ++i) {
        running += count[i + 1];
        count[i + 1] = running;
      }
      const std::size_t mine = running - used_by[t];
      std::memcpy(list.index.data() + used_by[t], buf.data(), mine * sizeof(std::uint32_t));
    }
  }
}

template void build_neighbour_list<2>(const CellList<2>&, const double*, const int*,
                                      const std::uint32_t*, std::size_t, double, NeighbourList&);
template void build_neighbour_list<3>(const CellList<3>&, const double*, const int*,
                                      const std::uint32_t*, std::size_t, double, NeighbourList&);

}  // namespace wec::sph
