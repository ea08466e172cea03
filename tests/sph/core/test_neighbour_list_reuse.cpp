// The neighbour list is kept across steps while no particle has moved half a skin since it was
// built: a run on kept lists must follow the run that rebuilds at every step it is given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "sph/core/simulation.hpp"

using namespace wec::sph;

namespace {

// A 2D block of fluid on a wall row, with small random velocities (so particles move apart).
Simulation sloshing_block() {
  SolverSettings s;
  s.dim = 2;
  s.dp = 0.02;
  s.h = 1.2 * std::sqrt(2.0) * s.dp;
  s.eos = TaitEos{1000.0, 20.0, 7.0};
  s.gravity = {0.0, -9.81, 0.0};
  s.grid_lower = {-0.1, -0.1, 0.0};
  s.grid_upper = {0.6, 0.6, 0.0};
  Particles p;
  p.dim = 2;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = -3; i < 28; ++i)
    for (int j = -3; j < 0; ++j) {
      const double x[2] = {i * s.dp, j * s.dp}, v[2] = {0.0, 0.0};
      p.add(x, v, 1000.0, ParticleKind::wall, -1);
    }
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 15; ++j) {
      const double x[2] = {i * s.dp, j * s.dp}, v[2] = {u(rng), u(rng)};
      p.add(x, v, 1000.0, ParticleKind::fluid, -1);
    }
  return Simulation(s, p, {}, {});
}

std::map<std::int64_t, std::pair<double, double>> positions_by_id(const Simulation& sim) {
  std::map<std::int64_t, std::pair<double, double>> out;
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    out[p.id[i]] = {p.position[2 * i], p.position[2 * i + 1]};
  return out;
}

}  // namespace

TEST(NeighbourListReuse, KeptListsGiveTheRunOfFreshOnes) {
  Simulation kept = sloshing_block();
  for (int k = 0; k < 20; ++k) kept.step();
  // the same state without its list: the copy builds a fresh one at every step below
  SimulationState state = kept.save();
  ASSERT_TRUE(state.reals.count("list_position"));
  state.reals.erase("list_position");
  Simulation fresh = sloshing_block();
  fresh.restore(state);
  const long long kept_builds = kept.neighbour_list_builds();
  double max_diff = 0.0;
  for (int k = 0; k < 40; ++k) {
    kept.step();
    fresh.step();
    SimulationState s = fresh.save();
    s.reals.erase("list_position");
    fresh.restore(s);  // forget the list again
    const auto a = positions_by_id(kept), b = positions_by_id(fresh);
    for (const auto& [id, xa] : a) {
      const auto& xb = b.at(id);
      max_diff =
          std::max({max_diff, std::abs(xa.first - xb.first), std::abs(xa.second - xb.second)});
    }
  }
  EXPECT_LT(max_diff, 1e-12);
  EXPECT_GE(fresh.neighbour_list_builds(), 40);  // at every predictor
  // the kept run built a list on some steps only, and at least once (particles move ~0.3 m/s)
  const long long builds = kept.neighbour_list_builds() - kept_builds;
  EXPECT_GE(builds, 1);
  EXPECT_LT(builds, 20);
  EXPECT_GT(kept.time(), 0.0);
}
