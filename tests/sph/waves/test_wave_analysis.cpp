// The wave-record analysis used by the wave tank tests, on synthetic records.
#include "tests/sph/waves/wave_analysis.hpp"

#include <gtest/gtest.h>

using namespace wec::sph::wavetest;

TEST(WaveAnalysis, SeparatesIncidentAndReflectedWaves) {
  const double omega = 2.0 * M_PI / 2.8, k = 0.56, ai = 0.125, ar = 0.02, phi = 0.7, dx = 1.0;
  std::vector<double> t, e1, e2;
  for (int i = 0; i < 2800; ++i) {  // 10 periods at 0.01 s
    const double s = 0.01 * i;
    t.push_back(s);
    auto eta = [&](double x) {
      return ai * std::cos(omega * s - k * x) + ar * std::cos(omega * s + k * x + phi) + 0.01;
    };
    e1.push_back(eta(2.0));
    e2.push_back(eta(2.0 + dx));
  }
  const Separation r = two_gauge(t, e1, e2, dx, k, omega);
  EXPECT_NEAR(r.incident, ai, 1e-3);
  EXPECT_NEAR(r.reflected, ar, 1e-3);
  const Waves w = zero_upcrossing(t, e1, 2.8);
  ASSERT_GE(w.heights.size(), 7u);
  for (double p : w.periods) EXPECT_NEAR(p, 2.8, 1e-3);
  // the height of the sum lies between (ai - ar) and (ai + ar), doubled
  for (double h : w.heights) {
    EXPECT_GT(h, 2.0 * (ai - ar) - 1e-3);
    EXPECT_LT(h, 2.0 * (ai + ar) + 1e-3);
  }
}
