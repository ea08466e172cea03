// Crash safety of `wec run` (issue 19, part 4): a run killed with SIGKILL (no handler, no
// checkpoint chance) leaves a run.h5 that h5py opens, holding every series row written before the
// last flush; the last periodic checkpoint resumes it. The run is killed three times (each time a
// while after a fresh checkpoint, at different delays, so the kill lands at different points of
// the step/record/flush cycle), resumed after each kill, and finally resumed to its end.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sph/io/checkpoint.hpp"
#include "tests/sph/scene_run.hpp"
#include "tests/sph/wec_process.hpp"

using namespace wec::sph::scenetest;
namespace fs = std::filesystem;

namespace {

constexpr double kSeriesInterval = 0.001;  // s of simulated time between rows

// The dam break at a/10 (a few hundred particles), a row every ms, a checkpoint every 50 ms of
// wall time, a snapshot every 20 ms of simulated time.
std::vector<std::string> run_args(const fs::path& dir, double end_time, bool resume) {
  return {WECSPH_WEC_EXE,
          "run",
          case_file("dam_break_2d.toml"),
          "--quiet",
          "--threads",
          "1",
          "--set",
          "domain.dp=0.0057150",
          "--set",
          "output.series_interval=0.001",
          "--set",
          "output.snapshot_interval=0.02",
          "--set",
          "output.checkpoint_interval=0.05",
          "--end-time",
          std::to_string(end_time),
          resume ? "--resume" : "--out",
          dir.string()};
}

pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  return start_process(args, log.string());
}

