// Hard cases of issue 3 at CI resolutions: they must stay numerically stable (finite fields, no
// fluid particle through a tank wall, fluid density within ±3% of rho0 away from the impacts,
// the run completes). The huge-C hinge is in test_body_scenes.cpp.
//  - the wedge dropped from H_d = 0.10 m (cases/wedge_entry_hd010_2d.toml) at dp = 0.01 m, 0.1 s;
//  - the freely pitching 2D float in the extreme wave H = 0.68 m, T = 2.0 s
//    (cases/wavestar_free_extreme_2d.toml) at dp = 0.1 m, the paddle at x = 2.5 m (2 m up-wave
//    of the float), the tank ending at 12 m (damping zone 8.5-12 m), 1 ramp period, 9.5 s: past
//    the instant (t = 9.3 s) at which the wave unloaded the float most in a 14 s run.
//    The float does NOT leave the water in any set-up that fits CI (docs/VALIDATION.md, hard
//    cases: the fluid moment falls at best to 13% of its at-rest value at dp = 0.1 m, 16% at
//    dp = 0.05 m in a 2 m deep tank, 33% with T scaled by the 2D section's natural period): the 2D
//    section heaves nearly in phase with the wave, and at dp = 0.1 m the fluid still pushes on the
//    hull from 2h = 0.34 m away, close to the 0.4 m draught. The test checks stability, that the
//    float is thrown well off its rest pose (theta range > 0.3 rad) and that the wave unloads it to
//    under a quarter of its at-rest moment at some instant, not the emergence itself;
//  - the same float resting on an end stop 0.2 rad up, in the same wave: it leaves the water in
//    the troughs and slams back in at the crests (the emergence the free float does not reach).
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "common/input/parameter_dictionary.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;

namespace {

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// The scene text with its artificial viscosity (Monaghan, alpha) replaced by laminar viscosity
// (Lo & Shao 2002, nu = 1e-6 m^2/s, water's): the less dissipative setting issue 18 weighs for the
// calibration must keep these cases stable too.
std::string laminar(std::string text, const std::string& alpha) {
  replace(text, "model = \"monaghan1992\"\nalpha = " + alpha,
          "model = \"lo_shao2002\"\nnu = 1.0e-6");
  return text;
}

// Checks of every step: finite fields, fluid inside the tank (walls sit dp/2 outside its faces;
// the top is open), density within ±3% wherever `away(x, z)` says the fluid is away from impacts.
struct Health {
  double x_lo = 0.0, x_hi = 0.0, floor = 0.0;  // tank interior faces
  std::function<bool(double, double)> away;
  double worst_density = 0.0;  // max |rho/rho0 - 1| where away
  long long steps = 0;
  std::string failure;  // the first failed check, empty if none
  void operator()(const Simulation& sim) {
    ++steps;
    if (!failure.empty()) return;
    const Particles& p = sim.particles();
    const int dim = p.dim;
    for (std::size_t i = 0; i < p.size(); ++i) {
      bool finite = std::isfinite(p.density[i]);
      for (int d = 0; d < dim; ++d) finite = finite && std::isfinite(p.position[i * dim + d]);
      if (!finite) failure = fmt::format("particle {}: non-finite field at t = {}", i, sim.time());
      if (p.body[i] >= 0 || !failure.empty()) continue;
      const double x = p.position[i * dim], z = p.position[i * dim + dim - 1];
      if (!(x > x_lo && x < x_hi && z > floor))
        failure = fmt::format("fluid particle {} through a wall at ({}, {}), t = {}", i, x, z,
                              sim.time());
      if (away(x, z))
        worst_density = std::max(worst_density, std::abs(p.density[i] / 1000.0 - 1.0));
    }
  }
};

void wedge_dropped_from_ten_centimetres(bool laminar_viscosity) {
  st::SingleThread one;
  const std::string file = st::case_file("wedge_entry_hd010_2d.toml");
  std::string text = st::read_text(file);
  if (laminar_viscosity) text = laminar(text, "0.02");
  auto d = wec::input::Dictionary::from_string(text, file);
  d->set("domain.dp=0.01");
  d->set("time.end=0.1");
  Scene scene = build_scene(*d);
  Health health;
  health.x_lo = -0.5;
  health.x_hi = 0.5;
  health.floor = -1.0;
  // the impact: the jet and the wedge's wake within 0.2 m of its axis and of the surface
  health.away = [](double x, double z) { return std::abs(x) > 0.2 || z < -0.2; };
  const auto s = st::run(scene, 0.1, 0.001, std::ref(health));
  ASSERT_EQ(health.failure, "");
  EXPECT_NEAR(s.time.back(), 0.1, 1e-3);
  const auto z = s.column("wedge.position"), v = s.column("wedge.velocity");
  ::testing::Test::RecordProperty("max_density_deviation", std::to_string(health.worst_density));
  std::printf(
      "wedge H_d = 0.10: %lld steps, keel travel %.4f m, v %.3f -> %.3f m/s, "
      "max |rho/rho0 - 1| away from the impact %.4f\n",
      health.steps, z.back() - z.front(), v.front(), v.back(), health.worst_density);
  EXPECT_LT(health.worst_density, 0.03);
  EXPECT_LT(z.back() - z.front(), -0.03);  // it entered the water (knuckles at 0.029 m)
  EXPECT_GT(v.back(), v.front());          // and the water slowed it
}

}  // namespace

