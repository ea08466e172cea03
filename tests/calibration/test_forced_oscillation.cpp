#include "calibration/forced_oscillation.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "calibration/calibration_error.hpp"
#include "tests/calibration/synthetic_noise.hpp"

using namespace wec::calibration;

namespace {

constexpr double pi = std::numbers::pi;

// A body with nonlinear hydrostatics, known added inertia, damping and (optionally) drag.
struct Truth {
  double inertia = 300.0, added = 150.0, damping = 400.0, drag = 0.0;
  double m0 = 50.0, k = 5000.0, k3 = 2000.0;  // M_hs = m0 − kθ − k3 θ³
  double hs(double th) const { return m0 - k * th - k3 * th * th * th; }
};

struct Series {
  std::vector<double> t, theta, moment;
};

// θ = θ0 + θa sin(ωt + φ), sampled 100 per period over `periods`, after 1.3 s of start offset.
Series forced(const Truth& b, double omega, double amp, bool holding, int periods = 8) {
  Series s;
  const double phi = 0.3, th0 = 0.01;
  const double dt = 2 * pi / omega / 100;
  for (int i = 0; i <= periods * 100; ++i) {
    const double t = 1.3 + i * dt;
    const double th = th0 + amp * std::sin(omega * t + phi);
    const double w = amp * omega * std::cos(omega * t + phi);
    const double a = -amp * omega * omega * std::sin(omega * t + phi);
    const double radiation = b.added * a + b.damping * w + b.drag * w * std::abs(w);
    s.t.push_back(t);
    s.theta.push_back(th);
    // holding: I θ'' = M_hs + M_rad(−) + M_hold;  fluid: M_fluid = M_hs − radiation (no gravity
    // split in this synthetic body: the static part is the whole M_hs)
    s.moment.push_back(holding ? b.inertia * a + radiation - b.hs(th) : b.hs(th) - radiation);
  }
  return s;
}

ForcedOscillationModel model_of(const Truth& b, MeasuredMoment kind) {
  return {kind, b.inertia, [b](double th) { return b.hs(th); }};
}

ForcedOscillationResult fit(const Series& s, double omega, const ForcedOscillationModel& m) {
  return fit_forced_oscillation({s.t, s.theta, s.moment, omega, 2.0}, m);
}

}  // namespace

TEST(ForcedOscillation, RecoversAddedInertiaAndDampingFromTheHoldingMoment) {
  const Truth b;
  const double omega_n = std::sqrt(b.k / (b.inertia + b.added));
  for (double f : {0.5, 0.75, 1.0, 1.5, 2.0}) {
    const double omega = f * omega_n;
    const Series s = forced(b, omega, 0.08, true);
    const auto r = fit(s, omega, model_of(b, MeasuredMoment::holding));
    EXPECT_NEAR(r.added_inertia, b.added, 1e-6 * b.added) << "omega " << omega;
    EXPECT_NEAR(r.damping, b.damping, 1e-6 * b.damping) << "omega " << omega;
    EXPECT_NEAR(r.amplitude, 0.08, 1e-9);
    EXPECT_LT(r.moment_residual, 1e-6);
    EXPECT_LT(r.motion_residual, 1e-9);
    EXPECT_GE(r.periods, 6);
  }
}

TEST(ForcedOscillation, RecoversFromTheFluidMomentToo) {
  const Truth b;
  const double omega = 3.0;
  const auto r = fit(forced(b, omega, 0.05, false), omega, model_of(b, MeasuredMoment::fluid));
  EXPECT_NEAR(r.added_inertia, b.added, 1e-6 * b.added);
  EXPECT_NEAR(r.damping, b.damping, 1e-6 * b.damping);
}

TEST(ForcedOscillation, WithinTwoPercentUnderRealisticNoise) {
  const Truth b;
  const double omega = 3.5;
  Series s = forced(b, omega, 0.08, true, 10);
  // 3% of the radiation moment amplitude on the load, 0.5% of θa on the angle
  const double rad_amp = 0.08 * std::hypot(omega * omega * b.added, omega * b.damping);
  synthetic::add_noise(s.moment, 0.03 * rad_amp, 3);
  synthetic::add_noise(s.theta, 0.005 * 0.08, 4);
  const auto r = fit(s, omega, model_of(b, MeasuredMoment::holding));
  EXPECT_NEAR(r.added_inertia, b.added, 0.02 * b.added);
  EXPECT_NEAR(r.damping, b.damping, 0.02 * b.damping);
  EXPECT_GT(r.moment_residual, 0.005);  // the noise shows in the residual
}

TEST(ForcedOscillation, TwoAmplitudesSeparateQuadraticDrag) {
  Truth b;
  b.drag = 900.0;
  const double omega = 3.0;
  std::vector<ForcedOscillationResult> fits;
  for (double amp : {0.05, 0.15}) {
    fits.push_back(fit(forced(b, omega, amp, true), omega, model_of(b, MeasuredMoment::holding)));
    // one amplitude gives the Lorentz-equivalent linear damping
    EXPECT_NEAR(fits.back().damping, b.damping + 8.0 / (3.0 * pi) * b.drag * omega * amp,
                1e-4 * b.damping);
    EXPECT_NEAR(fits.back().added_inertia, b.added, 1e-4 * b.added);
  }
  const DampingSplit split = split_quadratic_damping(fits);
  EXPECT_NEAR(split.linear, b.damping, 0.01 * b.damping);
  EXPECT_NEAR(split.quadratic, b.drag, 0.01 * b.drag);
  EXPECT_THROW(split_quadratic_damping(std::span(fits.data(), 1)), CalibrationError);
  fits[1].omega = 4.0;
  EXPECT_THROW(split_quadratic_damping(fits), CalibrationError);
}

