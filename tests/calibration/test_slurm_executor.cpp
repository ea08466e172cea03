// The Slurm executor without a Slurm (quick suite): `--executor slurm` where sbatch is not on
// PATH is one line and exit 2; the job array's task script, run by hand as Slurm would run task
// 0, makes the same run.h5 as a local `wec run` and continues a run from its checkpoint; a plan
// error stops the executor before it asks Slurm anything; a stop signal ends the wait (not the
// tasks, which are Slurm's) with what is left queued and how to cancel it. Against a real Slurm:
// tests/validation/test_slurm_calibration.cpp.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "calibration/calibration_error.hpp"
#include "calibration/run_record.hpp"
#include "calibration/scene_edit.hpp"
#include "calibration/slurm_executor.hpp"
#include "tests/calibration/cli_helpers.hpp"
#include "tests/sph/io/temp_dir.hpp"
#include "tests/sph/wec_process.hpp"

using namespace wec::calibration;
using wec::calibration::clitest::read;
using wec::calibration::clitest::run_wec;
using wec::sph::io::testing::TempDir;

namespace {

// Lines of a text, without the trailing empty one.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// A still-water scene of a few hundred particles and 0.06 s: a run of a second.
std::string tiny_scene(const TempDir& dir, const std::string& name) {
  const std::string file = dir.file(name + ".toml");
  write_if_changed(file, edited_scene_text(WECSPH_SOURCE_DIR "/cases/still_water_2d.toml",
                                           {"domain.dp=0.03", "time.end=0.06"}));
  return file;
}

// A Slurm that accepts every job array as job 4242 and keeps its tasks queued for ever: task 0
// running, the rest pending. sbatch's command lines go to DIR/sbatch.log, scancel's to
// DIR/scancel.log.
void write_fake_slurm(const TempDir& dir) {
  const auto script = [&](const std::string& name, const std::string& body) {
    const std::string file = dir.file(name);
    std::ofstream(file) << "#!/bin/sh\n" << body;
    std::filesystem::permissions(file, std::filesystem::perms::owner_all);
  };
  script("sbatch", "echo \"$@\" >> " + dir.file("sbatch.log") + "\necho 4242\n");
  script("squeue", "echo '4242_0 RUNNING'\necho '4242_1 PENDING'\n");
  script("scancel", "echo \"$@\" >> " + dir.file("scancel.log") + "\n");
}

// `dir` first on PATH for the scope of a test, PATH restored after it.
struct PathFor {
  explicit PathFor(const std::string& dir) {
    const char* old = std::getenv("PATH");
    saved = old ? old : "";
    setenv("PATH", (dir + ":" + saved).c_str(), 1);
  }
  ~PathFor() { setenv("PATH", saved.c_str(), 1); }
  std::string saved;
};

int run_shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(SlurmExecutor, WithoutSlurmEveryCommandSaysSoInOneLineAndExits2) {
  TempDir dir("slurm_missing");
  const std::string src = WECSPH_SOURCE_DIR;
  const std::string empty_path = "PATH=" + dir.str() + " ";  // an empty folder: no sbatch
  const std::string log = dir.file("out.txt");
  const std::string commands[] = {
      "calibrate " + src + "/cases/wavestar_2d_coarse.plan.toml --executor slurm",
      "spotcheck " + src + "/cases/wavestar_2d_coarse.sph.toml --scene " + src +
          "/cases/wavestar_pto_relax_2d.toml --executor slurm --out " + dir.file("sc"),
      "study accuracy --executor slurm --out " + dir.file("st"),
  };
  for (const auto& c : commands) {
    const int rc =
        std::system((empty_path + WECSPH_WEC_EXE + " " + c + " > " + log + " 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(rc)) << c;
    EXPECT_EQ(WEXITSTATUS(rc), 2) << c << "\n" << read(log);
    const auto lines = lines_of(read(log));
    ASSERT_EQ(lines.size(), 1u) << c << "\n" << read(log);
    EXPECT_NE(lines[0].find("--executor slurm: 'sbatch' is not on PATH"), std::string::npos)
        << lines[0];
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("sc")));  // nothing was started
  // the Slurm options without the executor are refused the same way
  EXPECT_EQ(run_wec("calibrate " + src + "/cases/wavestar_2d_coarse.plan.toml --no-wait", log), 2);
  EXPECT_EQ(lines_of(read(log)).size(), 1u) << read(log);

  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", dir.str().c_str(), 1);
  EXPECT_EQ(missing_slurm_command(), "sbatch");
  setenv("PATH", saved.c_str(), 1);
}

// Task 0 of the job array, run as Slurm runs it (bash, SLURM_* variables), is the local
// `wec run SCENE --out DIR --threads N`: the same run.h5 series; a folder with a checkpoint is
// continued from it, as a task resubmitted after its time limit is.
TEST(SlurmExecutor, ATaskOfTheJobArrayIsTheLocalRunAndContinuesFromACheckpoint) {
  TempDir dir("slurm_task");
  const std::string scene = tiny_scene(dir, "still");
  SlurmOptions o;
  o.wec = WECSPH_WEC_EXE;
  o.cpus_per_task = 1;
  const std::vector<RunRequest> tasks{{"'a'", scene, dir.file("runs/a")},
                                      {"'b'", scene, dir.file("runs/b")}};
  const std::string script = dir.file("array.sh");
  std::ofstream(script) << job_array_script(tasks, o, dir.file("runs/slurm"));
  ASSERT_EQ(run_shell("bash -n " + script), 0) << read(script);
  auto task = [&](int id) {
    return run_shell("SLURM_ARRAY_JOB_ID=7 SLURM_ARRAY_TASK_ID=" + std::to_string(id) +
                     " SLURM_CPUS_PER_TASK=1 bash " + script);
  };
  ASSERT_EQ(task(0), 0) << read(dir.file("runs/a/run.log"));
  const std::string local_log = dir.file("local.txt");
  ASSERT_EQ(run_wec("run " + scene + " --out " + dir.file("local") + " --threads 1", local_log), 0)
      << read(local_log);
  const RunRecord by_task = read_run_record(dir.file("runs/a"));
  const RunRecord local = read_run_record(dir.file("local"));
  EXPECT_TRUE(by_task.finished());
  EXPECT_EQ(by_task.scene, local.scene);
  EXPECT_EQ(by_task.version, local.version);
  EXPECT_EQ(by_task.threads, 1.0);
  EXPECT_EQ(by_task.time, local.time);
  ASSERT_FALSE(local.series.empty());
  EXPECT_EQ(by_task.series, local.series);
  const std::string log_a = read(dir.file("runs/a/run.log"));
  EXPECT_NE(log_a.find("== Slurm task 7_0"), std::string::npos) << log_a;
  EXPECT_FALSE(std::filesystem::exists(dir.file("runs/b")));  // task 0 made only its own run

  // run b made to half its end time (its checkpoint, as a task stopped at its time limit leaves
  // one), then its task: it continues to the scene's end, and the series are the local run's
  const std::string half = dir.file("half.txt");
  ASSERT_EQ(
      run_wec("run " + scene + " --out " + dir.file("runs/b") + " --threads 1 --end-time 0.03",
              half),
      0)
      << read(half);
  ASSERT_TRUE(std::filesystem::exists(dir.file("runs/b/checkpoint.h5")));
  ASSERT_EQ(task(1), 0) << read(dir.file("runs/b/run.log"));
  const RunRecord resumed = read_run_record(dir.file("runs/b"));
  EXPECT_TRUE(resumed.finished());
  EXPECT_NE(read(dir.file("runs/b/run.log")).find("from t = 0.03"), std::string::npos)
      << read(dir.file("runs/b/run.log"));
  EXPECT_EQ(resumed.time, local.time);
  EXPECT_EQ(resumed.series, local.series);
}

// A run that cannot be reused stops the executor before it asks Slurm anything (no sbatch on
// PATH here: reaching it would be a different error).
TEST(SlurmExecutor, AMismatchedRunStopsItBeforeAnySubmission) {
  TempDir dir("slurm_mismatch");
  const std::string scene = tiny_scene(dir, "still");
  const std::string other = dir.file("other.toml");
  write_if_changed(other, edited_scene_text(scene, {"time.end=0.03"}));
  const std::string log = dir.file("run.txt");
  ASSERT_EQ(run_wec("run " + other + " --out " + dir.file("runs/a") + " --threads 1", log), 0)
      << read(log);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", dir.str().c_str(), 1);
  SlurmOptions o;
  o.wec = WECSPH_WEC_EXE;
  std::ostringstream out;
  const std::vector<RunRequest> requests{{"'b'", scene, dir.file("runs/b")},
                                         {"'a'", scene, dir.file("runs/a")}};
  std::string message;
  try {
    obtain_runs_slurm(requests, 0.0, false, o, read_run_record(dir.file("runs/a")).version, out);
  } catch (const CalibrationError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("run 'a'"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot be reused"), std::string::npos) << message;
  // with the mismatch gone, the executor goes on to sbatch, which is not there
  std::filesystem::remove_all(dir.file("runs/a"));
  message.clear();
  try {
    obtain_runs_slurm(requests, 0.0, false, o, "any", out);
  } catch (const CalibrationError& e) {
    message = e.what();
  }
  setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(message.find("sbatch failed"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(dir.file("runs/b/slurm_task")));  // nothing recorded
}

// A stop signal while the executor waits: it stops waiting at once (not after the poll
// interval), cancels nothing (the tasks are Slurm's; the same command collects them later) and
// says so, naming the job array and its scancel. The library alone, the signal as a callback.
TEST(SlurmExecutor, AStopSignalEndsTheWaitAndLeavesTheTasksInSlurm) {
  TempDir dir("slurm_stop");
  write_fake_slurm(dir);
  PathFor path(dir.str());
  SlurmOptions o;
  o.wec = WECSPH_WEC_EXE;
  o.poll_seconds = 3600.0;  // an answer within the test's time is one within a slice
  int polls = 0;
  o.stop_signal = [&] { return ++polls >= 3 ? SIGTERM : 0; };
  const std::vector<RunRequest> requests{{"'a'", tiny_scene(dir, "a"), dir.file("runs/a")},
                                         {"'b'", tiny_scene(dir, "b"), dir.file("runs/b")}};
  std::ostringstream log;
  int signal = -1;
  std::string message;
  const auto start = std::chrono::steady_clock::now();
  try {
    obtain_runs_slurm(requests, 0.0, false, o, "any", log);
  } catch (const RunsQueued& e) {
    signal = e.signal;
    message = e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
  EXPECT_EQ(signal, SIGTERM) << message;
  EXPECT_NE(message.find("stopped waiting (signal 15)"), std::string::npos) << message;
  EXPECT_NE(message.find("2 of 2 run(s) queued or running in Slurm job array(s) 4242"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("`scancel 4242`"), std::string::npos) << message;
  EXPECT_NE(log.str().find("slurm: 0 done, 1 running, 1 pending, 0 failed of 2"), std::string::npos)
      << log.str();
  EXPECT_FALSE(std::filesystem::exists(dir.file("scancel.log")));
  EXPECT_EQ(read(dir.file("runs/a/slurm_task")), "4242_0\n");  // a later command finds them
  // a stop that came before the batch submits nothing
  {
    TempDir other("slurm_stop_first");
    o.stop_signal = [] { return SIGINT; };
    const std::vector<RunRequest> more{{"'c'", tiny_scene(other, "c"), other.file("runs/c")}};
    try {
      obtain_runs_slurm(more, 0.0, false, o, "any", log);
      ADD_FAILURE() << "no RunsQueued";
    } catch (const RunsQueued& e) {
      EXPECT_EQ(e.signal, SIGINT);
      EXPECT_NE(std::string(e.what()).find("before submitting 1 run(s)"), std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(other.file("runs/c/slurm_task")));
    EXPECT_EQ(lines_of(read(dir.file("sbatch.log"))).size(), 1u);  // the first array only
  }
  // without the callback, --no-wait's message has no signal
  o.stop_signal = nullptr;
  o.wait = false;
  try {
    obtain_runs_slurm(requests, 0.0, false, o, "any", log);
  } catch (const RunsQueued& e) {
    EXPECT_EQ(e.signal, 0);
    EXPECT_EQ(std::string(e.what()).find("stopped waiting"), std::string::npos) << e.what();
  }
}

// The same through `wec calibrate --executor slurm`: `kill PID` while it waits ends it with
// 128 + SIGTERM and the message, at once; before, it died silently (no handler) and said nothing
// of the tasks it left queued.
TEST(SlurmExecutor, WecCalibrateStoppedWhileWaitingSaysWhatItLeftQueued) {
  TempDir dir("slurm_stop_cli");
  write_fake_slurm(dir);
  const std::string log = dir.file("calibrate.txt");
  pid_t pid = 0;
  {
    PathFor path(dir.str());
    pid = wec::sph::scenetest::start_process(
        {WECSPH_WEC_EXE, "calibrate", WECSPH_SOURCE_DIR "/cases/wavestar_2d_coarse.plan.toml",
         "--set", "calibration.runs=" + dir.file("runs"), "--set",
         "calibration.output=" + dir.file("device.sph.toml"), "--executor", "slurm", "--poll",
         "3600"},
        log);
  }
  ASSERT_GT(pid, 0);
  for (int i = 0; i < 6000 && read(log).find("slurm: 0 done") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_NE(read(log).find("slurm: 0 done"), std::string::npos) << read(log);
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << "\n" << read(log);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << read(log);
  const std::string said = read(log);
  EXPECT_NE(said.find("wec calibrate: stopped waiting (signal 15)"), std::string::npos) << said;
  EXPECT_NE(said.find("`scancel 4242`"), std::string::npos) << said;
  EXPECT_FALSE(std::filesystem::exists(dir.file("scancel.log")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("device.sph.toml")));
}
