// The linear model level integrated by CVODE against the closed-form frequency response, and
// NLopt's optimum (on the CVODE model, and on the frequency-domain level for the shipped device)
// against C_opt = sqrt(B² + (K/ω − ω(I + I_a))²) / r².
#include <gtest/gtest.h>

#include <cmath>

#include "rom/hydrostatics.hpp"
#include "rom/linear_theory.hpp"
#include "rom/optimise.hpp"
#include "rom/pitch_model.hpp"
#include "rom/power.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

double phase_error(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * M_PI));
}

struct Case {
  PtoKind kind;
  double T;
};

class LinearClosedForm : public ::testing::TestWithParam<Case> {};

TEST_P(LinearClosedForm, ResponseAmplitudeAndPhase) {
  Device d = testing::synthetic_device();
  d.pto.kind = GetParam().kind;
  const double T = GetParam().T, H = 0.1;
  const RegularPowerProblem p(d, Fidelity::parse("linear"), H, T);
  const LinearCoefficients& lc = p.linear();
  // away from the optimum too: a light and a heavy PTO
  for (double f : {0.3, 1.0, 3.0}) {
    const double C = f * linear_optimal_damping(lc);
    const LinearResponse exact = linear_response(lc, 0.5 * H, C);
    const PitchRecord s = p.run(C);
    EXPECT_NEAR(s.amplitude / exact.amplitude, 1.0, 0.005) << "C = " << C;
    // phase within 0.5% of a cycle... and, stricter, of the phase itself
    EXPECT_LT(phase_error(s.phase, exact.phase), 0.005 * std::abs(exact.phase)) << "C = " << C;
    EXPECT_NEAR(s.mean_power / exact.power, 1.0, 0.005) << "C = " << C;
  }
}

TEST_P(LinearClosedForm, OptimumMatchesClosedForm) {
  Device d = testing::synthetic_device();
  d.pto.kind = GetParam().kind;
  d.pto.stiffness = 2000.0;  // a PTO spring enters K
  const double T = GetParam().T, H = 0.25;
  RegularOptions ro;
  ro.time_domain = true;  // NLopt on the CVODE model (the frequency-domain level is exact)
  const RegularPowerProblem p(d, Fidelity::parse("linear"), H, T, ro);
  const LinearCoefficients& lc = p.linear();
  // the closed form written out here, not through linear_optimal_damping
  const double w = 2 * M_PI / T;
  const double x = lc.stiffness / w - w * (lc.inertia + lc.added_inertia);
  const double C_exact = std::sqrt(lc.damping * lc.damping + x * x) / (lc.lever * lc.lever);
  const double P_exact = linear_response(lc, 0.5 * H, C_exact).power;
  OptimiseOptions o;
  o.C_min = 1.0;  // a wide bracket, not centred on the answer
  o.C_max = 1e8;
  o.scan_points = 17;
  const Optimum opt = optimise_damping([&](double C) { return p.power(C); }, o);
  EXPECT_NEAR(opt.C_opt / C_exact, 1.0, 0.01);
  EXPECT_NEAR(opt.P_opt / P_exact, 1.0, 0.005);
  EXPECT_FALSE(opt.multimodal);
  EXPECT_FALSE(opt.at_bound);
  EXPECT_EQ(opt.evaluations, static_cast<int>(opt.evaluated.size()));
  EXPECT_EQ(p.evaluations(), opt.evaluations);
}

INSTANTIATE_TEST_SUITE_P(Pto, LinearClosedForm,
                         ::testing::Values(Case{PtoKind::Linear, 2.8}, Case{PtoKind::Linear, 1.7},
                                           Case{PtoKind::Rotary, 2.8}));

TEST(LinearTheory, RotaryOptimumIsLinearOptimumTimesLeverSquared) {
  Device d = testing::synthetic_device();
  const double w = 2 * M_PI / 2.8;
  const LinearCoefficients lin = linearise(d, w);
  d.pto.kind = PtoKind::Rotary;
  const LinearCoefficients rot = linearise(d, w);
  EXPECT_DOUBLE_EQ(rot.lever, 1.0);
  EXPECT_NEAR(linear_optimal_damping(rot) / (linear_optimal_damping(lin) * lin.lever * lin.lever),
              1.0, 1e-12);
}

}  // namespace
}  // namespace wec::rom

namespace wec::rom {
namespace {

// An added stiffness ΔK (an SPH calibration's) is a spring about θ_eq at every model level: in
// the closed form's K, in the linear CVODE model (which must still match the closed form), and
// on top of the exact hydrostatic moment.
TEST(LinearTheory, AddedStiffnessIsASpringAboutEquilibriumAtEveryLevel) {
  Device d = testing::synthetic_device();
  const Hydrostatics hs(d.geometry, d.water.density, d.water.gravity);
  const double K = hs.stiffness(hs.equilibrium_angle());
  d.hydro.added_stiffness = 0.6 * K;
  const double T = 2.8, H = 0.1;
  const RegularPowerProblem p(d, Fidelity::parse("linear"), H, T);
  EXPECT_NEAR(p.linear().stiffness, 1.6 * K, 1e-9 * K);
  const double C = linear_optimal_damping(p.linear());
  const LinearResponse exact = linear_response(p.linear(), 0.5 * H, C);
  const PitchRecord s = p.run(C);
  EXPECT_NEAR(s.mean_power / exact.power, 1.0, 0.005);
  // without ΔK the optimum is elsewhere: the test above is not blind to it
  Device plain = d;
  plain.hydro.added_stiffness = 0.0;
  EXPECT_GT(std::abs(linear_optimal_damping(linearise(plain, 2 * M_PI / T)) / C - 1.0), 0.1);
  // nonlinear hydrostatics: the exact moment less ΔK (θ − θ_eq)
  const Excitation none = Excitation::regular(d.hydro, 0.0, T, 0.0);
  const PitchModel with(d, Fidelity::parse("nonlinear-hydrostatics"), none);
  const PitchModel without(plain, Fidelity::parse("nonlinear-hydrostatics"), none);
  for (double dth : {-0.2, 0.05, 0.3}) {
    const double y[2] = {with.theta_eq() + dth, 0.0};
    EXPECT_NEAR(with.moments(0.0, y).hydrostatic - without.moments(0.0, y).hydrostatic,
                -0.6 * K * dth, 1e-6 * K)
        << dth;
  }
}

// The README's main job at the linear level: NLopt on the shipped device file against the
// closed form, with the default (linear-optimum-centred) bracket the CLI uses.
TEST(LinearClosedForm, ShippedDeviceOptimum) {
  const Device d =
      read_device_file(std::string(WECSPH_SOURCE_DIR) + "/cases/wavestar_1to10.linear-theory.toml");
  const RegularPowerProblem p(d, Fidelity::parse("linear"), 0.25, 2.8);
  const double C_exact = linear_optimal_damping(p.linear());
  OptimiseOptions o;
  o.centre = C_exact * 3.7;  // off-centre on purpose
  o.decades = 2;
  const Optimum opt = optimise_damping([&](double C) { return p.power(C); }, o);
  EXPECT_NEAR(opt.C_opt / C_exact, 1.0, 0.01);
  EXPECT_NEAR(opt.P_opt / linear_response(p.linear(), 0.125, C_exact).power, 1.0, 0.005);
  EXPECT_FALSE(opt.multimodal);
}

}  // namespace
}  // namespace wec::rom
