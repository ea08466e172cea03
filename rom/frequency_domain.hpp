#pragma once
// The frequency-domain `linear` level: the closed-form response of the linearised pitch model
// (rom/linear_theory.hpp) summed over the excitation's harmonics, no time integration. Built
// from the same pieces as the time-domain `linear` level: coefficients I_a, B at the
// representative frequency (the wave's, or the largest component of an irregular sea), the
// moment harmonics |X(ω_i)| a_i of rom/excitation.hpp (the same spectrum discretisation), K at
// θ_eq with ΔK and the PTO spring, the PTO lever frozen at θ_eq. Each harmonic answers
// Φ_i = X_i a_i / (K − ω_i² (I + I_a) + i ω_i (B + C r²)); over the record (which repeats after
// 2π/Δω) the mean power is exactly Σ ½ C r² ω_i² |Φ_i|², which the time-domain level reaches
// as its record covers a whole repeat. Not valid with quadratic damping (B_q ≠ 0) or where the
// float reaches its end stops: the problems then integrate in time (rom/power.hpp).
#include <vector>

#include "rom/control.hpp"
#include "rom/excitation.hpp"
#include "rom/linear_theory.hpp"

namespace wec::rom {

enum class Sea { Regular, Irregular };

// `c`: linearise(device, representative ω) (its excitation fields are not used: the harmonics
// carry |X| a per frequency); u.K_pto replaces the device file's PTO spring.
// Regular: amplitudes of the single harmonic; irregular: significant values 2σ (ControlResponse).
// The supplied (reactive) power is the mean of max(0, −M_pto θ'): closed form for one harmonic;
// for a sea, that of jointly Gaussian moment and velocity with the spectral variances and
// covariance, E[max(0, −xy)] = σ_x σ_y ((2/π)(√(1−ρ²) + ρ asin ρ) − ρ) / 2.
ControlResponse frequency_domain_response(const LinearCoefficients& c,
                                          const std::vector<Harmonic>& moment_harmonics, Sea sea,
                                          const Control& u);

}  // namespace wec::rom
