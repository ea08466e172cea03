// The symmetry plane ([domain] symmetry = "y", sph/core/mirror_halo.hpp) on whole scenes: the half
// tank gives the whole tank's series (a body cut by the plane reports the whole body's motion and
// loads), and scenes that are not symmetric are refused before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/input/parameter_dictionary.hpp"
#include "sph/scene/float_device.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace input = wec::input;

namespace {

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// A scene text named as if in cases/ (a float's device file is found there), its device files
// written in (as `wec run` does), so that `--set bodies.float.device.KEY=...` reaches them.
Scene scene_from(const std::string& text, const std::vector<std::string>& sets = {}) {
  const std::string name = scenetest::case_file("scene.toml");
  auto d = input::Dictionary::from_string(with_device_files_inline(text, name), name);
  for (const auto& s : sets) d->set(s);
  return build_scene(*d);
}

// The half tank of a scene symmetric about y = y_mid: its lower y (tank and fluid) moved to
// the plane, which the scene then declares.
std::string half_of(const std::string& whole, const std::string& lower_y,
                    const std::string& plane_y) {
  std::string half = replace_all(whole, ", " + lower_y + ", ", ", " + plane_y + ", ");
  return replace_all(half, "[domain]\n", "[domain]\nsymmetry = \"y\"\n");
}

}  // namespace

// The 3D dam break between two side walls is symmetric about the tank's middle plane: the half
// with the plane follows the whole (front, energies) and keeps its fluid in the tank.
TEST(SymmetryPlane, HalfDamBreakFollowsTheWhole) {
  scenetest::SingleThread one_thread;
  const double a = 0.05715, dp = a / 8.0, t_end = 0.06;
  // with a gauge and a pressure probe on the plane (they must see the mirror images too)
  const std::string whole = replace_all(
      scenetest::read_text(scenetest::case_file("dam_break_3d.toml")),
      "[[probes]]\nkind = \"front\"",
      "[[probes]]\nkind = \"surface_elevation\"\nname = \"eta\"\nposition = [0.04, 0.028575]\n\n"
      "[[probes]]\nkind = \"pressure\"\nname = \"p_column\"\nposition = [0.03, 0.028575, 0.02]\n\n"
      "[[probes]]\nkind = \"front\"");
  // the tank is y in [0, a]: the plane at a/2
  const std::string half =
      replace_all(replace_all(whole, "lower = [0.0, 0.0, 0.0]", "lower = [0.0, 0.028575, 0.0]"),
                  "[domain]\n", "[domain]\nsymmetry = \"y\"\n");
  // dp to the last digit: the tank must hold a whole number of spacings either side of the plane
  const std::string set = fmt::format("domain.dp={:.17g}", dp);
  Scene w = scene_from(whole, {set}), h = scene_from(half, {set});
  EXPECT_EQ(2 * h.simulation->fluid_count(), w.simulation->fluid_count());
  std::size_t outside = 0;
  const auto rw = scenetest::run(w, t_end, 0.005);
  const auto rh = scenetest::run(h, t_end, 0.005, [&](const Simulation&) {
    outside = std::max(outside, scenetest::fluid_outside_tank(h, 0.0));
  });
  EXPECT_EQ(outside, 0u);
  ASSERT_EQ(rw.rows.size(), rh.rows.size());
  const double front = scenetest::relative_gap(rw.column("front_x"), rh.column("front_x"));
  const double kinetic =
      scenetest::relative_gap(rw.column("kinetic_energy"), rh.column("kinetic_energy"));
  const double potential =
      scenetest::relative_gap(rw.column("potential_energy"), rh.column("potential_energy"));
  const double eta = scenetest::relative_gap(rw.column("eta"), rh.column("eta"));
  const double pressure =
      scenetest::relative_gap(rw.column("p_column.fluid"), rh.column("p_column.fluid"));
  std::printf("half vs whole gauge on the plane: elevation %.2e, pressure %.2e of range\n", eta,
              pressure);
  EXPECT_LT(eta, 1e-8);
  EXPECT_LT(pressure, 1e-8);
  std::printf("half vs whole dam break: front %.2e, kinetic %.2e, potential %.2e of range\n", front,
              kinetic, potential);
  // the half run is the whole run to round-off (the issue asks 1% of each range)
  EXPECT_LT(front, 1e-8);
  EXPECT_LT(kinetic, 1e-8);
  EXPECT_LT(potential, 1e-8);
  EXPECT_GT(rh.column("front_x").back(), 1.3 * a);  // the column collapsed
}

