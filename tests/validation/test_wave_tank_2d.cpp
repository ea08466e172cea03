// Validation (ctest -L validation): the 2D wave tank (h = 3 m, T = 2.8 s, H = 0.25 m) lengthened to
// 26 m with a one-wavelength damping zone (cases/wave_tank_long_2d.toml; the seed's 16 m tank with
// its 5 m zone reflects 8%, docs/VALIDATION.md) at dp = 0.1 m, 20 s. After the ramp (2 periods)
// and the travel to the last gauge (t >= 8 s), every wave at the gauges before the float position
// (x = 0.53, 2, 3, 4 m) has its height within 5% of H over at least 3 periods, their mean period
// is within 1% of T, and the two-gauge (x = 2, 4 m) reflection coefficient over the last 3 whole
// periods (after the wave reflected by the zone is back at the gauges, t > 11.4 s) is below 10%.
// Why not CI: 9 300 particles x 32 000 steps = 3e8 particle-steps, 1171 s wall on the shared
// 2-core machine (load ~6; several minutes on an idle core). Measured results: docs/VALIDATION.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sph/input/parameter_dictionary.hpp"
#include "sph/waves/wave_theory.hpp"
#include "tests/sph/scene_run.hpp"
#include "tests/sph/waves/wave_analysis.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;
namespace wt = wec::sph::wavetest;

TEST(WaveTank2D, HeightPeriodAndReflectionAtTheGaugesBeforeTheFloat) {
  st::SingleThread one;
  const double H = 0.25, T = 2.8, depth = 3.0, end = 20.0, t0 = 8.0;
  auto d = wec::input::Dictionary::from_file(st::case_file("wave_tank_long_2d.toml"));
  d->set("domain.dp=0.1");
  Scene scene = build_scene(*d);
  const auto s = st::run(scene, end, 0.01);
  for (const char* g : {"eta_p1", "eta_2", "eta_3", "eta_4"}) {
    const auto w = wt::zero_upcrossing(s.time, s.column(g), t0);
    ASSERT_GE(w.heights.size(), 3u) << g;
    for (std::size_t i = 0; i < w.heights.size(); ++i) {
      std::printf("%s wave %zu: H = %.4f m (%+.1f%%), T = %.4f s (%+.2f%%)\n", g, i, w.heights[i],
                  100.0 * (w.heights[i] / H - 1.0), w.periods[i], 100.0 * (w.periods[i] / T - 1.0));
      EXPECT_NEAR(w.heights[i] / H, 1.0, 0.05) << g << " wave " << i;
    }
    // the wave period: the mean of the up-crossing periods (single ones scatter by about 1%)
    double mean = 0.0;
    for (double p : w.periods) mean += p / static_cast<double>(w.periods.size());
    EXPECT_NEAR(mean / T, 1.0, 0.01) << g;
  }
  // two-gauge separation over the last 3 whole periods
  const double omega = 2.0 * M_PI / T, k = wec::waves::wavenumber(omega, depth, 9.81);
  const int periods = 3;
  const double t_r = end - periods * T;
  std::vector<double> t, e1, e2;
  const auto a = s.column("eta_2"), b = s.column("eta_4");
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (s.time[i] >= t_r - 1e-9 && s.time[i] < end - 1e-9) {
      t.push_back(s.time[i]);
      e1.push_back(a[i]);
      e2.push_back(b[i]);
    }
  const auto r = wt::two_gauge(t, e1, e2, 2.0, k, omega);
  std::printf("two-gauge (x = 2, 4 m, %d periods): incident H = %.4f m, K_r = %.3f\n", periods,
              2.0 * r.incident, r.reflected / r.incident);
  EXPECT_LT(r.reflected / r.incident, 0.10);
}
