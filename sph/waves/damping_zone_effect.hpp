#pragma once
// [effects.damping_zone]: the DampingZone (sph/waves/damping_zone.hpp) as a per-step particle
// effect, applied to the fluid velocities after each corrector.
//   start = x where damping begins (m), end = x of full damping (m, default: the tank's end),
//   max_rate = β (1/s, default 10).
// [effects.damping_zone_upwave]: the same at the up-wave end, damping towards −x.
#include <memory>

#include "common/input/parameter_dictionary.hpp"
#include "sph/core/particle_effect.hpp"
#include "sph/waves/damping_zone.hpp"

namespace wec::sph {

struct SceneContext;

class DampingZoneEffect final : public ParticleEffect {
 public:
  explicit DampingZoneEffect(DampingZone zone) : zone_(std::move(zone)) {}
  std::string name() const override { return "damping_zone"; }
  void after_update(Stage stage, double t_n, double dt, Particles& particles) override;
  const DampingZone& zone() const { return zone_; }

 private:
  DampingZone zone_;
};

std::unique_ptr<ParticleEffect> build_damping_zone(const input::Section& s,
                                                   const SceneContext& ctx);
// [effects.damping_zone_upwave] start (default: the tank's up-wave end), end: the mirror zone at
// the up-wave end, full rate at `start`, none at `end` (for runs without a wave maker that radiate
// both ways: free decay, forced oscillation).
std::unique_ptr<ParticleEffect> build_upwave_damping_zone(const input::Section& s,
                                                          const SceneContext& ctx);

}  // namespace wec::sph