// The 3D float released from 0.1 rad with a PTO damper, at dp = 0.2 m: the shipped half tank
// (cases/wavestar_decay_half_3d.toml) reports the whole tank's (cases/wavestar_decay_3d.toml)
// pitch, fluid moment and PTO power.
TEST(SymmetryPlane, HalfFloatDecayFollowsTheWhole) {
  scenetest::SingleThread one_thread;
  auto with_pto = [](const std::string& file) {
    return replace_all(scenetest::read_text(scenetest::case_file(file)),
                       "[effects.density_diffusion]",
                       "[bodies.pto]\nkind = \"linear\"\nC = 2.0e4\n\n[effects.density_diffusion]");
  };
  const std::string whole = with_pto("wavestar_decay_3d.toml");
  const std::string half = with_pto("wavestar_decay_half_3d.toml");
  const std::vector<std::string> sets{"domain.dp=0.2", "time.end=0.8"};
  Scene w = scene_from(whole, sets), h = scene_from(half, sets);
  EXPECT_EQ(2 * h.simulation->fluid_count(), w.simulation->fluid_count());
  const auto rw = scenetest::run(w, 0.8, 0.02);
  const auto rh = scenetest::run(h, 0.8, 0.02);
  ASSERT_EQ(rw.rows.size(), rh.rows.size());
  const auto theta = rw.column("float.theta");
  EXPECT_LT(*std::min_element(theta.begin(), theta.end()), 0.05);  // it swung down
  for (const char* c : {"float.theta", "float.moment_fluid", "float.pto_power"}) {
    const double gap = scenetest::relative_gap(rw.column(c), rh.column(c));
    std::printf("half vs whole float decay: %s within %.2e of its range\n", c, gap);
    EXPECT_LT(gap, 1e-8) << c;  // round-off (the issue asks 1% of the range)
  }
  // the whole body's load: no y force, no roll or yaw moment
  for (const char* c : {"float.force_fluid_y", "float.moment_fluid_x", "float.moment_fluid_z"})
    for (double v : rh.column(c)) EXPECT_EQ(v, 0.0) << c;
}

// The calibration's empty wave tank (relaxation-zone wave maker, damping zone): the half tank
// makes the whole tank's wave, at gauges on the plane and off it.
TEST(SymmetryPlane, HalfWaveTankFollowsTheWhole) {
  scenetest::SingleThread one_thread;
  const std::string whole = replace_all(
      scenetest::read_text(scenetest::case_file("wave_tank_relax_3d.toml")),
      "[[probes]]\nkind = \"density\"",
      "[[probes]]\nkind = \"surface_elevation\"\nname = \"eta_x1\"\nposition = [1.0, 0.5]\n\n"
      "[[probes]]\nkind = \"density\"");
  const std::string half = half_of(whole, "-2.0", "0.0");
  const std::vector<std::string> sets{"domain.dp=0.25"};
  Scene w = scene_from(whole, sets), h = scene_from(half, sets);
  const auto rw = scenetest::run(w, 1.0, 0.02);
  const auto rh = scenetest::run(h, 1.0, 0.02);
  ASSERT_EQ(rw.rows.size(), rh.rows.size());
  const auto made = rw.column("eta_x1");
  const double range =
      *std::max_element(made.begin(), made.end()) - *std::min_element(made.begin(), made.end());
  EXPECT_GT(range, 0.005);  // the zone made a wave (ramping up: 8.6 mm at dp 0.25)
  for (const char* c : {"eta_x1", "eta_x4", "eta_x5", "eta_p5"}) {
    const auto a = rw.column(c), b = rh.column(c);
    double gap = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) gap = std::max(gap, std::abs(a[k] - b[k]));
    std::printf("half vs whole wave tank: %s within %.2e of the made wave's range\n", c,
                gap / range);
    EXPECT_LT(gap / range, 1e-8) << c;
  }
}

