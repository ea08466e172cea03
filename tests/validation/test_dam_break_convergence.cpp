// Validation (ctest -L validation, long): the 2D dam-break surge front at T = t sqrt(2g/a) = 2
// changes by less than 2% between a = 40 dp and a = 80 dp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sph/scene/scene.hpp"

using namespace wec::sph;

namespace {
constexpr double a = 0.05715, g = 9.81;

double front_at_T2(double dp) {
  Scene scene = load_scene(std::string(WECSPH_SOURCE_DIR) + "/cases/dam_break_2d.toml",
                           {"domain.dp=" + std::to_string(dp)});
  const double t_end = 2.0 / std::sqrt(2.0 * g / a);
  Simulation& sim = *scene.simulation;
  const std::size_t k = scene.probes.index("front_x");
  double t_prev = 0.0, z_prev = scene.probes.measure(sim)[k];
  while (true) {
    sim.step();
    const double z = scene.probes.measure(sim)[k];
    if (sim.time() >= t_end)  // linear interpolation onto T = 2
      return (z_prev + (z - z_prev) * (t_end - t_prev) / (sim.time() - t_prev)) / a;
    t_prev = sim.time();
    z_prev = z;
  }
}
}  // namespace

TEST(DamBreakConvergence, FrontAtT2ChangesLessThan2PercentFrom40To80dp) {
  const double z40 = front_at_T2(a / 40.0);
  const double z80 = front_at_T2(a / 80.0);
  std::printf("dam break front Z/a at T = 2: a = 40 dp %.4f, a = 80 dp %.4f (%+.2f%%)\n", z40, z80,
              100.0 * (z80 / z40 - 1.0));
  EXPECT_LT(std::abs(z80 / z40 - 1.0), 0.02);
}
