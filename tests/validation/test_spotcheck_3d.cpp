// Validation (ctest -L validation): the shipped 3D SPH calibration of the 1:10 device
// (cases/wavestar_1to10_dp02.sph.toml, `wec calibrate cases/wavestar_1to10.plan.toml`) predicts the
// mean PTO power of 3D SPH at its own optimum within 10% (issue 5's target for the shipped
// calibration), in the calibration's tank (cases/wavestar_pto_relax_3d.toml, dp = 0.2 m), at two
// of the seed study's points: the seed's wave H = 0.25 m, T = 2.8 s, and T = 2.3 s near the
// device's peak period. The ROM runs in the wave the tank delivers at the float (`wec spotcheck
// --incident`: an empty-tank run of the same wave and length, made beside the float runs), as the
// calibration referred the excitation to it. Also reported (not asserted): the ROM and SPH powers
// at C_opt/2 and 2 C_opt and whether SPH ranks C_opt best.
// Why not CI: four 3D runs of 18.5-24 s at about 100-150 CPU s per simulated second (990dea2),
// about 1-1.5 h per point on the 2-core machine.
// WECSPH_SPOTCHECK_3D_DIR=DIR keeps the runs in DIR (reused when their scene and code version
// match) instead of a fresh temporary folder.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <string>

#include <fmt/format.h>

#include "tests/calibration/cli_helpers.hpp"

namespace ct = wec::calibration::clitest;

namespace {

void check_point(double T, double end_time) {
  const std::string src = WECSPH_SOURCE_DIR;
  const std::string device = src + "/cases/wavestar_1to10_dp02.sph.toml";
  ASSERT_TRUE(std::filesystem::exists(device))
      << device << " is missing: make it with `wec calibrate cases/wavestar_1to10.plan.toml`";
  const char* keep = std::getenv("WECSPH_SPOTCHECK_3D_DIR");
  const auto out = (keep ? std::filesystem::path(keep)
                         : std::filesystem::temp_directory_path() / "wecsph_spotcheck_3d") /
                   fmt::format("T{:g}", T);
  if (!keep) std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const std::string empty = (out / "empty").string();
  // the empty tank (the incident wave at the float) beside the three float runs
  auto incident = std::async(std::launch::async, [&] {
    if (std::filesystem::exists(empty + "/run.h5")) return 0;  // kept from an earlier call
    return ct::run_wec(
        fmt::format("run {}/cases/wave_tank_relax_3d.toml --quiet --threads 1 --out {} --set "
                    "effects.wave_relaxation_zone.H=0.25 --set effects.wave_relaxation_zone.T={:g} "
                    "--set time.end={:g}",
                    src, empty, T, end_time),
        (out / "empty.log").string());
  });
  const std::string args = fmt::format(
      "spotcheck {} --scene {}/cases/wavestar_pto_relax_3d.toml --wave regular --H 0.25 --T {:g} "
      "--end-time {:g} --factors 0.5,1,2 --jobs 3 --threads 1 --no-plot --out {}",
      device, src, T, end_time, out.string());
  const std::string log = (out / "spotcheck.log").string();
  const int rc_runs = ct::run_wec(args, log);
  ASSERT_EQ(incident.get(), 0) << ct::read((out / "empty.log").string());
  ASSERT_EQ(rc_runs, 0) << ct::read(log);
  const int rc = ct::run_wec(args + " --no-run --incident " + empty + " --gauge eta_x5", log);
  const std::string text = ct::read(log);
  std::printf("%s\n", text.c_str());
  ASSERT_EQ(rc, 0) << text;
  const std::string json = ct::read((out / "spotcheck.json").string());
  // the incident wave was measured over the same window as the SPH power
  EXPECT_NE(json.find("\"same_window_as_sph\": true"), std::string::npos) << json;
  const auto at_opt = json.find("\"factor\": 1,");
  ASSERT_NE(at_opt, std::string::npos) << json;
  const double p_rom = ct::json_number(json, "P_rom", at_opt);
  const double p_sph = ct::json_number(json, "P_sph", at_opt);
  ASSERT_GT(p_sph, 0.0) << json;
  EXPECT_NEAR(p_rom / p_sph, 1.0, 0.10) << "ROM " << p_rom << " W, SPH " << p_sph << " W";
  EXPECT_EQ(json.find("\"window_before_steady\": true"), std::string::npos)
      << "the averaging window starts before the wave is steady at the float";
}

}  // namespace

// the seed's wave; 24 s: the window (3 T, from 15.6 s) starts after ramp + travel + 2 T = 12.6 s
TEST(SpotCheck3D, ShippedCalibrationPredictsSphPowerAtItsOptimum) {
  check_point(2.8, 24.0);
}

// near the device's peak period (docs/RESULTS.md); 18.5 s: the window (from 11.6 s) starts
// after 11.0 s
TEST(SpotCheck3D, ShippedCalibrationPredictsSphPowerAtItsOptimumT23) {
  check_point(2.3, 18.5);
}
