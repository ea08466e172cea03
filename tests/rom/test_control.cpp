// Control beyond a damper and limits: damping+stiffness reaches the reactive closed form, an
// unreached limit changes nothing, an active pitch limit gives the closed-form constrained
// optimum of the linear model, the active limit is named.
#include <gtest/gtest.h>

#include <cmath>

#include "rom/control.hpp"
#include "rom/linear_theory.hpp"
#include "rom/power.hpp"
#include "rom/power_matrix.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

const Fidelity kLinear = Fidelity::parse("linear");

struct Problem {
  RegularPowerProblem p;
  double a;  // wave amplitude
  std::function<ControlResponse(const Control&)> f() const {
    return [this](const Control& u) { return p.evaluate(u); };
  }
};

Problem regular(double T, bool time_domain = false) {
  RegularOptions o;
  o.time_domain = time_domain;
  return {RegularPowerProblem(testing::synthetic_device(), kLinear, 0.25, T, o), 0.125};
}

TEST(Control, DampingAloneIsTheDampingOptimiser) {
  const Problem pr = regular(2.8);
  const ControlOptions co = control_options(pr.p.linear(), ControlKind::Damping, {});
  const ControlOptimum c = optimise_control(pr.f(), co);
  const Optimum d = optimise_damping([&](double C) { return pr.p.power(C); }, co.damping);
  EXPECT_EQ(c.u.C, d.C_opt);
  EXPECT_EQ(c.r.mean_power, d.P_opt);
  EXPECT_EQ(c.evaluations, d.evaluations);
  EXPECT_FALSE(c.constrained);
  EXPECT_TRUE(c.active.empty());
}

TEST(Control, DampingAndStiffnessReachTheReactiveClosedForm) {
  for (double T : {1.7, 2.8, 3.6}) {
    const Problem pr = regular(T);
    const LinearCoefficients& lc = pr.p.linear();
    const ControlOptimum c =
        optimise_control(pr.f(), control_options(lc, ControlKind::DampingStiffness, {}));
    // written out: K_pto = ω²(I + I_a) − K, C r² = B, P = |X a|² / (8 B)
    const double w = lc.omega;
    const double K = w * w * (lc.inertia + lc.added_inertia) - (lc.stiffness - lc.pto_stiffness);
    const double C = lc.damping / (lc.lever * lc.lever);
    const double F = lc.excitation_amplitude * pr.a;
    EXPECT_NEAR(c.r.mean_power / (F * F / (8 * lc.damping)), 1.0, 1e-4) << T;
    EXPECT_NEAR(c.u.C / C, 1.0, 0.02) << T;
    EXPECT_NEAR(c.u.K_pto, K, 0.02 * std::abs(lc.stiffness)) << T;
    // more than the damper alone gives (by < 1% at T = 1.7 s, the natural period)
    const double P_damper = linear_response(lc, pr.a, linear_optimal_damping(lc)).power;
    EXPECT_GT(c.r.mean_power, P_damper * (T == 1.7 ? 1.001 : 1.05)) << T;
    EXPECT_GT(c.r.supplied_power, 0.0);
  }
}

TEST(Control, AnUnreachedLimitChangesNothing) {
  for (bool td : {false, true}) {
    for (ControlKind kind : {ControlKind::Damping, ControlKind::DampingStiffness}) {
      if (td && kind == ControlKind::DampingStiffness) continue;  // the grid costs ~1 s in time
      const Problem pr = regular(2.8, td);
      ControlOptions co = control_options(pr.p.linear(), kind, {});
      const ControlOptimum free = optimise_control(pr.f(), co);
      co.limits.pitch_up = 1.2 * free.r.pitch_up;
      co.limits.pitch_down = 1.2 * free.r.pitch_down;
      co.limits.force = 1.2 * free.r.force;
      co.limits.stroke = 1.2 * free.r.stroke;
      const ControlOptimum lim = optimise_control(pr.f(), co);
      EXPECT_EQ(lim.u.C, free.u.C) << td;
      EXPECT_EQ(lim.u.K_pto, free.u.K_pto) << td;
      EXPECT_EQ(lim.r.mean_power, free.r.mean_power) << td;
      EXPECT_FALSE(lim.constrained);
      EXPECT_TRUE(lim.active.empty());
      EXPECT_TRUE(lim.feasible);
    }
  }
}

