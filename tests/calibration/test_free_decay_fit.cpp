#include "calibration/free_decay_fit.hpp"
#include "calibration/tabulated_function.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "calibration/calibration_error.hpp"
#include "tests/calibration/synthetic_noise.hpp"

using namespace wec::calibration;

namespace {

// Nonlinear restoring moment about an equilibrium at 0.02 rad.
const auto hydrostatics = [](double th) {
  const double d = th - 0.02;
  return -5000.0 * d - 3000.0 * d * d * d;
};
const PitchDecayModel body{300.0, hydrostatics};
const PitchDecayParameters truth{150.0, 120.0, 400.0};

// Released from rest at θ_eq + release, sampled every 10 ms for 10 s (about 5 periods);
// generated with a step 100 times finer than the fit's.
DecayRecord decay(double release, const PitchDecayParameters& p = truth, double t0 = 0.0) {
  DecayRecord r;
  r.name = "release " + std::to_string(release);
  for (int i = 0; i <= 1000; ++i) r.time.push_back(t0 + 0.01 * i);
  r.theta = simulate_pitch_decay(body, p, 0.02 + release, 0.0, r.time, 1e-4);
  return r;
}

void expect_recovered(const FreeDecayFit& f, const PitchDecayParameters& p, double rel) {
  EXPECT_NEAR(f.parameters.added_inertia, p.added_inertia, rel * p.added_inertia);
  EXPECT_NEAR(f.parameters.linear_damping, p.linear_damping, rel * p.linear_damping);
  EXPECT_NEAR(f.parameters.quadratic_damping, p.quadratic_damping, rel * p.quadratic_damping);
}

}  // namespace

TEST(FreeDecayFit, RecoversParametersFromTwoReleaseAnglesWithinOnePercent) {
  const std::vector<DecayRecord> records{decay(0.05), decay(0.15)};
  const FreeDecayFit f = fit_free_decay(records, body);
  expect_recovered(f, truth, 0.01);
  EXPECT_NEAR(f.equilibrium_angle, 0.02, 1e-9);
  EXPECT_NEAR(f.stiffness, 5000.0, 1e-3);
  EXPECT_NEAR(f.natural_period, 2 * std::numbers::pi * std::sqrt(450.0 / 5000.0), 1e-3);
  EXPECT_NEAR(f.damping_ratio, 120.0 / (2 * std::sqrt(5000.0 * 450.0)), 1e-3);
  for (double r : f.residual) EXPECT_LT(r, 1e-4);
  EXPECT_NEAR(f.initial_angle[1], 0.17, 1e-4);
  EXPECT_NEAR(f.initial_velocity[0], 0.0, 1e-3);
}

TEST(FreeDecayFit, WithinTwoPercentUnderRealisticNoiseAtThreeAngles) {
  // 0.5 mrad (0.03°) white noise on the angle, records that start 0.2 s after release
  std::vector<DecayRecord> records{decay(0.05), decay(0.10), decay(0.15)};
  unsigned seed = 21;
  for (auto& r : records) {
    r.time.erase(r.time.begin(), r.time.begin() + 20);
    r.theta.erase(r.theta.begin(), r.theta.begin() + 20);
    synthetic::add_noise(r.theta, 5e-4, seed++);
  }
  const FreeDecayFit f = fit_free_decay(records, body);
  expect_recovered(f, truth, 0.02);
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_GT(f.residual[i], 0.5 * 5e-4 / (0.05 * (i + 1)));  // the noise is visible ...
    EXPECT_LT(f.residual[i], 2.0 * 5e-4 / (0.05 * (i + 1)));  // ... and nothing else is
  }
}

TEST(FreeDecayFit, RecoversAKnownEquilibriumOffset) {
  // the records oscillate about θ_eq + Δ, Δ = 0.04 rad (of the order a coarse SPH float shows):
  // θ = Δ + ψ with ψ from the exact M_hs, released at θ_eq + Δ + release
  const double offset = 0.04;
  std::vector<DecayRecord> records{decay(0.05), decay(0.15)};
  for (auto& r : records)
    for (double& th : r.theta) th += offset;
  const FreeDecayFit f = fit_free_decay(records, body);
  expect_recovered(f, truth, 0.01);
  EXPECT_NEAR(f.equilibrium_angle, 0.02, 1e-9);  // M_hs's own equilibrium is reported as such
  for (std::size_t r = 0; r < records.size(); ++r) {
    EXPECT_NEAR(f.equilibrium_offset[r], offset, 1e-5);
    EXPECT_NEAR(f.static_moment[r], 5000.0 * offset, 0.1);
  }
  for (double r : f.residual) EXPECT_LT(r, 1e-4);
  EXPECT_NEAR(f.initial_angle[1], 0.02 + offset + 0.15, 1e-4);

  // with noise as above it is still found
  unsigned seed = 5;
  for (auto& r : records) synthetic::add_noise(r.theta, 5e-4, seed++);
  const FreeDecayFit g = fit_free_decay(records, body);
  expect_recovered(g, truth, 0.02);
  for (double d : g.equilibrium_offset) EXPECT_NEAR(d, offset, 2e-4);

  // held at Δ = 0 the 0.05 rad release never crosses θ_eq: the fit refuses it (what the coarse
  // SPH decays did before the offset was fitted)
  FreeDecayOptions held;
  held.fit_equilibrium_offset = false;
  EXPECT_THROW(fit_free_decay(records, body, held), CalibrationError);
}

