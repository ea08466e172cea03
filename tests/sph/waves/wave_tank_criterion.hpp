#pragma once
// The wave-tank criterion of issue 3, shared by the CI test (tests/sph/waves/test_wave_tank_2d.cpp,
// short tank) and the validation test (tests/validation/test_wave_tank_2d.cpp, long tank): after
// the ramp, every wave at the gauges before the float position has its height within 5% of H over
// at least 3 periods, their mean period is within 1% of T, and the two-gauge reflection
// coefficient is below 10% over whole periods in which the wave reflected by the damping zone is
// present at both gauges of the pair.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/waves/wave_theory.hpp"
#include "tests/sph/scene_run.hpp"
#include "tests/sph/waves/wave_analysis.hpp"

namespace wec::sph::wavetest {

struct TankCriterion {
  double H = 0.25, T = 2.8, depth = 3.0;
  std::vector<std::string> gauges;  // the gauges before the float position
  double t_heights = 0.0;           // heights and periods from here to the end of the record
  std::size_t min_waves = 3;
  std::string near, far;  // the reflection pair, far − near = dx along the tank
  double dx = 0.0;
  double t_reflection = 0.0;  // earliest start of the reflection window
  int min_reflection_periods = 2;
};

// Whole wave periods that fit between `from` and `end` (the reflection window ends at `end`).
inline int whole_periods(double from, double end, double T) {
  return static_cast<int>(std::floor((end - from) / T + 1e-9));
}

// Checks the criterion on the series `s` (recorded up to `end`) with gtest EXPECTs and prints the
// numbers; returns the reflection coefficient.
inline double check_wave_tank(const scenetest::Series& s, const TankCriterion& c, double end) {
  for (const auto& g : c.gauges) {
    const auto w = zero_upcrossing(s.time, s.column(g), c.t_heights);
    EXPECT_GE(w.heights.size(), c.min_waves) << g;
    for (std::size_t i = 0; i < w.heights.size(); ++i) {
      std::printf("%s wave %zu: H = %.4f m (%+.1f%%), T = %.4f s (%+.2f%%)\n", g.c_str(), i,
                  w.heights[i], 100.0 * (w.heights[i] / c.H - 1.0), w.periods[i],
                  100.0 * (w.periods[i] / c.T - 1.0));
      EXPECT_NEAR(w.heights[i] / c.H, 1.0, 0.05) << g << " wave " << i;
    }
    // the wave period: the mean of the up-crossing periods (single ones scatter by about 1%)
    double mean = 0.0;
    for (double p : w.periods) mean += p / static_cast<double>(w.periods.size());
    EXPECT_NEAR(mean / c.T, 1.0, 0.01) << g;
  }
  // two-gauge separation over the last whole periods after t_reflection
  const double omega = 2.0 * M_PI / c.T, k = wec::waves::wavenumber(omega, c.depth, 9.81);
  const int periods = whole_periods(c.t_reflection, end, c.T);
  EXPECT_GE(periods, c.min_reflection_periods);
  const double t_r = end - periods * c.T;
  std::vector<double> t, e1, e2;
  const auto a = s.column(c.near), b = s.column(c.far);
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (s.time[i] >= t_r - 1e-9 && s.time[i] < end - 1e-9) {
      t.push_back(s.time[i]);
      e1.push_back(a[i]);
      e2.push_back(b[i]);
    }
  const auto r = two_gauge(t, e1, e2, c.dx, k, omega);
  const double K_r = r.reflected / r.incident;
  std::printf(
      "two-gauge (%s, %s, dx = %.2f m, %d periods from t = %.2f s): incident H = %.4f m, "
      "K_r = %.3f\n",
      c.near.c_str(), c.far.c_str(), c.dx, periods, t_r, 2.0 * r.incident, K_r);
  EXPECT_LT(K_r, 0.10);
  return K_r;
}

}  // namespace wec::sph::wavetest
