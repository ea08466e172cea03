// `kill PID` of a `wec calibrate` that is making runs: the signal is passed on to its `wec run`
// children, which checkpoint and end; calibrate waits for them and exits 128 + the signal, and
// no child is left running. (Before, the children ran on as orphans and a plan stopped with
// SIGTERM kept the machine busy.) The shipped coarse 2D plan, two runs side by side.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/calibration/cli_helpers.hpp"
#include "tests/sph/io/temp_dir.hpp"
#include "tests/sph/wec_process.hpp"

using wec::calibration::clitest::read;
using wec::sph::io::testing::TempDir;
namespace fs = std::filesystem;

namespace {

// The runs folders under `runs` that hold a run.h5 (their `wec run` is past its setup).
std::vector<fs::path> started_runs(const fs::path& runs) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(runs, ec))
    if (fs::exists(e.path() / "run.h5")) out.push_back(e.path());
  return out;
}

// Processes other than this one whose command line names `text`.
int processes_naming(const std::string& text) {
  int n = 0;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (std::stoi(name) == ::getpid()) continue;
    std::string cmdline = read((e.path() / "cmdline").string());
    for (char& c : cmdline)
      if (c == '\0') c = ' ';
    if (cmdline.find(text) != std::string::npos) ++n;
  }
  return n;
}

}  // namespace

TEST(WecCalibrate, SigtermIsPassedOnToItsRunsWhichCheckpointAndEnd) {
  TempDir dir("calibrate_stop");
  const fs::path runs = dir.file("runs");
  const std::string log = dir.file("calibrate.txt");
  const pid_t pid = wec::sph::scenetest::start_process(
      {WECSPH_WEC_EXE, "calibrate", WECSPH_SOURCE_DIR "/cases/wavestar_2d_coarse.plan.toml",
       "--set", "calibration.runs=" + runs.string(), "--set",
       "calibration.output=" + dir.file("device.sph.toml"), "--threads", "1", "--jobs", "2"},
      log);
  ASSERT_GT(pid, 0);
  // both runs past their setup (run.h5 written), so each has a run to checkpoint
  for (int i = 0; i < 6000 && started_runs(runs).size() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto started = started_runs(runs);
  ASSERT_EQ(started.size(), 2u) << read(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a few steps into them

  ASSERT_EQ(::kill(pid, SIGTERM), 0);  // the parent only, as `kill PID` does
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << "\n" << read(log);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << read(log);
  const std::string said = read(log);
  EXPECT_NE(said.find("stopped by signal 15"), std::string::npos) << said;
  EXPECT_NE(said.find("the same command continues them"), std::string::npos) << said;

  for (const auto& run : started) {
    const std::string run_log = read((run / "run.log").string());
    EXPECT_NE(run_log.find("Stopped by signal 15"), std::string::npos) << run << ":\n" << run_log;
    EXPECT_TRUE(fs::exists(run / "checkpoint.h5")) << run;
  }
  EXPECT_EQ(processes_naming(runs.string()), 0) << "a `wec run` outlived its calibrate";
  EXPECT_FALSE(fs::exists(dir.file("device.sph.toml")));
}
