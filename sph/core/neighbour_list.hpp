#pragma once
// Verlet neighbour list: for every particle, the particles within `radius` (the kernel support
// plus a skin) that it interacts with, in the cell list's fixed order. Built once per step from
// the cell list and used by both force evaluations of the step, so each evaluation visits about
// 1.2 candidates per pair in the support instead of 2.9 (2D) or 6.4 (3D) for the 3^dim cells.
// Each pair is listed once, under its lower index.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/core/cell_list.hpp"

namespace wec::sph {

struct NeighbourList {
  std::vector<std::size_t> begin;  // n + 1 offsets into index
  std::vector<std::uint32_t> index;
  double radius = 0.0;
  // per-thread scratch kept between builds, so a step neither allocates nor zero-fills (fresh
  // pages every step serialised the threads on page faults)
  std::vector<std::vector<std::uint32_t>> thread_buffers;
  std::vector<double> cell_smoothing_length;  // variable resolution: scratch, per cell
  std::size_t size() const { return begin.empty() ? 0 : begin.size() - 1; }
};

// For each sorted particle i, the particles j > i with |x_i - x_j| < radius and at least one of
// the two of kind `fluid` (boundary particles interact with fluid only): every unordered pair
// once, for a pair loop that adds to both ends. The cell list must have been built on
// the same positions with cells at least `radius` wide. fluid_prefix[k] counts the fluid
// particles among sorted [0, k) (n + 1 entries): a boundary particle with no fluid in its cells
// (most of a dry tank) skips its candidates. Deterministic for any thread count.
template <int Dim>
void build_neighbour_list(const CellList<Dim>& cells, const double* position, const int* kind,
                          const std::uint32_t* fluid_prefix, std::size_t n, double radius,
                          NeighbourList& list);

// Variable resolution (sph/core/resolution.hpp): the same with the pairs closer than
// h_i + h_j + skin, each pair's own support plus the skin. The cells must be at least
// 2 min(h) + skin wide; a particle scans as many rings of cells as the largest h needs, but only
// the cells whose own largest h could bring a neighbour that close, so a fine particle among
// fine ones scans what the uniform list does. list.radius becomes 2 max(h) + skin.
template <int Dim>
void build_variable_neighbour_list(const CellList<Dim>& cells, const double* position,
                                   const int* kind, const double* smoothing_length,
                                   const std::uint32_t* fluid_prefix, std::size_t n, double skin,
                                   NeighbourList& list);

}  // namespace wec::sph
