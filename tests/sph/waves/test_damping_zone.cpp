#include "sph/waves/damping_zone.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/input/parameter_dictionary.hpp"
#include "sph/scene/scene_context.hpp"
#include "sph/waves/damping_zone_effect.hpp"

using Eigen::Vector3d;
using wec::sph::DampingZone;

TEST(DampingZone, QuadraticRampFromStartToEnd) {
  const DampingZone z = DampingZone::far_end(16.0, 4.0, 10.0);  // zone 12..16 m
  const double dt = 1e-3;
  EXPECT_EQ(z.factor(Vector3d(11.0, 0, -1), dt), 1.0);
  EXPECT_EQ(z.factor(Vector3d(12.0, 0, -1), dt), 1.0);
  EXPECT_NEAR(z.ramp(Vector3d(13.0, 0, 0)), 0.25, 1e-15);
  EXPECT_NEAR(z.factor(Vector3d(14.0, 0, 0), dt), std::exp(-10.0 * 0.25 * dt), 1e-15);
  EXPECT_NEAR(z.factor(Vector3d(16.0, 0, 0), dt), std::exp(-10.0 * dt), 1e-15);
  EXPECT_NEAR(z.factor(Vector3d(17.0, 0, 0), dt), std::exp(-10.0 * dt), 1e-15);  // beyond: full
  EXPECT_THROW(DampingZone::far_end(16.0, 0.0), std::invalid_argument);
}

TEST(DampingZone, DampsOnlyFluidAndDecaysExponentially) {
  const DampingZone z = DampingZone::far_end(16.0, 4.0, 10.0);
  // 2D: (x, z) pairs; a fluid particle before the zone, one mid-zone, a wall particle at the end
  std::vector<double> pos{10.0, -1.0, 15.0, -1.0, 16.0, -1.0};
  std::vector<double> vel{1.0, 0.5, 1.0, 0.5, 1.0, 0.5};
  const std::vector<int> kind{0, 0, 1};
  const double dt = 1e-3;
  for (int i = 0; i < 1000; ++i) z.apply(2, pos, vel, kind, dt);
  EXPECT_EQ(vel[0], 1.0);
  EXPECT_EQ(vel[1], 0.5);
  const double decay = std::exp(-10.0 * 0.75 * 0.75 * 1.0);  // s = 0.75 for 1 s
  EXPECT_NEAR(vel[2], decay, 1e-12);
  EXPECT_NEAR(vel[3], 0.5 * decay, 1e-12);
  EXPECT_EQ(vel[4], 1.0);  // the wall particle is not touched
  std::vector<double> bad(5);
  EXPECT_THROW(z.apply(2, pos, bad, kind, dt), std::invalid_argument);
}

TEST(DampingZone, UpwaveZoneFromTheSceneDampsTowardsMinusX) {
  wec::sph::SceneContext ctx;
  ctx.dim = 3;
  ctx.tank.lower = {1.5, -2.0, -3.0};
  ctx.tank.upper = {9.0, 2.0, 0.6};
  auto d = wec::input::Dictionary::from_string("[z]\nend = 3.0\nmax_rate = 8.0\n", "t.toml");
  const auto effect = wec::sph::build_upwave_damping_zone(d->root().section("z"), ctx);
  const auto& z = dynamic_cast<const wec::sph::DampingZoneEffect&>(*effect).zone();
  const double dt = 1e-3;
  EXPECT_EQ(z.factor(Vector3d(3.5, 0, -1), dt), 1.0);  // down-wave of the zone: untouched
  EXPECT_EQ(z.factor(Vector3d(3.0, 0, -1), dt), 1.0);
  EXPECT_NEAR(z.ramp(Vector3d(2.25, 0, 0)), 0.5, 1e-12);  // start defaults to the tank wall
  EXPECT_NEAR(z.factor(Vector3d(2.25, 0, 0), dt), std::exp(-8.0 * 0.25 * dt), 1e-15);
  EXPECT_NEAR(z.factor(Vector3d(1.5, 0, 0), dt), std::exp(-8.0 * dt), 1e-15);
  auto bad = wec::input::Dictionary::from_string("[z]\nstart = 3.0\nend = 2.0\n", "b.toml");
  EXPECT_THROW(wec::sph::build_upwave_damping_zone(bad->root().section("z"), ctx),
               wec::input::InputError);
}
