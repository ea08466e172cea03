// The frequency-domain `linear` level against the time-domain `linear` level (CVODE) on the
// same problem: mean power within 0.5% over C, K_pto, T and a JONSWAP sea, and the motion
// measures and supplied (reactive) power the limits and the report use.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rom/frequency_domain.hpp"
#include "rom/linear_theory.hpp"
#include "rom/power.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

const Fidelity kLinear = Fidelity::parse("linear");

TEST(FrequencyDomain, RegularMatchesTheTimeDomainOverCAndT) {
  const Device d = testing::synthetic_device();
  for (double T : {1.7, 2.8, 3.6}) {
    const RegularPowerProblem p(d, kLinear, 0.2, T);
    ASSERT_TRUE(p.frequency_domain());
    const double C0 = linear_optimal_damping(p.linear());
    for (double f : {0.2, 1.0, 5.0}) {
      const Control u{f * C0, 0.0};
      const ControlResponse fd = p.evaluate(u);
      const PitchRecord td = p.run(u);
      EXPECT_NEAR(fd.mean_power / td.mean_power, 1.0, 0.005) << "T " << T << " C " << u.C;
      std::printf("regular T %g C %.4g: P fd/td - 1 = %.2e\n", T, u.C,
                  fd.mean_power / td.mean_power - 1);
      // largest excursion: the time domain samples 50 per period (cos(π/50) = 0.998)
      EXPECT_NEAR(fd.pitch_up / (td.theta_max - p.linear().theta_eq), 1.0, 0.005);
      EXPECT_NEAR(fd.pitch_down / (p.linear().theta_eq - td.theta_min), 1.0, 0.005);
      EXPECT_NEAR(fd.force / td.force_max, 1.0, 0.005);
      EXPECT_NEAR(fd.stroke / td.stroke_max, 1.0, 0.005);
      // a pure damper never returns power
      EXPECT_LT(fd.supplied_power, 1e-9 * fd.mean_power);
      EXPECT_LT(td.supplied_power, 1e-9 * td.mean_power);
      // and the frequency-domain power is the closed form of linear_theory
      EXPECT_NEAR(fd.mean_power, linear_response(p.linear(), 0.1, u.C).power,
                  1e-12 * fd.mean_power);
    }
  }
}

TEST(FrequencyDomain, RegularWithAPtoSpringMatchesTheTimeDomain) {
  // reactive control: the spring returns power to the float over part of each cycle
  const Device d = testing::synthetic_device();
  const RegularPowerProblem p(d, kLinear, 0.2, 2.8);
  const LinearReactiveOptimum ro = linear_reactive_optimum(p.linear());
  ASSERT_LT(ro.K_pto, 0);  // T = 2.8 s is longer than the natural period: a negative spring
  for (double fk : {0.5, 1.0}) {
    for (double fc : {1.0, 3.0}) {
      const Control u{fc * ro.C, fk * ro.K_pto};
      const ControlResponse fd = p.evaluate(u);
      const PitchRecord td = p.run(u);
      EXPECT_NEAR(fd.mean_power / td.mean_power, 1.0, 0.005) << fc << " " << fk;
      EXPECT_GT(fd.supplied_power, 0.0);
      EXPECT_NEAR(fd.supplied_power / td.supplied_power, 1.0, 0.01) << fc << " " << fk;
      EXPECT_NEAR(fd.force / td.force_max, 1.0, 0.005);
    }
  }
  // the device file's spring is what power(C) uses
  Device k = d;
  k.pto.stiffness = 0.5 * ro.K_pto;
  const RegularPowerProblem q(k, kLinear, 0.2, 2.8);
  EXPECT_NEAR(q.power(ro.C), p.evaluate({ro.C, 0.5 * ro.K_pto}).mean_power, 1e-12);
}

