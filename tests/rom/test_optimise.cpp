// The damping optimiser on curves with known peaks.
#include <gtest/gtest.h>

#include <cmath>

#include "rom/optimise.hpp"

namespace wec::rom {
namespace {

// A power-like curve: P = C / (a² + C²) peaks at C = a.
double one_peak(double C, double a) {
  return C / (a * a + C * C);
}

TEST(Optimise, FindsTheUniModalPeakOnALogScale) {
  for (const char* global : {"scan", "direct-l"})
    for (const char* local : {"bobyqa", "cobyla"}) {
      OptimiseOptions o;
      o.C_min = 1;
      o.C_max = 1e9;
      o.global = global;
      o.local = local;
      const Optimum r = optimise_damping([](double C) { return one_peak(C, 2.3e4); }, o);
      EXPECT_NEAR(r.C_opt / 2.3e4, 1.0, 2e-3) << global << "+" << local;
      EXPECT_FALSE(r.multimodal);
      EXPECT_EQ(r.peaks, 1);
      EXPECT_LT(r.local_lo, 2.3e4);
      EXPECT_GT(r.local_hi, 2.3e4);
    }
}

TEST(Optimise, ReportsTwoPeaksAndKeepsTheHigher) {
  auto two = [](double C) { return one_peak(C, 1e2) + 2.0 * one_peak(C, 1e6) * 1e4; };
  OptimiseOptions o;
  o.C_min = 1;
  o.C_max = 1e8;
  o.scan_points = 25;
  const Optimum r = optimise_damping(two, o);
  EXPECT_TRUE(r.multimodal);
  EXPECT_EQ(r.peaks, 2);
  EXPECT_EQ(r.peak_C.size(), 2u);
  // 2e4 · 1e6/(2e12) = 0.01 at 1e6 beats 1/200 = 0.005 at 1e2
  EXPECT_NEAR(r.C_opt / 1e6, 1.0, 0.02);
}

TEST(Optimise, DefaultBracketIsCentredAndPeakAtTheEdgeIsFlagged) {
  OptimiseOptions o;
  o.centre = 1e3;
  o.decades = 1;
  const Optimum r = optimise_damping([](double C) { return one_peak(C, 1e6); }, o);
  EXPECT_DOUBLE_EQ(r.C_min, 1e2);
  EXPECT_NEAR(r.C_max, 1e4, 1e-8);
  EXPECT_TRUE(r.at_bound);
}

TEST(Optimise, BadOptionsAreRefused) {
  OptimiseOptions o;
  o.C_min = 10;
  o.C_max = 1;
  EXPECT_THROW(optimise_damping([](double C) { return C; }, o), std::invalid_argument);
  o = {};
  o.local = "newton";
  EXPECT_THROW(optimise_damping([](double C) { return C; }, o), std::invalid_argument);
}

}  // namespace
}  // namespace wec::rom