TEST(SymmetryPlane, RefusesScenesThatAreNotSymmetric) {
  const std::string whole = scenetest::read_text(scenetest::case_file("wavestar_decay_3d.toml"));
  const std::string half = half_of(whole, "-2.0", "0.0");
  auto refused = [&](const std::string& text, const std::vector<std::string>& sets,
                     const std::string& says) {
    try {
      scene_from(text, sets);
      ADD_FAILURE() << "accepted; expected a refusal saying '" << says << "'";
    } catch (const input::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  const std::vector<std::string> coarse{"domain.dp=0.2"};
  // the float off the plane: its particles below it are not the mirrors of those above
  refused(half, {"domain.dp=0.2", "bodies.float.device.sphere_centre=[5.0, 0.1, 0.1]"},
          "not symmetric");
  // a hinge axis across the plane, a CoG off it
  refused(half, {"domain.dp=0.2", "bodies.float.hinge.axis=[1.0, 0.0, 0.0]"}, "along y");
  refused(half, {"domain.dp=0.2", "bodies.float.device.cog=[4.802, 0.3, 0.394]"}, "symmetry plane");
  // particles on the plane (a lattice whose points lie on it)
  // (the float moved onto the plane y = 0.1 m, where the dp/2-centred lattice has points)
  refused(half_of(whole, "-2.0", "0.1"),
          {"domain.dp=0.2", "bodies.float.device.sphere_centre=[5.0, 0.1, 0.1]",
           "bodies.float.device.hinge=[3.402, 0.1, 1.694]",
           "bodies.float.device.cog=[4.802, 0.1, 0.394]"},
          "a particle of the body lies on the symmetry plane");
  // not in 2D, not with mDBC
  const std::string dam2 = scenetest::read_text(scenetest::case_file("dam_break_2d.toml"));
  refused(replace_all(dam2, "[domain]\n", "[domain]\nsymmetry = \"y\"\n"), {}, "dim = 3");
  refused(half, {"domain.dp=0.2", "domain.boundary=mdbc"}, "dbc");
}

// A checkpoint of a half-tank run resumes bit-identically (the images are rebuilt from the
// saved list positions).
TEST(SymmetryPlane, ResumedHalfRunRepeatsTheUninterruptedOne) {
  scenetest::SingleThread one_thread;
  const std::string whole = scenetest::read_text(scenetest::case_file("dam_break_3d.toml"));
  const std::string half =
      replace_all(replace_all(whole, "lower = [0.0, 0.0, 0.0]", "lower = [0.0, 0.028575, 0.0]"),
                  "[domain]\n", "[domain]\nsymmetry = \"y\"\n");
  const std::vector<std::string> sets{fmt::format("domain.dp={:.17g}", 0.05715 / 8.0)};
  const auto [a, b] =
      scenetest::uninterrupted_and_resumed([&] { return scene_from(half, sets); }, 30);
  EXPECT_EQ(a.simulation->particles().position, b.simulation->particles().position);
  EXPECT_EQ(a.simulation->particles().density, b.simulation->particles().density);
}

// Thread independence in 3D with the plane and a moving body (the parallel cell sort, list
// offsets, images and load list): the half float decay steps bit-identically on 1 and 2 threads.
TEST(SymmetryPlane, HalfFloatIsBitIdenticalOnOneAndTwoThreads) {
  auto make = [] {
    return wec::sph::load_scene(scenetest::case_file("wavestar_decay_half_3d.toml"),
                                {"domain.dp=0.2"});
  };
  scenetest::expect_bit_identical(scenetest::state_after(make, 25, 1),
                                  scenetest::state_after(make, 25, 2),
                                  {"position", "velocity", "density", "body.float"});
}
