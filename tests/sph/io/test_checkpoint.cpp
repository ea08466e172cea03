#include "sph/io/checkpoint.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>

#include "tests/sph/io/temp_dir.hpp"

namespace wec::sph::io {
namespace {

using testing::TempDir;

Checkpoint sample(long long step, std::size_t n) {
  Checkpoint cp;
  cp.time = 0.1 * static_cast<double>(step) + 1e-17;
  cp.step = step;
  for (std::size_t i = 0; i < n; ++i) {
    cp.reals["position"].push_back(static_cast<double>(step) +
                                   1.0 / (1.0 + static_cast<double>(i)));
  }
  cp.reals["empty"] = {};
  cp.reals["dt"] = {std::numeric_limits<double>::denorm_min()};
  cp.integers["kind"] = {0, 1, -2, std::numeric_limits<long long>::max(), step};
  cp.reals["body/tank/angle"] = {0.25, -0.5};  // names with '/' become groups
  cp.reals["body/float"] = {1.0};
  cp.integers["output/counters/rows"] = {7};
  return cp;
}

TEST(Checkpoint, RoundTripIsExact) {
  TempDir dir("cp_roundtrip");
  const Checkpoint cp = sample(42, 1000);
  write_checkpoint(dir.str() + "/sub", cp);
  const Checkpoint back = read_checkpoint(dir.str() + "/sub");
  EXPECT_EQ(back.time, cp.time);
  EXPECT_EQ(back.step, cp.step);
  EXPECT_EQ(back.reals, cp.reals);
  EXPECT_EQ(back.integers, cp.integers);
  EXPECT_FALSE(std::filesystem::exists(dir.str() + "/sub/checkpoint.h5.tmp"));
}

TEST(Checkpoint, AbsentOrCorruptIsAnIoError) {
  TempDir dir("cp_bad");
  EXPECT_THROW(read_checkpoint(dir.str()), IoError);
  std::ofstream(dir.file("checkpoint.h5")) << "not an HDF5 file";
  EXPECT_THROW(read_checkpoint(dir.str()), IoError);
}

TEST(Checkpoint, ReplacesTheOldOneAndIgnoresAStaleTemporary) {
  TempDir dir("cp_replace");
  write_checkpoint(dir.str(), sample(1, 10));
  std::ofstream(dir.file("checkpoint.h5.tmp")) << "half a file from a killed writer";
  write_checkpoint(dir.str(), sample(2, 20));
  const Checkpoint back = read_checkpoint(dir.str());
  EXPECT_EQ(back.step, 2);
  EXPECT_EQ(back.reals.at("position").size(), 20u);
}

// A writer killed at an arbitrary moment leaves a complete checkpoint: the old or a new one.
TEST(Checkpoint, KilledWhileWritingLeavesACompleteCheckpoint) {
  TempDir dir("cp_kill");
  write_checkpoint(dir.str(), sample(0, 50000));
  const pid_t pid = fork();
  if (pid == 0) {
    for (long long step = 1;; ++step) write_checkpoint(dir.str(), sample(step, 50000));
  }
  ::usleep(300000);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const Checkpoint back = read_checkpoint(dir.str());
  const Checkpoint expected = sample(back.step, 50000);
  EXPECT_EQ(back.time, expected.time);
  EXPECT_EQ(back.reals, expected.reals);
  EXPECT_EQ(back.integers, expected.integers);
}

}  // namespace
}  // namespace wec::sph::io
