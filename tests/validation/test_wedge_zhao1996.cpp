// Validation (ctest -L validation): the free drop of the 30-degree wedge of Zhao, Faltinsen &
// Aarsnes (1996) (cases/wedge_drop_zhao1996_2d.toml, boundary layers along the sides) against
// data/validation/wedge_zhao1996_drop_30deg.csv, before flow separation (t < 14 ms after keel
// contact):
//  - the drop velocity within 15% of the measured one (2.5 <= t < 14 ms);
//  - for 5 <= t < 14 ms the vertical force on the 0.2 m measuring section (0.2 m x the per-metre
//    force) no more than 15% below the measured force and no more than 15% above the paper's
//    fully nonlinear 2-D result: the measured section sits on a 1 m rig, and from 10 ms on the
//    2-D theory exceeds the measurement by 22-27% (3-D flow), so a 2-D model is held to that band;
//  - at 2.5 ms (penetration 3 dp at dp = 0.005 m): the DBC body feels the water before the keel
//    reaches it (the force passes 100 N on 0.2 m 0.54 / 0.19 ms before keel contact at dp = 0.005
//    / 0.0025 m), which adds a first-order error to F(2.5 ms): +40% at dp 0.005, +19% at 0.0025.
//    So at dp = 0.005 m (234 s here) the force there is held within 50%, and at dp = 0.0018 m
//    (906 000 particles, about 2 h single-threaded here) within the 15%.
// Why not CI: the run times above. Measured results: docs/VALIDATION.md, wedge section.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "common/input/parameter_dictionary.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;

namespace {
struct Row {
  std::string kind;
  double t_ms, force, nonlinear, velocity;
};

std::vector<Row> zhao_data() {
  std::ifstream in(std::string(WECSPH_SOURCE_DIR) +
                   "/data/validation/wedge_zhao1996_drop_30deg.csv");
  std::vector<Row> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // kind,t_ms,F_meas_N,F_nonlinear_N,V_m_s,CF
      header = false;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    f.resize(6);
    auto num = [](const std::string& c) { return c.empty() ? NAN : std::stod(c); };
    rows.push_back({f[0], std::stod(f[1]), num(f[2]), num(f[3]), std::stod(f[4])});
  }
  return rows;
}

double interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] >= at) return y[i - 1] + (y[i] - y[i - 1]) * (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y.back();
}

// The drop at `dp`; before 5 ms the force is held within `early` of the measured one.
void check_drop(const std::string& dp, double early) {
  st::SingleThread one;
  auto d = wec::input::Dictionary::from_file(st::case_file("wedge_drop_zhao1996_2d.toml"));
  d->set("domain.dp=" + dp);
  d->set("time.end=0.0175");  // 14.2 ms after keel contact
  Scene scene = build_scene(*d);
  const auto s = st::run(scene, scene.end_time, 0.0001);
  const auto pos = s.column("wedge.position"), vel = s.column("wedge.velocity");
  const auto force = s.column("wedge.force_fluid");
  // t = 0 at keel contact: the keel starts 0.02 m above the water (keel = [0, 0.02])
  std::vector<double> keel;
  for (double p : pos) keel.push_back(-(0.02 + p));  // increasing through 0 at contact
  const double t_contact = interp(keel, s.time, 0.0);
  std::vector<double> t_ms;
  for (double t : s.time) t_ms.push_back(1e3 * (t - t_contact));
  const auto data = zhao_data();
  ASSERT_FALSE(data.empty());
  int checked = 0;
  for (const auto& r : data) {
    if (r.t_ms < 2.5 || r.t_ms >= 14.0) continue;
    if (r.kind == "force") {
      const double f = 0.2 * interp(t_ms, force, r.t_ms);
      std::printf(
          "t = %4.1f ms: F(0.2 m) SPH %6.0f N, measured %6.0f N (%+.0f%%), 2-D nonlinear "
          "%6.0f N (%+.0f%%)\n",
          r.t_ms, f, r.force, 100.0 * (f / r.force - 1.0), r.nonlinear,
          100.0 * (f / r.nonlinear - 1.0));
      if (r.t_ms < 5.0) {
        EXPECT_NEAR(f / r.force, 1.0, early) << "force at " << r.t_ms << " ms";
      } else {
        EXPECT_GE(f, 0.85 * r.force) << "force at " << r.t_ms << " ms";
        EXPECT_LE(f, 1.15 * r.nonlinear) << "force at " << r.t_ms << " ms";
      }
      ++checked;
    } else if (r.kind == "velocity") {
      const double v = -interp(t_ms, vel, r.t_ms);
      std::printf("t = %4.1f ms: V SPH %.3f m/s, measured %.3f (%+.1f%%)\n", r.t_ms, v, r.velocity,
                  100.0 * (v / r.velocity - 1.0));
      EXPECT_NEAR(v / r.velocity, 1.0, 0.15) << "velocity at " << r.t_ms << " ms";
      ++checked;
    }
  }
  EXPECT_GE(checked, 8);
}
}  // namespace

TEST(WedgeZhao1996, VelocityAndForceBeforeFlowSeparation) {
  check_drop("0.005", 0.5);
}

// At dp = 0.0018 m the contact lead is small enough for the 15% at 2.5 ms too.
TEST(WedgeZhao1996, ForceWithinFifteenPercentFromTwoAndAHalfMillisecondsAtFineDp) {
  check_drop("0.0018", 0.15);
}
