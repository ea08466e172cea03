// The shipped calibration plans read, and every edited scene they name loads as a scene (so a
// scene edit that a case no longer accepts fails here, not after hours of SPH).
#include <gtest/gtest.h>

#include "calibration/calibration_plan.hpp"
#include "calibration/run_store.hpp"
#include "sph/scene/scene.hpp"
#include "tests/sph/io/temp_dir.hpp"

using namespace wec::calibration;
using wec::sph::io::testing::TempDir;

namespace {

CalibrationPlan read_in(const std::string& plan, const TempDir& dir) {
  return read_calibration_plan(WECSPH_SOURCE_DIR "/cases/" + plan,
                               {"calibration.runs=" + dir.file("runs")});
}

}  // namespace

TEST(ShippedPlans, TwoDimensionalPlansReadAndTheirScenesLoad) {
  TempDir dir("shipped_plans");
  for (const char* name : {"wavestar_2d_coarse.plan.toml", "wavestar_2d.plan.toml"}) {
    const CalibrationPlan plan = read_in(name, dir);
    // B_q from two or more free decays, or (the coarse plan) from the forced runs' amplitudes
    if (plan.quadratic_damping == QuadraticDampingSource::free_decay) {
      EXPECT_GE(plan.of_kind(RunKind::free_decay).size(), 2u) << name;
    }
    for (const auto& run : plan.runs) {
      const std::string scene = run_scene_file(plan, run);
      EXPECT_NO_THROW({
        const auto s = wec::sph::load_scene(scene);
        EXPECT_NEAR(s.simulation->settings().dp, plan.dp, 1e-12) << run.name;
      }) << name
         << ": " << run.name;
    }
  }
  // the full 2D plan meets the minimum without allow_incomplete
  const CalibrationPlan full = read_in("wavestar_2d.plan.toml", dir);
  EXPECT_FALSE(full.allow_incomplete);
  EXPECT_EQ(full.quadratic_damping, QuadraticDampingSource::free_decay);
  EXPECT_EQ(full.of_kind(RunKind::forced).size(), 10u);
  EXPECT_EQ(full.of_kind(RunKind::fixed).size(), 5u);
}

TEST(ShippedPlans, ThreeDimensionalPlanReadsAndItsScenesLoad) {
  TempDir dir("shipped_plan_3d");
  const CalibrationPlan plan = read_in("wavestar_1to10.plan.toml", dir);
  EXPECT_FALSE(plan.allow_incomplete);
  EXPECT_EQ(plan.of_kind(RunKind::free_decay).size(), 2u);
  EXPECT_EQ(plan.of_kind(RunKind::forced).size(), 10u);
  EXPECT_EQ(plan.of_kind(RunKind::fixed).size(), 5u);
  EXPECT_EQ(plan.of_kind(RunKind::empty_tank).size(), 5u);
  EXPECT_EQ(plan.elevation_channel, "eta_x5");
  // the particle float's fits (docs/CALIBRATION.md): ΔK from the forced runs, no B_q
  EXPECT_EQ(plan.added_stiffness, AddedStiffnessSource::forced);
  EXPECT_EQ(plan.quadratic_damping, QuadraticDampingSource::none);
  // every run 3D, in one tank
  for (const auto& run : plan.runs) {
    const std::string scene = run_scene_file(plan, run);
    EXPECT_NO_THROW({
      const auto s = wec::sph::load_scene(scene);
      EXPECT_NEAR(s.simulation->settings().dp, plan.dp, 1e-12) << run.name;
      EXPECT_EQ(s.simulation->settings().dim, 3) << run.name;
    }) << run.name;
    if (run.kind == RunKind::fixed) {
      EXPECT_EQ(run.incident, "empty_T" + run.name.substr(7));
    }
  }
}
