// SPH runs with moving bodies at quick resolutions (issue 3 tests): the hinged 2D float in still
// water, a PTO-damped hinge's energy bookkeeping, a huge PTO damping, the wave maker's paddle.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/input/parameter_dictionary.hpp"
#include "sph/bodies/pto.hpp"
#include "sph/geometry/shapes.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;

namespace {

// The still-water float scene with `theta0`, an optional PTO table appended, ending at `end`.
Scene float_scene(double theta0, const std::string& pto, double end) {
  std::string text = st::read_text(st::case_file("wavestar_still_2d.toml"));
  const std::string key = "theta0 = 0.0";
  const auto at = text.find(key);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, key.size(), "theta0 = " + std::to_string(theta0));
  text += "\n" + pto;
  auto d = wec::input::Dictionary::from_string(text, st::case_file("wavestar_still_2d.toml"));
  d->set("time.end=" + std::to_string(end));
  return build_scene(*d);
}

void expect_healthy(const Simulation& sim) {
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(std::isfinite(p.density[i]));
    for (int d = 0; d < p.dim; ++d) ASSERT_TRUE(std::isfinite(p.position[i * p.dim + d]));
  }
}
}  // namespace

namespace {
// The linear PTO table of the 2D float (its cylinder ends are the device file's), damping C.
std::string linear_pto(const std::string& C) {
  return "[bodies.pto]\nkind = \"linear\"\nC = " + C + "\n";
}
}  // namespace

TEST(BodyScenes, HingedFloatStaysAtItsStillWaterEquilibrium2D) {
  st::SingleThread one;
  Scene scene = float_scene(0.0, "", 5.0);
  const auto s = st::run(scene, 5.0, 0.05);
  const auto theta = s.column("float.theta");
  double worst = 0.0;
  for (double t : theta) worst = std::max(worst, std::abs(t));
  RecordProperty("max_abs_theta_deg", std::to_string(worst * 180 / M_PI));
  EXPECT_LT(worst * 180 / M_PI, 0.5);
  expect_healthy(*scene.simulation);
}

TEST(BodyScenes, PtoEnergyEqualsTheIntegralOfCvr2) {
  st::SingleThread one;
  Scene scene = float_scene(0.08, linear_pto("2e4"), 2.0);
  const auto s = st::run(scene, 2.0, 0.005);
  const auto power = s.column("float.pto_power");
  const auto energy = s.column("float.pto_energy");
  ASSERT_GT(energy.back(), 0.0);
  EXPECT_NEAR(time_integral(s.time, power) / energy.back(), 1.0, 0.01);
  // the damper took out a real share of the initial potential energy
  const auto theta = s.column("float.theta");
  EXPECT_LT(std::abs(theta.back()), 0.08);
  expect_healthy(*scene.simulation);
}

TEST(BodyScenes, HugePtoDampingHoldsTheFloat) {
  st::SingleThread one;
  Scene scene = float_scene(0.05, linear_pto("1e9"), 1.0);
  const auto s = st::run(scene, 1.0, 0.01);
  for (double t : s.column("float.theta")) EXPECT_NEAR(t, 0.05, 1e-3);
  // fluid density within ±3% of rho0 (hydrostatic compression at 3 m is about 1%)
  for (double r : s.column("density_max")) EXPECT_LT(r, 1030.0);
  for (double r : s.column("density_min")) EXPECT_GT(r, 970.0);
  expect_healthy(*scene.simulation);
}

TEST(BodyScenes, SurfaceInsetFillsTheHullThatMuchSmallerAndTheFluidMeetsTheHull) {
  // surface_inset_dp = 0.5: every particle of the float lies at least dp/2 inside the true hull
  // (sdf of the scene's shape), and the fluid fills the layer it leaves
  const double dp = 0.05;
  auto build = [&](double inset) {
    auto d =
        wec::input::Dictionary::from_string(st::read_text(st::case_file("wavestar_still_2d.toml")),
                                            st::case_file("wavestar_still_2d.toml"));
    d->set("domain.dp=" + std::to_string(dp));
    d->set("bodies.float.surface_inset_dp=" + std::to_string(inset));
    return build_scene(*d);
  };
  const Scene plain = build(0.0), inset = build(0.5);
  // the scene's hull (its [[bodies]] numbers), theta0 = 0
  const auto hull = wec::geometry::float_body(
      {0.5, 0.22, Eigen::Vector3d(5.0, 0.0, 0.1), Eigen::Vector3d(3.402, 0.0, 1.694), 0.05});
  auto deepest_sdf = [&hull](const Scene& s, double& body_count) {
    const Particles& p = s.simulation->particles();
    int float_index = -1;
    for (std::size_t b = 0; b < s.simulation->bodies().size(); ++b)
      if (s.simulation->bodies()[b].name == "float") float_index = static_cast<int>(b);
    EXPECT_GE(float_index, 0);
    double worst = -1e9;
    body_count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] != float_index) continue;
      body_count += 1;
      const Eigen::Vector3d x(p.position[i * 2], 0.0, p.position[i * 2 + 1]);
      worst = std::max(worst, hull->sdf(x));
    }
    return worst;
  };
  double n_plain = 0, n_inset = 0;
  const double outer_plain = deepest_sdf(plain, n_plain), outer_inset = deepest_sdf(inset, n_inset);
  EXPECT_GT(outer_plain, -0.5 * dp);  // without: the outer layer within dp/2 of the hull
  EXPECT_LE(outer_inset, -0.5 * dp + 1e-12);
  EXPECT_LT(n_inset, n_plain);
  EXPECT_GT(inset.simulation->fluid_count(), plain.simulation->fluid_count());
}

TEST(BodyScenes, AHingedBodyIsOneParticleSetWhateverPoseItStartsIn) {
  // theta0 = 0.1 rad: the particles are those of theta0 = 0 turned about the hinge (-y axis),
  // not a lattice filled in the turned pose (which holds a different number of particles)
  auto build = [](double theta0) {
    auto d =
        wec::input::Dictionary::from_string(st::read_text(st::case_file("wavestar_still_2d.toml")),
                                            st::case_file("wavestar_still_2d.toml"));
    d->set("domain.dp=0.1");
    d->set("bodies.float.hinge.theta0=" + std::to_string(theta0));
    return build_scene(*d);
  };
  auto body_points = [](const Scene& s) {
    const Particles& p = s.simulation->particles();
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.body[i] >= 0 && p.kind[i] == static_cast<int>(ParticleKind::body))
        out.emplace_back(p.position[i * 2], p.position[i * 2 + 1]);
    return out;
  };
  const double theta0 = 0.1;
  const auto upright = body_points(build(0.0)), turned = body_points(build(theta0));
  ASSERT_GT(upright.size(), 50u);
  ASSERT_EQ(turned.size(), upright.size());
  // counter-clockwise in (x, z) about the hinge point
  const Eigen::Vector2d pivot(3.402, 1.694);
  const Eigen::Rotation2Dd r(theta0);
  double worst = 0.0;  // every turned upright particle has a particle of the turned scene there
  for (const auto& q : upright) {
    const Eigen::Vector2d e = r * (q - pivot) + pivot;
    double nearest = 1e9;
    for (const auto& t : turned) nearest = std::min(nearest, (t - e).norm());
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-9);
}