TEST(HardCases, WedgeDroppedFromTenCentimetresStaysStable) {
  wedge_dropped_from_ten_centimetres(false);
}

TEST(HardCases, WedgeDroppedFromTenCentimetresStaysStableWithLaminarViscosity) {
  wedge_dropped_from_ten_centimetres(true);
}

namespace {

constexpr double kExtremeWaveEnd = 9.5;  // s, the scenes' time.end

// cases/wavestar_free_extreme_2d.toml in the CI tank described at the top of this file.
std::shared_ptr<wec::input::Dictionary> extreme_wave_in_the_ci_tank(
    const std::string& extra, bool laminar_viscosity = false) {
  std::string text = st::read_text(st::case_file("wavestar_free_extreme_2d.toml"));
  if (laminar_viscosity) text = laminar(text, "0.01");
  replace(text, "lower = [-0.6, -3.0]", "lower = [1.9, -3.0]");  // tank
  replace(text, "upper = [16.0, 2.2]", "upper = [12.0, 2.2]");
  replace(text, "lower = [0.0, -3.0]", "lower = [2.5, -3.0]");  // fluid block
  replace(text, "upper = [16.0, 0.0]", "upper = [12.0, 0.0]");
  replace(text, "lower = [-0.2, -3.0]", "lower = [2.3, -3.0]");  // paddle
  replace(text, "upper = [0.0, 0.8]", "upper = [2.5, 0.8]");
  replace(text, "start = 11.0\nend = 16.0", "start = 8.5\nend = 12.0");  // damping zone
  replace(text, "theta0 = 0.0\n", "theta0 = 0.0\n" + extra);
  auto d =
      wec::input::Dictionary::from_string(text, st::case_file("wavestar_free_extreme_2d.toml"));
  d->set("domain.dp=0.1");
  d->set("bodies.paddle.prescribed.ramp_periods=1.0");
  d->set(fmt::format("time.end={}", kExtremeWaveEnd));
  return d;
}

Health extreme_wave_health() {
  Health health;
  health.x_lo = 1.9;
  health.x_hi = 12.0;
  health.floor = -3.0;
  // away from the float (slamming, green water), the paddle and the breaking crest region
  health.away = [](double x, double z) { return std::abs(x - 5.0) > 1.5 && x > 3.0 && z < -0.5; };
  return health;
}

// Runs the scene on one thread with the health checks at every step (the caller asserts
// health.failure is empty) and checks that it ran to its end.
st::Series run_extreme_wave(wec::input::Dictionary& d, Health& health) {
  st::SingleThread one;
  Scene scene = build_scene(d);
  health = extreme_wave_health();
  auto s = st::run(scene, kExtremeWaveEnd, 0.01, std::ref(health));
  EXPECT_NEAR(s.time.empty() ? 0.0 : s.time.back(), kExtremeWaveEnd, 1e-2);
  return s;
}

void float_in_the_extreme_wave(bool laminar_viscosity) {
  Health health;
  const auto s = run_extreme_wave(*extreme_wave_in_the_ci_tank("", laminar_viscosity), health);
  ASSERT_EQ(health.failure, "");
  const auto theta = s.column("float.theta"), m = s.column("float.moment_fluid");
  double th_min = 1e9, th_max = -1e9, m_min = 1e300;
  for (double v : theta) th_min = std::min(th_min, v), th_max = std::max(th_max, v);
  for (std::size_t i = 0; i < m.size(); ++i)
    if (s.time[i] > 2.0) m_min = std::min(m_min, m[i]);
  // buoyancy moment at rest (t = 0.5 s, before the first waves arrive)
  const double m_static = m.at(50);
  std::printf(
      "extreme wave 2D: %lld steps, theta in [%.3f, %.3f] rad, fluid moment min %.0f N m "
      "(at rest %.0f), max |rho/rho0 - 1| away from the float %.4f\n",
      health.steps, th_min, th_max, m_min, m_static, health.worst_density);
  EXPECT_LT(health.worst_density, 0.03);
  EXPECT_GT(th_max - th_min, 0.3);    // the extreme wave throws the float about
  EXPECT_LT(m_min, 0.25 * m_static);  // and unloads it (measured: 13% of the at-rest moment)
}

}  // namespace

