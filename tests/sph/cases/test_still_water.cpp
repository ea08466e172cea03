// Hydrostatic tank (2D, cases/still_water_2d.toml at H = 20 dp): after settling the bottom pressure
// reads rho g H within 2%, no fluid particle is inside or beyond a wall, the fluid volume changes
// by less than 0.5%, and the largest velocity is below 1% of sqrt(g H).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/sph/scene_run.hpp"

using namespace wec::sph;

namespace {
double fluid_volume(const Simulation& sim) {
  const auto& p = sim.particles();
  double v = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) v += sim.settings().mass() / p.density[i];
  return v;
}
double max_fluid_speed(const Simulation& sim) {
  const auto& p = sim.particles();
  double vmax = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_fluid(i)) vmax = std::max(vmax, std::hypot(p.velocity[2 * i], p.velocity[2 * i + 1]));
  return vmax;
}
}  // namespace

TEST(StillWater2D, HydrostaticPressureAndRest) {
  scenetest::SingleThread one_thread;
  Scene scene = load_scene(scenetest::case_file("still_water_2d.toml"), {"domain.dp=0.015"});
  const double g = 9.81, H = 0.3, rho0 = 1000.0;
  const double dp = scene.simulation->settings().dp;
  const double v0 = fluid_volume(*scene.simulation);
  std::size_t worst_outside = 0;
  auto series = scenetest::run(scene, 1.0, 0.01, [&](const Simulation&) {
    worst_outside = std::max(worst_outside, scenetest::fluid_outside_tank(scene, 0.0, false));
  });
  // means over the last 0.2 s
  auto late_mean = [&](const std::string& channel) {
    const auto p = series.column(channel);
    double mean = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (series.time[k] >= 0.8) mean += p[k], ++count;
    return mean / count;
  };
  const double mean = late_mean("p_bottom");
  // the fluid-only average at the wall sees only the fluid side of the kernel: it reads low
  const double fluid_only = late_mean("p_bottom.fluid");
  const double expected = rho0 * g * H;
  const double volume_change = fluid_volume(*scene.simulation) / v0 - 1.0;
  const double vmax = max_fluid_speed(*scene.simulation);
  std::printf(
      "still water: p_bottom %.1f Pa vs rho g H %.1f Pa (%+.2f%%; fluid-only %+.2f%%), volume "
      "%+.3f%%, max |v| %.3g m/s = %.2f%% of sqrt(gH)\n",
      mean, expected, 100 * (mean / expected - 1), 100 * (fluid_only / expected - 1),
      100 * volume_change, vmax, 100 * vmax / std::sqrt(g * H));
  EXPECT_LT(fluid_only, mean);
  EXPECT_NEAR(mean / expected, 1.0, 0.02);
  EXPECT_EQ(worst_outside, 0u);
  EXPECT_LT(std::abs(volume_change), 0.005);
  EXPECT_LT(vmax, 0.01 * std::sqrt(g * H));
  (void)dp;
}
