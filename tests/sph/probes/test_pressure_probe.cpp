// The pressure probe's two averages (sph/probes/point_probes.hpp): NAME over fluid and boundary
// particles, NAME.fluid over fluid particles only. In the still-water tank at t = 0 (hydrostatic
// fluid): away from the walls the two are the same; at the bottom wall only the fluid side of
// the kernel is fluid, and its average lies between the hydrostatic pressure 2h above the bottom
// and rho g H; inside the wall, beyond 2h of any fluid particle, the fluid average is 0.
#include <gtest/gtest.h>

#include "sph/scene/scene.hpp"
#include "tests/sph/scene_run.hpp"

namespace wec::sph {
namespace {

double channel(const Scene& scene, const std::vector<double>& values, const std::string& name) {
  const auto ch = scene.probes.channels();
  for (std::size_t k = 0; k < ch.size(); ++k)
    if (ch[k].name == name) return values.at(k);
  ADD_FAILURE() << "no channel " << name;
  return 0.0;
}

TEST(PressureProbe, FluidOnlyAverageBesideTheAverageOverAllParticles) {
  const double dp = 0.02, H = 0.3;
  Scene scene = load_scene(
      scenetest::case_file("still_water_2d.toml"),
      {"domain.dp=0.02", "probes.p_bottom.position=[0.3, 0.0]", "probes.p_mid.position=[0.3, 0.15]",
       "probes+={kind = \"pressure\", name = \"p_wall\", position = [0.3, -0.1]}"});
  const auto values = scene.probes.measure(*scene.simulation);
  const auto& s = scene.simulation->settings();
  ASSERT_GT(2.0 * s.h, dp);
  const double rho_g = s.eos.rho0 * 9.81;
  // mid-depth: no boundary particle within 2h
  EXPECT_EQ(channel(scene, values, "p_mid"), channel(scene, values, "p_mid.fluid"));
  EXPECT_NEAR(channel(scene, values, "p_mid.fluid"), rho_g * (H - 0.15), 0.05 * rho_g * H);
  // bottom wall: the fluid side of the kernel only
  const double bottom = channel(scene, values, "p_bottom.fluid");
  EXPECT_GT(bottom, rho_g * (H - 2.0 * s.h));
  EXPECT_LT(bottom, rho_g * H);
  EXPECT_NE(bottom, channel(scene, values, "p_bottom"));
  // 0.1 m below the bottom, more than 2h (0.068 m) from the fluid: boundary particles only
  EXPECT_GT(0.1, 2.0 * s.h);
  EXPECT_EQ(channel(scene, values, "p_wall.fluid"), 0.0);
}

}  // namespace
}  // namespace wec::sph