// Damping alone, |Φ| <= A: |Φ| falls as C grows, so the best C is the one where |Φ| = A:
// ω (B + C r²) = √((|X| a / A)² − (K − ω² (I + I_a))²), P = ½ C r² ω² A².
TEST(Control, AnActivePitchLimitGivesTheClosedFormConstrainedOptimum) {
  for (bool td : {false, true}) {
    for (double T : {1.7, 2.8}) {
      const Problem pr = regular(T, td);
      const LinearCoefficients& lc = pr.p.linear();
      const double w = lc.omega, r2 = lc.lever * lc.lever;
      const double A = 0.5 * linear_response(lc, pr.a, linear_optimal_damping(lc)).amplitude;
      const double F = lc.excitation_amplitude * pr.a;
      const double x = lc.stiffness - w * w * (lc.inertia + lc.added_inertia);
      const double C = (std::sqrt(F * F / (A * A) - x * x) / w - lc.damping) / r2;
      const double P = 0.5 * C * r2 * w * w * A * A;
      ControlOptions co = control_options(lc, ControlKind::Damping, {});
      co.limits.pitch_up = co.limits.pitch_down = A;
      co.limits.pitch_source = "test";
      const ControlOptimum c = optimise_control(pr.f(), co);
      EXPECT_TRUE(c.constrained);
      EXPECT_TRUE(c.feasible);
      EXPECT_NEAR(c.u.C / C, 1.0, 0.01) << "T " << T << " time domain " << td;
      EXPECT_NEAR(c.r.mean_power / P, 1.0, 0.01) << "T " << T << " time domain " << td;
      EXPECT_LE(c.r.pitch_up, A * (1 + 1e-4));
      ASSERT_EQ(c.active.size(), 1u);
      EXPECT_EQ(c.active[0], "pitch excursion (test)");
      EXPECT_NE(c.method.find("cobyla(constraints: pitch)"), std::string::npos) << c.method;
    }
  }
}

// Damping and stiffness, |Φ| <= A: the best velocity is in phase with the excitation at the
// limit, P = ½ ω A (|X a| − B ω A), with K_pto = ω²(I + I_a) − K and C r² = |X a| / (ω A) − B.
TEST(Control, AnActivePitchLimitWithStiffnessGivesTheClosedForm) {
  const Problem pr = regular(2.8);
  const LinearCoefficients& lc = pr.p.linear();
  const double w = lc.omega, r2 = lc.lever * lc.lever;
  const double F = lc.excitation_amplitude * pr.a;
  const double A = 0.4 * F / (2 * lc.damping * w);  // 40% of the reactive optimum's amplitude
  ControlOptions co = control_options(lc, ControlKind::DampingStiffness, {});
  co.limits.pitch_up = co.limits.pitch_down = A;
  const ControlOptimum c = optimise_control(pr.f(), co);
  EXPECT_TRUE(c.constrained);
  EXPECT_NEAR(c.r.mean_power / (0.5 * w * A * (F - lc.damping * w * A)), 1.0, 0.01);
  EXPECT_NEAR(c.u.C / ((F / (w * A) - lc.damping) / r2), 1.0, 0.02);
  EXPECT_NEAR(c.u.K_pto,
              w * w * (lc.inertia + lc.added_inertia) - (lc.stiffness - lc.pto_stiffness),
              0.05 * std::abs(lc.stiffness));
  EXPECT_LE(c.r.pitch_up, A * (1 + 1e-4));
}

TEST(Control, ForceAndStrokeLimitsAreRespectedAndNamed) {
  const Problem pr = regular(2.8);
  ControlOptions co = control_options(pr.p.linear(), ControlKind::DampingStiffness, {});
  const ControlOptimum free = optimise_control(pr.f(), co);
  co.limits.force = 0.5 * free.r.force;
  const ControlOptimum f = optimise_control(pr.f(), co);
  EXPECT_LE(f.r.force, co.limits.force * (1 + 1e-4));
  EXPECT_LT(f.r.mean_power, free.r.mean_power);
  ASSERT_EQ(f.active.size(), 1u);
  EXPECT_EQ(f.active[0].rfind("PTO force", 0), 0u) << f.active[0];
  co.limits.force = Limits::none;
  co.limits.stroke = 0.5 * free.r.stroke;
  const ControlOptimum s = optimise_control(pr.f(), co);
  EXPECT_LE(s.r.stroke, co.limits.stroke * (1 + 1e-4));
  ASSERT_EQ(s.active.size(), 1u);
  EXPECT_EQ(s.active[0].rfind("PTO stroke", 0), 0u) << s.active[0];
}

TEST(Control, TimeDomainStiffnessIsSeededByTheFrequencyDomain) {
  const Problem pr = regular(2.8, true);
  const LinearCoefficients& lc = pr.p.linear();
  ControlOptions co = control_options(lc, ControlKind::DampingStiffness, {});
  seed_from_frequency_domain(pr.p, co);
  EXPECT_FALSE(co.coarse_scan);
  EXPECT_NEAR(co.start.K_pto, linear_reactive_optimum(lc).K_pto, 0.02 * std::abs(lc.stiffness));
  const ControlOptimum c = optimise_control(pr.f(), co);
  const double F = lc.excitation_amplitude * pr.a;
  EXPECT_NEAR(c.r.mean_power / (F * F / (8 * lc.damping)), 1.0, 0.005);
  EXPECT_LT(c.evaluations, 80);
  EXPECT_NE(c.method.find("local box"), std::string::npos) << c.method;
  // a frequency-domain problem keeps its grid
  const Problem fd = regular(2.8);
  ControlOptions cf = control_options(fd.p.linear(), ControlKind::DampingStiffness, {});
  seed_from_frequency_domain(fd.p, cf);
  EXPECT_TRUE(cf.coarse_scan);
}

