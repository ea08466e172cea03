#pragma once
// Wave generation and absorption by a relaxation zone (Jacobsen et al. 2012; in SPH, Altomare et
// al. 2018): in a zone at the up-wave end of the tank the fluid velocity is relaxed towards the
// linear (Airy) velocity of the target regular wave,
//   v <- v_t + (v − v_t) exp(−β s² Δt),   s = clamp((x_end − x)/(x_end − x_start), 0, 1),
// full relaxation at the tank end x_start, none at the zone's inner edge x_end. The target wave
// enters the tank, and anything that deviates from it (waves reflected or radiated back towards
// the generator) is damped, as a passive damping zone damps everything. A piston paddle instead
// reflects those waves fully, so a float between paddle and absorber sits in a resonator whose
// response depends on the float (measured: docs/CALIBRATION.md); a relaxation zone makes the
// tank behave like the open sea the ROM assumes.
// Target: η = r(t) a cos(k (x − x_ref) − ω t), u = r a ω cosh k(z+h)/sinh kh cos(·),
// w = r a ω sinh k(z+h)/sinh kh sin(·), z from still water (profiles taken at z = 0 above it),
// r a cosine ramp over `ramp_time`.
#include <span>

#include "common/waves/wave_theory.hpp"
#include "sph/bodies/motion_law.hpp"

namespace wec::sph {

struct RelaxationZoneSpec {
  double x_start = 0.0;     // m: full relaxation (the tank's up-wave end)
  double x_end = 1.0;       // m: no relaxation (the zone's inner edge), > x_start
  double max_rate = 10.0;   // β, 1/s
  waves::RegularWave wave;  // H, T, depth, g of the target wave
  double x_ref = 0.0;       // m: where the target crest is at t = 0 (before the ramp)
  double z_still = 0.0;     // m: still-water level
  double ramp_time = 0.0;   // s: cosine ramp of the target amplitude; 0: none
};

struct Velocity2 {
  double u = 0.0, w = 0.0;  // horizontal (along x) and vertical, m/s
};

class RelaxationZone {
 public:
  explicit RelaxationZone(const RelaxationZoneSpec& spec);  // throws std::invalid_argument
  const RelaxationZoneSpec& spec() const { return spec_; }
  double ramp(double x) const;                           // s in [0, 1]
  Velocity2 target(double x, double z, double t) const;  // the target wave's velocity
  double target_elevation(double x, double t) const;     // and its surface elevation
  // Relax the fluid (kind 0) velocities at time t over a step dt; positions and velocities
  // interleaved n×dim ((x, z) in 2D, (x, y, z) in 3D; in 3D v_y is damped towards 0).
  void apply(int dim, std::span<const double> position, std::span<double> velocity,
             std::span<const int> kind, double t, double dt) const;

 private:
  RelaxationZoneSpec spec_;
  double k_ = 0.0, omega_ = 0.0, amplitude_ = 0.0, sinh_kh_ = 0.0;
  Ramp ramp_;
};

}  // namespace wec::sph
