// The 3D float's free decay in the half tank (symmetry plane) with a fine zone of dp 0.1 m around
// it and dp 0.2 m elsewhere (cases/wavestar_decay_half_zone_3d.toml), against the uniform
// dp 0.1 m half tank (cases/wavestar_decay_half_3d.toml) over its first 3.2 s: damped
// period within 1.5%, damping ratio within 5% (first three extrema), and theta(t) nearer the
// uniform fine run than the uniform dp 0.2 m run is. Two threads; about 25 min here.
#include <gtest/gtest.h>
#include <omp.h>

#include "tests/sph/scene_run.hpp"

using namespace wec::sph;

TEST(VariableResolution3D, HalfFloatDecayWithAZoneIsTheUniformFineOne) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  const double t_end = 3.2;  // the first three extrema (T_d about 1.85 s)
  auto decay = [&](const std::string& scene, const std::vector<std::string>& sets) {
    Scene s = load_scene(scenetest::case_file(scene), sets);
    std::printf("%s: %zu particles\n", scene.c_str(), s.simulation->particles().size());
    return scenetest::run(s, t_end, 0.01);
  };
  const auto fine = decay("wavestar_decay_half_3d.toml", {"domain.dp=0.1"});
  const auto zoned = decay("wavestar_decay_half_zone_3d.toml", {});
  const auto coarse = decay("wavestar_decay_half_3d.toml", {"domain.dp=0.2"});
  omp_set_num_threads(before);
  const auto th_f = fine.column("float.theta"), th_z = zoned.column("float.theta"),
             th_c = coarse.column("float.theta");
  const scenetest::Decay df = scenetest::decay_of(fine.time, th_f, 2),
                         dz = scenetest::decay_of(zoned.time, th_z, 2),
                         dc = scenetest::decay_of(coarse.time, th_c, 2);
  const double gap_zone = scenetest::relative_gap(th_f, th_z);
  const double gap_coarse = scenetest::relative_gap(th_f, th_c);
  std::printf(
      "3D half float decay: uniform 0.1 T_d %.4f s zeta %.4f; zone T_d %.4f s (%+.2f%%) zeta "
      "%.4f (%+.2f%%), theta gap %.2f%%; uniform 0.2 T_d %.4f s (%+.2f%%) zeta %.4f (%+.2f%%), "
      "theta gap %.2f%%\n",
      df.period, df.zeta, dz.period, 100 * (dz.period / df.period - 1), dz.zeta,
      100 * (dz.zeta / df.zeta - 1), 100 * gap_zone, dc.period, 100 * (dc.period / df.period - 1),
      dc.zeta, 100 * (dc.zeta / df.zeta - 1), 100 * gap_coarse);
  ASSERT_GT(df.period, 1.0);
  EXPECT_NEAR(dz.period / df.period, 1.0, 0.015);
  EXPECT_NEAR(dz.zeta / df.zeta, 1.0, 0.05);
  EXPECT_LT(gap_zone, gap_coarse);
}
