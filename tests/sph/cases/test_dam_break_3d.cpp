// Dam break (3D, cases/dam_break_3d.toml at a = 8 dp): the same templated solver in 3D starts
// the collapse like the 2D one and keeps every fluid particle in the tank.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/sph/scene_run.hpp"

using namespace wec::sph;

TEST(DamBreak3D, CollapsesLikeTheSliceIn2D) {
  scenetest::SingleThread one_thread;
  const double a = 0.05715, dp = a / 8.0, t_end = 0.04;  // T = t sqrt(2g/a) = 0.74
  const std::string set = "domain.dp=" + std::to_string(dp);
  Scene s3 = load_scene(scenetest::case_file("dam_break_3d.toml"), {set});
  Scene s2 = load_scene(scenetest::case_file("dam_break_2d.toml"), {set});
  std::size_t worst_outside = 0;
  const auto r3 = scenetest::run(s3, t_end, t_end, [&](const Simulation&) {
    worst_outside = std::max(worst_outside, scenetest::fluid_outside_tank(s3, 0.0));
  });
  const auto r2 = scenetest::run(s2, t_end, t_end);
  const double z3 = r3.column("front_x").back() / a, z2 = r2.column("front_x").back() / a;
  std::printf("front Z/a at t = %.3f s: 3D %.3f, 2D %.3f\n", t_end, z3, z2);
  EXPECT_EQ(worst_outside, 0u);
  EXPECT_GT(z3, 1.1);               // the column collapsed
  EXPECT_NEAR(z3 / z2, 1.0, 0.05);  // the 3D slice between walls follows the 2D front
  EXPECT_EQ(s3.simulation->fluid_count(), 8u * 8u * 16u);
}
