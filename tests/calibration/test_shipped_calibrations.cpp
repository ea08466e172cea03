// The shipped SPH calibrations are what their shipped plans make: each device file's provenance
// holds the plan it was made from (the shipped plan's TOML but for the output's name) and names
// every run of that plan; its table
// has a row per forced/fixed period of the plan. (Regenerating them takes the plan's SPH runs:
// minutes in 2D, hours in 3D, so CI checks the link instead; the 2D one is also remade end to end
// by EndToEnd2D.)
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "calibration/calibration_plan.hpp"
#include "rom/device_file.hpp"
#include "tests/calibration/cli_helpers.hpp"

namespace {

void check_shipped(const std::string& plan_name, const std::string& device_name) {
  const std::string dir = std::string(WECSPH_SOURCE_DIR) + "/cases/";
  SCOPED_TRACE(device_name);
  const wec::rom::Device device = wec::rom::read_device_file(dir + device_name);
  const wec::calibration::CalibrationPlan plan =
      wec::calibration::read_calibration_plan(dir + plan_name);
  ASSERT_TRUE(device.provenance.count("calibration_plan"));
  // the plan it ran is the shipped one: the same TOML (comments aside) but for the output's
  // name, since a device file may be renamed after it was made (the dp = 0.2 m 3D file was
  // cases/wavestar_1to10.sph.toml); the shipped plan's output key names the file as shipped
  auto without_output = [](toml::table t) {
    if (auto* c = t["calibration"].as_table()) c->erase("output");
    return t;
  };
  const toml::table ran = toml::parse(device.provenance.at("calibration_plan"));
  const toml::table shipped = toml::parse_file(dir + plan_name);
  EXPECT_TRUE(without_output(ran) == without_output(shipped))
      << device_name << " was not made from the shipped " << plan_name
      << ": rerun `wec calibrate cases/" << plan_name << "`";
  EXPECT_EQ(std::filesystem::path(plan.output).filename().string(), device_name);
  const std::string& runs = device.provenance.at("runs");
  std::set<double> periods;
  for (const auto& run : plan.runs) {
    EXPECT_NE(runs.find(run.name + " ("), std::string::npos) << run.name;
    if (run.kind == wec::calibration::RunKind::fixed) periods.insert(run.period);
  }
  ASSERT_EQ(device.hydro.omega.size(), periods.size());
  for (double w : device.hydro.omega) {
    const double T = 2.0 * M_PI / w;
    bool found = false;
    for (double p : periods) found = found || std::abs(p - T) < 1e-6 * p;
    EXPECT_TRUE(found) << "table row at T = " << T << " s is not a fixed-float period of the plan";
  }
}

}  // namespace

TEST(ShippedCalibrations, TwoDCoarseFileComesFromItsPlan) {
  check_shipped("wavestar_2d_coarse.plan.toml", "wavestar_2d_coarse.sph.toml");
}

TEST(ShippedCalibrations, OneToTenThreeDFileComesFromItsPlan) {
  check_shipped("wavestar_1to10.plan.toml", "wavestar_1to10_dp02.sph.toml");
}

// The resolved device (dp 0.1 m in the half tank, issue 18): the main job's.
TEST(ShippedCalibrations, ResolvedThreeDFileComesFromItsPlan) {
  check_shipped("wavestar_1to10_half_dp01.plan.toml", "wavestar_1to10.sph.toml");
  // with each run's cost (issue 18: the wall time of each run, over all its sittings)
  const wec::rom::Device device =
      wec::rom::read_device_file(std::string(WECSPH_SOURCE_DIR) + "/cases/wavestar_1to10.sph.toml");
  ASSERT_TRUE(device.provenance.count("run_costs"));
  const std::string& costs = device.provenance.at("run_costs");
  for (const std::string run : {"forced_T1.9_a10", "forced_T2.8_a10", "empty_T1.9", "empty_T2.8",
                                "fixed_T1.9", "fixed_T2.8"})
    EXPECT_NE(costs.find(run + ": 18"), std::string::npos) << costs;  // 182-190 k particles each
}
