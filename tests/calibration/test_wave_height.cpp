// Wave height at a gauge of an SPH record over whole periods (calibration/wave_height.hpp).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "calibration/calibration_error.hpp"
#include "calibration/wave_height.hpp"

using namespace wec::calibration;

namespace {

// η = m + a cos(ωt + 0.3) + r a cos(2ωt) from t = 4 s on (still before), sampled at dt.
RunRecord record(double a, double r, double m, double T, double t_end, double dt) {
  RunRecord rec;
  rec.file = "synthetic";
  const double w = 2 * std::numbers::pi / T;
  std::vector<double> eta;
  for (int i = 0; i * dt <= t_end + 1e-12; ++i) {
    const double t = i * dt;
    rec.time.push_back(t);
    eta.push_back(t < 4 ? 0.0 : m + a * std::cos(w * t + 0.3) + r * a * std::cos(2 * w * t));
  }
  rec.series["eta_x5"] = eta;
  return rec;
}

}  // namespace

TEST(WaveHeight, FirstHarmonicOverTheWholePeriodsEndingAtTheWindowEnd) {
  const double a = 0.1315, T = 2.3;
  const RunRecord rec = record(a, 0.2, 0.004, T, 24.0, 0.005);
  const MeasuredWave w = measure_wave_height(rec, "eta_x5", T, 8.0, 20.0);
  EXPECT_EQ(w.periods, 5);  // 12 s holds 5 whole periods of 2.3 s
  EXPECT_NEAR(w.window.end, 20.0, 1e-12);
  EXPECT_NEAR(w.window.begin, 20.0 - 5 * T, 1e-12);
  EXPECT_NEAR(w.height, 2 * a, 1e-6 * a);
  EXPECT_NEAR(w.mean, 0.004, 1e-6);
  // the second harmonic is what the first leaves: 0.2 / sqrt(1 + 0.2^2) of the fluctuation
  EXPECT_NEAR(w.residual, 0.2 / std::sqrt(1.04), 1e-4);
  // the still start inside the window lowers the height: the window is what it measures
  EXPECT_LT(measure_wave_height(rec, "eta_x5", T, 0.0, 4.0 + T).height, 1.9 * a);
}

TEST(WaveHeight, MissingGaugeOrWindowOutsideTheRecordIsAnError) {
  const RunRecord rec = record(0.1, 0.0, 0.0, 2.8, 12.0, 0.01);
  try {
    measure_wave_height(rec, "eta_5", 2.8, 4.0, 12.0);
    FAIL() << "no error";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("eta_x5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(measure_wave_height(rec, "eta_x5", 2.8, 4.0, 13.0), CalibrationError);
  EXPECT_THROW(measure_wave_height(rec, "eta_x5", 2.8, 10.0, 12.0), CalibrationError);  // < 1 T
  EXPECT_THROW(measure_wave_height(rec, "eta_x5", 0.0, 4.0, 12.0), CalibrationError);
}
