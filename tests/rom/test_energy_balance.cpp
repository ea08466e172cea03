// Over whole steady periods the work of the waves equals what the PTO absorbs plus what the float
// radiates plus what viscous damping dissipates (hydrostatics, springs and end stops store energy
// and give it back).
#include <gtest/gtest.h>

#include "rom/power.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

class EnergyBalance : public ::testing::TestWithParam<const char*> {};

TEST_P(EnergyBalance, ExcitationEqualsAbsorbedPlusRadiatedPlusViscous) {
  Device d = testing::synthetic_device();
  d.hydro.quadratic_damping = 400.0;  // N·m·s²/rad²: a visible viscous share
  const RegularPowerProblem p(d, Fidelity::parse(GetParam()), 0.25, 2.8);
  for (double C : {2e3, 6e3, 3e4}) {
    const PitchRecord s = p.run(C);
    const double out = s.mean_power + s.radiated_power + s.viscous_power;
    EXPECT_GT(s.mean_power, 0);
    EXPECT_GT(s.radiated_power, 0);
    EXPECT_GT(s.viscous_power, 0);
    EXPECT_NEAR(out / s.excitation_power, 1.0, 0.01) << GetParam() << " C = " << C;
  }
}

INSTANTIATE_TEST_SUITE_P(Fidelity, EnergyBalance,
                         ::testing::Values("linear", "nonlinear-hydrostatics",
                                           "nonlinear-hydrostatics+radiation-memory",
                                           "nonlinear-hydrostatics+radiation-memory+nonlinear-"
                                           "froude-krylov"));

}  // namespace
}  // namespace wec::rom
