// The neighbour list is kept across steps while no particle has moved half a skin since it was
// built: a run on kept lists must follow the run that rebuilds at every step it is given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "sph/core/simulation.hpp"
#include "tests/sph/core/random_block.hpp"

using namespace wec::sph;

namespace {

// A 2D block of fluid on a wall row, with small random velocities (so particles move apart).
Simulation sloshing_block() {
  return coretest::random_fluid_block(3, 0.3);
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
