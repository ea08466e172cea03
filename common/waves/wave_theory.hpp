#pragma once
// Linear and second-order wave theory shared by the SPH wave maker and the ROM: dispersion,
// regular-wave kinematics, incident power, Miche's breaking limit, Stokes second-order elevation,
// JONSWAP / Pierson-Moskowitz spectra and random-phase component synthesis.
// Conventions: η = a cos(k x − ω t + φ); depth = +inf means deep water.
#include <limits>
#include <stdexcept>
#include <vector>

#include "common/waves/piston_transfer.hpp"

namespace wec::waves {

// Thrown for waves that cannot be run (non-positive H or T, past the breaking limit, ...).
class WaveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr double deep_water = std::numeric_limits<double>::infinity();

// k from ω² = g k tanh(k h), by Newton from Eckart's estimate (|residual| < 1e-14 relative).
double wavenumber(double omega, double depth, double g = 9.81);

struct RegularWave {
  double H = 0.0;      // wave height (crest to trough), m
  double T = 0.0;      // period, s
  double depth = 0.0;  // m; deep_water for deep water
  double g = 9.81;
  double rho = 1000.0;
  double omega() const;
  double k() const;
  double wavelength() const;
  double celerity() const;
  double group_velocity() const;
  double amplitude() const { return 0.5 * H; }
};

// Deep-water incident power per metre of crest, ρ g² H² T / (32π) (seed Eq. 9), W/m.
double incident_power_deep(double H, double T, double rho = 1000.0, double g = 9.81);
// Finite-depth incident power per metre of crest, ρ g H² c_g / 8, W/m.
double incident_power(double H, double T, double depth, double rho = 1000.0, double g = 9.81);

// Miche's limit H_b = 0.142 λ tanh(k h), m.
double breaking_height(double T, double depth, double g = 9.81);
// Throws WaveError for H <= 0, T <= 0, depth <= 0, or H > H_b unless `allow` is true.
void check_breaking(double H, double T, double depth, bool allow, double g = 9.81);

// Stokes second order: η = a cos θ + (k a²/4) cosh kh (2 + cosh 2kh)/sinh³ kh cos 2θ, θ = kx − ωt
// (deep water: a cos θ + (k a²/2) cos 2θ).
double stokes2_second_harmonic_amplitude(const RegularWave& w);
double stokes2_elevation(const RegularWave& w, double x, double t);

// η = Σ a cos(k x − ω t + φ)
struct WaveComponent {
  double amplitude, omega, k, phase;
};
double elevation(const std::vector<WaveComponent>& sea, double x, double t);

// JONSWAP spectrum S(ω) in m²·s, normalised so that ∫ S dω = Hs²/16 exactly (the peak
// enhancement's area is integrated once, in the constructor); σ = 0.07 below ωp, 0.09 above;
// gamma = 1 gives Pierson-Moskowitz.
class JonswapSpectrum {
 public:
  JonswapSpectrum(double Hs, double Tp, double gamma);
  double density(double omega) const;
  double peak_omega() const { return wp_; }

 private:
  double Hs_, wp_, gamma_, area_;
};
double jonswap_density(double omega, double Hs, double Tp, double gamma);  // one-off evaluation
// Frequency band of irregular_sea: [0.5, 4] ωp (holds > 99.5 % of the variance for γ in [1, 7]).
inline constexpr double irregular_band_low = 0.5;
inline constexpr double irregular_band_high = 4.0;
// n_components frequencies on a grid ω_i = (i0 + i) Δω, Δω = 3.5 ωp / n_components, covering the
// band, amplitude sqrt(2 S(ω_i) Δω) and a uniform random phase from a Mersenne twister seeded with
// `seed` (the same seed gives the same sea on every platform). Every ω_i is a multiple of Δω, so
// the record repeats exactly after 2π/Δω, and over that time its variance is exactly Σ a²/2:
// choose n_components so that 2π/Δω = n_components Tp / 3.5 is at least the record length.
std::vector<WaveComponent> irregular_sea(double Hs, double Tp, double gamma, double depth,
                                         int n_components, unsigned seed, double g = 9.81);

}  // namespace wec::waves
