// `wec run --resume DIR` continues from the checkpoint and reproduces the uninterrupted series
// (bit-identical: the checkpoint holds the exact state, in its cell-sorted order).
#include <gtest/gtest.h>

#include <hdf5.h>

#include "sph/io/run_writer.hpp"
#include "sph/version.hpp"
#include "tests/sph/scene_run.hpp"
#include "tests/sph/wec_process.hpp"

using namespace wec::sph::scenetest;

namespace {

std::vector<double> read_series(const std::filesystem::path& h5, const std::string& name) {
  std::vector<double> out;
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t d = H5Dopen2(f, ("/series/" + name).c_str(), H5P_DEFAULT);
  if (d >= 0) {
    const hid_t s = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(s, &n, nullptr);
    out.resize(n);
    if (n) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return out;
}

double read_wall_seconds(const std::filesystem::path& h5) {
  double v = -1.0;
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return v;
  if (H5Aexists(f, "wall_seconds") > 0) {
    const hid_t a = H5Aopen(f, "wall_seconds", H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
  }
  H5Fclose(f);
  return v;
}

}  // namespace

TEST(Resume, ResumedRunEqualsUninterrupted) {
  const auto dir = scratch_dir("resume");
  std::string scene = case_file("dam_break_2d.toml");
  scene.insert(0, 1, '\'').push_back('\'');
  const std::string common =
      " --quiet --threads 1 --set domain.dp=0.0028575 --set output.series_interval=0.001"
      " --set output.snapshot_interval=0.01";
  const auto whole = dir / "whole", part = dir / "part";
  auto r1 =
      run_wec("run " + scene + common + " --end-time 0.03 --out '" + whole.string() + "'", dir);
  ASSERT_EQ(r1.status, 0) << r1.err;
  auto r2 =
      run_wec("run " + scene + common + " --end-time 0.0152 --out '" + part.string() + "'", dir);
  ASSERT_EQ(r2.status, 0) << r2.err;
  const double part_wall = read_wall_seconds(part / "run.h5");
  ASSERT_GT(part_wall, 0.0);
  // as if an older build had made the first part
  wec::sph::io::RunWriter::resume(part.string(), 1e9).set_attribute("version", "0.1.0 (older)");
  auto r3 =
      run_wec("run " + scene + common + " --end-time 0.03 --resume '" + part.string() + "'", dir);
  ASSERT_EQ(r3.status, 0) << r3.err;
  // the continued run's wall time counts the first sitting too
  EXPECT_GT(read_wall_seconds(part / "run.h5"), part_wall);
  // and the file names both builds
  EXPECT_EQ(wec::sph::io::RunWriter::resume(part.string(), 1e9).string_attribute("version"),
            "0.1.0 (older) + " + wec::version_string());
  for (const char* channel : {"time", "front_x", "kinetic_energy", "density_max"}) {
    const auto a = read_series(whole / "run.h5", channel);
    const auto b = read_series(part / "run.h5", channel);
    ASSERT_GT(a.size(), 25u) << channel;
    EXPECT_EQ(a, b) << channel;
  }
  std::filesystem::remove_all(dir);
}
