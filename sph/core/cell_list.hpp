#pragma once
// Cell-linked list: a uniform grid of cells no smaller than the kernel support, and particles
// sorted by cell so that the candidates of a particle are a few contiguous runs of memory.
// Points outside the grid are clamped into the border cells; clamping never separates two points
// closer than one cell size, so the search stays exact for every point.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace wec::sph {

template <int Dim>
class CellList {
 public:
  using Cell = std::array<int, Dim>;

  CellList() = default;
  // Grid over [lower, upper]; cells are at least `min_cell_size` wide in every direction.
  CellList(const std::array<double, Dim>& lower, const std::array<double, Dim>& upper,
           double min_cell_size);

  // Stable sort of n points by cell: afterwards sorted slot k holds point order[k], and the
  // cell ranges below refer to the sorted order. Points must be finite.
  void build(const double* position, std::size_t n, std::vector<std::size_t>& order);

  Cell cell_of(const double* x) const {
    Cell c;
    for (int d = 0; d < Dim; ++d) {
      const double s = std::floor((x[d] - lower_[d]) * inv_cell_);
      c[d] = s < 0.0 ? 0 : (s >= count_[d] ? count_[d] - 1 : static_cast<int>(s));
    }
    return c;
  }
  std::size_t linear(const Cell& c) const {
    std::size_t k = static_cast<std::size_t>(c[Dim - 1]);
    for (int d = Dim - 2; d >= 0; --d) k = k * count_[d] + c[d];
    return k;
  }

  // Calls fn(begin, end) for each contiguous run [begin, end) of sorted particles in the cells
  // around `c` (one run per row of 3 cells along x), in a fixed order.
  template <class Fn>
  void for_each_candidate_run(const Cell& c, Fn&& fn) const {
    const int x0 = std::max(c[0] - 1, 0), x1 = std::min(c[0] + 1, count_[0] - 1);
    if constexpr (Dim == 2) {
      for (int z = std::max(c[1] - 1, 0); z <= std::min(c[1] + 1, count_[1] - 1); ++z) {
        const std::size_t row = static_cast<std::size_t>(z) * count_[0];
        fn(begin_[row + x0], begin_[row + x1 + 1]);
      }
    } else {
      for (int z = std::max(c[2] - 1, 0); z <= std::min(c[2] + 1, count_[2] - 1); ++z)
        for (int y = std::max(c[1] - 1, 0); y <= std::min(c[1] + 1, count_[1] - 1); ++y) {
          const std::size_t row =
              (static_cast<std::size_t>(z) * count_[1] + y) * static_cast<std::size_t>(count_[0]);
          fn(begin_[row + x0], begin_[row + x1 + 1]);
        }
    }
  }

  // Calls fn(linear, begin, end, distance) for each cell within `reach` cells of `c` (distance:
  // the largest of the per-axis cell offsets), in ascending linear order, so the sorted particles
  // [begin, end) come in ascending order too. Points in cells `distance` apart are at least
  // (distance - 1) cell sizes apart.
  template <class Fn>
  void for_each_cell_within(const Cell& c, int reach, Fn&& fn) const {
    std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int d = 0; d < Dim; ++d) {
      lo[d] = std::max(c[d] - reach, 0);
      hi[d] = std::min(c[d] + reach, count_[d] - 1);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          int distance = std::max(std::abs(x - c[0]), std::abs(y - c[1]));
          std::size_t k = static_cast<std::size_t>(y) * count_[0] + x;
          if constexpr (Dim == 3) {
            distance = std::max(distance, std::abs(z - c[2]));
            k += static_cast<std::size_t>(z) * count_[1] * count_[0];
          }
          fn(k, static_cast<std::size_t>(begin_[k]), static_cast<std::size_t>(begin_[k + 1]),
             distance);
        }
  }
  // Sorted particles of the cell of linear index k: [cell_begin(k), cell_begin(k + 1)).
  std::size_t cell_begin(std::size_t k) const { return begin_[k]; }

  std::size_t cell_count() const { return begin_.empty() ? 0 : begin_.size() - 1; }
  double cell_size() const { return 1.0 / inv_cell_; }
  // Cell of sorted particle k (valid after build()).
  const Cell& cell_of_sorted(std::size_t k) const { return sorted_cell_[k]; }

 private:
  std::array<double, Dim> lower_{};
  std::array<int, Dim> count_{};
  double inv_cell_ = 1.0;
  std::vector<std::uint32_t> begin_;         // cell_count + 1 offsets into the sorted order
  std::vector<std::uint32_t> key_;           // scratch: linear cell of each unsorted point
  std::vector<std::uint32_t> thread_count_;  // scratch: per thread and cell, counts then slots
  std::vector<Cell> sorted_cell_;
};

}  // namespace wec::sph