TEST(ForcedOscillation, OneQuadraticDragPooledOverFrequencies) {
  // a linear damping that changes with ω, one B_q: the pooled fit recovers B_q, and each
  // frequency's B follows as B_eq − (8/3π) B_q ω θa
  Truth b;
  b.drag = 900.0;
  std::vector<ForcedOscillationResult> fits;
  for (double omega : {2.0, 3.0, 4.5}) {
    b.damping = 300.0 + 100.0 * omega;
    for (double amp : {0.05, 0.1})
      fits.push_back(fit(forced(b, omega, amp, true), omega, model_of(b, MeasuredMoment::holding)));
  }
  const double bq = pooled_quadratic_damping(fits);
  EXPECT_NEAR(bq, b.drag, 0.01 * b.drag);
  for (const auto& f : fits)
    EXPECT_NEAR(f.damping - 8.0 / (3.0 * pi) * bq * f.omega * f.amplitude, 300.0 + 100.0 * f.omega,
                0.01 * (300.0 + 100.0 * f.omega))
        << f.omega;
  // one amplitude per frequency: B and B_q cannot be told apart
  std::vector<ForcedOscillationResult> single{fits[0], fits[2], fits[4]};
  EXPECT_THROW(pooled_quadratic_damping(single), CalibrationError);
}

TEST(ForcedOscillation, ANonStationaryRecordShowsItsDrift) {
  // a stationary record has no drift; one whose added inertia grows linearly in time (as waves
  // back from the tank walls build up) shows the change between its first and last period
  const Truth b;
  const double omega = 3.0, T = 2 * pi / omega;
  const Series steady = forced(b, omega, 0.08, false);
  const auto r0 = fit(steady, omega, model_of(b, MeasuredMoment::fluid));
  EXPECT_LT(r0.drift, 1e-6);
  EXPECT_NEAR(r0.added_inertia_change, 0.0, 1e-6 * b.added);
  Series growing = steady;
  const double rate = 40.0;  // kg·m² per second
  for (std::size_t i = 0; i < growing.t.size(); ++i) {
    const double acc = -0.08 * omega * omega * std::sin(omega * growing.t[i] + 0.3);
    growing.moment[i] -= rate * (growing.t[i] - 1.3) * acc;
  }
  const auto r = fit(growing, omega, model_of(b, MeasuredMoment::fluid));
  ASSERT_GE(r.periods, 2);
  // first and last projected periods are (periods − 1) periods apart
  EXPECT_NEAR(r.added_inertia_change, rate * (r.periods - 1) * T, 0.02 * rate * r.periods * T);
  EXPECT_NEAR(r.damping_change, 0.0, 0.02 * b.damping);
  EXPECT_GT(r.drift, 0.1);
}

TEST(ForcedOscillation, AnAddedStiffnessSplitsFromInertiaConstantOverTheBand) {
  // in-phase impedance I_app = A(θa) − ΔK/ω², the A of each amplitude its own (a particle
  // float's added inertia grows with θa): one ΔK recovered exactly, A the mean of the two
  auto result = [](double omega, double amp, double a) {
    ForcedOscillationResult r;
    r.omega = omega;
    r.amplitude = amp;
    r.added_inertia = a - 12000.0 / (omega * omega);
    return r;
  };
  std::vector<ForcedOscillationResult> fits;
  for (double omega : {1.7, 2.2, 3.3, 4.5, 6.3}) {
    fits.push_back(result(omega, 0.05, 1300.0));
    fits.push_back(result(omega, 0.1 * (1 + 0.01 * omega), 1600.0));  // θa realised within 5%
  }
  const StiffnessSplit s = split_added_stiffness(fits);
  EXPECT_NEAR(s.added_stiffness, 12000.0, 1e-6);
  EXPECT_NEAR(s.added_inertia, 1450.0, 1e-6);
  EXPECT_LT(s.residual, 1e-9);
  // pooled over amplitudes without the groups, the 300 kg·m² gap would be misfit: it is not
  // there, so the groups were formed; an I_a varying like 1/ω² is indistinguishable from a
  // spring and is taken as one (the residual cannot tell), one that varies otherwise shows
  std::vector<ForcedOscillationResult> wavy;
  for (double omega : {1.7, 2.2, 3.3, 4.5, 6.3})
    wavy.push_back(result(omega, 0.05, 1300.0 + 400.0 * std::sin(2.0 * omega)));
  EXPECT_GT(split_added_stiffness(wavy).residual, 0.1);
  // one frequency per amplitude: nothing to separate
  std::vector<ForcedOscillationResult> single{fits[0], fits[3]};
  EXPECT_THROW(split_added_stiffness(single), CalibrationError);
}

TEST(ForcedOscillation, UnusableRecordsAreRefused) {
  const Truth b;
  Series s = forced(b, 3.0, 0.05, true, 1);
  EXPECT_THROW(fit(s, 3.0, model_of(b, MeasuredMoment::holding)), CalibrationError);  // < 1 period
  Series still = forced(b, 3.0, 0.0, true);
  EXPECT_THROW(fit(still, 3.0, model_of(b, MeasuredMoment::holding)), CalibrationError);
  Series ok = forced(b, 3.0, 0.05, true);
  EXPECT_THROW(fit(ok, 3.0, ForcedOscillationModel{}), CalibrationError);  // no hydrostatics
}
