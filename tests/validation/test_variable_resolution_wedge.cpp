// Validation (ctest -L validation): the Zhao et al. (1996) wedge drop with a fine zone around the
// keel (dp 0.005 m in 0.01 m water, tests/sph/scene_run.hpp `wedge_with_a_keel_zone`) against
// the uniform 0.005 m run of the validation test WedgeZhao1996: the force on the measuring
// section within 1% at 2.5-10 ms (the issue asks 5%), at about a third of the particles. About
// 12 min here on one thread (the uniform run is most of it).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/sph/scene_run.hpp"

namespace st = wec::sph::scenetest;

TEST(VariableResolutionWedge, KeelZoneGivesTheUniformFineForceAtAThirdOfTheParticles) {
  st::SingleThread one;
  const std::vector<double> ms{2.5, 5.0, 7.5, 10.0};
  const auto c = st::wedge_with_a_keel_zone(0.005, 10.1, ms);
  st::expect_zone_force_is_uniform(c, ms, 0.01);
  EXPECT_LT(c.zoned_particles, 0.4 * static_cast<double>(c.uniform_particles));
}
