#include "common/waves/piston_transfer.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/waves/wave_theory.hpp"

namespace wv = wec::waves;

TEST(PistonTransfer, FirstOrderLimits) {
  // deep water: H/S0 → 2; shallow water: H/S0 → kh
  EXPECT_NEAR(wv::piston_transfer(30.0), 2.0, 1e-12);
  EXPECT_NEAR(wv::piston_transfer(1e-3) / 1e-3, 1.0, 1e-5);
  // both published forms agree: 2 sinh²(kh)/(sinh kh cosh kh + kh)
  for (double kh : {0.1, 0.7, 1.67, 3.0}) {
    const double alt = 2 * std::sinh(kh) * std::sinh(kh) / (std::sinh(kh) * std::cosh(kh) + kh);
    EXPECT_NEAR(wv::piston_transfer(kh), alt, 1e-13);
  }
}

TEST(PistonTransfer, DisplacementHasTheFirstAndSecondHarmonicInPhase) {
  const double H = 0.25, T = 2.8, h = 3.0;
  const double S0 = wv::piston_stroke(H, T, h);
  const double X2 = wv::piston_second_order_amplitude(H, T, h);
  const wv::PistonMotion m{H, T, h, 0.3, 9.81, true};
  const wv::PistonMotion lin{H, T, h, 0.3, 9.81, false};
  const double w = 2 * std::numbers::pi / T;
  for (double t : {0.0, 0.4, 1.3, 2.2}) {
    EXPECT_NEAR(lin.displacement(t), 0.5 * S0 * std::sin(w * t + 0.3), 1e-14);
    EXPECT_NEAR(m.displacement(t) - lin.displacement(t), X2 * std::sin(2 * (w * t + 0.3)), 1e-14);
    const double dt = 1e-6;
    EXPECT_NEAR(m.velocity(t), (m.displacement(t + dt) - m.displacement(t - dt)) / (2 * dt), 1e-8);
  }
  const wv::PistonMotion plain{H, T, h};
  EXPECT_NEAR(wv::piston_displacement(H, T, h, 0.7), plain.displacement(0.7), 1e-15);
  // shallow water: the bound-harmonic term dominates and X2 > 0; deep water: X2 → 0⁻ like 1/h
  EXPECT_GT(wv::piston_second_order_amplitude(0.05, 3.0, 0.5), 0.0);
  EXPECT_LT(wv::piston_second_order_amplitude(0.05, 1.0, 0.5), 0.0);
  EXPECT_NEAR(wv::piston_second_order_amplitude(0.05, 1.0, 50.0) * 50.0 /
                  (wv::piston_second_order_amplitude(0.05, 1.0, 5.0) * 5.0),
              1.0, 1e-6);
}
