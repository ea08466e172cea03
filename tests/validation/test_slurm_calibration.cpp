// `wec calibrate --executor slurm` against a real Slurm (validation: it installs and starts one):
// tools/slurm_local.sh starts Debian's slurm-wlm on this machine (one node, localhost), and a
// test-size 2D calibration plan, the shipped CI plan cases/wavestar_2d_coarse.plan.toml at a
// coarser dp (test_plan), goes through it as a job array.
//   1. The device file equals the one the same plan makes locally, byte for byte apart from the
//      provenance's executor line.
//   2. --no-wait submits and returns; one task cancelled while it runs (scancel: SIGTERM, so
//      `wec run` checkpoints) leaves the plan unfinished; running the command again resubmits that
//      run alone, which continues from its checkpoint, collects the others and writes the file,
//      again the local plan's.
//   3. A spot-check run longer than its task's time limit (sbatch --time=1): Slurm stops it
//      (SIGTERM at the limit: `wec run` checkpoints), the command names the task and exits 1; the
//      same command with a longer limit continues the run from its checkpoint and finishes.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "calibration/run_record.hpp"
#include "tests/calibration/cli_helpers.hpp"
#include "tests/sph/io/temp_dir.hpp"

using wec::calibration::clitest::read;
using wec::calibration::clitest::run_wec;
using wec::sph::io::testing::TempDir;

