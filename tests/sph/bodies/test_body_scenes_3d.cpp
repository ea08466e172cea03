// The 3D Wavestar cases of issue 3 (cases/wavestar_*_3d.toml) at a very coarse dp: each builds and
// steps with finite series; --set reaches the float's PTO by the body's name.
#include <cmath>

#include <gtest/gtest.h>

#include "common/input/parameter_dictionary.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;

namespace {
std::size_t count_of(const Simulation& sim, const std::string& body) {
  for (const auto& b : sim.bodies())
    if (b.name == body) return b.count;
  ADD_FAILURE() << "no body " << body;
  return 0;
}
}  // namespace

TEST(BodyScenes3D, EveryWavestarCaseBuildsAndSteps) {
  st::SingleThread one;
  for (const char* name :
       {"wavestar_fixed_3d", "wavestar_free_3d", "wavestar_free_extreme_3d", "wavestar_pto_3d",
        "wavestar_decay_3d", "wavestar_forced_3d", "wavestar_fixed_relax_3d",
        "wavestar_pto_relax_3d", "wavestar_decay_half_3d"}) {
    SCOPED_TRACE(name);
    auto d = wec::input::Dictionary::from_file(st::case_file(std::string(name) + ".toml"));
    d->set("domain.dp=0.25");
    Scene scene = build_scene(*d);
    ASSERT_EQ(scene.dim, 3);
    ASSERT_GT(count_of(*scene.simulation, "float"), 0u);
    const auto s = st::run(scene, 0.004, 0.002);
    for (const auto& row : s.rows)
      for (double v : row) ASSERT_TRUE(std::isfinite(v));
  }
}

// The empty relaxation-zone tank of the 3D calibration, from which the plan takes the incident
// wave (cases/wavestar_1to10.plan.toml): it builds and steps.
TEST(BodyScenes3D, TheCalibrationTankBuildsAndSteps) {
  st::SingleThread one;
  auto d = wec::input::Dictionary::from_file(st::case_file("wave_tank_relax_3d.toml"));
  d->set("domain.dp=0.25");
  Scene scene = build_scene(*d);
  ASSERT_EQ(scene.dim, 3);
  const auto s = st::run(scene, 0.004, 0.002);
  ASSERT_FALSE(s.rows.empty());
  for (const auto& row : s.rows)
    for (double v : row) ASSERT_TRUE(std::isfinite(v));
}

TEST(BodyScenes3D, PtoDampingIsSetByTheBodysName) {
  auto d = wec::input::Dictionary::from_file(st::case_file("wavestar_pto_3d.toml"));
  d->set("domain.dp=0.25");
  d->set("bodies.float.pto.C=2e4");
  EXPECT_NE(d->text().find("# --set bodies.float.pto.C=2e4"), std::string::npos);
  EXPECT_NO_THROW(build_scene(*d));
  auto bad = wec::input::Dictionary::from_file(st::case_file("wavestar_free_3d.toml"));
  EXPECT_THROW(bad->set("bodies.float.pto.C=2e4"), wec::input::InputError);  // no PTO there
}
