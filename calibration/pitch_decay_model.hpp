#pragma once
// The 1-DOF pitch model that a free-decay record identifies, in the ROM's sign convention
// (θ about the hinge, + lifts the float; M_hs = gravity + buoyancy moment, + lifts):
//   (I + I_a) θ'' = M_hs(θ) − B θ' − B_q θ'|θ'|
// and a fixed-step RK4 integrator that samples it at given times. The ROM's own CVODE model can
// replace it through the DecaySimulator callable of free_decay_fit.hpp.
#include <functional>
#include <span>
#include <vector>

namespace wec::calibration {

struct PitchDecayParameters {
  double added_inertia = 0.0;      // I_a at the natural frequency, kg·m²
  double linear_damping = 0.0;     // B, N·m·s/rad
  double quadratic_damping = 0.0;  // B_q, N·m·s²/rad²
};

struct PitchDecayModel {
  double inertia = 0.0;                              // I about the hinge (body), kg·m²
  std::function<double(double)> hydrostatic_moment;  // M_hs(θ), N·m
};

// θ at the sample times t (t[0] is the start, with θ(t0) = theta0, θ'(t0) = omega0); RK4 with
// steps no longer than max_step between samples. Throws CalibrationError if the total inertia
// is not positive or the solution stops being finite.
std::vector<double> simulate_pitch_decay(const PitchDecayModel& model,
                                         const PitchDecayParameters& p, double theta0,
                                         double omega0, std::span<const double> t, double max_step);

// Equilibrium M_hs(θ_eq) = 0 found by Newton from `guess` and the stiffness K = −dM_hs/dθ there
// (central differences). Throws if no equilibrium is found within 0.5 rad of the guess.
struct Equilibrium {
  double angle = 0.0;      // rad
  double stiffness = 0.0;  // N·m/rad
};
Equilibrium find_equilibrium(const std::function<double(double)>& hydrostatic_moment, double guess);

}  // namespace wec::calibration
