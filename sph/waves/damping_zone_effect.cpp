#include "sph/waves/damping_zone_effect.hpp"

#include "sph/scene/scene_context.hpp"

namespace wec::sph {

void DampingZoneEffect::after_update(Stage stage, double /*t_n*/, double dt, Particles& p) {
  if (stage != Stage::corrector) return;
  zone_.apply(p.dim, p.position, p.velocity, p.kind, dt);
}

std::unique_ptr<ParticleEffect> build_damping_zone(const input::Section& s,
                                                   const SceneContext& ctx) {
  const double end = s.number("end", ctx.tank.upper[0]);
  const double start = s.number("start");
  if (!(end > start)) s.fail("start", "must lie before 'end' (the zone runs along +x)");
  const double rate = s.number("max_rate", 10.0, input::Range::non_negative());
  return std::make_unique<DampingZoneEffect>(DampingZone::far_end(end, end - start, rate));
}

std::unique_ptr<ParticleEffect> build_upwave_damping_zone(const input::Section& s,
                                                          const SceneContext& ctx) {
  const double start = s.number("start", ctx.tank.lower[0]);
  const double end = s.number("end");
  if (!(end > start)) s.fail("end", "must lie after 'start' (the zone damps towards -x)");
  DampingZoneSpec z;
  z.start = Eigen::Vector3d(end, 0.0, 0.0);
  z.direction = -Eigen::Vector3d::UnitX();
  z.length = end - start;
  z.max_rate = s.number("max_rate", 10.0, input::Range::non_negative());
  return std::make_unique<DampingZoneEffect>(DampingZone(z));
}

}  // namespace wec::sph