TEST(HardCases, FloatInTheExtremeWaveStaysStableAndIsUnloaded2D) {
  float_in_the_extreme_wave(false);
}

TEST(HardCases, FloatInTheExtremeWaveStaysStableWithLaminarViscosity2D) {
  float_in_the_extreme_wave(true);
}

// The float on an end stop 0.2 rad above its still-water angle (the lower stop of the hinge, as a
// Wavestar float is held in storms): its draught at rest is ~0.08 m instead of 0.4 m, so the
// wave's troughs leave it fully out of the water and its crests slam it back in (measured: out of
// the water at 3.52-4.16 s and 5.74-5.88 s; at dp = 0.1 m the wave reaching the float is 0.41 m
// high, not 0.68 m, so not every trough clears it: since the float is filled at theta = 0 and
// turned to the stop, one spell of 0.52 s, then the slam; 0.48 s with the former inelastic clamp).
TEST(HardCases, FloatOnItsEndStopLeavesAndReentersTheExtremeWave2D) {
  // a stiff, critically damped stop (I about the hinge 1411 kg m^2/m without the fluid's added
  // inertia: k = 1e6 N m/rad lets its weight sink it a few mrad, c = 2 sqrt(k I))
  auto d = extreme_wave_in_the_ci_tank(
      "\n[bodies.pto]\nkind = \"none\"\nend_stops = [0.2, 1.0]\nend_stop_stiffness = 1e6\n"
      "end_stop_damping = 7.5e4\n");
  d->set("bodies.float.hinge.theta0=0.2");
  Health health;
  const auto s = run_extreme_wave(*d, health);
  ASSERT_EQ(health.failure, "");
  const auto theta = s.column("float.theta"), m = s.column("float.moment_fluid"),
             g = s.column("float.moment_gravity");
  // out of the water: no fluid moment (under 1% of the weight's); count the separate spells
  double out_time = 0.0, th_max = -1e9, m_max = 0.0, m_back = 0.0;
  int spells = 0;
  bool out_before = false;
  for (std::size_t i = 0; i < m.size(); ++i) {
    th_max = std::max(th_max, theta[i]);
    if (s.time[i] < 3.0) continue;
    m_max = std::max(m_max, m[i]);
    const bool out = std::abs(m[i]) < 0.01 * std::abs(g[i]);
    if (out) out_time += 0.01;
    if (out && !out_before) ++spells;
    if (spells > 0 && !out) m_back = std::max(m_back, m[i]);  // after it first left
    out_before = out;
  }
  const double m_rest = m.at(50);  // t = 0.5 s, before the waves arrive
  std::printf(
      "end stop, extreme wave 2D: out of the water %.2f s in %d spells after 3 s, theta max %.3f "
      "rad, fluid moment max %.0f N m (after it first left %.0f; at rest %.0f), max |rho/rho0 - "
      "1| away %.4f\n",
      out_time, spells, th_max, m_max, m_back, m_rest, health.worst_density);
  EXPECT_LT(health.worst_density, 0.03);
  EXPECT_GT(out_time, 0.3);  // it leaves the water ...
  EXPECT_GE(spells, 1);
  EXPECT_GT(m_back, 3.0 * m_rest);  // ... and a crest slams it back in
  EXPECT_GT(th_max, 0.2 + 0.005);   // and lift it off the stop
}
