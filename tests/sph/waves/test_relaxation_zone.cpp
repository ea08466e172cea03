#include "sph/waves/relaxation_zone.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "common/input/parameter_dictionary.hpp"
#include "sph/scene/scene_context.hpp"
#include "sph/waves/relaxation_zone_effect.hpp"

using wec::sph::RelaxationZone;
using wec::sph::RelaxationZoneSpec;

namespace {

RelaxationZoneSpec spec_h15() {
  RelaxationZoneSpec s;
  s.x_start = -4.0;
  s.x_end = 0.0;
  s.max_rate = 30.0;
  s.wave.H = 0.1;
  s.wave.T = 2.4;
  s.wave.depth = 1.5;
  return s;
}

}  // namespace

TEST(RelaxationZone, TargetIsTheLinearWaveKinematics) {
  const RelaxationZone z(spec_h15());
  const double w = 2 * std::numbers::pi / 2.4, k = z.spec().wave.k(), a = 0.05, h = 1.5;
  // kinematic surface condition at z = 0: w = dη/dt
  for (double t : {0.3, 1.1, 2.0}) {
    const double x = -1.3, e = 1e-6;
    const double deta = (z.target_elevation(x, t + e) - z.target_elevation(x, t - e)) / (2 * e);
    EXPECT_NEAR(z.target(x, 0.0, t).w, deta, 1e-8);
    // continuity du/dx + dw/dz = 0 inside the water
    const double zz = -0.7;
    const double dudx = (z.target(x + e, zz, t).u - z.target(x - e, zz, t).u) / (2 * e);
    const double dwdz = (z.target(x, zz + e, t).w - z.target(x, zz - e, t).w) / (2 * e);
    EXPECT_NEAR(dudx + dwdz, 0.0, 1e-7);
  }
  // no ramp: the bed velocity is a ω / sinh kh in amplitude, w = 0 there; crest at x_ref, t = 0
  EXPECT_NEAR(z.target(0.0, -h, 0.0).u, a * w / std::sinh(k * h), 1e-12);
  EXPECT_NEAR(z.target(0.0, -h, 0.0).w, 0.0, 1e-12);
  EXPECT_NEAR(z.target_elevation(0.0, 0.0), a, 1e-15);
  // above still water the profile is held at its z = 0 value
  EXPECT_DOUBLE_EQ(z.target(-0.5, 0.04, 0.7).u, z.target(-0.5, 0.0, 0.7).u);
  // the ramp starts the target from rest
  RelaxationZoneSpec s = spec_h15();
  s.ramp_time = 4.8;
  const RelaxationZone ramped(s);
  EXPECT_EQ(ramped.target(-1.0, -0.5, 0.0).u, 0.0);
  EXPECT_NEAR(ramped.target(-1.0, -0.5, 5.0).u, z.target(-1.0, -0.5, 5.0).u, 1e-15);
}

TEST(RelaxationZone, RelaxesFluidVelocitiesTowardsTheTargetInsideTheZoneOnly) {
  const RelaxationZone z(spec_h15());
  EXPECT_EQ(z.ramp(-4.0), 1.0);
  EXPECT_NEAR(z.ramp(-1.0), 0.25, 1e-15);
  EXPECT_EQ(z.ramp(0.5), 0.0);
  // 2D (x, z): fluid at the tank end, fluid mid-zone, fluid beyond the zone, a wall particle
  std::vector<double> pos{-4.0, -0.5, -2.0, -0.5, 1.0, -0.5, -4.0, -1.0};
  std::vector<double> vel{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  const std::vector<int> kind{0, 0, 0, 1};
  const double t = 0.9, dt = 1e-3;
  z.apply(2, pos, vel, kind, t, dt);
  const auto vt = z.target(-4.0, -0.5, t);
  const double f = std::exp(-30.0 * dt);
  EXPECT_NEAR(vel[0], vt.u + (1.0 - vt.u) * f, 1e-15);
  EXPECT_NEAR(vel[1], vt.w + (1.0 - vt.w) * f, 1e-15);
  for (int i = 0; i < 20000; ++i) z.apply(2, pos, vel, kind, t, dt);  // held at t: converges
  EXPECT_NEAR(vel[0], vt.u, 1e-12);
  EXPECT_NEAR(vel[2], z.target(-2.0, -0.5, t).u, 1e-6);  // s = 0.5: slower, same limit
  EXPECT_EQ(vel[4], 1.0);                                // beyond the zone: untouched
  EXPECT_EQ(vel[6], 1.0);                                // a wall particle: untouched
  // 3D (x, y, z): the transverse velocity relaxes to 0
  std::vector<double> p3{-4.0, 0.3, -0.5}, v3{0.0, 1.0, 0.0};
  z.apply(3, p3, v3, std::vector<int>{0}, t, dt);
  EXPECT_NEAR(v3[1], f, 1e-15);
}

TEST(RelaxationZone, SceneTableIsCheckedAndBreakingWavesAreRefused) {
  wec::sph::SceneContext ctx;
  ctx.tank.lower = {-4.0, -1.5, 0.0};
  ctx.tank.upper = {10.0, 2.2, 0.0};
  ctx.gravity = {0.0, -9.81, 0.0};
  auto d = wec::input::Dictionary::from_string(
      "[z]\nend = 0.0\nH = 0.1\nT = 2.4\ndepth = 1.5\nmax_rate = 30.0\n", "t.toml");
  const auto effect = wec::sph::build_relaxation_zone(d->root().section("z"), ctx);
  const auto& z = dynamic_cast<const wec::sph::RelaxationZoneEffect&>(*effect).zone();
  EXPECT_EQ(z.spec().x_start, -4.0);  // start defaults to the tank's up-wave wall
  EXPECT_EQ(z.spec().x_ref, 0.0);     // crest reference defaults to the zone edge
  EXPECT_NEAR(z.spec().ramp_time, 4.8, 1e-12);
  EXPECT_NEAR(z.spec().wave.g, 9.81, 1e-12);
  using wec::input::InputError;
  auto backwards = wec::input::Dictionary::from_string(
      "[z]\nstart = 1.0\nend = 0.0\nH = 0.1\nT = 2.4\ndepth = 1.5\n", "b.toml");
  EXPECT_THROW(wec::sph::build_relaxation_zone(backwards->root().section("z"), ctx), InputError);
  auto breaking = wec::input::Dictionary::from_string(
      "[z]\nend = 0.0\nH = 0.6\nT = 1.0\ndepth = 1.5\n", "c.toml");
  EXPECT_THROW(wec::sph::build_relaxation_zone(breaking->root().section("z"), ctx), InputError);
  auto allowed = wec::input::Dictionary::from_string(
      "[z]\nend = 0.0\nH = 0.6\nT = 1.0\ndepth = 1.5\nallow_breaking = true\n", "d.toml");
  EXPECT_NO_THROW(wec::sph::build_relaxation_zone(allowed->root().section("z"), ctx));
}
