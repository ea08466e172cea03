// Validation (ctest -L validation): the free drop of the 30-degree wedge of Zhao, Faltinsen &
// Aarsnes (1996) (cases/wedge_drop_zhao1996_2d.toml at its dp = 0.01 m, 84 000 particles, 30 ms)
// against ../shared/validation/wedge_zhao1996_drop_30deg.csv: before flow separation
// (2.5 <= t < 14 ms after keel contact) the drop velocity and the vertical force on the 0.2 m
// measuring section (0.2 m x the per-metre force) are within 15% of the measured values.
// Why not CI: 910 steps x 84 000 particles = 7.7e7 particle-steps (several minutes on an idle core,
// 30 min on the shared machine). Measured results and the coarser runs: docs/VALIDATION.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sph/input/parameter_dictionary.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;

namespace {
struct Row {
  std::string kind;
  double t_ms, force, velocity;
};

std::vector<Row> zhao_data() {
  std::ifstream in(std::string(WECSPH_SHARED_DIR) + "/validation/wedge_zhao1996_drop_30deg.csv");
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
    rows.push_back({f[0], std::stod(f[1]), f[2].empty() ? NAN : std::stod(f[2]), std::stod(f[4])});
  }
  return rows;
}

double interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] >= at) return y[i - 1] + (y[i] - y[i - 1]) * (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y.back();
}
}  // namespace

TEST(WedgeZhao1996, VelocityAndForceBeforeFlowSeparation) {
  st::SingleThread one;
  auto d = wec::input::Dictionary::from_file(st::case_file("wedge_drop_zhao1996_2d.toml"));
  Scene scene = build_scene(*d);
  const auto s = st::run(scene, scene.end_time, 0.0002);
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
      std::printf("t = %4.1f ms: F(0.2 m) SPH %6.0f N, measured %6.0f N (%+.0f%%)\n", r.t_ms, f,
                  r.force, 100.0 * (f / r.force - 1.0));
      EXPECT_NEAR(f / r.force, 1.0, 0.15) << "force at " << r.t_ms << " ms";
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
