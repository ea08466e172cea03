#pragma once
// Piston wave-maker transfer functions: the first-order Biesel & Suquet (1951) stroke and the
// Madsen (1971) second-order correction that suppresses the spurious free second harmonic, in the
// form used by DualSPHysics (Altomare et al. 2017):
//   X(t) = (S0/2) sin(ωt + δ) + X2 sin(2ωt + 2δ),
//   m1 = H/S0 = 2 (cosh 2kh − 1)/(sinh 2kh + 2kh),  X2 = H²/(32 h) (3 cosh kh / sinh³ kh − 2/m1).
// Phase (checked in piston_transfer.cpp): X = (S0/2) sin ωt makes the progressive wave
// η = (H/2) cos(kx − ωt), so the second-order term is written against the same phase 2(ωt + δ).
namespace wec::waves {

double piston_transfer(double kh);                                        // m1 = H/S0
double piston_stroke(double H, double T, double depth, double g = 9.81);  // S0 (peak to peak), m
double piston_second_order_amplitude(double H, double T, double depth, double g = 9.81);  // X2, m

// Paddle displacement X(t) (without ramp) and velocity, for a regular wave of height H and period
// T in depth h; `phase` is δ; second_order adds Madsen's correction.
struct PistonMotion {
  double H = 0.0, T = 0.0, depth = 0.0, phase = 0.0, g = 9.81;
  bool second_order = true;
  double displacement(double t) const;
  double velocity(double t) const;
};
double piston_displacement(double H, double T, double depth, double t, bool second_order = true,
                           double g = 9.81);

}  // namespace wec::waves
