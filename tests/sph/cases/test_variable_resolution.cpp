// Variable resolution ([[resolution.zones]], sph/core/resolution.hpp) on whole scenes: a zone
// that holds no particle changes nothing but round-off; still water across a zone's interfaces
// stays at rest and hydrostatic; the float's free decay with a fine zone around it has the period
// and damping of the uniform fine run; mass is conserved exactly; bodies in a zone are made at its
// spacing; runs resume and thread exactly; bad zones are refused before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/input/parameter_dictionary.hpp"
#include "sph/scene/float_device.hpp"
#include "tests/sph/cases/dam_break_reference.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace input = wec::input;

namespace {

// A scene text named as if in cases/ (a float's device file is found there), its device files
// written in (as `wec run` does), so that `--set bodies.float.device.KEY=...` reaches them.
Scene scene_from(const std::string& text, const std::vector<std::string>& sets = {}) {
  const std::string name = scenetest::case_file("scene.toml");
  auto d = input::Dictionary::from_string(with_device_files_inline(text, name), name);
  for (const auto& s : sets) d->set(s);
  return build_scene(*d);
}

std::string zone(const std::string& lower, const std::string& upper, double dp) {
  return fmt::format("\n[[resolution.zones]]\nlower = {}\nupper = {}\ndp = {}\n", lower, upper, dp);
}

std::string with_mass_probe(const std::string& text) {
  return text + "\n[[probes]]\nkind = \"mass\"\n";
}

double max_fluid_speed(const Simulation& sim) {
  const auto& p = sim.particles();
  const int dim = p.dim;
  double v2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    double s = 0.0;
    for (int d = 0; d < dim; ++d) s += p.velocity[i * dim + d] * p.velocity[i * dim + d];
    v2 = std::max(v2, s);
  }
  return std::sqrt(v2);
}

std::size_t count_level(const Simulation& sim, int level, bool fluid) {
  const auto& p = sim.particles();
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) n += p.level[i] == level && p.is_fluid(i) == fluid;
  return n;
}

}  // namespace

// A zone where there is no fluid and no body leaves every particle at level 0 but runs the
// variable-resolution loop (per-particle h and m, its own list and cells): the same run to
// round-off.
TEST(VariableResolution, AnEmptyZoneGivesTheUniformRun) {
  scenetest::SingleThread one_thread;
  const std::string text = scenetest::read_text(scenetest::case_file("still_water_2d.toml"));
  const std::vector<std::string> sets{"domain.dp=0.02", "time.end=0.3"};
  Scene uniform = scene_from(text, sets);
  Scene zoned = scene_from(text + zone("[0.0, 0.38]", "[0.6, 0.45]", 0.01), sets);
  ASSERT_EQ(zoned.simulation->settings().levels, 2);
  ASSERT_EQ(count_level(*zoned.simulation, 1, true) + count_level(*zoned.simulation, 1, false), 0u);
  const auto a = scenetest::run(uniform, 0.3, 0.01), b = scenetest::run(zoned, 0.3, 0.01);
  for (const std::string ch : {"p_bottom", "p_mid", "kinetic_energy", "potential_energy"}) {
    SCOPED_TRACE(ch);
    const double scale = std::max(std::abs(a.column(ch).back()), 1e-300);
    double gap = 0.0;
    for (std::size_t k = 0; k < a.rows.size(); ++k)
      gap = std::max(gap, std::abs(a.column(ch)[k] - b.column(ch)[k]));
    EXPECT_LT(gap, 1e-9 * scale);
  }
}

