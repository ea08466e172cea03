#include "calibration/excitation_fit.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "calibration/calibration_error.hpp"
#include "tests/calibration/synthetic_noise.hpp"

using namespace wec::calibration;

namespace {

constexpr double pi = std::numbers::pi;

// Incident wave of amplitude a, phase φ at the float, with a 10% second harmonic; the moment
// responds with |X| and phase ψ plus a static offset and its own second harmonic.
struct Case {
  double omega = 2 * pi / 2.8, a = 0.125, phi = 0.7, x_amp = 4200.0, x_phase = -1.1;
  double k = 0.6;  // rad/m
};

struct Series {
  std::vector<double> t, y;
};

Series elevation(const Case& c, double gauge_offset, double dt) {
  Series s;
  for (double t = 0.0; t <= 40.0; t += dt) {
    // a gauge at x_float − offset sees the wave offset/c earlier: phase + k·offset
    const double ph = c.omega * t + c.phi + c.k * gauge_offset;
    s.t.push_back(t);
    s.y.push_back(c.a * std::cos(ph) + 0.1 * c.a * std::cos(2 * ph));
  }
  return s;
}

Series moment(const Case& c, double dt) {
  Series s;
  for (double t = 0.0; t <= 40.0; t += dt) {
    const double ph = c.omega * t + c.phi + c.x_phase;
    s.t.push_back(t);
    s.y.push_back(-1800.0 + c.x_amp * c.a * std::cos(ph) + 0.05 * c.x_amp * c.a * std::cos(2 * ph));
  }
  return s;
}

ExcitationResult fit(const Case& c, const Series& m, const Series& e, double offset) {
  return fit_excitation({m.t, m.y, e.t, e.y, c.omega, 8.0, 0.0, offset, c.k});
}

}  // namespace

TEST(ExcitationFit, RecoversAmplitudeAndPhaseAtTheFloat) {
  const Case c;
  const auto r = fit(c, moment(c, 0.01), elevation(c, 0.0, 0.02), 0.0);
  EXPECT_NEAR(r.amplitude, c.x_amp, 1e-3 * c.x_amp);
  EXPECT_NEAR(r.phase, c.x_phase, 1e-3);
  EXPECT_NEAR(r.wave_amplitude, c.a, 1e-3 * c.a);
  EXPECT_NEAR(r.second_harmonic_ratio, 0.05, 1e-3);
  EXPECT_GE(r.periods, 11);
  EXPECT_GT(r.moment_residual, 0.02);  // the second harmonic is not in the first
}

TEST(ExcitationFit, GaugeUpWaveIsShiftedToTheFloat) {
  const Case c;
  const auto r = fit(c, moment(c, 0.01), elevation(c, 1.5, 0.01), 1.5);
  EXPECT_NEAR(r.amplitude, c.x_amp, 1e-3 * c.x_amp);
  EXPECT_NEAR(r.phase, c.x_phase, 1e-3);
  // ignoring the offset gets the phase wrong by k·offset
  const auto wrong =
      fit_excitation({moment(c, 0.01).t, moment(c, 0.01).y, elevation(c, 1.5, 0.01).t,
                      elevation(c, 1.5, 0.01).y, c.omega, 8.0});
  EXPECT_NEAR(std::remainder(wrong.phase - c.x_phase + c.k * 1.5, 2 * pi), 0.0, 1e-3);
}

TEST(ExcitationFit, WithinTwoPercentUnderNoise) {
  const Case c;
  Series m = moment(c, 0.01), e = elevation(c, 0.0, 0.01);
  synthetic::add_noise(m.y, 0.05 * c.x_amp * c.a, 5);
  synthetic::add_noise(e.y, 0.05 * c.a, 6);
  const auto r = fit(c, m, e, 0.0);
  EXPECT_NEAR(r.amplitude, c.x_amp, 0.02 * c.x_amp);
  EXPECT_NEAR(r.phase, c.x_phase, 0.02);
}

TEST(ExcitationFit, UnusableRecordsAreRefused) {
  const Case c;
  const Series m = moment(c, 0.01), e = elevation(c, 0.0, 0.01);
  // window after the ramp shorter than one period
  EXPECT_THROW(fit_excitation({m.t, m.y, e.t, e.y, c.omega, 39.0}), CalibrationError);
  EXPECT_THROW(fit_excitation({m.t, m.y, e.t, e.y, c.omega, 8.0, 0.0, 1.0, 0.0}),
               CalibrationError);  // offset without wavenumber
  const std::vector<double> flat(e.y.size(), 0.0);
  EXPECT_THROW(fit_excitation({m.t, m.y, e.t, flat, c.omega, 8.0}), CalibrationError);
}
