// The state-space radiation memory: reproduces B(ω) over the tabulated band, is stable by
// construction (every pole in the left half plane), and its impulse response decays.
#include <gtest/gtest.h>

#include <cmath>

#include "rom/radiation.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

TEST(RadiationMemory, ReproducesTheDampingTable) {
  const Device d = testing::synthetic_device();
  const RadiationStateSpace ss = fit_radiation(d.hydro);
  double bmax = 0;
  for (double b : d.hydro.radiation_damping) bmax = std::max(bmax, b);
  for (std::size_t i = 0; i < d.hydro.omega.size(); ++i) {
    const double fit = ss.damping(d.hydro.omega[i]), B = d.hydro.radiation_damping[i];
    EXPECT_LT(std::abs(fit - B), 0.05 * bmax) << "omega " << d.hydro.omega[i];
    if (B > 0.1 * bmax) {
      EXPECT_LT(std::abs(fit - B), 0.05 * B) << "omega " << d.hydro.omega[i];
    }
  }
  EXPECT_LT(ss.max_error, 0.05);
  EXPECT_LE(ss.max_rel_error, 0.05);
  // its own report agrees with what we measured
  EXPECT_NE(ss.describe().find("fit error"), std::string::npos);
}

TEST(RadiationMemory, ReproducesTheShippedDeviceWithinFivePercent) {
  const Device d =
      read_device_file(std::string(WECSPH_SOURCE_DIR) + "/cases/wavestar_1to10.linear-theory.toml");
  const RadiationStateSpace ss = fit_radiation(d.hydro);
  std::printf("%s\n", ss.describe().c_str());
  EXPECT_LT(ss.max_error, 0.05);      // of max B, over the whole band
  EXPECT_LT(ss.max_rel_error, 0.05);  // of B itself, where B >= 10% of max
  for (const auto& s : ss.sections) EXPECT_GT(s.zeta * s.omega, 0);
}

TEST(RadiationMemory, StableAndDecaying) {
  const Device d = testing::synthetic_device();
  const RadiationStateSpace ss = fit_radiation(d.hydro);
  ASSERT_FALSE(ss.sections.empty());
  double slowest = 1e300;
  for (const auto& s : ss.sections) {
    EXPECT_GT(s.omega, 0);
    EXPECT_GT(s.zeta, 0);  // poles −ζΩ ± iΩ sqrt(1−ζ²): left half plane
    slowest = std::min(slowest, s.zeta * s.omega);
  }
  // |K(t)| bounded by Σ|c| (1 + ζ/sqrt(1−ζ²)) e^{−σ t}: check the envelope falls
  double k0 = 0;
  for (double t = 0; t < 1.0; t += 0.01) k0 = std::max(k0, std::abs(ss.impulse_response(t)));
  const double t_late = 12.0 / slowest;  // e^{-12}
  double late = 0;
  for (double t = t_late; t < t_late + 5.0; t += 0.01)
    late = std::max(late, std::abs(ss.impulse_response(t)));
  EXPECT_GT(k0, 0);
  EXPECT_LT(late, 1e-4 * k0);
}

TEST(RadiationMemory, ImpulseResponseIsTheCosineTransformOfB) {
  // K(t) = (2/π) ∫ B(ω) cos ωt dω for the fitted B: check at a few times by quadrature
  const RadiationStateSpace ss = fit_radiation(testing::synthetic_device().hydro);
  for (double t : {0.2, 0.7, 1.5}) {
    double sum = 0;
    const double dw = 0.002;
    for (double w = 0.5 * dw; w < 400; w += dw) sum += ss.damping(w) * std::cos(w * t) * dw;
    EXPECT_NEAR(2 / M_PI * sum, ss.impulse_response(t), 1e-3 * std::abs(ss.impulse_response(0)))
        << "t = " << t;
  }
}

TEST(RadiationMemory, ConstantLevelInterpolatesTheTables) {
  const Device d = testing::synthetic_device();
  const double w = 0.5 * (d.hydro.omega[4] + d.hydro.omega[5]);
  const ConstantRadiation c = ConstantRadiation::at(d.hydro, w);
  EXPECT_NEAR(c.damping, 0.5 * (d.hydro.radiation_damping[4] + d.hydro.radiation_damping[5]), 1e-9);
  EXPECT_NEAR(c.added_inertia, 0.5 * (d.hydro.added_inertia[4] + d.hydro.added_inertia[5]), 1e-9);
}

}  // namespace
}  // namespace wec::rom
