#include "sph/bodies/hinge_motion.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/sph/bodies/synthetic_load.hpp"

using namespace wec::sph;
using Eigen::Vector3d;
using wec::sph::testing::drive;
using wec::sph::testing::no_load;

namespace {
// A body of mass m with its CoG at `cog`, pitch inertia i_cog about the CoG (axis y).
MassProperties body(double m, const Vector3d& cog, double i_cog) {
  MassProperties p;
  p.mass = m;
  p.cog = cog;
  p.inertia = Eigen::Matrix3d::Identity() * i_cog;
  return p;
}

// Closed form of I θ'' + c θ' + k θ = 0, θ(0) = θ0, θ'(0) = 0 (underdamped).
double damped_oscillator(double t, double theta0, double i, double c, double k) {
  const double wn = std::sqrt(k / i), zeta = c / (2 * std::sqrt(k * i));
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return theta0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
}

double series_integral(const std::vector<double>& t, const std::vector<double>& v) {
  return time_integral(t, v);
}
}  // namespace

TEST(HingeMotion, SpringAndRotaryDamperMatchClosedForm) {
  HingeSpec s;
  s.mass = body(10.0, Vector3d(1.0, 0, 0), 0.5);  // I_axis = 0.5 + 10·1² = 10.5
  s.gravity.setZero();
  s.theta0 = 0.1;
  s.pto.kind = PtoSpec::Kind::Rotary;
  s.pto.stiffness = 100.0;
  s.pto.damping = 0.2 * std::sqrt(100.0 * 10.5);  // ζ = 0.1
  HingeMotion h(s);
  EXPECT_DOUBLE_EQ(h.inertia_about_axis(), 10.5);
  double worst = 0.0;
  drive(h, no_load, 0.0, 1e-3, 5000, [&](double t) {
    worst = std::max(worst,
                     std::abs(h.theta() - damped_oscillator(t, 0.1, 10.5, s.pto.damping, 100.0)));
  });
  EXPECT_LT(worst, 1e-4 * 0.1 * 10);  // 0.1% of θ0 over 5 s (about 2.5 periods)
}

TEST(HingeMotion, PendulumWithRotaryDamperMatchesLinearClosedForm) {
  // CoG 1 m straight below the hinge: small oscillations with k = m g l
  HingeSpec s;
  const double m = 5.0, l = 1.0, ic = 0.2;
  s.mass = body(m, Vector3d(0, 0, -l), ic);
  s.theta0 = 0.005;
  s.pto.kind = PtoSpec::Kind::Rotary;
  s.pto.damping = 1.5;
  HingeMotion h(s);
  const double i = ic + m * l * l, k = m * 9.81 * l;
  double worst = 0.0;
  drive(h, no_load, 0.0, 5e-4, 10000, [&](double t) {
    worst = std::max(worst, std::abs(h.theta() - damped_oscillator(t, s.theta0, i, 1.5, k)));
  });
  EXPECT_LT(worst, 2e-3 * s.theta0);
}

TEST(HingeMotion, LinearPtoEnergyEqualsIntegralOfCvr2) {
  // a float-like pendulum: CoG downstream of and below the hinge; θ > 0 lifts it (axis -y)
  HingeSpec s;
  s.mass = body(220.0, Vector3d(1.4, 0, -1.3), 124.26);
  s.axis = Vector3d(0, -1, 0);
  s.theta0 = 0.4;
  s.pto.kind = PtoSpec::Kind::Linear;
  s.pto.damping = 2e3;
  s.pto.support = Vector3d(0, 0, 0.824);
  s.pto.arm_point = Vector3d(0.4, 0, -0.2);
  HingeMotion h(s);
  // the lever is the derivative of the cylinder length
  const double eps = 1e-6;
  EXPECT_NEAR(h.pto().lever(0.1),
              (h.pto().length(0.1 + eps) - h.pto().length(0.1 - eps)) / (2 * eps), 1e-7);
  auto energy = [&] {
    const Kinematics k = h.kinematics();
    return 0.5 * h.inertia_about_axis() * h.omega() * h.omega() + 220.0 * 9.81 * k.cog.z();
  };
  const double e0 = energy();
  std::vector<double> t{0.0}, power{0.0};
  const auto names = h.channels();
  std::size_t ip = 0;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].name == "pto_power") ip = i;
  ASSERT_GT(ip, 0u);
  drive(h, no_load, 0.0, 1e-3, 8000, [&](double tt) {
    t.push_back(tt);
    power.push_back(h.values()[ip]);
  });
  const double dissipated = e0 - energy();
  ASSERT_GT(dissipated, 0.1 * (e0 - 220.0 * 9.81 * -1.3));  // the damper took a real share
  EXPECT_NEAR(h.pto_energy() / dissipated, 1.0, 0.01);
  EXPECT_NEAR(series_integral(t, power) / h.pto_energy(), 1.0, 0.01);
}

