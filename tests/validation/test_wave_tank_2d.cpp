// Validation (ctest -L validation): the 2D wave tank (h = 3 m, T = 2.8 s, H = 0.25 m) lengthened to
// 26 m with a one-wavelength damping zone (cases/wave_tank_long_2d.toml; the seed's 16 m tank with
// its 5 m zone reflects 8%, docs/VALIDATION.md) at dp = 0.1 m, 20 s. After the ramp (2 periods)
// and the travel to the last gauge (t >= 8 s), every wave at the gauges before the float position
// (x = 0.53, 2, 3, 4 m) has its height within 5% of H over at least 3 periods, their mean period
// is within 1% of T, and the two-gauge (x = 2, 4 m) reflection coefficient over the last 3 whole
// periods (t > 11.4 s, when the front of the first waves, travelling at c_g = 2.52 m/s from t = 0,
// is back from the zone's start at x = 4 m) is below 10%. In this tank the reflection of the
// full-height waves (after the ramp) is back at x = 2 m only at t = 5.6 + 30 / c_g = 17.5 s, so
// the window holds mostly the reflection of the ramp; the CI test in the short tank
// (tests/sph/waves/test_wave_tank_2d.cpp) measures it with the full reflected wave present.
// Criterion code shared with it: tests/sph/waves/wave_tank_criterion.hpp.
// Why not CI: 9 300 particles x 32 000 steps = 3e8 particle-steps, 1171 s wall on the shared
// 2-core machine (load ~6; several minutes on an idle core). Measured results: docs/VALIDATION.md.
#include <gtest/gtest.h>

#include "common/input/parameter_dictionary.hpp"
#include "tests/sph/scene_run.hpp"
#include "tests/sph/waves/wave_tank_criterion.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;
namespace wt = wec::sph::wavetest;

TEST(WaveTank2D, HeightPeriodAndReflectionAtTheGaugesBeforeTheFloat) {
  st::SingleThread one;
  const double end = 20.0;
  auto d = wec::input::Dictionary::from_file(st::case_file("wave_tank_long_2d.toml"));
  d->set("domain.dp=0.1");
  Scene scene = build_scene(*d);
  const auto s = st::run(scene, end, 0.01);
  wt::TankCriterion c;
  c.gauges = {"eta_p1", "eta_2", "eta_3", "eta_4"};
  c.t_heights = 8.0;
  c.near = "eta_2";
  c.far = "eta_4";
  c.dx = 2.0;
  c.t_reflection = 11.4;
  c.min_reflection_periods = 3;
  wt::check_wave_tank(s, c, end);
}
