// Observed order of convergence (calibration/convergence.hpp).
#include <cmath>

#include <gtest/gtest.h>

#include "calibration/convergence.hpp"

using wec::calibration::observed_order;

TEST(ObservedOrder, RecoversThePowerOfAnExactErrorLaw) {
  for (double p : {1.0, 1.5, 2.0}) {
    auto f = [&](double h) { return 3.0 + 0.7 * std::pow(h, p); };
    EXPECT_NEAR(observed_order(0.05, 0.1, 0.2, f(0.05), f(0.1), f(0.2)), p, 1e-9) << p;
    // non-constant ratio
    EXPECT_NEAR(observed_order(0.1, 0.14, 0.2, f(0.1), f(0.14), f(0.2)), p, 1e-8) << p;
  }
  // decreasing from above or below: the same order
  auto g = [](double h) { return 1.0 - 2.0 * h * h; };
  EXPECT_NEAR(observed_order(0.1, 0.14, 0.2, g(0.1), g(0.14), g(0.2)), 2.0, 1e-8);
}

TEST(ObservedOrder, OscillatoryOrFlatHasNoOrder) {
  EXPECT_TRUE(std::isnan(observed_order(0.1, 0.14, 0.2, 1.0, 1.1, 1.05)));
  EXPECT_TRUE(std::isnan(observed_order(0.1, 0.14, 0.2, 1.0, 1.0, 1.05)));
}

TEST(Richardson, ExtrapolatesAnExactErrorLawToItsLimit) {
  using wec::calibration::richardson;
  for (double p : {1.0, 2.0, 3.0}) {
    auto f = [&](double h) { return 1.9 - 0.8 * std::pow(h, p); };
    const auto e = richardson(0.07, 0.1, 0.14, f(0.07), f(0.1), f(0.14));
    ASSERT_TRUE(e.valid()) << p;
    EXPECT_NEAR(e.order, p, 1e-8);
    EXPECT_NEAR(e.value, 1.9, 1e-9) << p;
    // the band is 1.25 times the distance from the finest solution to the limit
    EXPECT_NEAR(e.uncertainty, 1.25 * 0.8 * std::pow(0.07, p), 1e-9) << p;
  }
}

TEST(Richardson, OscillatoryConvergenceGivesNoExtrapolation) {
  const auto e = wec::calibration::richardson(0.1, 0.14, 0.2, 1.0, 1.1, 1.05);
  EXPECT_FALSE(e.valid());
  EXPECT_TRUE(std::isnan(e.value));
}

TEST(Richardson, OscillatingSolutionsBoundTheLimitByTheirRange) {
  using wec::calibration::limit_of;
  // the 3D decay's damped periods at dp 0.14, 0.1, 0.07 m: up, then down
  const auto e = limit_of(0.07, 0.1, 0.14, 1.8433, 1.8517, 1.8399);
  ASSERT_TRUE(e.valid());
  EXPECT_TRUE(std::isnan(e.order));
  EXPECT_NEAR(e.value, 0.5 * (1.8399 + 1.8517), 1e-12);
  EXPECT_NEAR(e.uncertainty, 0.5 * (1.8517 - 1.8399), 1e-12);
  // monotone solutions: the Richardson limit itself
  auto f = [](double h) { return 2.0 + h * h; };
  EXPECT_NEAR(limit_of(0.05, 0.1, 0.2, f(0.05), f(0.1), f(0.2)).value, 2.0, 1e-9);
}

TEST(Richardson, TooSlowAConvergenceGivesNoLimit) {
  using wec::calibration::limit_of;
  // the laminar forced damping at dp 0.14, 0.17, 0.2 m: monotone, observed order 0.59, and a
  // Richardson step that overshoots to a negative damping
  const auto e = limit_of(0.14, 0.17, 0.2, 2373.0, 3017.0, 3616.0);
  EXPECT_FALSE(e.valid());
  EXPECT_NEAR(e.order, 0.59, 0.01);
  EXPECT_LT(wec::calibration::richardson(0.14, 0.17, 0.2, 2373.0, 3017.0, 3616.0).value, 0.0);
  // an exact first-order law is still extrapolated
  auto f = [](double h) { return 3.0 + 2.0 * h; };
  const auto first = limit_of(0.05, 0.1, 0.2, f(0.05), f(0.1), f(0.2));
  ASSERT_TRUE(first.valid());
  EXPECT_NEAR(first.order, 1.0, 1e-9);
  EXPECT_NEAR(first.value, 3.0, 1e-9);
}

// The 3D forced C_opt of docs/ACCURACY_3D.md: 55 783 / 49 415 / 45 476 N·s/m at dp 0.2 / 0.14 /
// 0.1 m, 0.195 / 0.656 / 2.26 CPU hours; the finest is 21% from the limit, so 10% needs a finer dp.
TEST(Richardson, TheSpacingAndCostOfAToleranceFollowTheObservedLaws) {
  using namespace wec::calibration;
  const auto e = limit_of(0.1, 0.14, 0.2, 45476.0, 49415.0, 55783.0);
  ASSERT_TRUE(e.valid());
  const double h = spacing_for_tolerance(0.1, 45476.0, e, 0.10);
  ASSERT_TRUE(std::isfinite(h));
  // at h the error law gives exactly 10% of the limit
  EXPECT_NEAR(std::abs(45476.0 - e.value) * std::pow(h / 0.1, e.order), 0.10 * e.value, 1e-6);
  EXPECT_LT(h, 0.1);
  // a tolerance the finest run already meets needs no finer run
  EXPECT_TRUE(std::isnan(spacing_for_tolerance(0.1, 45476.0, e, 0.5)));
  // an exact power law of cost is followed: c = 2.26 (0.1 / h)^3.67
  const auto c = cost_at_spacing(0.1, 2.26, 0.14, 2.26 * std::pow(0.1 / 0.14, 3.67), 0.05);
  EXPECT_NEAR(c.exponent, 3.67, 1e-9);
  EXPECT_NEAR(c.value, 2.26 * std::pow(2.0, 3.67), 1e-9);
  EXPECT_TRUE(std::isnan(cost_at_spacing(0.1, 0.5, 0.14, 1.0, 0.05).value));  // cost fell
}
