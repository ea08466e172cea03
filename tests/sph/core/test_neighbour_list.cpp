// The Verlet neighbour list equals a brute-force O(N^2) search (2D, 3D) for pairs i < j with the
// fluid/boundary rule (boundary-boundary pairs excluded), is ordered like the cell list, and does
// not depend on the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <set>
#include <utility>

#include "sph/core/neighbour_list.hpp"
#include "sph/core/particles.hpp"

namespace {

using wec::sph::CellList;
using wec::sph::NeighbourList;

template <int Dim>
struct Cloud {
  std::vector<double> x;  // cell-sorted
  std::vector<int> kind;
  std::vector<std::uint32_t> fluid_prefix;
  CellList<Dim> cells;
};

template <int Dim>
Cloud<Dim> make_cloud(std::size_t n, double radius, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(n * Dim);
  std::vector<int> kind(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) x[i * Dim + d] = u(rng);
    // a dry wall strip (x0 > 0.8, boundary only) and a mixed region
    kind[i] = x[i * Dim] > 0.8 || u(rng) < 0.3 ? static_cast<int>(wec::sph::ParticleKind::wall)
                                               : static_cast<int>(wec::sph::ParticleKind::fluid);
  }
  std::array<double, Dim> lo{}, hi{};
  hi.fill(1.0);
  Cloud<Dim> c{{}, {}, {}, CellList<Dim>(lo, hi, radius)};
  std::vector<std::size_t> order;
  c.cells.build(x.data(), n, order);
  for (std::size_t k = 0; k < n; ++k) {
    for (int d = 0; d < Dim; ++d) c.x.push_back(x[order[k] * Dim + d]);
    c.kind.push_back(kind[order[k]]);
  }
  c.fluid_prefix.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k)
    c.fluid_prefix[k + 1] =
        c.fluid_prefix[k] + (c.kind[k] == static_cast<int>(wec::sph::ParticleKind::fluid));
  return c;
}

template <int Dim>
void check(std::size_t n, double radius) {
  const Cloud<Dim> c = make_cloud<Dim>(n, radius, 7u + Dim);
  NeighbourList one, two;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  wec::sph::build_neighbour_list<Dim>(c.cells, c.x.data(), c.kind.data(), c.fluid_prefix.data(), n,
                                      radius, one);
  omp_set_num_threads(2);
  wec::sph::build_neighbour_list<Dim>(c.cells, c.x.data(), c.kind.data(), c.fluid_prefix.data(), n,
                                      radius, two);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.begin, two.begin);
  EXPECT_EQ(one.index, two.index);

  std::set<std::pair<std::size_t, std::size_t>> listed, brute;
  constexpr int kFluid = static_cast<int>(wec::sph::ParticleKind::fluid);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = one.begin[i]; k < one.begin[i + 1]; ++k) {
      listed.insert({i, one.index[k]});
      if (k > one.begin[i]) {
        EXPECT_LT(one.index[k - 1], one.index[k]);  // ascending = cell order
      }
    }
    for (std::size_t j = 0; j < n; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) r2 += std::pow(c.x[i * Dim + d] - c.x[j * Dim + d], 2);
      if (i < j && r2 < radius * radius && (c.kind[i] == kFluid || c.kind[j] == kFluid))
        brute.insert({i, j});
    }
  }
  EXPECT_GT(brute.size(), 2 * n);  // not vacuous
  EXPECT_EQ(listed, brute);
  EXPECT_EQ(one.size(), n);
}

TEST(NeighbourList, MatchesBruteForce2D) {
  check<2>(3000, 0.045);
}
TEST(NeighbourList, MatchesBruteForce3D) {
  check<3>(3000, 0.13);
}

// Variable resolution: three levels (h, h/2, h/4) at random, with nested regions where only fine
// particles are (so that the cell test skips cells): the pairs nearer than h_i + h_j + skin.
template <int Dim>
void check_variable(std::size_t n, double h) {
  std::mt19937_64 rng(3u + Dim);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double skin = 0.1 * h / 4.0;
  const Cloud<Dim> c = make_cloud<Dim>(n, 2.0 * h / 4.0 + skin, 9u + Dim);
  std::vector<double> smoothing(n);
  for (std::size_t i = 0; i < n; ++i) {
    // fine only in x0 < 0.3, coarse allowed beyond 0.6
    const double x0 = c.x[i * Dim];
    const int top = x0 < 0.3 ? 2 : (x0 < 0.6 ? 1 : 0);
    const int level = std::min(2, top + static_cast<int>(u(rng) * 2.0));
    smoothing[i] = h * std::ldexp(1.0, -level);
  }
  NeighbourList one, two;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  wec::sph::build_variable_neighbour_list<Dim>(c.cells, c.x.data(), c.kind.data(), smoothing.data(),
                                               c.fluid_prefix.data(), n, skin, one);
  omp_set_num_threads(2);
  wec::sph::build_variable_neighbour_list<Dim>(c.cells, c.x.data(), c.kind.data(), smoothing.data(),
                                               c.fluid_prefix.data(), n, skin, two);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.begin, two.begin);
  EXPECT_EQ(one.index, two.index);
  EXPECT_DOUBLE_EQ(one.radius, 2.0 * h + skin);

  std::set<std::pair<std::size_t, std::size_t>> listed, brute;
  constexpr int kFluid = static_cast<int>(wec::sph::ParticleKind::fluid);
  std::size_t mixed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = one.begin[i]; k < one.begin[i + 1]; ++k) {
      listed.insert({i, one.index[k]});
      if (k > one.begin[i]) {
        EXPECT_LT(one.index[k - 1], one.index[k]);  // ascending
      }
    }
    for (std::size_t j = i + 1; j < n; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) r2 += std::pow(c.x[i * Dim + d] - c.x[j * Dim + d], 2);
      const double rmax = smoothing[i] + smoothing[j] + skin;
      if (r2 < rmax * rmax && (c.kind[i] == kFluid || c.kind[j] == kFluid)) {
        brute.insert({i, j});
        mixed += smoothing[i] != smoothing[j];
      }
    }
  }
  EXPECT_GT(brute.size(), 2 * n);
  EXPECT_GT(mixed, n / 4);
  EXPECT_EQ(listed, brute);
}

TEST(NeighbourList, VariableResolutionMatchesBruteForce2D) {
  check_variable<2>(3000, 0.045);
}
TEST(NeighbourList, VariableResolutionMatchesBruteForce3D) {
  check_variable<3>(3000, 0.13);
}

}  // namespace
