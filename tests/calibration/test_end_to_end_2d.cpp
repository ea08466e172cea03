// The product end to end on the coarse 2D analogue of the float (CI): the shipped coarse plan
// (cases/wavestar_2d_coarse.plan.toml, dp = 0.1 m, 1.5 m deep tanks) -> 8 SPH runs -> a device
// file -> the ROM's optimal damping in a regular wave -> an SPH spot-check at that damping in the
// plan's wave tank (cases/wavestar_pto_relax_2d.toml), whose mean PTO power the calibrated ROM
// must predict within 15%. The plan's runs go two at a time (--jobs 2), each on one thread: two
// OpenMP threads on a busy 2-core machine ran 4.5x slower than one (measured, 1.2e5 against
// 5.5e5 particle-steps/s); cost in docs/CALIBRATION.md.
#include <cmath>
#include <iostream>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "tests/calibration/cli_helpers.hpp"
#include "tests/sph/io/temp_dir.hpp"

using wec::calibration::clitest::json_number;
using wec::calibration::clitest::read;
using wec::calibration::clitest::run_wec;
using wec::sph::io::testing::TempDir;

TEST(EndToEnd2D, CalibratedRomPredictsTheSphPowerAtItsOptimum) {
  TempDir dir("end_to_end_2d");
  const std::string src = WECSPH_SOURCE_DIR;
  const std::string device = dir.file("wavestar_2d_coarse.sph.toml");

  // plan -> SPH runs -> device file (wec calibrate reads it back with the ROM's reader)
  const std::string cal_log = dir.file("calibrate.txt");
  const int cal_rc = run_wec("calibrate " + src + "/cases/wavestar_2d_coarse.plan.toml --set " +
                                 "calibration.runs=" + dir.file("runs") +
                                 " --set calibration.output=" + device + " --threads 1 --jobs 2",
                             cal_log);
  ASSERT_EQ(cal_rc, 0) << read(cal_log);
  const toml::table cal = toml::parse_file(device);
  const auto* omega = cal["hydrodynamics"]["omega"].as_array();
  ASSERT_NE(omega, nullptr);
  EXPECT_EQ(omega->size(), 2u);
  const auto* damping = cal["hydrodynamics"]["radiation_damping"].as_array();
  ASSERT_NE(damping, nullptr);
  for (const auto& b : *damping) EXPECT_GT(b.value_or(-1.0), 0.0);
  EXPECT_GE(cal["hydrodynamics"]["quadratic_damping"].value_or(-1.0), 0.0);
  const std::string runs = cal["provenance"]["runs"].value_or(std::string());
  EXPECT_NE(runs.find("dp 0.1 m"), std::string::npos) << runs;
  EXPECT_NE(runs.find("fixed_T2.4"), std::string::npos) << runs;
  // the relaxation zone makes the wave asked for: incident amplitude at the float (empty tank)
  // within 10% of H/2 = 0.05 m at both periods
  const std::string text = read(cal_log);
  const std::regex amplitude(R"((fixed_T[0-9.]+) +T +[0-9.]+ s +a ([0-9.]+) m)");
  int amplitudes = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), amplitude);
       it != std::sregex_iterator(); ++it, ++amplitudes)
    EXPECT_NEAR(std::stod((*it)[2]), 0.05, 0.005) << (*it)[1];
  EXPECT_EQ(amplitudes, 2) << text;

  // ROM optimum -> SPH at that damping, in a wave at a calibrated period
  // (the plan's tank: 1.5 m deep, waves from a relaxation zone, so that no paddle reflects the
  // float's waves back at it, which the ROM's open sea does not do); in the wave asked for
  // (--no-incident: no empty-tank run of its own, the criterion and the cost as they were)
  const std::string args = "spotcheck " + device + " --scene " + src +
                           "/cases/wavestar_pto_relax_2d.toml --wave regular --H 0.1 --T 2.4 " +
                           "--factors 1 --end-time 17.2 --periods 2 --threads 1 --no-incident " +
                           "--no-plot --out " + dir.file("sc");
  const std::string sc_log = dir.file("spotcheck.txt");
  ASSERT_EQ(run_wec(args, sc_log), 0) << read(sc_log);
  const std::string json = read(dir.file("sc/spotcheck.json"));
  const auto at = json.find("\"factor\": 1");
  ASSERT_NE(at, std::string::npos) << json;
  const double p_rom = json_number(json, "P_rom", at), p_sph = json_number(json, "P_sph", at);
  ASSERT_GT(p_sph, 0.0) << json;
  EXPECT_EQ(json.find("\"window_before_steady\": true"), std::string::npos) << read(sc_log);
  // the issue's criterion: the calibrated ROM's power at its optimum within 15% of SPH's
  EXPECT_LT(std::abs(p_rom - p_sph) / p_sph, 0.15)
      << "P_rom " << p_rom << " W/m, P_sph " << p_sph << " W/m\n"
      << read(cal_log) << read(sc_log);
  // the fits and the spot-check, for the record (docs/CALIBRATION.md quotes them)
  const std::string fits = read(cal_log);
  std::cout << fits.substr(std::min(fits.find("forced oscillation:"), fits.size())) << "\n";
  std::cout << "P_rom " << p_rom << " W/m, P_sph " << p_sph << " W/m, C_opt "
            << json_number(json, "C_opt") << " N s/m per m\n";
}
