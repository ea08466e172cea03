#include "sph/core/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sph/core/particles.hpp"

namespace wec::sph {

namespace {

// The list's frame: for each sorted i, scan(i, buf, used) appends i's neighbours j > i to the
// thread's buffer (growing it as needed) and advances `used`; the blocks of the threads are then
// joined in slot order, so the list does not depend on the thread count. Each thread fills its
// own buffer for its block of i (static schedule: one contiguous block per thread).
template <class Scan>
void build_list(std::size_t n, NeighbourList& list, Scan&& scan) {
  std::vector<std::size_t>& count = list.begin;  // neighbours of i at [i + 1], summed below
  count.assign(n + 1, 0);
  const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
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
      scan(i, buf, used);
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
      // (a thread with no pairs may hold empty buffers: memcpy of null pointers is undefined)
      if (mine > 0)
        std::memcpy(list.index.data() + used_by[t], buf.data(), mine * sizeof(std::uint32_t));
    }
  }
}

template <int Dim>
double distance2(const double* a, const double* b) {
  double r2 = 0.0;
  for (int d = 0; d < Dim; ++d) r2 += (a[d] - b[d]) * (a[d] - b[d]);
  return r2;
}

void reserve(std::vector<std::uint32_t>& buf, std::size_t needed) {
  if (buf.size() < needed) buf.resize(std::max(2 * buf.size(), needed));
}

}  // namespace

template <int Dim>
void build_neighbour_list(const CellList<Dim>& cells, const double* position, const int* kind,
                          const std::uint32_t* fluid_prefix, std::size_t n, double radius,
                          NeighbourList& list) {
  constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
  const double r2max = radius * radius;
  list.radius = radius;
  // every candidate is written and `used` advances only for a neighbour, so the scan has no
  // unpredictable branch
  build_list(n, list, [&](std::size_t i, std::vector<std::uint32_t>& buf, std::size_t& used) {
    const double* xi = position + i * Dim;
    const bool fluid_i = kind[i] == kFluid;
    const auto& cell_i = cells.cell_of_sorted(i);
    bool wet = fluid_i;
    if (!wet)
      cells.for_each_candidate_run(cell_i, [&](std::size_t b, std::size_t e) {
        wet = wet || fluid_prefix[e] > fluid_prefix[b];
      });
    if (!wet) return;
    cells.for_each_candidate_run(cell_i, [&](std::size_t b, std::size_t e) {
      reserve(buf, used + (e - b));
      std::uint32_t* out = buf.data();
      for (std::size_t j = std::max(b, i + 1); j < e; ++j) {
        out[used] = static_cast<std::uint32_t>(j);
        used += (distance2<Dim>(xi, position + j * Dim) < r2max) & (fluid_i | (kind[j] == kFluid));
      }
    });
  });
}

template <int Dim>
void build_variable_neighbour_list(const CellList<Dim>& cells, const double* position,
                                   const int* kind, const double* smoothing_length,
                                   const std::uint32_t* fluid_prefix, std::size_t n, double skin,
                                   NeighbourList& list) {
  constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
  // the largest smoothing length in each cell (0: empty), and the reach that the largest pair
  // support plus the skin needs in cells
  const std::size_t ncell = cells.cell_count();
  std::vector<double>& cell_h = list.cell_smoothing_length;
  cell_h.assign(ncell, 0.0);
  double h_max = 0.0;
  const std::ptrdiff_t sc = static_cast<std::ptrdiff_t>(ncell);
#pragma omp parallel for schedule(static) reduction(max : h_max) if (sc > 4096)
  for (std::ptrdiff_t k = 0; k < sc; ++k) {
    double m = 0.0;
    for (std::size_t i = cells.cell_begin(k); i < cells.cell_begin(k + 1); ++i)
      m = std::max(m, smoothing_length[i]);
    cell_h[k] = m;
    h_max = std::max(h_max, m);
  }
  const double cell = cells.cell_size();
  const int reach = std::max(1, static_cast<int>(std::ceil((2.0 * h_max + skin) / cell)));
  list.radius = 2.0 * h_max + skin;
  build_list(n, list, [&](std::size_t i, std::vector<std::uint32_t>& buf, std::size_t& used) {
    const double* xi = position + i * Dim;
    const double hi = smoothing_length[i];
    const bool fluid_i = kind[i] == kFluid;
    const auto& cell_i = cells.cell_of_sorted(i);
    // a cell `distance` away can hold a neighbour only if its points can be nearer than
    // h_i + h_j + skin
    auto near = [&](std::size_t k, int distance) {
      return cell_h[k] > 0.0 && (distance - 1) * cell < hi + cell_h[k] + skin;
    };
    bool wet = fluid_i;
    if (!wet)
      cells.for_each_cell_within(
          cell_i, reach, [&](std::size_t k, std::size_t b, std::size_t e, int distance) {
            wet = wet || (near(k, distance) && fluid_prefix[e] > fluid_prefix[b]);
          });
    if (!wet) return;
    cells.for_each_cell_within(cell_i, reach,
                               [&](std::size_t k, std::size_t b, std::size_t e, int distance) {
                                 if (e <= i + 1 || !near(k, distance)) return;
                                 reserve(buf, used + (e - b));
                                 std::uint32_t* out = buf.data();
                                 for (std::size_t j = std::max(b, i + 1); j < e; ++j) {
                                   const double rmax = hi + smoothing_length[j] + skin;
                                   out[used] = static_cast<std::uint32_t>(j);
                                   used += (distance2<Dim>(xi, position + j * Dim) < rmax * rmax) &
                                           (fluid_i | (kind[j] == kFluid));
                                 }
                               });
  });
}

template void build_neighbour_list<2>(const CellList<2>&, const double*, const int*,
                                      const std::uint32_t*, std::size_t, double, NeighbourList&);
template void build_neighbour_list<3>(const CellList<3>&, const double*, const int*,
                                      const std::uint32_t*, std::size_t, double, NeighbourList&);
template void build_variable_neighbour_list<2>(const CellList<2>&, const double*, const int*,
                                               const double*, const std::uint32_t*, std::size_t,
                                               double, NeighbourList&);
template void build_variable_neighbour_list<3>(const CellList<3>&, const double*, const int*,
                                               const double*, const std::uint32_t*, std::size_t,
                                               double, NeighbourList&);

}  // namespace wec::sph