// Waits until checkpoint.h5 is newer than `since` (a checkpoint after the run started).
bool wait_for_checkpoint(const fs::path& dir, fs::file_time_type since, pid_t pid) {
  const fs::path ck = dir / "checkpoint.h5";
  for (int i = 0; i < 6000; ++i) {
    std::error_code ec;
    const auto t = fs::last_write_time(ck, ec);
    if (!ec && t > since) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;  // it ended by itself
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Waits for a checkpoint newer than `since` of at least `min_time` simulated seconds: the
// checkpoint interval is wall time, so a slow build (the sanitizers') writes its first one after
// only a few series rows; later ones hold more.
bool wait_for_checkpoint_past(const fs::path& dir, fs::file_time_type since, pid_t pid,
                              double min_time) {
  for (;;) {
    if (!wait_for_checkpoint(dir, since, pid)) return false;
    since = fs::last_write_time(dir / "checkpoint.h5");
    if (wec::sph::io::read_checkpoint(dir.string()).time >= min_time) return true;
  }
}

// What h5py reads from run.h5: every channel's length and the time column.
struct H5pyView {
  int status = -1;
  std::string error;
  std::size_t min_rows = 0, max_rows = 0, snapshots = 0;
  std::vector<double> time;
};

H5pyView read_with_h5py(const fs::path& run_h5, const fs::path& scratch) {
  const fs::path script = scratch / "read_run.py", out = scratch / "h5py.txt",
                 err = scratch / "h5py_err.txt";
  std::ofstream(script) << "import sys, h5py\n"
                           "with h5py.File(sys.argv[1], 'r') as f:\n"
                           "    s = f['series']\n"
                           "    n = [s[k].shape[0] for k in s.keys()]\n"
                           "    print(min(n), max(n), len(f['snapshots']))\n"
                           "    for t in s['time'][...]:\n"
                           "        print(repr(float(t)))\n";
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + run_h5.string() +
                          "' > '" + out.string() + "' 2> '" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  H5pyView v;
  v.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  v.error = slurp(err);
  std::istringstream in(slurp(out));
  in >> v.min_rows >> v.max_rows >> v.snapshots;
  for (double t; in >> t;) v.time.push_back(t);
  return v;
}

// Rows start at t = 0, increase, and leave no gap of two intervals: none is missing.
void expect_contiguous(const std::vector<double>& time, double up_to, const std::string& when) {
  ASSERT_FALSE(time.empty()) << when;
  EXPECT_EQ(time.front(), 0.0) << when;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 1 < time.size() && time[i + 1] <= up_to; ++i, ++n) {
    ASSERT_GT(time[i + 1], time[i]) << when << ": row " << i + 1;
    ASSERT_LT(time[i + 1] - time[i], 2.0 * kSeriesInterval) << when << ": a gap after row " << i;
  }
  EXPECT_GT(n, 10u) << when;
}

TEST(CrashSafety, SigkilledRunLeavesAReadableFileAndResumesFromItsLastCheckpoint) {
  const fs::path scratch = scratch_dir("sigkill");
  const fs::path dir = scratch / "run";
  const int delays_ms[] = {130, 270, 410};
  double checkpoint_time = 0.0;
  std::size_t rows_at_checkpoint = 0;
  for (int round = 0; round < 3; ++round) {
    const std::string when = "kill " + std::to_string(round + 1);
    const auto since =
        round == 0 ? fs::file_time_type::min() : fs::last_write_time(dir / "checkpoint.h5");
    const pid_t pid = start(run_args(dir, 100.0, round > 0), scratch / "run.log");
    ASSERT_GT(pid, 0);
    // enough rows before it for expect_contiguous's check below
    ASSERT_TRUE(wait_for_checkpoint_past(dir, since, pid, 12 * kSeriesInterval))
        << when << ": " << slurp(scratch / "run.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(delays_ms[round]));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << when << ": the run ended before the kill: " << slurp(scratch / "run.log");

    const H5pyView v = read_with_h5py(dir / "run.h5", scratch);
    ASSERT_EQ(v.status, 0) << when << ": h5py cannot read run.h5:\n" << v.error;
    const wec::sph::io::Checkpoint ck = wec::sph::io::read_checkpoint(dir.string());
    EXPECT_GT(ck.time, checkpoint_time) << when << ": no checkpoint since the last kill";
    checkpoint_time = ck.time;
    // every row up to the checkpoint (flushed before it was written) is in every channel
    std::size_t up_to_checkpoint = 0;
    while (up_to_checkpoint < v.time.size() && v.time[up_to_checkpoint] <= ck.time)
      ++up_to_checkpoint;
    ASSERT_GT(up_to_checkpoint, rows_at_checkpoint) << when;
    EXPECT_LT(ck.time - v.time[up_to_checkpoint - 1], kSeriesInterval) << when;
    EXPECT_GE(v.min_rows, up_to_checkpoint) << when;
    EXPECT_GE(v.snapshots, 1u) << when;
    expect_contiguous(v.time, ck.time, when);
    rows_at_checkpoint = up_to_checkpoint;
  }
  // the last checkpoint resumes, and the run finishes a little later
  const double end = checkpoint_time + 0.02;
  const pid_t pid = start(run_args(dir, end, true), scratch / "run.log");
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(scratch / "run.log");
  const H5pyView v = read_with_h5py(dir / "run.h5", scratch);
  ASSERT_EQ(v.status, 0) << v.error;
  EXPECT_EQ(v.min_rows, v.max_rows);
  EXPECT_EQ(v.min_rows, v.time.size());
  EXPECT_GE(v.time.back(), end - kSeriesInterval);
  expect_contiguous(v.time, end, "after the last resume");
  fs::remove_all(scratch);
}

// Stopped by SIGINT, a run made with --set prints the command that continues it, and that
// command, as printed (no --set: DIR/run.h5 holds them), finishes the run.
TEST(StopSignal, PrintedCommandContinuesTheRun) {
  const fs::path scratch = scratch_dir("sigint");
  const fs::path dir = scratch / "run";
  const double end = 1.0;  // about 1.3 s of wall time: the signal comes long before the end
  const pid_t pid = start(run_args(dir, end, false), scratch / "run.log");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_checkpoint(dir, fs::file_time_type::min(), pid))
      << slurp(scratch / "run.log");
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string log = slurp(scratch / "run.log");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT) << log;
  const std::string mark = "continue with: wec ";
  const auto at = log.find(mark);
  ASSERT_NE(at, std::string::npos) << log;
  const std::string command = log.substr(at + mark.size(), log.find('\n', at) - at - mark.size());
  EXPECT_EQ(command, "run " + case_file("dam_break_2d.toml") + " --resume " + dir.string() +
                         " --end-time 1");
  const ProcessResult r = run_wec(command + " --quiet", scratch);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const H5pyView v = read_with_h5py(dir / "run.h5", scratch);
  ASSERT_EQ(v.status, 0) << v.error;
  EXPECT_GE(v.time.back(), end - kSeriesInterval);
  expect_contiguous(v.time, end, "after the printed command");
  fs::remove_all(scratch);
}

// Killed while it starts (creating run.h5, writing its first rows), a run leaves no run.h5 or
// a readable one (RunWriter::create writes run.h5.part and renames it after its first flush).
TEST(CrashSafety, ARunKilledWhileStartingLeavesNoFileOrAReadableOne) {
  const fs::path scratch = scratch_dir("sigkill_start");
  int readable = 0, absent = 0;
  for (int delay_ms : {0, 20, 50, 100, 200, 400, 800}) {
    const fs::path dir = scratch / ("run_" + std::to_string(delay_ms));
    const pid_t pid = start(run_args(dir, 100.0, false), scratch / "run.log");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    if (!fs::exists(dir / "run.h5")) {
      ++absent;
      continue;
    }
    const H5pyView v = read_with_h5py(dir / "run.h5", scratch);
    EXPECT_EQ(v.status, 0) << "killed after " << delay_ms << " ms: h5py cannot read run.h5:\n"
                           << v.error;
    readable += v.status == 0;
  }
  std::printf("killed while starting: %d without run.h5, %d with a readable one\n", absent,
              readable);
  fs::remove_all(scratch);
}

}  // namespace
