// Prescribed, slider and free motions against closed-form answers with synthetic loads.
#include <cmath>

#include <gtest/gtest.h>

#include "sph/bodies/free_motion.hpp"
#include "sph/bodies/prescribed_motion.hpp"
#include "sph/bodies/slider_motion.hpp"
#include "tests/sph/bodies/synthetic_load.hpp"

using namespace wec::sph;
using Eigen::Vector3d;
using wec::sph::testing::drive;
using wec::sph::testing::no_load;

TEST(PrescribedMotion, TranslationFollowsTheLawAndReportsTheHoldingForce) {
  PrescribedSpec s;
  s.mass.mass = 50.0;
  s.mass.cog = Vector3d(0.1, 0, -1);
  s.direction = Vector3d(2, 0, 0);  // normalised inside
  s.law = std::make_shared<RampedHarmonics>(2.0, std::vector<Harmonic>{{0.3, 1, 0.0}},
                                            Ramp{Ramp::Kind::Cosine, 3.0});
  PrescribedMotion m(s);
  const Vector3d f(40.0, 0.0, 700.0);
  auto load = [&](double, const Kinematics&) {
    return Load{f, Vector3d::Zero(), Vector3d::Zero()};
  };
  const double dt = 1e-3;
  drive(m, load, 0.0, dt, 2000);
  const double t = 2.0;
  const Kinematics k = m.kinematics();
  EXPECT_NEAR(k.cog.x(), 0.1 + s.law->value(t), 1e-12);
  EXPECT_NEAR(k.velocity.x(), s.law->rate(t), 1e-12);
  const auto v = m.values();  // position, velocity, accel, force_fluid, holding_force, x, y, z
  const double a_mid = s.law->accel(t - dt / 2);
  EXPECT_NEAR(v[2], a_mid, 1e-12);
  EXPECT_NEAR(v[4], 50.0 * a_mid - 40.0, 1e-9);
  EXPECT_NEAR(v[7], -700.0 + 50.0 * 9.81, 1e-9);  // the holder carries weight minus lift
  // mid stage after a predict
  m.predict(t, dt, load(t, k));
  EXPECT_NEAR(m.kinematics().cog.x(), 0.1 + s.law->value(t + dt / 2), 1e-12);
}

TEST(PrescribedMotion, RotationHoldingMomentIsInertiaMinusFluidMinusGravity) {
  PrescribedSpec s;
  s.kind = PrescribedSpec::Kind::Rotation;
  s.mass.mass = 220.0;
  s.mass.cog = Vector3d(1.4, 0, -1.3);
  s.mass.inertia = Eigen::Matrix3d::Identity() * 124.26;
  s.direction = Vector3d(0, -1, 0);
  const double w = 2 * M_PI / 1.9, ta = 0.05;
  s.law = std::make_shared<RampedHarmonics>(w, std::vector<Harmonic>{{ta, 1, 0.0}},
                                            Ramp{Ramp::Kind::Cosine, 2 * 1.9});
  PrescribedMotion m(s);
  const double i_axis = 124.26 + 220.0 * (1.4 * 1.4 + 1.3 * 1.3);
  EXPECT_NEAR(m.inertia_about_axis(), i_axis, 1e-9);
  // a synthetic hydrodynamic moment: restoring spring and damper about the hinge axis
  const double k = 2e4, b = 800;
  auto load = [&](double t, const Kinematics&) {
    const double th = s.law->value(t), om = s.law->rate(t);
    Load l;
    l.moment = Vector3d(0, -1, 0) * (-k * th - b * om);
    return l;
  };
  const double dt = 2e-4;
  drive(m, load, 0.0, dt, 25000);
  const double tm = 5.0 - dt / 2, th = s.law->value(tm);
  const Vector3d arm = Eigen::AngleAxisd(th, Vector3d(0, -1, 0)) * s.mass.cog;
  const double mg = Vector3d(0, -1, 0).dot(arm.cross(Vector3d(0, 0, -220.0 * 9.81)));
  const double expected = i_axis * s.law->accel(tm) + k * th + b * s.law->rate(tm) - mg;
  EXPECT_NEAR(m.values()[5], expected, 1e-6 * std::abs(expected) + 1e-6);
  // a body point follows the rotation: the CoG's angle about the hinge
  const Vector3d c = m.kinematics().cog;
  EXPECT_NEAR(c.norm(), s.mass.cog.norm(), 1e-12);
}

