#include "sph/core/cell_list.hpp"

#include "sph/core/parallel.hpp"

#include <omp.h>

#include <stdexcept>

#include <fmt/format.h>

namespace wec::sph {

template <int Dim>
CellList<Dim>::CellList(const std::array<double, Dim>& lower, const std::array<double, Dim>& upper,
                        double min_cell_size) {
  if (!(min_cell_size > 0.0)) throw std::invalid_argument("CellList: cell size must be positive");
  // A hair larger than the support, so rounding in (x - lower)/size can never put two points
  // closer than the support more than one cell apart.
  const double size = min_cell_size * (1.0 + 1e-12);
  inv_cell_ = 1.0 / size;
  lower_ = lower;
  std::size_t cells = 1;
  for (int d = 0; d < Dim; ++d) {
    const double extent = std::max(upper[d] - lower[d], 0.0);
    count_[d] = std::max(1, static_cast<int>(std::ceil(extent * inv_cell_)));
    cells *= static_cast<std::size_t>(count_[d]);
  }
  if (cells > (std::size_t{1} << 31))
    throw std::invalid_argument(fmt::format("CellList: {} cells is too many", cells));
  begin_.assign(cells + 1, 0);
}

template <int Dim>
void CellList<Dim>::build(const double* position, std::size_t n, std::vector<std::size_t>& order) {
  // find each point's cell
  key_.resize(n);
#pragma omp parallel for schedule(static) if (n > static_cast <std::size_t>(kParallelMin))
  for (std::size_t i = 0; i < n; ++i)
    key_[i] = static_cast<std::uint32_t>(linear(cell_of(position + i * Dim)));
  // counting sort, stable (keeps the previous order inside a cell, so the result is unique and
  // does not depend on the thread count): each thread counts its static range of points per
  // cell, a point's slot is then the cell's start plus the counts of the threads before it in that
  // cell plus its rank in its own range
  order.resize(n);
  const std::size_t cells = begin_.size() - 1;
  const bool parallel = n > static_cast<std::size_t>(kParallelMin);
  const int threads = parallel ? omp_get_max_threads() : 1;
  thread_count_.assign(static_cast<std::size_t>(threads) * cells, 0u);
#pragma omp parallel num_threads(threads) if (parallel)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    std::size_t first, last;
    static_range(n, t, nt, first, last);
    std::uint32_t* mine = thread_count_.data() + static_cast<std::size_t>(t) * cells;
    for (std::size_t i = first; i < last; ++i) ++mine[key_[i]];
#pragma omp barrier
#pragma omp single
    {
      // cell-major, thread-minor offsets; begin_ gets each cell's first slot
      std::uint32_t running = 0;
      for (std::size_t c = 0; c < cells; ++c) {
        begin_[c] = running;
        for (int s = 0; s < nt; ++s) {
          std::uint32_t& k = thread_count_[static_cast<std::size_t>(s) * cells + c];
          const std::uint32_t count = k;
          k = running;
          running += count;
        }
      }
      begin_[cells] = running;
    }
    for (std::size_t i = first; i < last; ++i) order[mine[key_[i]]++] = i;
  }
  sorted_cell_.resize(n);
#pragma omp parallel for schedule(static) if (n > static_cast <std::size_t>(kParallelMin))
  for (std::size_t k = 0; k < n; ++k) sorted_cell_[k] = cell_of(position + order[k] * Dim);
}

template class CellList<2>;
template class CellList<3>;

}  // namespace wec::sph
