// The id-to-slot map: where each particle is after the cell sorts, the one inverse of the sort
// that probes, restores and (later) a domain decomposition use.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "sph/core/id_slot_map.hpp"
#include "sph/core/simulation.hpp"
#include "tests/sph/core/random_block.hpp"

using namespace wec::sph;

TEST(IdSlotMap, GivesTheSlotOfEachIdAndTheSlotsInIdOrder) {
  const std::vector<std::int64_t> id{3, 0, 4, 1, 2};
  IdSlotMap map;
  map.rebuild(id.data(), id.size());
  EXPECT_EQ(map.local_size(), 5u);
  EXPECT_EQ(map.id_bound(), 5u);
  for (std::size_t s = 0; s < id.size(); ++s) EXPECT_EQ(map.slot(id[s]), s);
  EXPECT_EQ(map.slots_in_id_order(), (std::vector<std::size_t>{1, 3, 4, 0, 2}));
  EXPECT_FALSE(map.contains(5));
  EXPECT_FALSE(map.contains(-1));
  EXPECT_EQ(map.slot(7), IdSlotMap::npos);
}

TEST(IdSlotMap, HoldsASubsetOfTheIds) {
  // what one rank of a domain decomposition would hold: some ids, not 0..n-1
  const std::vector<std::int64_t> id{9, 2, 6};
  IdSlotMap map;
  map.rebuild(id.data(), id.size());
  EXPECT_EQ(map.local_size(), 3u);
  EXPECT_EQ(map.id_bound(), 10u);
  EXPECT_TRUE(map.contains(6));
  EXPECT_FALSE(map.contains(5));
  EXPECT_EQ(map.slot(9), 0u);
  EXPECT_EQ(map.slots_in_id_order(), (std::vector<std::size_t>{1, 2, 0}));
}

TEST(IdSlotMap, RefusesRepeatedAndNegativeIds) {
  IdSlotMap map;
  const std::vector<std::int64_t> repeated{0, 1, 1}, negative{0, -2};
  EXPECT_THROW(map.rebuild(repeated.data(), repeated.size()), std::invalid_argument);
  EXPECT_THROW(map.rebuild(negative.data(), negative.size()), std::invalid_argument);
}

namespace {

// Fluid with random velocities: particles move across cells, so the cell sorts permute them.
Simulation stirred_block() {
  return coretest::random_fluid_block(5, 0.5);
}

void expect_map_matches(const Simulation& sim) {
  const Particles& p = sim.particles();
  ASSERT_EQ(sim.id_slots().local_size(), p.size());
  for (std::size_t s = 0; s < p.size(); ++s) ASSERT_EQ(sim.id_slots().slot(p.id[s]), s);
}

}  // namespace

TEST(IdSlotMap, FollowsTheSimulationsCellSortsAndRestores) {
  Simulation sim = stirred_block();
  expect_map_matches(sim);
  const long long builds0 = sim.neighbour_list_builds();
  bool permuted = false;
  for (int k = 0; k < 60; ++k) {
    sim.step();
    for (std::size_t s = 0; s < sim.particles().size(); ++s)
      permuted = permuted || sim.particles().id[s] != static_cast<std::int64_t>(s);
    expect_map_matches(sim);
  }
  EXPECT_GT(sim.neighbour_list_builds(), builds0 + 1);  // re-sorted on the way
  EXPECT_TRUE(permuted);                                // and the sorts moved particles
  // a restore into a fresh simulation takes the saved slots with it
  Simulation restored = stirred_block();
  SimulationState state = sim.save();
  state.reals.erase("list_position");  // no saved list: the restore keeps the saved order
  restored.restore(state);
  expect_map_matches(restored);
  EXPECT_EQ(restored.particles().id, sim.particles().id);
}

TEST(IdSlotMap, ASimulationRefusesParticlesWhoseIdsAreNotEachOnce) {
  Particles p;
  p.dim = 2;
  const double x0[2] = {0.0, 0.0}, x1[2] = {0.02, 0.0}, v[2] = {0.0, 0.0};
  p.add(x0, v, 1000.0, ParticleKind::fluid, -1);
  p.add(x1, v, 1000.0, ParticleKind::fluid, -1);
  p.id[1] = 0;  // two particles with id 0
  SolverSettings s;
  s.dim = 2;
  s.dp = 0.02;
  s.h = 0.034;
  s.eos = TaitEos{1000.0, 20.0, 7.0};
  s.grid_lower = {-0.1, -0.1, 0.0};
  s.grid_upper = {0.1, 0.1, 0.0};
  EXPECT_THROW(Simulation(s, p, {}, {}), std::invalid_argument);
  p.id[1] = 5;  // each once, but not 0..n-1
  EXPECT_THROW(Simulation(s, p, {}, {}), std::invalid_argument);
}
