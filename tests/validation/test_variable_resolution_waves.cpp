// A regular wave (2D, H 0.25 m, T 2.8 s, h 3 m; cases/wave_tank_ci_2d.toml) passing from water at
// dp 0.1 m into a zone of dp 0.05 m (x in [2.5, 4.5] m, from 1.5 m deep to above the crests) and
// out again, against the uniform dp 0.05 m tank: the wave heights at gauges inside (x = 3, 4 m)
// and after (x = 5 m) the zone within 2% of the uniform fine run's, and the reflection the
// interface adds at the up-wave pair (x = 0.53, 2 m) below 3%, over the period after the wave
// reflected by the zone's start is back there and before the damping zone's reflection is. The
// uniform dp 0.1 m tank is run too and printed: the wave made and carried in coarse water alone
// (measured: within 1% of the fine run's heights at every gauge, so a gap through the zone is the
// zone's, not the coarse paddle's). Two threads; about 9 min here.
#include <gtest/gtest.h>
#include <omp.h>

#include <fmt/format.h>

#include "common/input/parameter_dictionary.hpp"
#include "common/waves/wave_theory.hpp"
#include "tests/sph/scene_run.hpp"
#include "tests/sph/waves/wave_tank_criterion.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;
namespace wt = wec::sph::wavetest;

namespace {

double mean_height(const st::Series& s, const std::string& gauge, double from) {
  const auto w = wt::zero_upcrossing(s.time, s.column(gauge), from);
  EXPECT_GE(w.heights.size(), 1u) << gauge;
  double mean = 0.0;
  for (double h : w.heights) mean += h / static_cast<double>(w.heights.size());
  return mean;
}

// reflected / incident height at the pair (near, far = near + dx) over [t0, t0 + periods T)
double reflection(const st::Series& s, const std::string& near, const std::string& far, double dx,
                  double t0, int periods) {
  const double T = 2.8, omega = 2.0 * M_PI / T;
  const double k = wec::waves::wavenumber(omega, 3.0, 9.81);
  std::vector<double> t, e1, e2;
  const auto a = s.column(near), b = s.column(far);
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (s.time[i] >= t0 - 1e-9 && s.time[i] < t0 + periods * T - 1e-9) {
      t.push_back(s.time[i]);
      e1.push_back(a[i]);
      e2.push_back(b[i]);
    }
  const auto r = wt::two_gauge(t, e1, e2, dx, k, omega);
  return r.reflected / r.incident;
}

}  // namespace

TEST(VariableResolutionWaves, RegularWaveCrossesAFineZone2D) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  const double end = 13.0, T = 2.8, zone_start = 2.5;
  auto run = [&](const std::string& dp, bool zone) {
    std::string text = st::read_text(st::case_file("wave_tank_ci_2d.toml"));
    if (zone)
      text +=
          fmt::format("\n[[resolution.zones]]\nlower = [{}, -1.5]\nupper = [4.5, 1.0]\ndp = 0.05\n",
                      zone_start);
    auto d = wec::input::Dictionary::from_string(text, "wave_tank_ci_2d.toml");
    d->set("domain.dp=" + dp);
    d->set("bodies.paddle.prescribed.ramp_periods=1.0");
    Scene scene = build_scene(*d);
    std::printf("dp %s%s: %zu particles\n", dp.c_str(), zone ? " + zone" : "",
                scene.simulation->particles().size());
    return st::run(scene, end, 0.01);
  };
  const auto fine = run("0.05", false), zoned = run("0.1", true), coarse = run("0.1", false);
  omp_set_num_threads(before);
  const double cg = wec::waves::RegularWave{0.25, T, 3.0}.group_velocity();
  // heights once the ramp's wave has passed the last gauge (x = 5 m) and one period more
  const double t_heights = T + 5.0 / cg + T;
  for (const std::string g : {"eta_3", "eta_4", "eta_5"}) {
    const double hf = mean_height(fine, g, t_heights), hz = mean_height(zoned, g, t_heights),
                 hc = mean_height(coarse, g, t_heights);
    std::printf(
        "%s: H %.4f m uniform fine, %.4f m through the zone (%+.2f%%), %.4f m uniform "
        "coarse (%+.2f%%)\n",
        g.c_str(), hf, hz, 100 * (hz / hf - 1), hc, 100 * (hc / hf - 1));
    EXPECT_NEAR(hz / hf, 1.0, 0.02) << g;
  }
  // the interface's reflection is back at x = 2 m at T + (2 x 2.5 - 2)/c_g; the damping zone's
  // (x = 8 m) at T + (2 x 8 - 2)/c_g: one whole period fits between
  const double t0 = T + (2.0 * zone_start - 2.0) / cg + 0.5;
  ASSERT_LT(t0 + T, T + (2.0 * 8.0 - 2.0) / cg);
  const double kf = reflection(fine, "eta_p1", "eta_2", 2.0 - 0.53, t0, 1);
  const double kz = reflection(zoned, "eta_p1", "eta_2", 2.0 - 0.53, t0, 1);
  std::printf(
      "reflection at x = 0.53, 2 m over [%.2f, %.2f] s: %.3f uniform fine, %.3f with the "
      "zone\n",
      t0, t0 + T, kf, kz);
  EXPECT_LT(kz - kf, 0.03);
}