namespace {

// Particle shifting as a scene declares it (sph/core/particle_shifting.hpp).
const std::string kShifting = "\n[effects.shifting]\nmodel = \"skillen2013\"\n";

// Still water with a fine zone inside the water (interfaces on three sides, the surface in it),
// dp 0.02 / 0.01 m, run for t_end: the pressures at 0.2 m depth on the coarse and the fine side
// (means over the last 0.2 s, relative to rho g d), the largest fluid speed over the second half
// (relative to sqrt(g H)), the mass, no particle out of the tank, and the share of the fine
// particles that left the zone.
struct StillWaterAcrossAZone {
  double p_coarse = 0.0, p_fine = 0.0, vmax_late = 0.0;
  double mass_change = 0.0, drift_start = 0.0, drift_end = 0.0;
  std::size_t worst_outside = 0;
};
StillWaterAcrossAZone still_water_across_a_zone(double t_end, const std::string& effects = "") {
  const double g = 9.81, H = 0.3, rho0 = 1000.0;
  std::string text = scenetest::read_text(scenetest::case_file("still_water_2d.toml")) + effects;
  text += "\n[[probes]]\nkind = \"pressure\"\nname = \"p_coarse\"\nposition = [0.1, 0.1]\n";
  text += "\n[[probes]]\nkind = \"pressure\"\nname = \"p_fine\"\nposition = [0.3, 0.1]\n";
  Scene scene = scene_from(with_mass_probe(text) + zone("[0.2, 0.06]", "[0.4, 0.4]", 0.01),
                           {"domain.dp=0.02"});
  const Simulation& sim = *scene.simulation;
  EXPECT_GT(count_level(sim, 1, true), 400u);
  EXPECT_GT(count_level(sim, 0, true), 200u);
  StillWaterAcrossAZone r;
  auto series = scenetest::run(scene, t_end, 0.01, [&](const Simulation& s) {
    r.worst_outside = std::max(r.worst_outside, scenetest::fluid_outside_tank(scene, 0.0, false));
    if (s.time() > 0.5 * t_end) r.vmax_late = std::max(r.vmax_late, max_fluid_speed(s));
  });
  auto late_mean = [&](const std::string& channel) {
    const auto p = series.column(channel);
    double mean = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (series.time[k] >= t_end - 0.2) mean += p[k], ++count;
    return mean / count;
  };
  const double expected = rho0 * g * (H - 0.1);
  r.p_coarse = late_mean("p_coarse") / expected - 1.0;
  r.p_fine = late_mean("p_fine") / expected - 1.0;
  r.vmax_late /= std::sqrt(g * H);
  const auto mass = series.column("fluid_mass");
  const auto drift = series.column("level1_outside_zones");
  r.mass_change = mass.back() - mass.front();
  r.drift_start = drift.front();
  r.drift_end = drift.back();
  std::printf(
      "still water across a zone%s over %.1f s: p coarse %+.2f%%, p fine %+.2f%% of rho g d; max "
      "|v| over the second half %.2f%% of sqrt(gH); mass change %.2g; level-1 particles outside "
      "the zone %.2f%%\n",
      effects.empty() ? "" : " with shifting", t_end, 100 * r.p_coarse, 100 * r.p_fine,
      100 * r.vmax_late, r.mass_change, 100 * r.drift_end);
  return r;
}

}  // namespace

// Without shifting: the pressure is hydrostatic on both sides within 2%, no particle leaves the
// tank, the mass is the initial one exactly, and the interface noise stays below 4% of sqrt(g H)
// over the second second. Measured over 10 s (`wec run` of the same scene): the largest speed
// is 1.2% of sqrt(g H) at 10 s and up to 1.6% over the last 5 s (the target is 1%:
// missed), against 0.12% in the uniform dp 0.01 m tank (docs/SCENES.md); with shifting, the next
// test.
TEST(VariableResolution, StillWaterStaysAtRestAcrossTheInterfaces2D) {
  scenetest::SingleThread one_thread;
  const auto r = still_water_across_a_zone(2.0);
  EXPECT_NEAR(r.p_coarse, 0.0, 0.02);
  EXPECT_NEAR(r.p_fine, 0.0, 0.02);
  EXPECT_LT(r.vmax_late, 0.04);
  EXPECT_EQ(r.worst_outside, 0u);
  EXPECT_EQ(r.mass_change, 0.0);
  EXPECT_EQ(r.drift_start, 0.0);
  EXPECT_LT(r.drift_end, 0.05);
}

