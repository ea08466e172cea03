// Waves the model refuses: past the breaking limit (unless the user insists), or outside the
// device's frequency table.
#include <gtest/gtest.h>

#include "rom/power.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

std::string error_of(double H, double T, bool allow) {
  RegularOptions o;
  o.allow_breaking = allow;
  try {
    RegularPowerProblem p(testing::synthetic_device(), Fidelity::parse("linear"), H, T, o);
  } catch (const input::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WaveInput, PastBreakingIsRefusedWithTheKeyUnlessAllowed) {
  const std::string e = error_of(1.6, 2.8, false);  // Miche ≈ 1.5 m at T = 2.8 s, h = 3 m
  EXPECT_NE(e.find("--H"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow-breaking"), std::string::npos) << e;
  EXPECT_EQ(error_of(1.6, 2.8, true), "");
  EXPECT_EQ(error_of(0.25, 2.8, false), "");
}

TEST(WaveInput, FrequencyOutsideTheTableIsRefused) {
  const std::string e = error_of(0.1, 20.0, false);  // ω = 0.31 rad/s < 0.5
  EXPECT_NE(e.find("hydrodynamics.omega"), std::string::npos) << e;
}

TEST(WaveInput, NonPositiveHeightIsRefused) {
  EXPECT_NE(error_of(0.0, 2.8, false).find("--H"), std::string::npos);
  EXPECT_NE(error_of(0.1, -1.0, false).find("--T"), std::string::npos);
}

}  // namespace
}  // namespace wec::rom