TEST(SliderMotion, FreeFallIsExactAndForcesAct) {
  SliderSpec s;
  s.mass.mass = 241.0;
  s.direction = Vector3d(0, 0, 1);
  s.v0 = -6.15;
  SliderMotion m(s);
  drive(m, no_load, 0.0, 1e-4, 250);
  const double t = 0.025;
  EXPECT_NEAR(m.velocity(), -6.15 - 9.81 * t, 1e-12);
  EXPECT_NEAR(m.position(), -6.15 * t - 0.5 * 9.81 * t * t, 1e-12);
  // a fluid force equal to the weight stops the acceleration
  SliderMotion n(s);
  auto lift = [](double, const Kinematics&) {
    return Load{Vector3d(50.0, 0, 241.0 * 9.81), Vector3d::Zero(), Vector3d::Zero()};
  };
  drive(n, lift, 0.0, 1e-4, 100);
  EXPECT_NEAR(n.velocity(), -6.15, 1e-12);
  EXPECT_NEAR(n.kinematics().cog.x(), 0.0, 1e-15);  // the sideways force does nothing
}

TEST(FreeMotion, TorqueFreeBodyConservesAngularMomentumAndEnergy) {
  FreeSpec s;
  s.mass.mass = 3.0;
  s.mass.inertia = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  s.omega0 = Vector3d(0.1, 2.0, 0.3);  // near the unstable middle axis: a hard case
  s.gravity.setZero();
  FreeMotion m(s);
  const Vector3d l0 = m.angular_momentum();
  const double e0 = m.kinetic_energy();
  drive(m, no_load, 0.0, 1e-4, 30000);
  EXPECT_LT((m.angular_momentum() - l0).norm() / l0.norm(), 1e-4);
  EXPECT_NEAR(m.kinetic_energy() / e0, 1.0, 1e-4);
  // the tumbling actually happened: ω moved far from its start
  EXPECT_GT((m.kinematics().omega - s.omega0).norm(), 0.5);
}

TEST(FreeMotion, PlanarBodyUnderConstantMomentAndGravity) {
  FreeSpec s;
  s.dim = 2;
  s.mass.mass = 2.0;
  s.mass.cog = Vector3d(1, 0, 1);
  s.mass.inertia = Eigen::Matrix3d::Identity() * 0.5;
  s.velocity0 = Vector3d(1.0, 0.0, 2.0);
  FreeMotion m(s);
  auto load = [](double, const Kinematics& k) {
    return Load{Vector3d(0, 3.0, 0), Vector3d(0.7, 0.25, 0.9),
                k.cog};  // y force, x/z moment ignored
  };
  drive(m, load, 0.0, 1e-3, 1000);
  const auto v = m.values();  // x, z, angle, vx, vz, wy, ...
  EXPECT_NEAR(v[0], 2.0, 1e-12);
  EXPECT_NEAR(v[1], 1.0 + 2.0 - 0.5 * 9.81, 1e-12);
  EXPECT_NEAR(v[2], 0.5 * 0.25 / 0.5, 1e-9);  // θ = M t²/(2 I)
  EXPECT_NEAR(v[5], 0.25 / 0.5, 1e-12);
  EXPECT_NEAR(m.kinematics().cog.y(), 0.0, 1e-15);
  // a body point follows the rotation about y
  const Kinematics k = m.kinematics();
  const Vector3d p = k.position_of(s.mass.cog + Vector3d(1, 0, 0));
  EXPECT_NEAR((p - k.cog).norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::atan2(-(p - k.cog).z(), (p - k.cog).x()), v[2], 1e-9);
}
