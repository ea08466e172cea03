#pragma once
// An effect that acts on particles once per integrator half-step, outside the pair loop
// (a damping zone, a wave-maker's inflow, shifting). A scene builds only the effects it declares;
// the simulation calls them in the order they were added.
#include <span>
#include <string>
#include <vector>

#include "sph/bodies/body_motion.hpp"  // Stage
#include "sph/core/particles.hpp"

namespace wec::sph {

class ParticleEffect {
 public:
  virtual ~ParticleEffect() = default;
  virtual std::string name() const = 0;
  // Called after the solver has updated the particles for a half-step: to t_n + dt/2 after the
  // predictor, to t_n + dt after the corrector. Particles are in cell-sorted order; use `id` to
  // recognise a particle across steps.
  virtual void after_update(Stage stage, double t_n, double dt, Particles& particles) = 0;
  // Everything needed to continue bit-identically after a checkpoint.
  virtual std::vector<double> state() const { return {}; }
  virtual void restore(std::span<const double> /*state*/) {}
};

}  // namespace wec::sph
