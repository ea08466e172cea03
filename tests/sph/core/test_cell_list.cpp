// Neighbour search with the cell list equals a brute-force O(N^2) search (2D, 3D), including
// points on cell edges and pairs exactly one support apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "sph/core/cell_list.hpp"

namespace {

template <int Dim>
void check_against_brute_force(std::vector<double> pts, double support, double lo, double hi) {
  using wec::sph::CellList;
  const std::size_t n = pts.size() / Dim;
  std::array<double, Dim> lower, upper;
  lower.fill(lo);
  upper.fill(hi);
  CellList<Dim> cells(lower, upper, support);
  std::vector<std::size_t> order;
  cells.build(pts.data(), n, order);
  std::vector<double> sorted(pts.size());
  for (std::size_t k = 0; k < n; ++k)
    for (int d = 0; d < Dim; ++d) sorted[k * Dim + d] = pts[order[k] * Dim + d];
  auto dist2 = [&](const double* a, const double* b) {
    double s = 0;
    for (int d = 0; d < Dim; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
    return s;
  };
  const double s2 = support * support;
  std::set<std::pair<std::size_t, std::size_t>> fast, brute;
  for (std::size_t k = 0; k < n; ++k) {
    // the sorted copy must map onto the same cell the list recorded
    EXPECT_EQ(cells.cell_of(&sorted[k * Dim]), cells.cell_of_sorted(k));
    cells.for_each_candidate_run(cells.cell_of_sorted(k), [&](std::size_t b, std::size_t e) {
      for (std::size_t j = b; j < e; ++j)
        if (j != k && dist2(&sorted[k * Dim], &sorted[j * Dim]) < s2)
          fast.insert({order[k], order[j]});
    });
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && dist2(&pts[i * Dim], &pts[j * Dim]) < s2) brute.insert({i, j});
  EXPECT_GT(brute.size(), n);  // the test is not vacuous
  EXPECT_EQ(fast, brute);
}

template <int Dim>
std::vector<double> random_points(std::size_t n, double lo, double hi, double cell, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::uniform_int_distribution<int> grid(0, static_cast<int>((hi - lo) / cell));
  std::vector<double> p;
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) p.push_back(u(rng));
  // points exactly on cell edges, and pairs exactly one cell (the support) apart
  for (std::size_t i = 0; i < n / 4; ++i) {
    std::array<double, Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = i % 2 ? lo + grid(rng) * cell : u(rng);
    x[i % Dim] = lo + grid(rng) * cell;
    for (int d = 0; d < Dim; ++d) p.push_back(x[d]);
    x[(i + 1) % Dim] += cell;
    for (int d = 0; d < Dim; ++d) p.push_back(x[d]);
  }
  // points outside the grid (clamped into the border cells)
  for (int d = 0; d < Dim; ++d) p.push_back(hi + 0.3 * cell);
  for (int d = 0; d < Dim; ++d) p.push_back(hi + 0.9 * cell);
  for (int d = 0; d < Dim; ++d) p.push_back(lo - 2.5 * cell);
  return p;
}

}  // namespace

TEST(CellList, MatchesBruteForce2D) {
  const double support = 0.1;
  check_against_brute_force<2>(random_points<2>(1500, 0.0, 1.0, support, 1), support, 0.0, 1.0);
  // a support that does not divide the box
  check_against_brute_force<2>(random_points<2>(1500, -0.3, 0.77, 0.0731, 2), 0.0731, -0.3, 0.77);
}

TEST(CellList, MatchesBruteForce3D) {
  const double support = 0.15;
  check_against_brute_force<3>(random_points<3>(2000, 0.0, 1.0, support, 3), support, 0.0, 1.0);
}

TEST(CellList, SortIsStableAndGroupsByCell) {
  std::vector<double> p = {0.05, 0.05, 0.95, 0.95, 0.06, 0.04, 0.94, 0.96};
  wec::sph::CellList<2> cells({0.0, 0.0}, {1.0, 1.0}, 0.1);
  std::vector<std::size_t> order;
  cells.build(p.data(), 4, order);
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 2, 1, 3}));
}
