#pragma once
// [effects.wave_relaxation_zone]: regular waves made by a relaxation zone at the up-wave end of
// the tank (sph/waves/relaxation_zone.hpp), applied to the fluid velocities after each corrector.
//   start = x of full relaxation (m, default: the tank's up-wave end), end = x where it stops (m),
//   max_rate = β (1/s, default 10), H, T, depth (m, s, m: the target wave and the water depth),
//   ramp_periods (default 2), x_ref (m, where the crest is at t = 0, default `end`),
//   still_water_level (m, default 0), allow_breaking (default false: Miche's limit refused).
#include <memory>

#include "common/input/parameter_dictionary.hpp"
#include "sph/core/particle_effect.hpp"
#include "sph/waves/relaxation_zone.hpp"

namespace wec::sph {

struct SceneContext;

// ramp_periods when the scene does not say (tools that predict when the wave is steady use it too)
inline constexpr double relaxation_zone_default_ramp_periods = 2.0;

class RelaxationZoneEffect final : public ParticleEffect {
 public:
  explicit RelaxationZoneEffect(RelaxationZone zone) : zone_(std::move(zone)) {}
  std::string name() const override { return "wave_relaxation_zone"; }
  void after_update(Stage stage, double t_n, double dt, Particles& particles) override;
  const RelaxationZone& zone() const { return zone_; }

 private:
  RelaxationZone zone_;
};

std::unique_ptr<ParticleEffect> build_relaxation_zone(const input::Section& s,
                                                      const SceneContext& ctx);

}  // namespace wec::sph