// With particle shifting (skillen2013, A = 2): over the same 2 s the largest speed over the second
// second falls from 2.45% (the test above) to 1.69% of sqrt(g H) and no fine particle leaves the
// zone (0.42% without); the pressures stay hydrostatic within 2%, the mass exact (shifting moves
// particles, it makes none), no particle leaves the tank. It does not last: over 10 s (`wec run`,
// docs/VALIDATION.md) the largest speed over the last 5 s is 1.52% of sqrt(g H) against 1.61%
// without, and 12% of the fine particles leave the zone against 17.5%.
TEST(VariableResolution, ShiftingKeepsStillWaterAtRestAcrossTheInterfaces2D) {
  scenetest::SingleThread one_thread;
  const auto r = still_water_across_a_zone(2.0, kShifting);
  EXPECT_NEAR(r.p_coarse, 0.0, 0.02);
  EXPECT_NEAR(r.p_fine, 0.0, 0.02);
  EXPECT_LT(r.vmax_late, 0.02);
  EXPECT_LT(r.drift_end, 0.002);
  EXPECT_EQ(r.worst_outside, 0u);
  EXPECT_EQ(r.mass_change, 0.0);
}

// The float's free decay (2D section) with a zone of dp 0.05 m around the float and its arm,
// dp 0.1 m elsewhere, against the uniform dp 0.05 m run: damped period within 1.5% and damping
// ratio within 5% over the first swing and return (three extrema; later the closed tank's
// reflections take over), and theta(t) nearer the fine run than the uniform dp 0.1 m run is, by
// 2x at least (measured: 1.3% against 5.5% of the range). The float is made at the zone's
// spacing. With h jumping at the zone's edge (transition 0) theta was 11.5% off.
TEST(VariableResolution, FloatDecayWithAFineZoneIsTheUniformFineOne2D) {
  scenetest::SingleThread one_thread;
  const std::string text = scenetest::read_text(scenetest::case_file("wavestar_decay_2d.toml"));
  const double t_end = 4.2;
  Scene coarse = scene_from(text, {"domain.dp=0.1"});
  Scene fine = scene_from(text, {"domain.dp=0.05"});
  Scene zoned = scene_from(text + zone("[3.0, -1.5]", "[7.0, 2.0]", 0.05), {"domain.dp=0.1"});
  const Simulation& z = *zoned.simulation;
  ASSERT_EQ(z.settings().levels, 2);
  // every particle of the float is at level 1
  const auto& p = z.particles();
  std::size_t float_particles = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] == 1) {
      EXPECT_EQ(p.level[i], 1);
      ++float_particles;
    }
  EXPECT_GT(float_particles, 100u);
  std::printf("float decay: uniform fine %zu particles, with the zone %zu (%zu fine fluid)\n",
              fine.simulation->particles().size(), z.particles().size(), count_level(z, 1, true));
  const auto a = scenetest::run(fine, t_end, 0.01), b = scenetest::run(zoned, t_end, 0.01),
             c = scenetest::run(coarse, t_end, 0.01);
  const scenetest::Decay da = scenetest::decay_of(a.time, a.column("float.theta"), 2),
                         db = scenetest::decay_of(b.time, b.column("float.theta"), 2);
  const double gap_zone = scenetest::relative_gap(a.column("float.theta"), b.column("float.theta"));
  const double gap_coarse =
      scenetest::relative_gap(a.column("float.theta"), c.column("float.theta"));
  std::printf(
      "float decay: uniform dp 0.05 T_d %.4f s zeta %.4f; zone dp 0.05 in 0.1 T_d %.4f s (%+.2f%%) "
      "zeta %.4f (%+.2f%%); theta gap to the fine run %.2f%% of its range (uniform dp 0.1: "
      "%.2f%%)\n",
      da.period, da.zeta, db.period, 100 * (db.period / da.period - 1), db.zeta,
      100 * (db.zeta / da.zeta - 1), 100 * gap_zone, 100 * gap_coarse);
  ASSERT_GT(da.period, 1.0);
  EXPECT_NEAR(db.period / da.period, 1.0, 0.015);
  EXPECT_NEAR(db.zeta / da.zeta, 1.0, 0.05);
  EXPECT_LT(gap_zone, 0.5 * gap_coarse);
}

