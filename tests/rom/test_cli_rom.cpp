// `wec optimise` end to end on a synthetic device file: exit codes, printed result, JSON + CSV.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/rom/synthetic_device.hpp"

namespace {

namespace fs = std::filesystem;

struct WecRun {
  int rc;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

WecRun wec(const std::string& args, const fs::path& dir) {
  const std::string cmd = std::string(WECSPH_WEC_EXE) + " " + args + " >" +
                          (dir / "stdout").string() + " 2>" + (dir / "stderr").string();
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), slurp(dir / "stdout"), slurp(dir / "stderr")};
}

class CliRom : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("wecsph_cli_rom_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(dir_ / "device.toml") << wec::rom::testing::synthetic_device_toml();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CliRom, OptimisePrintsTheOptimumAndWritesResults) {
  const WecRun r = wec("optimise " + (dir_ / "device.toml").string() +
                           " --wave regular --H 0.25 --T 2.8 --out " + (dir_ / "res").string(),
                       dir_);
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* s : {"C_opt", "P_opt", "CWR", "bracket", "evaluations", "N·m·s/rad"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << " missing from:\n" << r.out;
  const std::string json = slurp(dir_ / "res" / "optimum.json");
  EXPECT_NE(json.find("\"C_opt\""), std::string::npos);
  EXPECT_NE(json.find("\"cwr_finite_depth\""), std::string::npos);
  const std::string csv = slurp(dir_ / "res" / "power_curve.csv");
  EXPECT_NE(csv.find("C,C_rotational,P"), std::string::npos);
  // the P(C) plot of the README's main job
  const std::string plot = "/usr/bin/python3 " + std::string(WECSPH_SOURCE_DIR) +
                           "/tools/plot_power_curve.py " + (dir_ / "res").string() + " >" +
                           (dir_ / "plot.log").string() + " 2>&1";
  EXPECT_EQ(std::system(plot.c_str()), 0) << slurp(dir_ / "plot.log");
  EXPECT_GT(fs::file_size(dir_ / "res" / "power_curve.png"), 1000u);
}

TEST_F(CliRom, SweepAndPowerMatrixWriteResultsAndPlot) {
  const std::string dev = (dir_ / "device.toml").string();
  WecRun r =
      wec("sweep " + dev + " --over T --values 2.0,2.8 --out " + (dir_ / "sw").string(), dir_);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(slurp(dir_ / "sw" / "sweep.json").find("\"points\""), std::string::npos);
  r = wec("power-matrix " + dev + " --Hs 0.1,0.2 --Tp 2.5 --record-periods 20 --out " +
              (dir_ / "pm").string(),
          dir_);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(slurp(dir_ / "pm" / "power_matrix.csv").find("Hs,Tp,P"), std::string::npos);
  for (const char* script : {"plot_sweep.py sw", "plot_power_matrix.py pm"}) {
    const std::string cmd = "cd " + dir_.string() + " && /usr/bin/python3 " +
                            std::string(WECSPH_SOURCE_DIR) + "/tools/" + script + " >plot.log 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << script << ": " << slurp(dir_ / "plot.log");
  }
  EXPECT_TRUE(fs::exists(dir_ / "sw" / "sweep.png"));
  EXPECT_TRUE(fs::exists(dir_ / "pm" / "power_matrix.png"));
}

TEST_F(CliRom, ControlWithStiffnessAndLimits) {
  const std::string dev = (dir_ / "device.toml").string();
  WecRun r = wec("optimise " + dev +
                     " --fidelity linear --H 0.25 --T 2.8 --control damping+stiffness "
                     "--max-pitch 0.1 --out " +
                     (dir_ / "opt").string(),
                 dir_);
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* s : {"frequency domain", "K_pto", "reactive", "active      pitch excursion",
                        "cobyla(constraints: pitch)"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << " missing from:\n" << r.out;
  const std::string json = slurp(dir_ / "opt" / "optimum.json");
  for (const char* s : {"\"K_pto\"", "\"supplied_power\"", "\"active_limits\": \"pitch",
                        "\"control\": \"damping+stiffness\""})
    EXPECT_NE(json.find(s), std::string::npos) << s << " missing from:\n" << json;
  // the device file's end stops are a limit too; --ignore-device-limits drops them
  std::ofstream(dir_ / "stops.toml") << wec::rom::testing::replace_line(
      wec::rom::testing::synthetic_device_toml(), "stiffness",
      "stiffness = 0.0\nend_stops = [-0.1, 0.1]\nmax_force = 3000.0");
  r = wec("optimise " + (dir_ / "stops.toml").string() + " --fidelity linear --H 0.25 --T 2.8",
          dir_);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("end stops [-0.1, 0.1]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PTO force 3000"), std::string::npos) << r.out;
  r = wec("optimise " + (dir_ / "stops.toml").string() +
              " --fidelity linear --H 0.25 --T 2.8 --ignore-device-limits",
          dir_);
  EXPECT_NE(r.out.find("limits      none"), std::string::npos) << r.out;
  r = wec("power-matrix " + dev +
              " --fidelity linear --Hs 0.1,0.2 --Tp 2.5 --damping optimise --control "
              "damping+stiffness --max-pitch 0.05 --out " +
              (dir_ / "pm").string(),
          dir_);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string csv = slurp(dir_ / "pm" / "power_matrix.csv");
  EXPECT_NE(csv.find("K_pto,supplied_power,active_limits"), std::string::npos) << csv;
  EXPECT_NE(csv.find("--max-pitch 0.05 rad"), std::string::npos) << csv;
  r = wec("power-matrix " + dev + " --Hs 0.1 --Tp 2.5 --control damping+stiffness", dir_);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--damping optimise"), std::string::npos) << r.err;
}

TEST_F(CliRom, BadInputExitsTwoNamingTheKey) {
  std::ofstream(dir_ / "bad.toml") << wec::rom::testing::replace_line(
      wec::rom::testing::synthetic_device_toml(), "mass", "mass = -1.0");
  WecRun r = wec("optimise " + (dir_ / "bad.toml").string() + " --H 0.25 --T 2.8", dir_);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("device.mass"), std::string::npos) << r.err;
  r = wec("optimise " + (dir_ / "device.toml").string() + " --H 1.8 --T 2.8", dir_);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--H"), std::string::npos) << r.err;
  r = wec("optimise " + (dir_ / "device.toml").string() + " --fidelity cfd", dir_);
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--fidelity"), std::string::npos) << r.err;
}

