#include "sph/waves/relaxation_zone_effect.hpp"

#include <cmath>

#include "sph/scene/scene_context.hpp"

namespace wec::sph {

void RelaxationZoneEffect::after_update(Stage stage, double t_n, double dt, Particles& p) {
  if (stage != Stage::corrector) return;
  zone_.apply(p.dim, p.position, p.velocity, p.kind, t_n + dt, dt);
}

std::unique_ptr<ParticleEffect> build_relaxation_zone(const input::Section& s,
                                                      const SceneContext& ctx) {
  using input::Range;
  RelaxationZoneSpec z;
  z.x_start = s.number("start", ctx.tank.lower[0]);
  z.x_end = s.number("end");
  if (!(z.x_end > z.x_start)) s.fail("end", "must lie after 'start' (the zone ends down-wave)");
  z.max_rate = s.number("max_rate", 10.0, Range::non_negative());
  z.wave.H = s.number("H", Range::positive());
  z.wave.T = s.number("T", Range::positive());
  z.wave.depth = s.number("depth", Range::positive());
  const auto& g = ctx.gravity;
  z.wave.g = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  z.z_still = s.number("still_water_level", 0.0);
  z.x_ref = s.number("x_ref", z.x_end);
  z.ramp_time =
      s.number("ramp_periods", relaxation_zone_default_ramp_periods, Range::non_negative()) *
      z.wave.T;
  try {
    waves::check_breaking(z.wave.H, z.wave.T, z.wave.depth, s.boolean("allow_breaking", false),
                          z.wave.g);
  } catch (const waves::WaveError& e) {
    s.fail("H", e.what());
  }
  return std::make_unique<RelaxationZoneEffect>(RelaxationZone(z));
}

}  // namespace wec::sph
