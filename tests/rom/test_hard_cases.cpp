// Hard cases finish with finite results.
#include <gtest/gtest.h>

#include <cmath>

#include "rom/hydrostatics.hpp"
#include "rom/power.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

void expect_finite(const PitchRecord& s) {
  EXPECT_TRUE(std::isfinite(s.mean_power));
  EXPECT_TRUE(std::isfinite(s.excitation_power));
  EXPECT_TRUE(std::isfinite(s.theta_min));
  EXPECT_TRUE(std::isfinite(s.theta_max));
}

const Fidelity kFull = Fidelity::parse("nonlinear-hydrostatics+radiation-memory");

TEST(HardCases, ZeroDampingAbsorbsNothing) {
  const RegularPowerProblem p(testing::synthetic_device(), kFull, 0.25, 2.8);
  const PitchRecord s = p.run(0.0);
  expect_finite(s);
  EXPECT_EQ(s.mean_power, 0.0);
  EXPECT_GT(s.theta_max - s.theta_min, 0.01);  // it still moves
}

TEST(HardCases, HugeDampingIsStiffButFinite) {
  const RegularPowerProblem p(testing::synthetic_device(), kFull, 0.25, 2.8);
  const PitchRecord s = p.run(1e9);
  expect_finite(s);
  EXPECT_GE(s.mean_power, 0.0);
  EXPECT_LT(s.mean_power, 1e-2 * p.run(6e3).mean_power);  // the float is locked
  EXPECT_LT(s.theta_max - s.theta_min, 1e-3);
}

TEST(HardCases, SteepWaveLiftsTheFloatOutOfTheWater) {
  const Device d = testing::synthetic_device();
  RegularOptions o;
  o.allow_breaking = true;  // near and past the limit on purpose
  for (const char* f :
       {"nonlinear-hydrostatics", "nonlinear-hydrostatics+nonlinear-froude-krylov"}) {
    const RegularPowerProblem p(d, Fidelity::parse(f), 1.4, 2.8, o);
    const PitchRecord s = p.run(500.0);
    expect_finite(s);
    // at the highest pose the float is clear of the still-water plane
    const Hydrostatics hs(d.geometry, d.water.density, d.water.gravity);
    EXPECT_EQ(hs.submerged(s.theta_max, 0.0).volume, 0.0) << f << ": theta_max " << s.theta_max;
  }
}

TEST(HardCases, EndStopsHitEveryPeriod) {
  Device d = testing::synthetic_device();
  const RegularPowerProblem free(d, kFull, 0.25, 2.8);
  const PitchRecord sf = free.run(2000.0);
  // stops at a third of the free swing about the mean
  const double mid = 0.5 * (sf.theta_max + sf.theta_min),
               half = 0.5 * (sf.theta_max - sf.theta_min);
  d.pto.end_stops = std::array<double, 2>{mid - half / 3, mid + half / 3};
  RegularOptions o;
  o.record = true;
  const RegularPowerProblem p(d, kFull, 0.25, 2.8, o);
  const PitchRecord s = p.run(2000.0);
  expect_finite(s);
  // every period of the window goes past both stops (an elastic stop may bounce the float
  // more than once per period)
  const double T = 2.8;
  std::vector<int> upper(30, 0), lower(30, 0);
  for (std::size_t i = 0; i < s.series.t.size(); ++i) {
    const double since = s.series.t[i] - s.average_from;
    if (since < 0 || since >= 30 * T) continue;
    const auto k = static_cast<std::size_t>(since / T);
    upper[k] += s.series.theta[i] > (*d.pto.end_stops)[1];
    lower[k] += s.series.theta[i] < (*d.pto.end_stops)[0];
  }
  for (std::size_t k = 0; k < 30; ++k) {
    EXPECT_GT(upper[k], 0) << "period " << k;
    EXPECT_GT(lower[k], 0) << "period " << k;
  }
  EXPECT_LT(s.theta_max - s.theta_min, sf.theta_max - sf.theta_min);
  // elastic stops store and return energy: the balance still holds
  EXPECT_NEAR((s.mean_power + s.radiated_power + s.viscous_power) / s.excitation_power, 1.0, 0.01);
}

}  // namespace
}  // namespace wec::rom
