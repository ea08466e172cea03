#include "sph/io/run_writer.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/sph/io/h5_read.hpp"
#include "tests/sph/io/temp_dir.hpp"

namespace wec::sph::io {
namespace {

using testing::H5File;
using testing::TempDir;

RunInfo info(int dim) {
  return {"[domain]\nlength = 1.0\n", "0.1.0 (abc)", dim, 0.01, 0.013, 30, 1000};
}

std::vector<Channel> two_channels() {
  return {{"front_x", "m"}, {"e_kin", "J"}};
}

// Particle fields whose every value says which snapshot, particle and component it is.
struct Fields {
  std::vector<double> position, velocity, density, pressure;
  std::vector<int> kind;
  SnapshotView view(double time, int dim) const {
    return {time,
            dim,
            density.size(),
            position.data(),
            velocity.data(),
            density.data(),
            pressure.data(),
            kind.data()};
  }
};

Fields fields(std::size_t n, int dim, double seed) {
  Fields f;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < dim; ++c) {
      f.position.push_back(seed + static_cast<double>(i) + 0.1 * c);
      f.velocity.push_back(-seed - static_cast<double>(i) - 0.1 * c);
    }
    f.density.push_back(1000 + seed + static_cast<double>(i));
    f.pressure.push_back(seed * static_cast<double>(i));
    f.kind.push_back(static_cast<int>(i % 2));
  }
  return f;
}

