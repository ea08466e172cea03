// `wec optimise` end to end on a synthetic device file: exit codes, printed result, JSON + CSV.
#include <gtest/gtest.h>

#include <cstdlib>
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

}  // namespace
