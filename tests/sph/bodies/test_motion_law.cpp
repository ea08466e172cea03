#include "sph/bodies/motion_law.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sph/bodies/pto.hpp"
#include "sph/bodies/rigid_motion.hpp"

using namespace wec::sph;

namespace {
// derivatives of a law against central differences of its value (and of its rate)
void expect_consistent(const MotionLaw& law, double t0, double t1) {
  const double e = 1e-5;
  for (double t = t0; t <= t1; t += (t1 - t0) / 97) {
    EXPECT_NEAR(law.rate(t), (law.value(t + e) - law.value(t - e)) / (2 * e), 1e-6) << "t " << t;
    EXPECT_NEAR(law.accel(t), (law.rate(t + e) - law.rate(t - e)) / (2 * e), 1e-4) << "t " << t;
  }
}
}  // namespace

TEST(MotionLaw, RampedHarmonicsDerivativesAreConsistent) {
  const RampedHarmonics cosine(2.5, {{0.2, 1, 0.3}, {0.01, 2, 0.6}}, Ramp{Ramp::Kind::Cosine, 2.0},
                               0.5, 0.1);
  expect_consistent(cosine, 0.51, 6.0);
  EXPECT_EQ(cosine.value(0.2), 0.1);  // before the start: the offset
  EXPECT_NEAR(cosine.value(0.5 + 1e-6), 0.1, 1e-6);
  // after the ramp the law is the plain harmonic sum
  const double t = 4.0, tau = t - 0.5;
  EXPECT_NEAR(cosine.value(t),
              0.1 + 0.2 * std::sin(2.5 * tau + 0.3) + 0.01 * std::sin(5 * tau + 0.6), 1e-14);
  const RampedHarmonics linear(2.5, {{0.2, 1, 0.0}}, Ramp{Ramp::Kind::Linear, 2.0});
  expect_consistent(linear, 0.01, 1.98);
  EXPECT_NEAR(linear.value(1.0), 0.5 * 0.2 * std::sin(2.5), 1e-14);
  EXPECT_THROW(Ramp::parse("smooth"), MotionError);
  EXPECT_THROW(RampedHarmonics(0.0, {}, Ramp{}), MotionError);
}

TEST(MotionLaw, MonotoneTableHoldsARampWithoutOvershoot) {
  // ramp 0 -> 0.1 rad over [1, 2] s, hold to 4 s: the spline overshoots, PCHIP does not
  const std::vector<double> t{0.0, 1.0, 2.0, 4.0}, s{0.0, 0.0, 0.1, 0.1};
  const TabulatedLaw spline(t, s);
  const TabulatedLaw law(t, s, TabulatedLaw::Interpolation::monotone);
  double spline_max = 0;
  for (double x = -0.5; x < 4.5; x += 0.001) {
    spline_max = std::max(spline_max, spline.value(x));
    EXPECT_GE(law.value(x), -1e-15) << x;  // round-off of the Hermite basis on a flat segment
    EXPECT_LE(law.value(x), 0.1 + 1e-15) << x;
    EXPECT_GE(law.rate(x), -1e-12) << x;
  }
  EXPECT_GT(spline_max, 0.105);  // the case the option is for
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(law.value(t[i]), s[i], 1e-15);
  // rate and accel are the derivatives of value and rate; the rate is continuous at the knots
  // and into the constant ends
  const double e = 1e-6;
  for (double x : {0.5, 1.3, 1.5, 1.9, 2.7}) {
    EXPECT_NEAR(law.rate(x), (law.value(x + e) - law.value(x - e)) / (2 * e), 1e-7) << x;
    EXPECT_NEAR(law.accel(x), (law.rate(x + e) - law.rate(x - e)) / (2 * e), 1e-5) << x;
  }
  for (double knot : {1.0, 2.0, 4.0})
    EXPECT_NEAR(law.rate(knot - 1e-9), law.rate(knot + 1e-9), 1e-6) << knot;
  // on a smooth monotone curve PCHIP is close to it
  std::vector<double> tt, ss;
  for (int i = 0; i <= 100; ++i) {
    tt.push_back(0.01 * i);
    ss.push_back(std::tanh(3 * tt.back()));
  }
  const TabulatedLaw smooth(tt, ss, TabulatedLaw::Interpolation::monotone);
  for (double x = 0.05; x < 0.95; x += 0.0137) EXPECT_NEAR(smooth.value(x), std::tanh(3 * x), 1e-6);
}

TEST(MotionLaw, TableIsASmoothSpline) {
  std::vector<double> t, s;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(0.02 * i);
    s.push_back(std::sin(2.0 * t.back()));
  }
  const TabulatedLaw law(t, s);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(law.value(t[i]), s[i], 1e-14);
  for (double x = 0.1; x < 3.9; x += 0.013) {
    EXPECT_NEAR(law.value(x), std::sin(2 * x), 1e-5);
    EXPECT_NEAR(law.rate(x), 2 * std::cos(2 * x), 1e-3);
    if (x > 0.5 && x < 3.5) {  // natural spline ends: s'' = 0 there
      EXPECT_NEAR(law.accel(x), -4 * std::sin(2 * x), 2e-3);
    }
  }
  // velocity and acceleration continuous across a knot
  EXPECT_NEAR(law.rate(1.0 - 1e-9), law.rate(1.0 + 1e-9), 1e-6);
  EXPECT_NEAR(law.accel(1.0 - 1e-9), law.accel(1.0 + 1e-9), 1e-6);
  EXPECT_EQ(law.value(-1.0), s.front());
  EXPECT_EQ(law.value(9.0), s.back());
  EXPECT_THROW(TabulatedLaw({0.0, 0.0}, {1.0, 2.0}), MotionError);
}

TEST(PtoSeries, MeanOverLastWholePeriods) {
  const double period = 2.8;
  std::vector<double> t, p;
  for (int i = 0; i <= 20000; ++i) {
    t.push_back(i * 1e-3);
    const double s = std::sin(2 * M_PI * t.back() / period + 0.3);
    p.push_back(100.0 * s * s + (t.back() < 5 ? 1e3 : 0.0));  // a transient before t = 5 s
  }
  EXPECT_NEAR(mean_over_last_periods(t, p, period, 5), 50.0, 1e-3);
  EXPECT_THROW(mean_over_last_periods(t, p, period, 10), MotionError);
  EXPECT_NEAR(time_integral({0, 1, 3}, {0, 2, 2}), 1.0 + 4.0, 1e-15);
}
