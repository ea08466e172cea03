// Dam break (2D, cases/dam_break_2d.toml): the surge front against Martin & Moyce (1952), and no
// fluid particle lost through a wall, also after the front hits the far wall and overturns.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/sph/cases/dam_break_reference.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;

namespace {
constexpr double a = 0.05715, g = 9.81;
double T_of(double t) {
  return t * std::sqrt(2.0 * g / a);
}
double t_of(double T) {
  return T / std::sqrt(2.0 * g / a);
}
}  // namespace

// Front within 15% of the data over 1.5 <= T <= 3, never more than 5% behind (a = 30 dp), and no
// particle through a wall until T = 4.5 (the front hits the far wall at T ~ 3.4).
TEST(DamBreak2D, SurgeFrontFollowsMartinMoyce) {
  scenetest::SingleThread one_thread;
  Scene scene = load_scene(scenetest::case_file("dam_break_2d.toml"), {"domain.dp=0.001905"});
  std::size_t worst_outside = 0;
  auto series = scenetest::run(scene, t_of(4.5), t_of(0.05), [&](const Simulation&) {
    worst_outside = std::max(worst_outside, scenetest::fluid_outside_tank(scene, 0.0));
  });
  std::vector<double> T, Z;
  const auto front = series.column("front_x");
  for (std::size_t k = 0; k < front.size(); ++k) {
    T.push_back(T_of(series.time[k]));
    Z.push_back(front[k] / a);
  }
  double worst_early = 0, worst_window = 0, most_behind = 0;
  std::size_t compared = 0;
  for (const auto& pt : scenetest::martin_moyce_n2_2()) {
    if (pt.T < 0.5 || pt.T > 3.0) continue;
    ++compared;
    const double dev = scenetest::interpolate(T, Z, pt.T) / pt.Z - 1.0;
    std::printf("T = %.3f  Z/a: data %.3f  sph %.3f  (%+.1f%%)\n", pt.T, pt.Z,
                scenetest::interpolate(T, Z, pt.T), 100 * dev);
    if (pt.T < 1.5)
      worst_early = std::abs(dev) > std::abs(worst_early) ? dev : worst_early;
    else
      worst_window = std::abs(dev) > std::abs(worst_window) ? dev : worst_window;
    most_behind = std::min(most_behind, dev);
  }
  std::printf(
      "dam break a = 30 dp: worst deviation %+.1f%% over 1.5 <= T <= 3, %+.1f%% over "
      "0.5 <= T < 1.5, most behind %+.1f%%\n",
      100 * worst_window, 100 * worst_early, 100 * most_behind);
  // the table's 26 points in 0.5 <= T <= 3 (none read: the file is missing or malformed)
  EXPECT_EQ(compared, 26u);
  EXPECT_LE(std::abs(worst_window), 0.15);
  EXPECT_GE(most_behind, -0.05);
  EXPECT_EQ(worst_outside, 0u);
}

// Coarse resolution (a = 20 dp), until well after the front has hit the far wall and overturned.
TEST(DamBreak2D, NoParticleLostAtCoarseResolution) {
  scenetest::SingleThread one_thread;
  Scene scene = load_scene(scenetest::case_file("dam_break_2d.toml"), {"domain.dp=0.0028575"});
  std::size_t worst_outside = 0;
  double t_worst = -1;
  scenetest::run(scene, t_of(9.0), 1.0, [&](const Simulation& sim) {
    const std::size_t out = scenetest::fluid_outside_tank(scene, 0.0);
    if (out > worst_outside) worst_outside = out, t_worst = sim.time();
  });
  EXPECT_EQ(worst_outside, 0u) << "first at t = " << t_worst;
  EXPECT_EQ(scene.simulation->fluid_count(), 800u);
}
