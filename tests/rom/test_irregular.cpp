// Irregular seas: the realised record has the target Hs, the tabulated excitation equals the
// direct sum, and the mean power converges as the record grows.
#include <gtest/gtest.h>

#include <cmath>

#include "rom/linear_theory.hpp"
#include "rom/power.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

TEST(Irregular, RealisedSpectrumHasTheTargetHs) {
  const Device d = testing::synthetic_device();
  for (double gamma : {1.0, 3.3}) {
    IrregularOptions o;
    o.gamma = gamma;
    o.record = true;
    o.record_periods = 200;
    o.samples_per_period = 20;
    const IrregularPowerProblem p(d, Fidelity::parse("linear"), 0.2, 2.5, o);
    const PitchRecord s = p.run(5000);
    double sum = 0, sum2 = 0;
    long n = 0;
    for (std::size_t i = 0; i < s.series.t.size(); ++i) {
      if (s.series.t[i] < s.average_from) continue;
      sum += s.series.eta[i];
      sum2 += s.series.eta[i] * s.series.eta[i];
      ++n;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    EXPECT_NEAR(4 * std::sqrt(var) / 0.2, 1.0, 0.02) << "gamma " << gamma;
  }
}

TEST(Irregular, TabulatedExcitationMatchesTheDirectSum) {
  const Device d = testing::synthetic_device();
  const auto sea = waves::irregular_sea(0.2, 2.5, 3.3, 3.0, 300, 7);
  Excitation direct = Excitation::irregular(d.hydro, sea, 5.0, 10.0);
  Excitation table = direct;
  const double wmax = 4 * 2 * M_PI / 2.5;
  table.tabulate(200.0, 0.25 / wmax);
  double scale = 0, err = 0;
  for (double t = 0; t < 200; t += 0.0371) {
    scale = std::max(scale, std::abs(direct.moment(t)));
    err = std::max(err, std::abs(direct.moment(t) - table.moment(t)));
    err = std::max(err, std::abs(direct.elevation(t) - table.elevation(t)) * scale / 0.2);
  }
  EXPECT_LT(err, 1e-3 * scale);
}

TEST(Irregular, MeanPowerConvergesWithRecordLength) {
  // Linear level: the record mean tends to the spectral sum Σ ½ C r² ω_i² |Φ_i|², each
  // component answered by the same constant-coefficient model (I_a and B at ωp)
  const Device d = testing::synthetic_device();
  const Fidelity lin = Fidelity::parse("linear");
  const double C = 5000;
  std::vector<double> err;
  for (double periods : {25.0, 100.0, 400.0}) {
    IrregularOptions o;
    o.record_periods = periods;
    const IrregularPowerProblem p(d, lin, 0.2, 2.5, o);
    double spectral = 0;
    for (const auto& c : p.components()) {
      LinearCoefficients lc = p.linear();
      lc.omega = c.omega;
      lc.excitation_amplitude = d.hydro.excitation_amplitude_at(c.omega);
      spectral += linear_response(lc, c.amplitude, C).power;
    }
    const double P = p.power(C);
    err.push_back(std::abs(P / spectral - 1));
    std::printf("record %g Tp: P = %.5g W, spectral sum %.5g W, error %.2e\n", periods, P, spectral,
                err.back());
  }
  // the record-to-record scatter is random (not monotone), but the longest record beats both
  EXPECT_LT(err[2], err[0]);
  EXPECT_LT(err[2], err[1]);
  EXPECT_LT(err[2], 0.01);
}

TEST(Irregular, CaptureWidthUsesTheSeaIncidentPower) {
  const Device d = testing::synthetic_device();
  IrregularOptions o;
  o.record_periods = 50;
  const IrregularPowerProblem p(d, Fidelity::parse("linear"), 0.2, 2.5, o);
  const CaptureWidth cw = p.capture_width(10.0);
  // deep water: ρ g² Σ a²/(4ω) = ρ g² Hs² Te / (64π) with the energy period Te = m_-1 / m_0
  double m0 = 0, m_1 = 0;
  for (const auto& c : p.components()) {
    m0 += 0.5 * c.amplitude * c.amplitude;
    m_1 += 0.5 * c.amplitude * c.amplitude / c.omega;
  }
  const double Hs = 4 * std::sqrt(m0), Te = 2 * M_PI * m_1 / m0;
  EXPECT_NEAR(cw.incident_deep, 1000 * 9.81 * 9.81 * Hs * Hs * Te / (64 * M_PI),
              1e-9 * cw.incident_deep);
  EXPECT_NEAR(cw.cwr_deep, 10.0 / (1.0 * cw.incident_deep), 1e-12);
  EXPECT_GT(cw.incident_finite, 0);
}

}  // namespace
}  // namespace wec::rom
