// Mean PTO power of an SPH record over whole periods at its end (calibration/sph_power.hpp).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "calibration/calibration_error.hpp"
#include "calibration/sph_power.hpp"

using namespace wec::calibration;

namespace {

// P(t) = P0 (1 + cos 2ωt) for t > 2 (a start-up before), energy its integral, sampled at dt.
RunRecord record(double P0, double T, double t_end, double dt, bool with_energy) {
  RunRecord r;
  r.file = "synthetic";
  const double w = 2 * std::numbers::pi / T;
  std::vector<double> p, e;
  for (double t = 0; t <= t_end + 1e-12; t += dt) {
    r.time.push_back(t);
    const double on = t > 2 ? 1.0 : 0.0;
    p.push_back(on * P0 * (1 + std::cos(2 * w * t)));
    const double tt = std::max(t, 2.0);
    e.push_back(P0 * ((tt - 2) + (std::sin(2 * w * tt) - std::sin(2 * w * 2.0)) / (2 * w)));
  }
  r.series["float.pto_power"] = p;
  if (with_energy) r.series["float.pto_energy"] = e;
  return r;
}

}  // namespace

TEST(SphPower, MeanOverTheLastWholePeriods) {
  const double P0 = 75.0, T = 2.8;
  for (bool energy : {true, false}) {
    const MeanPower m = mean_pto_power(record(P0, T, 20.0, 0.01, energy), "float", T, 3);
    EXPECT_EQ(m.periods, 3);
    EXPECT_NEAR(m.t1, 20.0, 1e-9);
    EXPECT_NEAR(m.t0, 20.0 - 3 * T, 1e-9);
    EXPECT_NEAR(m.power, P0, energy ? 1e-9 : 1e-3 * P0) << m.source;
    EXPECT_EQ(m.source, energy ? "float.pto_energy" : "float.pto_power");
  }
  // a record with room for only two periods uses two
  EXPECT_EQ(mean_pto_power(record(P0, T, 6.0, 0.01, true), "float", T, 3).periods, 2);
}

TEST(SphPower, MissingSeriesOrShortRecordIsAnError) {
  EXPECT_THROW(mean_pto_power(record(1, 2.8, 2.0, 0.01, true), "float", 2.8, 3), CalibrationError);
  try {
    mean_pto_power(record(1, 2.8, 20.0, 0.01, true), "paddle", 2.8, 3);
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("paddle.pto_power"), std::string::npos) << e.what();
  }
}
