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

// The half-tank plan (cases/wavestar_1to10_half.plan.toml) is the whole plan with a symmetry
// plane: the same runs, each scene the half of its whole-tank twin (half the fluid, the plane at
// the tank's lower y = 0), the same fits.
TEST(ShippedPlans, HalfPlanIsTheWholePlanInTheHalfTank) {
  TempDir dir("shipped_plan_half");
  const CalibrationPlan whole = read_in("wavestar_1to10.plan.toml", dir);
  const CalibrationPlan half = read_in("wavestar_1to10_half.plan.toml", dir);
  ASSERT_EQ(half.runs.size(), whole.runs.size());
  EXPECT_EQ(half.added_stiffness, whole.added_stiffness);
  EXPECT_EQ(half.quadratic_damping, whole.quadratic_damping);
  EXPECT_EQ(half.elevation_channel, whole.elevation_channel);
  for (std::size_t k = 0; k < half.runs.size(); ++k) {
    const auto& h = half.runs[k];
    const auto& w = whole.runs[k];
    ASSERT_EQ(h.name, w.name);
    EXPECT_EQ(h.kind, w.kind);
    const auto sh = wec::sph::load_scene(run_scene_file(half, h));
    const auto sw = wec::sph::load_scene(run_scene_file(whole, w));
    ASSERT_TRUE(sh.simulation->settings().symmetry_y.has_value()) << h.name;
    EXPECT_EQ(*sh.simulation->settings().symmetry_y, 0.0) << h.name;
    EXPECT_EQ(2 * sh.simulation->fluid_count(), sw.simulation->fluid_count()) << h.name;
    EXPECT_EQ(sh.end_time, sw.end_time) << h.name;
    EXPECT_EQ(sh.probes.channels().size(), sw.probes.channels().size()) << h.name;
  }
}

// The resolved plan (cases/wavestar_1to10_half_dp01.plan.toml) is the half-tank plan at dp 0.1 m,
// reduced to two periods and one forced amplitude: each of its runs is the half plan's run of the
// same name (kind, scene, edits, analysis windows), and every scene loads at 0.1 m in the half
// tank.
TEST(ShippedPlans, ResolvedPlanIsTheHalfPlanAtATenthOfAMetre) {
  TempDir dir("shipped_plan_dp01");
  const CalibrationPlan half = read_in("wavestar_1to10_half.plan.toml", dir);
  const CalibrationPlan fine = read_in("wavestar_1to10_half_dp01.plan.toml", dir);
  EXPECT_EQ(fine.dp, 0.1);
  EXPECT_TRUE(fine.allow_incomplete);
  EXPECT_EQ(fine.added_stiffness, half.added_stiffness);
  EXPECT_EQ(fine.quadratic_damping, QuadraticDampingSource::none);
  EXPECT_EQ(fine.elevation_channel, half.elevation_channel);
  EXPECT_EQ(fine.of_kind(RunKind::forced).size(), 2u);
  EXPECT_EQ(fine.of_kind(RunKind::fixed).size(), 2u);
  for (const auto& r : fine.runs) {
    const PlannedRun* h = half.find(r.name);
    ASSERT_NE(h, nullptr) << r.name;
    EXPECT_EQ(r.kind, h->kind) << r.name;
    EXPECT_EQ(r.scene, h->scene) << r.name;
    EXPECT_EQ(r.scene_edits, h->scene_edits) << r.name;
    EXPECT_EQ(r.period, h->period) << r.name;
    EXPECT_EQ(r.settle, h->settle) << r.name;
    EXPECT_EQ(r.incident, h->incident) << r.name;
    const auto s = wec::sph::load_scene(run_scene_file(fine, r));
    EXPECT_NEAR(s.simulation->settings().dp, 0.1, 1e-12) << r.name;
    ASSERT_TRUE(s.simulation->settings().symmetry_y.has_value()) << r.name;
  }
}

// The laminar resolved plan (cases/wavestar_1to10_half_dp01_laminar.plan.toml) is the resolved
// plan with laminar viscosity in every run: the same runs and analysis, its plan-wide edits the
// resolved plan's plus the viscosity, and every scene loads with Lo & Shao's viscosity at 0.1 m.
TEST(ShippedPlans, LaminarResolvedPlanIsTheResolvedPlanWithLaminarViscosity) {
  TempDir dir("shipped_plan_dp01_laminar");
  const CalibrationPlan alpha = read_in("wavestar_1to10_half_dp01.plan.toml", dir);
  const CalibrationPlan lam = read_in("wavestar_1to10_half_dp01_laminar.plan.toml", dir);
  EXPECT_EQ(lam.dp, alpha.dp);
  EXPECT_EQ(lam.added_stiffness, alpha.added_stiffness);
  EXPECT_EQ(lam.quadratic_damping, alpha.quadratic_damping);
  EXPECT_EQ(lam.max_moment_residual, alpha.max_moment_residual);
  std::vector<std::string> edits = alpha.scene_edits;
  edits.push_back("effects.viscosity={model=\"lo_shao2002\", nu=1.0e-6}");
  EXPECT_EQ(lam.scene_edits, edits);
  ASSERT_EQ(lam.runs.size(), alpha.runs.size());
  for (std::size_t i = 0; i < lam.runs.size(); ++i) {
    const PlannedRun& r = lam.runs[i];
    EXPECT_EQ(r.name, alpha.runs[i].name);
    EXPECT_EQ(r.kind, alpha.runs[i].kind) << r.name;
    EXPECT_EQ(r.scene, alpha.runs[i].scene) << r.name;
    EXPECT_EQ(r.scene_edits, alpha.runs[i].scene_edits) << r.name;
    EXPECT_EQ(r.settle, alpha.runs[i].settle) << r.name;
    const auto s = wec::sph::load_scene(run_scene_file(lam, r));
    EXPECT_EQ(s.simulation->settings().model.viscosity, wec::sph::Viscosity::lo_shao2002) << r.name;
    EXPECT_NEAR(s.simulation->settings().dp, 0.1, 1e-12) << r.name;
  }
}
