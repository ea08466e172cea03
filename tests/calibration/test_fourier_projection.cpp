#include "calibration/fourier_projection.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "calibration/calibration_error.hpp"
#include "tests/calibration/synthetic_noise.hpp"

using namespace wec::calibration;

namespace {

constexpr double pi = std::numbers::pi;
const double omega = 2.0 * pi / 1.7;  // period 1.7 s

// 0.3 + 1.2 cos ωt − 0.7 sin ωt + 0.25 cos(3ωt + 0.4) − 0.1 sin 2ωt
double signal(double t) {
  return 0.3 + 1.2 * std::cos(omega * t) - 0.7 * std::sin(omega * t) +
         0.25 * std::cos(3 * omega * t + 0.4) - 0.1 * std::sin(2 * omega * t);
}

struct Record {
  std::vector<double> t, y;
};

Record uniform(double t0, int periods, int per_period) {
  Record r;
  const double dt = 2 * pi / omega / per_period;
  for (int i = 0; i <= periods * per_period; ++i) {
    r.t.push_back(t0 + i * dt);
    r.y.push_back(signal(r.t.back()));
  }
  return r;
}

void expect_known_harmonics(const std::vector<Harmonic>& h, double tol) {
  ASSERT_EQ(h.size(), 3u);
  EXPECT_NEAR(h[0].cos_coefficient, 1.2, tol);
  EXPECT_NEAR(h[0].sin_coefficient, -0.7, tol);
  EXPECT_NEAR(h[1].cos_coefficient, 0.0, tol);
  EXPECT_NEAR(h[1].sin_coefficient, -0.1, tol);
  EXPECT_NEAR(h[2].amplitude(), 0.25, tol);
  EXPECT_NEAR(h[2].phase(), 0.4, tol / 0.25);
}

}  // namespace

TEST(FourierProjection, UniformWholePeriodsAreExact) {
  const Record r = uniform(0.37, 6, 64);
  const TimeWindow w{r.t.front(), r.t.back()};
  EXPECT_NEAR(window_mean(r.t, r.y, w), 0.3, 1e-12);
  expect_known_harmonics(project_harmonics(r.t, r.y, omega, 3, w), 1e-12);
  // amplitude and phase of the first harmonic: y1 = A cos(ωt + φ)
  const Harmonic h1 = project_harmonic(r.t, r.y, omega, 1, w);
  EXPECT_NEAR(h1.amplitude(), std::hypot(1.2, 0.7), 1e-12);
  EXPECT_NEAR(h1.phase(), std::atan2(0.7, 1.2), 1e-12);
  // three harmonics explain everything but the mean
  const auto h = project_harmonics(r.t, r.y, omega, 3, w);
  EXPECT_LT(unexplained_fraction(r.t, r.y, omega, 0.3, h, w), 1e-10);
  EXPECT_GT(unexplained_fraction(r.t, r.y, omega, 0.3, std::span(h.data(), 1), w), 0.1);
}

TEST(FourierProjection, NonUniformSamplingConvergesSecondOrder) {
  // jittered spacing; the window ends between samples and is interpolated
  std::vector<double> errors;
  for (int per_period : {100, 200}) {
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> jitter(0.5, 1.5);
    Record r;
    const double dt = 2 * pi / omega / per_period;
    for (double t = 0.0; t < 8 * 2 * pi / omega + 2 * dt; t += dt * jitter(gen)) {
      r.t.push_back(t);
      r.y.push_back(signal(t));
    }
    const TimeWindow w = whole_periods(2 * pi / omega, 0.1, r.t.back() - 0.05);
    const auto h = project_harmonics(r.t, r.y, omega, 3, w);
    expect_known_harmonics(h, 2e-3);
    errors.push_back(std::abs(h[0].cos_coefficient - 1.2) + std::abs(h[0].sin_coefficient + 0.7) +
                     std::abs(h[2].amplitude() - 0.25));
  }
  EXPECT_LT(errors[1], 0.5 * errors[0]);  // refinement helps (about 4x for second order)
}

TEST(FourierProjection, NoiseAveragesOut) {
  Record r = uniform(0.0, 20, 100);
  synthetic::add_noise(r.y, 0.1, 11);
  const TimeWindow w{r.t.front(), r.t.back()};
  // standard error of each coefficient: 0.1 * sqrt(2 / 2000) = 0.0032
  expect_known_harmonics(project_harmonics(r.t, r.y, omega, 3, w), 0.015);
  EXPECT_NEAR(window_mean(r.t, r.y, w), 0.3, 0.01);
}

TEST(FourierProjection, WholePeriodsEndAtTheRecordEnd) {
  const TimeWindow w = whole_periods(2.0, 1.0, 10.5);
  EXPECT_DOUBLE_EQ(w.end, 10.5);
  EXPECT_DOUBLE_EQ(w.begin, 2.5);
  EXPECT_THROW(whole_periods(2.0, 1.0, 2.9), CalibrationError);
  EXPECT_THROW(whole_periods(0.0, 1.0, 2.9), CalibrationError);
}

TEST(FourierProjection, BadRecordsAreRefused) {
  Record r = uniform(0.0, 3, 40);
  const TimeWindow w{r.t.front(), r.t.back()};
  EXPECT_THROW(project_harmonic(r.t, r.y, omega, 11, w), CalibrationError);  // under 4 per period
  EXPECT_THROW(project_harmonic(r.t, r.y, omega, 1, TimeWindow{-1.0, 2.0}), CalibrationError);
  EXPECT_THROW(project_harmonic(r.t, std::span(r.y.data(), 10), omega, 1, w), CalibrationError);
  std::swap(r.t[3], r.t[4]);
  EXPECT_THROW(project_harmonic(r.t, r.y, omega, 1, w), CalibrationError);
}