// Checkpoint and resume with zones: the resumed run repeats the uninterrupted one exactly.
// With particle shifting too (stateless: the checkpoint holds nothing more).
TEST(VariableResolution, ResumedRunRepeatsTheUninterruptedOne) {
  scenetest::SingleThread one_thread;
  for (const std::string effects : {"", kShifting.c_str()}) {
    SCOPED_TRACE(effects);
    const std::string text = scenetest::read_text(scenetest::case_file("still_water_2d.toml")) +
                             effects + zone("[0.2, 0.06]", "[0.4, 0.4]", 0.01);
    const auto [a, b] = scenetest::uninterrupted_and_resumed(
        [&] { return scene_from(text, {"domain.dp=0.02"}); }, 40);
    EXPECT_EQ(a.simulation->particles().position, b.simulation->particles().position);
    EXPECT_EQ(a.simulation->particles().density, b.simulation->particles().density);
    EXPECT_EQ(a.simulation->particles().level, b.simulation->particles().level);
  }
}

// 3D half float with a fine zone around it: 1 and 2 threads step bit-identically (the variable
// list, the images with their masses, the per-body load masses), without and with particle
// shifting (its sums over the list and the images).
TEST(VariableResolution, HalfFloatWithAZoneIsBitIdenticalOnOneAndTwoThreads) {
  for (const std::string effects : {"", kShifting.c_str()}) {
    SCOPED_TRACE(effects);
    const std::string text =
        scenetest::read_text(scenetest::case_file("wavestar_decay_half_3d.toml")) + effects +
        zone("[3.0, 0.0, -1.0]", "[6.0, 1.0, 2.0]", 0.1);
    auto make = [&] {
      Scene s = scene_from(text, {"domain.dp=0.2"});
      EXPECT_GT(count_level(*s.simulation, 1, true), 1000u);
      // the float (given whole, its half kept) lies in the zone and its mirror: made at 0.1 m
      const auto& p = s.simulation->particles();
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.body[i] == 1) {
          EXPECT_EQ(p.level[i], 1) << "float particle " << i;
        }
      return s;
    };
    const auto one = scenetest::state_after(make, 20, 1), two = scenetest::state_after(make, 20, 2);
    scenetest::expect_bit_identical(one, two, {"position", "velocity", "density", "body.float"});
  }
}