void append_rows(RunWriter& w, int first, int last) {
  for (int k = first; k < last; ++k) {
    const double values[2] = {0.5 * k, 10.0 * k};
    w.append(static_cast<double>(k), values);
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(RunWriter, RoundTripFollowsTheOutputContract2D) {
  TempDir dir("roundtrip");
  const Fields f = fields(5, 2, 3.0);
  {
    RunWriter w = RunWriter::create(dir.str() + "/nested", info(2), two_channels());
    append_rows(w, 0, 10);
    w.write_snapshot(f.view(0.25, 2));
    append_rows(w, 10, 12);
    w.set_attribute("front_max", 1.75);
    w.set_attribute("stopped_by", std::string("end time"));
    EXPECT_EQ(w.rows(), 12u);
    EXPECT_EQ(w.snapshots(), 1u);
  }
  H5File h(dir.str() + "/nested/run.h5");
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h.attr_string("/", "scene"), "[domain]\nlength = 1.0\n");
  EXPECT_EQ(h.attr_string("/", "version"), "0.1.0 (abc)");
  EXPECT_EQ(h.attr_int("/", "dim"), 2);
  EXPECT_EQ(h.attr_double("/", "dp"), 0.01);
  EXPECT_EQ(h.attr_double("/", "h"), 0.013);
  EXPECT_EQ(h.attr_double("/", "c0"), 30.0);
  EXPECT_EQ(h.attr_double("/", "rho0"), 1000.0);
  EXPECT_EQ(h.attr_double("/", "front_max"), 1.75);
  EXPECT_EQ(h.attr_string("/", "stopped_by"), "end time");

  const std::vector<double> time = h.doubles("/series/time");
  const std::vector<double> front = h.doubles("/series/front_x");
  const std::vector<double> ekin = h.doubles("/series/e_kin");
  ASSERT_EQ(time.size(), 12u);
  ASSERT_EQ(front.size(), 12u);
  ASSERT_EQ(ekin.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(time[k], k);
    EXPECT_EQ(front[k], 0.5 * k);
    EXPECT_EQ(ekin[k], 10.0 * k);
  }
  EXPECT_EQ(h.attr_string("/series/time", "units"), "s");
  EXPECT_EQ(h.attr_string("/series/front_x", "units"), "m");
  EXPECT_EQ(h.attr_string("/series/e_kin", "units"), "J");

  EXPECT_EQ(h.attr_double("/snapshots/000000", "time"), 0.25);
  EXPECT_EQ(h.dims("/snapshots/000000/position"), (std::vector<hsize_t>{5, 2}));
  EXPECT_EQ(h.dims("/snapshots/000000/velocity"), (std::vector<hsize_t>{5, 2}));
  EXPECT_EQ(h.doubles("/snapshots/000000/position"), f.position);
  EXPECT_EQ(h.doubles("/snapshots/000000/velocity"), f.velocity);
  EXPECT_EQ(h.doubles("/snapshots/000000/density"), f.density);
  EXPECT_EQ(h.doubles("/snapshots/000000/pressure"), f.pressure);
  EXPECT_EQ(h.ints("/snapshots/000000/kind"), f.kind);

  const std::string xmf = slurp(dir.str() + "/nested/run.xmf");
  EXPECT_NE(xmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(xmf.find("TopologyType=\"Polyvertex\" NumberOfElements=\"5\""), std::string::npos);
  EXPECT_NE(xmf.find("GeometryType=\"XY\""), std::string::npos);
  EXPECT_NE(xmf.find("<Time Value=\"0.25\"/>"), std::string::npos);
  EXPECT_NE(xmf.find("run.h5:/snapshots/000000/position"), std::string::npos);
  // 2D velocity padded to three components for ParaView
  EXPECT_NE(xmf.find("JOIN($0, $1, 0*$0)"), std::string::npos);
  for (const char* a : {"velocity", "density", "pressure", "kind"}) {
    EXPECT_EQ(count(xmf, std::string("Attribute Name=\"") + a + "\""), 1u) << a;
  }
}

TEST(RunWriter, ThreeDimensionalSnapshotsUseXYZ) {
  TempDir dir("three_d");
  const Fields f = fields(4, 3, 1.0);
  {
    RunWriter w = RunWriter::create(dir.str(), info(3), {});
    w.write_snapshot(f.view(0.0, 3));
    w.write_snapshot(f.view(0.5, 3));
  }
  H5File h(dir.file("run.h5"));
  EXPECT_EQ(h.dims("/snapshots/000001/position"), (std::vector<hsize_t>{4, 3}));
  EXPECT_EQ(h.doubles("/snapshots/000001/velocity"), f.velocity);
  EXPECT_EQ(h.doubles("/series/time").size(), 0u);
  const std::string xmf = slurp(dir.file("run.xmf"));
  EXPECT_EQ(count(xmf, "GeometryType=\"XYZ\""), 2u);
  EXPECT_EQ(count(xmf, "JOIN("), 0u);
  EXPECT_NE(xmf.find("Dimensions=\"4 3\""), std::string::npos);
}

TEST(RunWriter, SnapshotsCarryEachParticlesSpacingAndIdWhenGiven) {
  TempDir dir("spacing_id");
  const Fields f = fields(3, 3, 2.0);
  const std::vector<double> spacing{0.1, 0.05, 0.1};
  const std::vector<long long> id{2, 0, 1};
  {
    RunWriter w = RunWriter::create(dir.str(), info(3), {});
    SnapshotView v = f.view(0.0, 3);
    w.write_snapshot(v);  // neither
    v.spacing = spacing.data();
    v.id = id.data();
    v.time = 0.5;
    w.write_snapshot(v);
  }
  {
    H5File h(dir.file("run.h5"));
    EXPECT_EQ(h.doubles("/snapshots/000001/spacing"), spacing);
    EXPECT_EQ(h.read<long long>("/snapshots/000001/id", H5T_NATIVE_LLONG), id);
    EXPECT_EQ(h.dims("/snapshots/000001/id"), (std::vector<hsize_t>{3}));
  }
  const std::string xmf = slurp(dir.file("run.xmf"));
  // only the second snapshot names them, ids as 8-byte integers
  EXPECT_EQ(count(xmf, "Attribute Name=\"spacing\""), 1u);
  EXPECT_EQ(count(xmf, "Attribute Name=\"id\""), 1u);
  EXPECT_NE(xmf.find("NumberType=\"Int\" Precision=\"8\""), std::string::npos) << xmf;
  EXPECT_NE(xmf.find("run.h5:/snapshots/000001/id"), std::string::npos);
  // a resumed writer keeps them in run.xmf
  { RunWriter w = RunWriter::resume(dir.str(), 1.0); }
  EXPECT_EQ(count(slurp(dir.file("run.xmf")), "Attribute Name=\"id\""), 1u);
}

// Run as a separate process by the next test (fork alone would share HDF5's open-file table):
// reads the file named by WECSPH_IO_READ_ME and exits with the number of rows it found.
TEST(RunWriterReaderProcess, ReadsTheFileNamedInTheEnvironment) {
  const char* path = std::getenv("WECSPH_IO_READ_ME");
  if (path == nullptr) return;  // only meaningful when started by the test below
  H5File h(path);
  std::_Exit(h.ok() ? static_cast<int>(h.doubles("/series/front_x").size()) : 100);
}

TEST(RunWriter, ReadersCanOpenTheFileWhileTheRunWrites) {
  TempDir dir("live");
  RunWriter w = RunWriter::create(dir.str(), info(2), two_channels());
  append_rows(w, 0, 3);
  w.flush();
  // another process, with HDF5's default file locking, reads what was flushed so far
  const std::string path = dir.file("run.h5");
  const pid_t pid = fork();
  if (pid == 0) {
    ::setenv("WECSPH_IO_READ_ME", path.c_str(), 1);
    ::execl("/proc/self/exe", "test_sph",
            "--gtest_filter=RunWriterReaderProcess.ReadsTheFileNamedInTheEnvironment",
            static_cast<char*>(nullptr));
    ::_exit(101);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
}

TEST(RunWriter, BadUseIsAnIoError) {
  TempDir dir("bad");
  EXPECT_THROW(RunWriter::create(dir.str(), info(2), {{"a/b", "m"}}), IoError);
  EXPECT_THROW(RunWriter::create(dir.str(), info(2), {{"time", "s"}}), IoError);
  EXPECT_THROW(RunWriter::create(dir.str(), info(2), {{"a", "m"}, {"a", "m"}}), IoError);
  EXPECT_THROW(RunWriter::create(dir.str(), info(4), {}), IoError);
  RunWriter w = RunWriter::create(dir.str(), info(2), two_channels());
  const double one[1] = {1.0};
  EXPECT_THROW(w.append(0.0, one), IoError);
  const Fields f = fields(2, 3, 0.0);
  EXPECT_THROW(w.write_snapshot(f.view(0.0, 3)), IoError);
  EXPECT_THROW(RunWriter::resume(dir.str() + "/absent", 0.0), IoError);
}

// Writes rows 0..flushed-1 and a snapshot, flushes, then buffers more rows and dies without
// closing: either _exit (no destructors) or SIGKILL. Returns the child's wait status.
int write_then_die(const std::string& dir, int flushed, bool sigkill) {
  const pid_t pid = fork();
  if (pid == 0) {
    RunWriter w = RunWriter::create(dir, info(2), two_channels());
    append_rows(w, 0, flushed);
    const Fields f = fields(3, 2, 2.0);
    w.write_snapshot(f.view(0.5, 2));
    w.flush();
    append_rows(w, flushed, flushed + 7);  // buffered, never flushed
    if (sigkill) ::raise(SIGKILL);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

void expect_readable_up_to_last_flush(const std::string& dir, int flushed) {
  H5File h(dir + "/run.h5");
  ASSERT_TRUE(h.ok()) << "run.h5 not readable after the writer died";
  const std::vector<double> time = h.doubles("/series/time");
  const std::vector<double> ekin = h.doubles("/series/e_kin");
  ASSERT_EQ(time.size(), static_cast<std::size_t>(flushed));
  ASSERT_EQ(ekin.size(), static_cast<std::size_t>(flushed));
  for (int k = 0; k < flushed; ++k) EXPECT_EQ(ekin[k], 10.0 * k);
  EXPECT_EQ(h.attr_double("/snapshots/000000", "time"), 0.5);
  EXPECT_EQ(h.doubles("/snapshots/000000/density").size(), 3u);
}

TEST(RunWriter, ExitWithoutCloseLeavesEverythingUpToTheLastFlush) {
  TempDir dir("exit");
  const int status = write_then_die(dir.str(), 5000, false);  // more than one chunk of rows
  ASSERT_TRUE(WIFEXITED(status));
  expect_readable_up_to_last_flush(dir.str(), 5000);
}

TEST(RunWriter, SigkillLeavesEverythingUpToTheLastFlush) {
  TempDir dir("kill");
  const int status = write_then_die(dir.str(), 123, true);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);
  expect_readable_up_to_last_flush(dir.str(), 123);
  // and the killed run can be resumed from it
  RunWriter w = RunWriter::resume(dir.str(), 1e9);
  EXPECT_EQ(w.rows(), 123u);
  EXPECT_EQ(w.snapshots(), 1u);
}

TEST(RunWriter, ResumeDropsRowsAndSnapshotsAfterTheCheckpoint) {
  TempDir dir("resume");
  {
    RunWriter w = RunWriter::create(dir.str(), info(2), two_channels());
    for (int k = 0; k < 10; ++k) {
      const double values[2] = {0.5 * k, 10.0 * k};
      w.append(k, values);
      if (k % 3 == 0) w.write_snapshot(fields(4, 2, k).view(k, 2));  // t = 0, 3, 6, 9
    }
  }
  {
    RunWriter w = RunWriter::resume(dir.str(), 4.5);
    EXPECT_EQ(w.rows(), 5u);
    EXPECT_EQ(w.snapshots(), 2u);
    ASSERT_EQ(w.channels().size(), 2u);
    EXPECT_EQ(w.channels()[0].name, "front_x");
    EXPECT_EQ(w.channels()[1].units, "J");
    for (int k = 5; k < 8; ++k) {
      const double values[2] = {0.5 * k, 10.0 * k};
      w.append(k, values);
      if (k == 6) w.write_snapshot(fields(4, 2, 60).view(k, 2));
    }
  }
  H5File h(dir.file("run.h5"));
  const std::vector<double> time = h.doubles("/series/time");
  const std::vector<double> front = h.doubles("/series/front_x");
  ASSERT_EQ(time.size(), 8u);
  ASSERT_EQ(front.size(), 8u);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(time[k], k);
    EXPECT_EQ(front[k], 0.5 * k);
  }
  EXPECT_EQ(h.attr_double("/snapshots/000000", "time"), 0.0);
  EXPECT_EQ(h.attr_double("/snapshots/000001", "time"), 3.0);
  EXPECT_EQ(h.attr_double("/snapshots/000002", "time"), 6.0);
  EXPECT_EQ(h.doubles("/snapshots/000002/density"), fields(4, 2, 60).density);
  EXPECT_FALSE(h.has("/snapshots/000003"));
  const std::string xmf = slurp(dir.file("run.xmf"));
  EXPECT_EQ(count(xmf, "<Time Value="), 3u);
  EXPECT_EQ(xmf.find("<Time Value=\"9\"/>"), std::string::npos);
}

TEST(RunWriter, ResumeKeepsTheRowAndSnapshotAtExactlyTheCheckpointTime) {
  TempDir dir("resume_exact");
  {
    RunWriter w = RunWriter::create(dir.str(), info(2), two_channels());
    append_rows(w, 0, 6);
    w.write_snapshot(fields(2, 2, 3).view(3.0, 2));
    w.write_snapshot(fields(2, 2, 4).view(4.0, 2));
  }
  RunWriter w = RunWriter::resume(dir.str(), 3.0);
  EXPECT_EQ(w.rows(), 4u);
  EXPECT_EQ(w.snapshots(), 1u);
}

}  // namespace
}  // namespace wec::sph::io