// A list option (--values, --Hs, --Tp) is given once, as one comma-separated value: given twice it
// is a usage error like any option of one value (CLI11 would have joined the two lists), and an
// item that is not a number is named.
TEST_F(CliRom, ListOptionsAreGivenOnce) {
  const std::string dev = (dir_ / "device.toml").string();
  WecRun r = wec(
      "sweep " + dev + " --over T --values 2.0 --values 2.8 --out " + (dir_ / "sw").string(), dir_);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("--values: At Most 1 required but received 2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sw"));
  r = wec("power-matrix " + dev + " --Hs 1 --Tp 2.5,x", dir_);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("--Tp: 'x' is not a number"), std::string::npos) << r.err;
  r = wec("power-matrix " + dev + " --Hs 1,2 --Hs 3 --Tp 2.5", dir_);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("--Hs: At Most 1 required but received 2"), std::string::npos) << r.err;
}

// tools/seed_study.py --table summary (docs/RESULTS.md's summary): one column per device file
// beside the paper's, each C_opt the one `wec optimise` finds for that file in the seed's wave.
TEST_F(CliRom, SeedStudySummaryPutsDevicesBesideThePaper) {
  const std::string lin =
      std::string(WECSPH_SOURCE_DIR) + "/cases/wavestar_1to10.linear-theory.toml";
  const std::string dev = (dir_ / "device.toml").string();
  const std::string cmd =
      "/usr/bin/python3 " + std::string(WECSPH_SOURCE_DIR) + "/tools/seed_study.py --wec " +
      WECSPH_WEC_EXE + " --table summary --device " + lin + " --device " + dev + " --out " +
      (dir_ / "summary.md").string() + " >" + (dir_ / "seed.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir_ / "seed.log");
  const std::string md = slurp(dir_ / "summary.md");
  EXPECT_NE(md.find("| quantity | `wavestar_1to10.linear-theory.toml` | `device.toml` | paper"),
            std::string::npos)
      << md;
  for (const char* row : {"| C_opt at D = 1 m", "| C of peak P", "| power peak period",
                          "| P_o scaling", "| T_o scaling", "| C_o scaling"})
    EXPECT_NE(md.find(row), std::string::npos) << row << " missing from:\n" << md;
  // the linear-theory file's C_opt cell is wec optimise's C_opt, to the 4 digits printed
  const WecRun r = wec(
      "optimise " + lin + " --wave regular --H 0.25 --T 2.8 --out " + (dir_ / "o").string(), dir_);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string json = slurp(dir_ / "o" / "optimum.json");
  const char* key = "\"C_opt\": ";
  const double c_opt = std::stod(json.substr(json.find(key) + std::strlen(key)));
  char cell[64];
  std::snprintf(cell, sizeof cell, "| %.4g N·s/m (", c_opt);
  const std::string row = md.substr(md.find("| C_opt at D = 1 m"));
  EXPECT_NE(row.substr(0, row.find('\n')).find(std::string(cell).substr(1)), std::string::npos)
      << cell << " in " << row.substr(0, row.find('\n'));
}

}  // namespace