namespace {

namespace fs = std::filesystem;

int shell(const std::string& cmd, const std::string& out) {
  const int rc = std::system((cmd + " > " + out + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Starts the one-node Slurm of tools/slurm_local.sh (installs it the first time).
void start_slurm(const TempDir& dir) {
  const std::string log = dir.file("slurm_local.txt");
  ASSERT_EQ(shell("bash " WECSPH_SOURCE_DIR "/tools/slurm_local.sh start", log), 0) << read(log);
}

// The test-size plan: the shipped CI plan with absolute paths (it is written elsewhere) at
// dp = 0.2 m instead of 0.1 m (8x fewer particle-steps in 2D: the 8 runs, 103 simulated s, take
// about 40 s on 2 cores). What is compared is the device file, not the physics.
std::string test_plan(const TempDir& dir) {
  const std::string cases = WECSPH_SOURCE_DIR "/cases/";
  std::string text = read(cases + "wavestar_2d_coarse.plan.toml");
  text = std::regex_replace(text, std::regex(R"re((device|scene) = ")re"), "$1 = \"" + cases);
  text = std::regex_replace(text, std::regex(R"(dp = 0\.1\b)"), "dp = 0.2");
  text = std::regex_replace(text, std::regex(R"(domain\.dp=0\.1\b)"), "domain.dp=0.2");
  const std::string file = dir.file("plan.toml");
  std::ofstream(file) << text;
  return file;
}

std::string calibrate(const std::string& plan, const TempDir& dir, const std::string& tag) {
  return "calibrate " + plan + " --set calibration.runs=" + dir.file(tag + "_runs") +
         " --set calibration.output=" + dir.file(tag + ".sph.toml") + " --threads 1 --accept-poor";
}

// The file's lines less the provenance's executor and run-cost lines (wall times differ).
std::vector<std::string> without_executor(const std::string& file) {
  std::vector<std::string> out;
  std::istringstream in(read(file));
  for (std::string l; std::getline(in, l);)
    if (l.rfind("executor = ", 0) != 0 && l.rfind("run_costs = ", 0) != 0) out.push_back(l);
  return out;
}

std::string executor_line(const std::string& file) {
  std::istringstream in(read(file));
  for (std::string l; std::getline(in, l);)
    if (l.rfind("executor = ", 0) == 0) return l;
  return "";
}

// The Slurm task id a run folder's marker names, and its squeue state ("" once it left).
std::string task_of(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / "slurm_task");
  std::string id;
  in >> id;
  return id;
}
std::string queue_state(const TempDir& dir, const std::string& task) {
  const std::string out = dir.file("squeue.txt");
  shell("squeue --noheader --array --format='%i %T'", out);
  std::istringstream in(read(out));
  for (std::string id, state; in >> id >> state;)
    if (id == task) return state;
  return "";
}

// With --accept-poor wec calibrate writes the file and exits 1 when fits are poor (none were in
// the runs of 2026-12-20, but the test is about the file, not the fits).
bool wrote(int rc) {
  return rc == 0 || rc == 1;
}

}  // namespace

TEST(SlurmCalibration, JobArrayMakesTheDeviceFileOfTheLocalRuns) {
  TempDir dir("slurm_calibration");
  start_slurm(dir);
  const std::string plan = test_plan(dir);
  const std::string local_log = dir.file("local.txt"), slurm_log = dir.file("slurm.txt");
  ASSERT_TRUE(wrote(run_wec(calibrate(plan, dir, "local") + " --jobs 2", local_log)))
      << read(local_log);
  ASSERT_TRUE(
      wrote(run_wec(calibrate(plan, dir, "slurm") + " --executor slurm --poll 1", slurm_log)))
      << read(slurm_log);
  const std::string text = read(slurm_log);
  EXPECT_NE(text.find("submitted job array"), std::string::npos) << text;
  EXPECT_NE(text.find("8 done, 0 running, 0 pending, 0 failed of 8"), std::string::npos) << text;
  ASSERT_TRUE(fs::exists(dir.file("slurm.sph.toml"))) << text;
  // each run's log in its folder, with the task that made it and its wec run lines
  const std::string run_log = read(dir.file("slurm_runs/fixed_T2.4/run.log"));
  EXPECT_NE(run_log.find("== Slurm task "), std::string::npos) << run_log;
  EXPECT_NE(run_log.find("1 thread"), std::string::npos) << run_log;
  EXPECT_EQ(without_executor(dir.file("slurm.sph.toml")),
            without_executor(dir.file("local.sph.toml")));
  EXPECT_NE(executor_line(dir.file("local.sph.toml")).find("local: "), std::string::npos);
  EXPECT_NE(executor_line(dir.file("slurm.sph.toml")).find("slurm: job array"), std::string::npos)
      << executor_line(dir.file("slurm.sph.toml"));
}

TEST(SlurmCalibration, RerunAfterACancelledTaskFinishesThePlan) {
  TempDir dir("slurm_scancel");
  start_slurm(dir);
  const std::string plan = test_plan(dir);
  const std::string cmd = calibrate(plan, dir, "slurm") + " --executor slurm --poll 1";
  const std::string log1 = dir.file("submit.txt");
  ASSERT_EQ(run_wec(cmd + " --no-wait", log1), 0) << read(log1);
  EXPECT_NE(read(log1).find("run the same command again"), std::string::npos) << read(log1);
  EXPECT_FALSE(fs::exists(dir.file("slurm.sph.toml")));

  // the longest run (fixed_T2.4, last in the array, 17 s simulated, about 8 s of wall): cancelled
  // 3 s after Slurm started it (its scene is built in a fraction of a second; its run.log is
  // written in blocks, so it cannot tell)
  const std::string victim = dir.file("slurm_runs/fixed_T2.4");
  const std::string task = task_of(victim);
  ASSERT_FALSE(task.empty());
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(20);
  while (queue_state(dir, task) != "RUNNING") {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << read(victim + "/run.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const std::string cancel = dir.file("scancel.txt");
  ASSERT_EQ(shell("scancel " + task, cancel), 0) << read(cancel);
  while (!queue_state(dir, task).empty()) {
    ASSERT_LT(std::chrono::steady_clock::now(), give_up);
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  const auto stopped = wec::calibration::read_run_record(victim);
  ASSERT_FALSE(stopped.finished());
  ASSERT_TRUE(fs::exists(victim + "/checkpoint.h5"));  // SIGTERM: wec run checkpointed

  // the same command again: waits for the others, resubmits the cancelled run, which continues
  const std::string log2 = dir.file("rerun.txt");
  ASSERT_TRUE(wrote(run_wec(cmd, log2))) << read(log2);
  const std::string text = read(log2);
  EXPECT_NE(text.find("submitted job array"), std::string::npos) << text;
  EXPECT_NE(text.find("of 1 run(s)"), std::string::npos) << text;  // only the cancelled one
  EXPECT_NE(text.find("8 done, 0 running, 0 pending, 0 failed of 8"), std::string::npos) << text;
  ASSERT_TRUE(fs::exists(dir.file("slurm.sph.toml"))) << text;
  const auto finished = wec::calibration::read_run_record(victim);
  EXPECT_TRUE(finished.finished());
  const std::string run_log = read(victim + "/run.log");
  EXPECT_NE(run_log.find("Stopped by signal 15"), std::string::npos) << run_log;
  // the second sitting started where the first stopped
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run_log, m, std::regex(R"(\nRan \S+ from t = ([0-9.]+) s)")))
      << run_log;
  EXPECT_GT(std::stod(m[1]), 0.0) << run_log;
  EXPECT_NEAR(std::stod(m[1]), stopped.time.back(), 0.02) << run_log;
  EXPECT_FALSE(fs::exists(victim + "/slurm_task"));  // collected

  // and the plan is the local plan: a run stopped and continued is the same run
  const std::string local_log = dir.file("local.txt");
  ASSERT_TRUE(wrote(run_wec(calibrate(plan, dir, "local") + " --jobs 2", local_log)))
      << read(local_log);
  EXPECT_EQ(without_executor(dir.file("slurm.sph.toml")),
            without_executor(dir.file("local.sph.toml")));
}

TEST(SlurmSpotcheck, ATaskStoppedAtItsTimeLimitContinuesFromItsCheckpoint) {
  TempDir dir("slurm_timeout");
  start_slurm(dir);
  const std::string src = WECSPH_SOURCE_DIR;
  // one SPH run of the shipped 2D spot-check tank at dp = 0.1 m, 100 s simulated: several
  // minutes of wall, past a 1 min limit (enforced within 30 s of it); --no-incident: without it
  // the empty tank would be a second task of the array
  const std::string cmd = "spotcheck " + src + "/cases/wavestar_2d_coarse.sph.toml --scene " + src +
                          "/cases/wavestar_pto_relax_2d.toml --wave regular --H 0.1 --T 2.4 "
                          "--factors 1 --end-time 100 --periods 2 --threads 1 --no-incident "
                          "--no-plot --out " +
                          dir.file("sc") + " --executor slurm --poll 2";
  const std::string log1 = dir.file("first.txt");
  EXPECT_EQ(run_wec(cmd + " --sbatch '--time=1'", log1), 1) << read(log1);
  const std::string text1 = read(log1);
  EXPECT_NE(text1.find("0 done, 0 running, 0 pending, 1 failed of 1"), std::string::npos) << text1;
  EXPECT_NE(text1.find("rerun the command to resubmit it (it continues from its checkpoint)"),
            std::string::npos)
      << text1;
  EXPECT_FALSE(fs::exists(dir.file("sc/spotcheck.json")));
  fs::path run;
  for (const auto& e : fs::directory_iterator(dir.file("sc/runs")))
    if (e.is_directory() && e.path().filename().string().rfind("C", 0) == 0) run = e.path();
  ASSERT_FALSE(run.empty());
  const auto stopped = wec::calibration::read_run_record(run.string());
  ASSERT_FALSE(stopped.finished());
  ASSERT_GT(stopped.time.back(), 1.0);
  EXPECT_NE(read((run / "run.log").string()).find("Stopped by signal 15"), std::string::npos);

  const std::string log2 = dir.file("second.txt");
  ASSERT_EQ(run_wec(cmd + " --sbatch '--time=30'", log2), 0) << read(log2);
  const std::string run_log = read((run / "run.log").string());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run_log, m, std::regex(R"(\nRan \S+ from t = ([0-9.]+) s)")))
      << run_log;
  EXPECT_NEAR(std::stod(m[1]), stopped.time.back(), 0.02) << run_log;
  EXPECT_TRUE(wec::calibration::read_run_record(run.string()).finished());
  const std::string json = read(dir.file("sc/spotcheck.json"));
  EXPECT_NE(json.find("\"executor\": \"slurm: job array"), std::string::npos) << json;
}
