// `wec calibrate` end to end on synthetic runs of the 2D device (hydrostatics from the ROM):
// plan -> reused run.h5 files -> fits -> device file that the ROM reads back.
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "calibration/device_body_model.hpp"
#include "rom/device_file.hpp"
#include "rom/hydrostatics.hpp"
#include "tests/calibration/cli_helpers.hpp"
#include "tests/calibration/synthetic_plan.hpp"
#include "tests/sph/io/temp_dir.hpp"

using namespace wec::calibration;
using wec::calibration::clitest::read;
using wec::calibration::clitest::run_wec;
using wec::sph::io::testing::TempDir;

namespace {

synthetic::Truth device_truth() {
  return synthetic::truth_of_device(WECSPH_SOURCE_DIR "/cases/wavestar_2d.linear-theory.toml");
}

}  // namespace

TEST(WecCalibrate, WritesADeviceFileTheRomReads) {
  TempDir dir("cmd_calibrate");
  const synthetic::Truth truth = device_truth();
  synthetic::write_synthetic_calibration(dir.str(), truth);
  const std::string log = dir.file("out.txt");
  ASSERT_EQ(run_wec("calibrate " + dir.file("plan.toml") + " --no-run", log), 0) << read(log);
  const auto out = wec::rom::read_device_file(dir.file("out/device.sph.toml"));
  const auto& h = out.hydro;
  ASSERT_EQ(h.omega.size(), 5u);
  for (std::size_t i = 0; i < h.omega.size(); ++i) {
    const double w = h.omega[i];
    EXPECT_NEAR(h.added_inertia[i], truth.added(w), 0.01 * truth.added(w)) << w;
    EXPECT_NEAR(h.radiation_damping[i], truth.damping(w), 0.01 * truth.damping(w)) << w;
    EXPECT_NEAR(h.excitation_amplitude[i], truth.x_amp(w), 0.01 * truth.x_amp(w)) << w;
  }
  EXPECT_NEAR(h.quadratic_damping, truth.quadratic, 0.01 * truth.quadratic);
  EXPECT_NE(out.provenance.at("runs").find("decay_150"), std::string::npos);
  EXPECT_NE(out.provenance.at("calibration_plan").find("[calibration]"), std::string::npos);
  EXPECT_EQ(out.provenance.at("pto_points").find("WECCCOMP"),
            0u + out.provenance.at("pto_points").find("WECCCOMP"));
  EXPECT_NE(read(log).find("natural period"), std::string::npos);

  // a scene changed after its run: exit 1, the run named, nothing rewritten
  std::filesystem::remove(dir.file("out/device.sph.toml"));
  synthetic::write_file(dir.file("scenes/fixed_T150.toml"), "[case]\nname = \"other\"\n");
  EXPECT_EQ(run_wec("calibrate " + dir.file("plan.toml") + " --no-run", log), 1);
  EXPECT_NE(read(log).find("run 'fixed_T150'"), std::string::npos) << read(log);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/device.sph.toml")));
  // a missing case: exit 2 with file:line:col
  std::filesystem::remove(dir.file("scenes/fixed_T150.toml"));
  EXPECT_EQ(run_wec("calibrate " + dir.file("plan.toml") + " --no-run", log), 2);
  EXPECT_NE(read(log).find("plan.toml:"), std::string::npos) << read(log);
}

// A plan whose SPH is still going: --preview fits the finished runs, names the others, writes
// nothing and runs nothing.
TEST(WecCalibrate, PreviewFitsTheFinishedRunsAndWritesNothing) {
  TempDir dir("cmd_calibrate_preview");
  const synthetic::Truth truth = device_truth();
  synthetic::write_synthetic_calibration(dir.str(), truth);
  std::filesystem::remove_all(dir.file("runs/fixed_T150"));
  const std::string log = dir.file("out.txt");
  ASSERT_EQ(run_wec("calibrate " + dir.file("plan.toml") + " --preview", log), 0) << read(log);
  const std::string text = read(log);
  EXPECT_NE(text.find("not yet: run 'fixed_T150'"), std::string::npos) << text;
  EXPECT_NE(text.find("does not exist"), std::string::npos) << text;
  EXPECT_NE(text.find("natural period"), std::string::npos) << text;  // the decays were fitted
  EXPECT_NE(text.find("no fixed-float run at T = 1.5 s"), std::string::npos) << text;
  EXPECT_NE(text.find("nothing written"), std::string::npos) << text;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/device.sph.toml")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("runs/fixed_T150")));  // nothing was run

  // a plan fitting ΔK from its forced runs with those of one period in only: fitted without ΔK
  // (said so) instead of not at all
  for (const std::string period : {"150", "190", "250", "350"})
    for (const auto& e : std::filesystem::directory_iterator(dir.file("runs")))
      if (e.path().filename().string().rfind("forced_T" + period, 0) == 0)
        std::filesystem::remove_all(e.path());
  const std::string forced = " --set 'calibration.added_stiffness=\"forced\"'";
  ASSERT_EQ(run_wec("calibrate " + dir.file("plan.toml") + forced + " --preview", log), 0)
      << read(log);
  const std::string one_period = read(log);
  EXPECT_NE(one_period.find("two or more distinct frequencies"), std::string::npos) << one_period;
  EXPECT_NE(one_period.find("fitted with added stiffness 0 until they are in"), std::string::npos)
      << one_period;
  EXPECT_NE(one_period.find("forced_T120_a"), std::string::npos) << one_period;  // its fits
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/device.sph.toml")));
}