TEST(FreeDecayFit, NoOffsetIsFoundWhereThereIsNone) {
  const std::vector<DecayRecord> records{decay(0.05), decay(0.15)};
  const FreeDecayFit f = fit_free_decay(records, body);
  for (double d : f.equilibrium_offset) EXPECT_NEAR(d, 0.0, 1e-6);
}

// The SPH float's rest angle depends on its release (3D, dp 0.2 m: 0.065 / 0.120 rad after 0.1 /
// 0.2 rad): each record gets its own offset. One offset shared by both, about their mean, left
// the smaller release without a crossing of its centre, and the fit refused the records.
TEST(FreeDecayFit, EachRecordHasItsOwnEquilibriumOffset) {
  const double offsets[] = {0.04, 0.09};
  std::vector<DecayRecord> records{decay(0.05), decay(0.15)};
  for (std::size_t r = 0; r < records.size(); ++r)
    for (double& th : records[r].theta) th += offsets[r];
  const FreeDecayFit f = fit_free_decay(records, body);
  expect_recovered(f, truth, 0.01);
  ASSERT_EQ(f.equilibrium_offset.size(), 2u);
  EXPECT_NEAR(f.equilibrium_offset[0], offsets[0], 1e-5);
  EXPECT_NEAR(f.equilibrium_offset[1], offsets[1], 1e-5);
  for (double r : f.residual) EXPECT_LT(r, 1e-4);
}

TEST(FreeDecayFit, LinearModelWithKnownReleaseState) {
  const PitchDecayParameters linear{80.0, 200.0, 0.0};
  const std::vector<DecayRecord> records{decay(0.08, linear)};
  FreeDecayOptions opt;
  opt.fit_quadratic = false;
  opt.fit_initial_state = false;
  const FreeDecayFit f = fit_free_decay(records, body, opt);
  EXPECT_NEAR(f.parameters.added_inertia, 80.0, 0.8);
  EXPECT_NEAR(f.parameters.linear_damping, 200.0, 2.0);
  EXPECT_EQ(f.parameters.quadratic_damping, 0.0);
}

TEST(FreeDecayFit, OneReleaseAngleCannotSeparateDragWellButStillFits) {
  // a single record still gives a small residual (the model is right), whatever the split
  const std::vector<DecayRecord> records{decay(0.12)};
  const FreeDecayFit f = fit_free_decay(records, body);
  EXPECT_NEAR(f.parameters.added_inertia, truth.added_inertia, 0.01 * truth.added_inertia);
  EXPECT_LT(f.residual[0], 1e-3);
}

TEST(FreeDecayFit, UnusableRecordsAreRefused) {
  DecayRecord short_one = decay(0.05);
  short_one.time.resize(100);  // 1 s: about half an oscillation
  short_one.theta.resize(100);
  EXPECT_THROW(fit_free_decay(std::vector{short_one}, body), CalibrationError);
  DecayRecord still = decay(0.0);
  EXPECT_THROW(fit_free_decay(std::vector{still}, body), CalibrationError);
  DecayRecord mismatched = decay(0.05);
  mismatched.theta.pop_back();
  EXPECT_THROW(fit_free_decay(std::vector{mismatched}, body), CalibrationError);
  EXPECT_THROW(fit_free_decay(std::vector<DecayRecord>{}, body), CalibrationError);
}

TEST(TabulatedFunction, CubicHermiteIsFourthOrderAndFallsBackOutside) {
  const auto f = [](double x) { return std::sin(3 * x) + 0.1 * x * x * x; };
  std::vector<double> err;
  for (int n : {101, 201}) {
    const TabulatedFunction t(f, -0.5, 0.7, n);
    double e = 0;
    for (double x = -0.5; x <= 0.7; x += 0.00137) e = std::max(e, std::abs(t(x) - f(x)));
    err.push_back(e);
    EXPECT_EQ(t(0.9), f(0.9));  // outside the grid: the function itself
  }
  EXPECT_LT(err[0], 1e-7);
  EXPECT_LT(err[1], err[0] / 10);  // 16x for fourth order
  EXPECT_THROW(TabulatedFunction(f, 1.0, 0.0, 10), CalibrationError);
}