TEST(HingeMotion, HugeDampingStaysStableAndNearlyFixed) {
  HingeSpec s;
  s.mass = body(220.0, Vector3d(1.4, 0, -1.3), 124.26);
  s.axis = Vector3d(0, -1, 0);
  s.pto.kind = PtoSpec::Kind::Linear;
  s.pto.damping = 1e9;
  s.pto.support = Vector3d(0, 0, 0.824);
  s.pto.arm_point = Vector3d(0.4, 0, -0.2);
  HingeMotion h(s);
  // a large oscillating "fluid" moment as well as gravity
  auto load = [](double t, const Kinematics&) {
    Load l;
    l.moment = Vector3d(0, 5e3 * std::sin(2 * t), 0);
    return l;
  };
  drive(h, load, 0.0, 1e-4, 50000);
  EXPECT_TRUE(std::isfinite(h.theta()));
  EXPECT_LT(std::abs(h.theta()), 1e-3);
}

TEST(HingeMotion, ElasticEndStopsBoundTheAngleAndKeepTheRate) {
  // no gravity: the arm turns at 3 rad/s between the stops and bounces off each; an elastic stop
  // (c = 0) of stiffness k returns it at the rate it came, after penetrating by ω sqrt(I/k)
  HingeSpec s;
  s.mass = body(5.0, Vector3d(0, 0, -1), 0.2);  // I = 5.2
  s.gravity.setZero();
  s.omega0 = 3.0;
  s.pto.kind = PtoSpec::Kind::Rotary;
  const double k = 5e4, overshoot = 3.0 * std::sqrt(5.2 / k);
  s.pto.end_stops = wec::pto::EndStops{{-0.2, 0.25}, k, 0.0};
  HingeMotion h(s);
  double lo = 0, hi = 0, rate_error = 0;
  int bounces = 0;
  double last = 3.0;
  drive(h, no_load, 0.0, 1e-3, 3000, [&](double) {
    lo = std::min(lo, h.theta());
    hi = std::max(hi, h.theta());
    if (h.theta() > -0.2 && h.theta() < 0.25) {
      rate_error = std::max(rate_error, std::abs(std::abs(h.omega()) - 3.0));
      if (h.omega() * last < 0) ++bounces;
      last = h.omega();
    }
  });
  std::printf("elastic stops: %d bounces, overshoot %.5f / %.5f rad, worst rate error %.2e\n",
              bounces, hi - 0.25, overshoot, rate_error);
  EXPECT_GE(bounces, 15);  // 3 s at 3 rad/s across 0.45 rad
  EXPECT_NEAR(hi - 0.25, overshoot, 0.02 * overshoot);
  EXPECT_NEAR(-0.2 - lo, overshoot, 0.02 * overshoot);
  EXPECT_LT(rate_error, 1e-3 * 3.0);
  for (const auto& [stops, why] :
       {std::pair{wec::pto::EndStops{{0.3, 0.1}, k, 0.0}, "min > max"},
        std::pair{wec::pto::EndStops{{-0.2, 0.25}, 0.0, 0.0}, "no stiffness"},
        std::pair{wec::pto::EndStops{{-0.2, 0.25}, k, -1.0}, "negative damping"}}) {
    auto bad = s;
    bad.pto.end_stops = stops;
    EXPECT_THROW(HingeMotion{bad}, MotionError) << why;
  }
}

TEST(HingeMotion, FluidMomentAboutTheAxisAndCheckpoint) {
  // a constant vertical force at 1 m downstream of the hinge lifts the body (axis -y)
  HingeSpec s;
  s.mass = body(1.0, Vector3d(1, 0, 0), 0.0 + 1e-3);
  s.axis = Vector3d(0, -1, 0);
  s.gravity.setZero();
  HingeMotion h(s);
  auto load = [](double, const Kinematics& k) {
    Load l;
    l.force = Vector3d(0, 0, 2.0);
    l.point = k.cog;  // applied at the CoG
    return l;
  };
  drive(h, load, 0.0, 1e-3, 10);
  EXPECT_NEAR(h.values()[3], 2.0, 1e-4);  // moment_fluid about the axis ≈ F·cosθ·1 m
  EXPECT_GT(h.theta(), 0.0);
  HingeMotion copy(s);
  copy.restore(h.state());
  drive(h, load, 0.01, 1e-3, 10);
  drive(copy, load, 0.01, 1e-3, 10);
  EXPECT_EQ(h.theta(), copy.theta());
  EXPECT_EQ(h.omega(), copy.omega());
}
