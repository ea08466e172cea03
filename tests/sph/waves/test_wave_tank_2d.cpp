// CI test of the wave-tank criterion of issue 3 (h = 3 m, T = 2.8 s, H = 0.25 m) in the short tank
// of cases/wave_tank_ci_2d.toml (18 m, damping zone 8-18 m, 1 ramp period) at dp = 0.1 m, 17.5 s:
// 6 572 particles x 28 000 steps = 1.8e8 particle-steps, 60% of the validation test's
// (tests/validation/test_wave_tank_2d.cpp: the 26 m tank, 20 s). Wall times and results:
// docs/VALIDATION.md, section "Wave tank 2D". The windows follow from the group velocity
// c_g = 2.52 m/s (lambda = 11.4 m):
//  - heights and periods at the gauges before the float position (x = 0.53, 2, 3, 4 m) from the
//    end of the ramp plus the travel to the last gauge plus one period (t = 7.2 s) to the end: a
//    one-period ramp spreads the paddle's energy over a band of frequencies whose shorter waves
//    travel slower than c_g, and they spoil the first wave after the ramp at x = 4 m (-5.5%).
//    The window holds 3 waves at every gauge and the arrival of the wave reflected by the zone:
//    the local height is that of incident + reflected, which is what the 5% must hold for;
//  - reflection from the pair x = 2, 4 m over the last whole periods that start after the wave
//    reflected at the zone's start (x = 8 m) from the end of the ramp is back at the up-wave gauge,
//    t = T + (2*8 - 2)/c_g = 8.3 s: before that only the incident wave is at the gauges and the
//    separation would measure no reflection whatever the zone does. (The part that crosses the zone
//    and returns from the end wall is back at x = 2 m at 16.3 s, damped to about
//    exp(-max_rate * 10 m / (3 c_g)) = 0.5%.)
#include <gtest/gtest.h>

#include "common/input/parameter_dictionary.hpp"
#include "common/waves/wave_theory.hpp"
#include "tests/sph/scene_run.hpp"
#include "tests/sph/waves/wave_tank_criterion.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;
namespace wt = wec::sph::wavetest;

TEST(WaveTankShort2D, HeightPeriodAndReflectionAtTheGaugesBeforeTheFloat) {
  st::SingleThread one;
  const double end = 17.5, ramp_periods = 1.0, zone_start = 8.0, last_gauge = 4.0;
  auto d = wec::input::Dictionary::from_file(st::case_file("wave_tank_ci_2d.toml"));
  d->set("domain.dp=0.1");
  // the two numbers the windows below depend on, stated here rather than read back
  d->set("bodies.paddle.prescribed.ramp_periods=1.0");
  d->set("effects.damping_zone.start=8.0");
  Scene scene = build_scene(*d);
  const auto s = st::run(scene, end, 0.01);
  wt::TankCriterion c;
  const wec::waves::RegularWave wave{c.H, c.T, c.depth};
  const double cg = wave.group_velocity(), t_ramp = ramp_periods * c.T;
  c.gauges = {"eta_p1", "eta_2", "eta_3", "eta_4"};
  c.t_heights = t_ramp + last_gauge / cg + c.T;
  c.near = "eta_2";
  c.far = "eta_4";
  c.dx = 2.0;
  c.t_reflection = t_ramp + (2.0 * zone_start - 2.0) / cg;
  c.min_reflection_periods = 3;
  const double K_r = wt::check_wave_tank(s, c, end);
  RecordProperty("reflection_coefficient", std::to_string(K_r));
}
