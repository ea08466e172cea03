#include "sph/waves/damping_zone.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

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
