#pragma once
// Drive a RigidMotion through the symplectic predictor-corrector with a synthetic "fluid" load
// computed from the body's pose, the way the SPH solver does with the particle forces.
#include <functional>

#include "sph/bodies/rigid_motion.hpp"

namespace wec::sph::testing {

using LoadFn = std::function<Load(double t, const Kinematics&)>;

// Advances `steps` steps of size dt from time t0; calls `after_step(t)` after each one.
inline void drive(RigidMotion& m, const LoadFn& load, double t0, double dt, int steps,
                  const std::function<void(double)>& after_step = {}) {
  double t = t0;
  for (int i = 0; i < steps; ++i) {
    m.predict(t, dt, load(t, m.kinematics()));
    m.correct(t, dt, load(t + 0.5 * dt, m.kinematics()));
    t = t0 + (i + 1) * dt;
    if (after_step) after_step(t);
  }
}

inline Load no_load(double, const Kinematics&) {
  return {};
}

}  // namespace wec::sph::testing