// Zones that are not a halving of dp, not nested in the level above, or with mDBC are refused
// with the key that is wrong.
TEST(VariableResolution, RefusesZonesItCannotRun) {
  const std::string text = scenetest::read_text(scenetest::case_file("still_water_2d.toml"));
  auto refusal = [&](const std::string& extra, const std::vector<std::string>& sets = {}) {
    try {
      scene_from(text + extra, sets);
    } catch (const input::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal(zone("[0.2, 0.06]", "[0.4, 0.2]", 0.004)).find("halved"), std::string::npos);
  EXPECT_NE(refusal(zone("[0.2, 0.06]", "[0.4, 0.2]", 0.0025)).find("inside a zone of dp 0.005"),
            std::string::npos);
  EXPECT_NE(refusal(zone("[0.2, 0.06]", "[0.4, 0.2]", 0.005), {"domain.boundary=mdbc"}).find("dbc"),
            std::string::npos);
  EXPECT_NE(refusal(zone("[0.2, 0.06]", "[0.1, 0.2]", 0.005)).find("above 'lower'"),
            std::string::npos);
  EXPECT_EQ(refusal(zone("[0.2, 0.06]", "[0.4, 0.2]", 0.005) +
                    zone("[0.25, 0.1]", "[0.3, 0.15]", 0.0025)),
            "accepted");
}

// Slamming is where a fine zone pays most: the Zhao wedge drop at 0.02 m with a 0.01 m zone
// around the keel has the uniform 0.01 m run's force to 7.5 ms after contact (the validation
// test `VariableResolutionWedge` does 0.01 / 0.005 m to 10 ms) at under half its particles.
TEST(VariableResolution, WedgeDropWithAKeelZoneHasTheUniformFineForce) {
  scenetest::SingleThread one;
  const std::vector<double> ms{2.5, 5.0, 7.5};
  const auto c = scenetest::wedge_with_a_keel_zone(0.01, 7.6, ms);
  scenetest::expect_zone_force_is_uniform(c, ms, 0.02);
  EXPECT_LT(c.zoned_particles, c.uniform_particles / 2);
}

// A dam break whose column is half fine, half coarse: the zone (a = 30 dp) holds the column's
// front half and the floor ahead of it, the back half is at a = 15 dp. The levels are Lagrangian
// (resolution.hpp), so the coarse water falls onto and pushes the fine water for the whole surge.
// The front Z = x/a over T = t sqrt(2g/a) in [1, 3] stays within 2% of the uniform a = 30 dp run
// (measured -0.96% at worst; the uniform a = 15 dp run is -6.0%), the fluid's mass is exact and
// no particle leaves the tank. A zone that ends at the column's front face instead grades the
// smoothing length of the very particles that form the front to the coarse one (the last 3 coarse
// h before a zone's face, graded_smoothing_length): -4.5%, hardly better than all coarse.
TEST(VariableResolution, DamBreakFrontAcrossTheLevelsIsTheUniformFineOne2D) {
  scenetest::SingleThread one_thread;
  constexpr double a = 0.05715, g = 9.81, fine_dp = a / 30;
  const double t_end = 3.2 / std::sqrt(2.0 * g / a);
  const std::string text =
      with_mass_probe(scenetest::read_text(scenetest::case_file("dam_break_2d.toml")));
  Scene fine = scene_from(text, {fmt::format("domain.dp={}", fine_dp)});
  Scene coarse = scene_from(text, {fmt::format("domain.dp={}", 2.0 * fine_dp)});
  // the zone runs to the tank's far wall and lid, so its only face is the column's middle
  Scene zoned = scene_from(text + zone(fmt::format("[{}, 0.0]", 0.5 * a),
                                       fmt::format("[{}, {}]", 5.0 * a, 4.0 * a), fine_dp),
                           {fmt::format("domain.dp={}", 2.0 * fine_dp)});
  ASSERT_EQ(zoned.simulation->settings().levels, 2);
  const std::size_t fine_fluid = count_level(*zoned.simulation, 1, true);
  EXPECT_GT(fine_fluid, 0u);
  EXPECT_GT(count_level(*zoned.simulation, 0, true), 0u);
  std::size_t outside = 0;
  const auto a_run = scenetest::run(fine, t_end, 0.002);
  const auto b_run = scenetest::run(zoned, t_end, 0.002, [&](const Simulation&) {
    outside = std::max(outside, scenetest::fluid_outside_tank(zoned, 0.0));
  });
  const auto c_run = scenetest::run(coarse, t_end, 0.002);
  const double T_of_t = std::sqrt(2.0 * g / a);
  std::vector<double> Ta, Tb, Tc;
  for (double t : a_run.time) Ta.push_back(t * T_of_t);
  for (double t : b_run.time) Tb.push_back(t * T_of_t);
  for (double t : c_run.time) Tc.push_back(t * T_of_t);
  const auto za = a_run.column("front_x"), zb = b_run.column("front_x"),
             zc = c_run.column("front_x");
  double worst = 0.0, worst_coarse = 0.0;
  for (double T = 1.0; T <= 3.0 + 1e-9; T += 0.1) {
    const double ref = scenetest::interpolate(Ta, za, T);
    const double dev = scenetest::interpolate(Tb, zb, T) / ref - 1.0,
                 dev_c = scenetest::interpolate(Tc, zc, T) / ref - 1.0;
    worst = std::abs(dev) > std::abs(worst) ? dev : worst;
    worst_coarse = std::abs(dev_c) > std::abs(worst_coarse) ? dev_c : worst_coarse;
  }
  const auto mass = b_run.column("fluid_mass");
  std::printf(
      "dam break: uniform a = 30 dp %zu particles; front half fine (a = 30 dp), back half a = 15 "
      "dp: %zu particles (%zu fine fluid); worst front deviation from the uniform fine run over "
      "1 <= T <= 3 %+.2f%% (uniform a = 15 dp: %+.2f%%); mass change %.2g of %.6g kg\n",
      fine.simulation->particles().size(), zoned.simulation->particles().size(), fine_fluid,
      100 * worst, 100 * worst_coarse, mass.back() - mass.front(), mass.front());
  EXPECT_LE(std::abs(worst), 0.02);
  EXPECT_LT(std::abs(worst), 0.5 * std::abs(worst_coarse));
  EXPECT_LE(std::abs(mass.back() - mass.front()), 1e-9 * mass.front());
  EXPECT_EQ(outside, 0u);
}
