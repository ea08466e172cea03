#pragma once
// Closed-form answers of the linearised pitch model at one frequency (regular waves):
// (I + I_a) φ'' + (B + C r²) φ' + (K + K_pto) φ = |X| a cos(ωt + arg X), φ = θ − θ_eq.
// The tests check the time-domain model against these, and the optimiser uses the optimum
// as the centre of its default bracket.
#include "rom/device_file.hpp"

namespace wec::rom {

struct LinearCoefficients {
  double omega;                 // rad/s
  double inertia;               // I about the hinge, kg·m²
  double added_inertia;         // I_a(ω)
  double damping;               // B(ω), N·m·s/rad
  double stiffness;             // K_hs(θ_eq) + ΔK + K_pto, N·m/rad
  double pto_stiffness;         // the K_pto inside `stiffness` (the device file's), N·m/rad
  double lever;                 // r(θ_eq), m/rad (1 for a rotary PTO)
  double excitation_amplitude;  // |X(ω)|, N·m/m
  double excitation_phase;      // arg X(ω), rad
  double theta_eq;              // rad
};

LinearCoefficients linearise(const Device& device, double omega);
// The same coefficients with the PTO spring K_pto in place of the device file's.
LinearCoefficients with_pto_stiffness(LinearCoefficients c, double K_pto);

struct LinearResponse {
  double amplitude;  // of φ, rad
  double phase;      // φ = amplitude cos(ωt + phase) for η = a cos ωt at the float
  double power;      // mean absorbed power, W
};

// C in the PTO's units (N·s/m for a linear cylinder, N·m·s/rad for rotary).
LinearResponse linear_response(const LinearCoefficients& c, double wave_amplitude, double C);
// C_opt = sqrt(B² + (K/ω − ω(I + I_a))²) / r², in the PTO's units.
double linear_optimal_damping(const LinearCoefficients& c);
// Reactive (complex-conjugate) control of the linear model: the PTO spring cancels the
// reactance, K_pto = ω²(I + I_a) − (K − K_pto), and the damper matches the radiation, C r² = B;
// mean power |X a|² / (8 B).
struct LinearReactiveOptimum {
  double C, K_pto;
};
LinearReactiveOptimum linear_reactive_optimum(const LinearCoefficients& c);

}  // namespace wec::rom
