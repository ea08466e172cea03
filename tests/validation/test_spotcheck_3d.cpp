// Validation (ctest -L validation): the shipped 3D SPH calibration of the 1:10 device
// (cases/wavestar_1to10.sph.toml, `wec calibrate cases/wavestar_1to10.plan.toml`) predicts the
// mean PTO power of 3D SPH at its own optimum within 10% (issue 5's target for the shipped
// calibration), in the seed's wave H = 0.25 m, T = 2.8 s, in the calibration's tank
// (cases/wavestar_pto_relax_3d.toml, dp = 0.2 m). Also reported (not asserted): the ROM and SPH
// powers at C_opt/2 and 2 C_opt and whether SPH ranks C_opt best.
// Why not CI: three 3D runs of 24 s at about 80-130 CPU s per simulated second (990dea2), 1.6-2.6
// CPU hours; side by side (--jobs 3) about 1-1.5 h on the 2-core machine.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/calibration/cli_helpers.hpp"

namespace ct = wec::calibration::clitest;

TEST(SpotCheck3D, ShippedCalibrationPredictsSphPowerAtItsOptimum) {
  const std::string src = WECSPH_SOURCE_DIR;
  const std::string device = src + "/cases/wavestar_1to10.sph.toml";
  ASSERT_TRUE(std::filesystem::exists(device))
      << device << " is missing: make it with `wec calibrate cases/wavestar_1to10.plan.toml`";
  const auto out = std::filesystem::temp_directory_path() / "wecsph_spotcheck_3d";
  std::filesystem::remove_all(out);
  const std::string log = (out.string() + ".log");
  const int rc = ct::run_wec("spotcheck " + device + " --scene " + src +
                                 "/cases/wavestar_pto_relax_3d.toml --wave regular --H 0.25 "
                                 "--T 2.8 --factors 0.5,1,2 --jobs 3 --threads 1 --no-plot --out " +
                                 out.string(),
                             log);
  const std::string text = ct::read(log);
  std::printf("%s\n", text.c_str());
  ASSERT_EQ(rc, 0) << text;
  const std::string json = ct::read((out / "spotcheck.json").string());
  const auto at_opt = json.find("\"factor\": 1,");
  ASSERT_NE(at_opt, std::string::npos) << json;
  const double p_rom = ct::json_number(json, "P_rom", at_opt);
  const double p_sph = ct::json_number(json, "P_sph", at_opt);
  ASSERT_GT(p_sph, 0.0) << json;
  EXPECT_NEAR(p_rom / p_sph, 1.0, 0.10) << "ROM " << p_rom << " W, SPH " << p_sph << " W";
  EXPECT_EQ(json.find("\"window_before_steady\": true"), std::string::npos)
      << "the averaging window starts before the wave is steady at the float";
}