// At a time-domain level the matrix searches C on a shorter record from the frequency-domain
// optimum; the cell's P (the whole record at that C) is the full optimiser's to within the
// flatness of the peak.
TEST(Control, TimeDomainMatrixCellIsTheFullOptimum) {
  const Device d = testing::synthetic_device();
  const Fidelity nl = Fidelity::parse("nonlinear-hydrostatics");
  PowerMatrixOptions o;
  o.Hs = {0.2};
  o.Tp = {2.5};
  o.damping = MatrixDamping::Optimise;
  o.irregular.record_periods = 60;
  o.search_record_periods = 20;
  const PowerMatrix m = power_matrix(d, nl, o);
  ASSERT_TRUE(m.note[0].empty()) << m.note[0];
  const IrregularPowerProblem p(d, nl, 0.2, 2.5, o.irregular);
  OptimiseOptions oo;
  oo.centre = linear_optimal_damping(p.linear());
  oo.decades = 1.5;
  oo.scan_points = 9;
  const Optimum full = optimise_damping([&](double C) { return p.power(C); }, oo);
  EXPECT_NEAR(m.P[0] / full.P_opt, 1.0, 0.005);
  EXPECT_LE(m.P[0], full.P_opt * (1 + 1e-3));
  EXPECT_NEAR(m.C[0] / full.C_opt, 1.0, 0.15);
  EXPECT_NEAR(m.P[0], p.power(m.C[0]), 1e-9 * m.P[0]);  // the whole record at the C found
  EXPECT_LT(m.evaluations, full.evaluations + 25);      // 3 + BOBYQA short, 1 long, FD seed
}

// A negative spring stronger than the hydrostatics at large angles capsizes the nonlinear
// float: the integration stops at |θ − θ_eq| = π and the evaluation counts as zero power past
// any pitch limit, instead of integrating a runaway for minutes.
TEST(Control, ARunawayFloatStopsTheIntegration) {
  const Device d =
      read_device_file(std::string(WECSPH_SOURCE_DIR) + "/cases/wavestar_1to10.linear-theory.toml");
  const RegularPowerProblem p(d, Fidelity::parse("nonlinear-hydrostatics"), 0.25, 2.8);
  const PitchRecord s = p.run(Control{6450, -14780});
  EXPECT_TRUE(s.runaway);
  const ControlResponse r = p.evaluate(Control{6450, -14780});
  EXPECT_TRUE(r.runaway);
  EXPECT_EQ(r.mean_power, 0.0);
  EXPECT_GT(std::max(r.pitch_up, r.pitch_down), M_PI);
  EXPECT_FALSE(p.run(Control{20410, -9477}).runaway);
}

TEST(Control, DeviceLimitsComeFromTheEndStopsAndThePto) {
  PtoSpec pto;
  pto.end_stops = std::array<double, 2>{-0.3, 0.5};
  pto.max_force = 2e4;
  const Limits l = device_limits(pto, 0.1);
  EXPECT_DOUBLE_EQ(l.pitch_up, 0.4);
  EXPECT_DOUBLE_EQ(l.pitch_down, 0.4);
  EXPECT_DOUBLE_EQ(l.force, 2e4);
  EXPECT_FALSE(std::isfinite(l.stroke));
  Limits cli;
  cli.pitch_up = cli.pitch_down = 0.2;
  cli.pitch_source = "--max-pitch 0.2 rad";
  const Limits t = tighter(cli, l);
  EXPECT_DOUBLE_EQ(t.pitch_up, 0.2);
  EXPECT_DOUBLE_EQ(t.force, 2e4);
  EXPECT_NE(t.pitch_source.find("end stops"), std::string::npos);
  EXPECT_FALSE(Limits{}.any());
  EXPECT_THROW(parse_control("stiffness"), std::invalid_argument);
}

TEST(Control, PowerMatrixWithStiffnessAndEndStops) {
  Device d = testing::synthetic_device();
  PowerMatrixOptions o;
  o.Hs = {0.1, 0.3};
  o.Tp = {2.0, 3.0};
  o.damping = MatrixDamping::Optimise;
  o.irregular.record_periods = 50;
  const PowerMatrix damper = power_matrix(d, kLinear, o);
  o.control = ControlKind::DampingStiffness;
  const PowerMatrix reactive = power_matrix(d, kLinear, o);
  const double theta_eq = linearise(d, 2.0).theta_eq;
  d.pto.end_stops = std::array<double, 2>{theta_eq - 0.05, theta_eq + 0.05};
  const PowerMatrix stops = power_matrix(d, kLinear, o);
  for (std::size_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(damper.note[k].empty()) << damper.note[k];
    EXPECT_GT(reactive.P[k], damper.P[k]) << k;
    EXPECT_GT(reactive.supplied_power[k], 0) << k;
    EXPECT_LE(stops.P[k], reactive.P[k] * (1 + 1e-9)) << k;
    EXPECT_TRUE(reactive.active[k].empty());
  }
  // the larger sea reaches the stops (significant pitch 2σ at 0.05 rad)
  EXPECT_NE(stops.active[2].find("end stops"), std::string::npos) << stops.active[2];
  EXPECT_LT(stops.P[2], 0.99 * reactive.P[2]);
}

}  // namespace
}  // namespace wec::rom
