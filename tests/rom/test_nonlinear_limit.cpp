// The nonlinear-hydrostatics level tends to the linear one as the wave height goes to zero:
// the relative difference in response amplitude per metre of wave shrinks with H.
#include <gtest/gtest.h>

#include <cmath>

#include "rom/power.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

TEST(NonlinearHydrostatics, TendsToLinearAsWaveHeightVanishes) {
  const Device d = testing::synthetic_device();
  const double T = 2.8, C = 6000;
  std::vector<double> diff;
  for (double H : {0.2, 0.05, 0.0125}) {
    const RegularPowerProblem lin(d, Fidelity::parse("linear"), H, T);
    const RegularPowerProblem nl(d, Fidelity::parse("nonlinear-hydrostatics"), H, T);
    const double a_lin = lin.run(C).amplitude, a_nl = nl.run(C).amplitude;
    diff.push_back(std::abs(a_nl / a_lin - 1));
    std::printf("H = %g m: |A_nl / A_lin - 1| = %.3e\n", H, diff.back());
  }
  // first-order convergence in H: each quartering of H cuts the difference by ~4
  EXPECT_GT(diff[0], 1e-3);  // the nonlinearity is visible at the largest height
  EXPECT_LT(diff[1], 0.5 * diff[0]);
  EXPECT_LT(diff[2], 0.5 * diff[1]);
  EXPECT_LT(diff[2], 2e-3);
}

}  // namespace
}  // namespace wec::rom