TEST(FrequencyDomain, JonswapSeaMatchesTheTimeDomainOverC) {
  // 350 components: the sea repeats after 350 Tp / 3.5 = 100 Tp, the record averaged
  const Device d = testing::synthetic_device();
  IrregularOptions o;
  o.components = 350;
  o.record_periods = 100;
  o.gamma = 3.3;
  const IrregularPowerProblem p(d, kLinear, 0.2, 2.5, o);
  ASSERT_TRUE(p.frequency_domain());
  const double C0 = linear_optimal_damping(p.linear());
  const LinearReactiveOptimum ro = linear_reactive_optimum(p.linear());
  for (const Control u : {Control{0.3 * C0, 0}, Control{C0, 0}, Control{3 * C0, 0},
                          Control{2 * ro.C, 0.5 * ro.K_pto}}) {
    const ControlResponse fd = p.evaluate(u);
    const PitchRecord td = p.run(u);
    EXPECT_NEAR(fd.mean_power / td.mean_power, 1.0, 0.005) << u.C << " " << u.K_pto;
    std::printf(
        "JONSWAP C %.4g K_pto %.4g: P fd/td - 1 = %.2e, 2 sigma pitch %.2e, supplied %.2e\n", u.C,
        u.K_pto, fd.mean_power / td.mean_power - 1, fd.pitch_up / (2 * td.pitch_rms) - 1,
        u.K_pto != 0 ? fd.supplied_power / td.supplied_power - 1 : 0.0);
    // significant values 2σ: the time domain's RMS over the same record
    EXPECT_NEAR(fd.pitch_up / (2 * td.pitch_rms), 1.0, 0.005);
    EXPECT_NEAR(fd.force / (2 * td.force_rms), 1.0, 0.005);
    EXPECT_NEAR(fd.stroke / (2 * td.stroke_rms), 1.0, 0.005);
    if (u.K_pto != 0) {
      // the Gaussian closed form against the record of 350 components: a looser match
      EXPECT_GT(fd.supplied_power, 0);
      EXPECT_NEAR(fd.supplied_power / td.supplied_power, 1.0, 0.03);
    }
  }
  // the frequency-domain level builds no time-domain model until asked
  EXPECT_EQ(p.evaluations(), 8);
}

TEST(FrequencyDomain, OnlyTheLinearLevelWithoutQuadraticDamping) {
  Device d = testing::synthetic_device();
  EXPECT_TRUE(uses_frequency_domain(d, kLinear, false));
  EXPECT_FALSE(uses_frequency_domain(d, kLinear, true));
  EXPECT_FALSE(uses_frequency_domain(d, Fidelity::parse("nonlinear-hydrostatics"), false));
  EXPECT_FALSE(uses_frequency_domain(d, Fidelity::parse("linear+radiation-memory"), false));
  d.hydro.quadratic_damping = 100;
  EXPECT_FALSE(uses_frequency_domain(d, kLinear, false));
  RegularOptions ro;
  ro.time_domain = true;
  const RegularPowerProblem p(testing::synthetic_device(), kLinear, 0.2, 2.8, ro);
  EXPECT_FALSE(p.frequency_domain());
}

TEST(FrequencyDomain, SuppliedPowerOfOneHarmonicIsTheNegativePartOfItsCycle) {
  // P(t) = m + a cos s: the mean of max(0, −P) by quadrature against the closed form
  LinearCoefficients c{};
  c.omega = 2.0;
  c.inertia = 1000;
  c.added_inertia = 500;
  c.damping = 800;
  c.stiffness = 9000;
  c.pto_stiffness = 0;
  c.lever = 0.4;
  const std::vector<Harmonic> h{{5000.0, 2.0, 0.3}};
  const Control u{3000, -2500};
  const ControlResponse r = frequency_domain_response(c, h, Sea::Regular, u);
  const std::complex<double> z(c.stiffness + u.K_pto - 4 * 1500, 2 * (800 + 3000 * 0.16));
  const std::complex<double> phi = 5000.0 / z;
  double neg = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI / 2.0 * i / n;
    const double th = std::real(phi * std::polar(1.0, 2.0 * t));
    const double w = std::real(std::complex<double>(0, 2.0) * phi * std::polar(1.0, 2.0 * t));
    neg += std::max(0.0, -(3000 * 0.16 * w + u.K_pto * th) * w);
  }
  EXPECT_NEAR(r.supplied_power, neg / n, 1e-6 * r.supplied_power);
  EXPECT_NEAR(r.mean_power, 0.5 * 3000 * 0.16 * 4 * std::norm(phi), 1e-9 * r.mean_power);
}

}  // namespace
}  // namespace wec::rom
