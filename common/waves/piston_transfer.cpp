#include "common/waves/piston_transfer.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/waves/wave_theory.hpp"

namespace wec::waves {

namespace {
constexpr double pi = std::numbers::pi;
void require_positive(double v, const char* what) {
  if (!(v > 0.0) || std::isnan(v))
    throw WaveError(fmt::format("piston wave maker: {} = {} must be > 0", what, v));
}
}  // namespace

double piston_transfer(double kh) {
  require_positive(kh, "kh");
  if (kh > 20.0) return 2.0;  // deep-water limit of 2 (cosh 2kh − 1)/(sinh 2kh + 2kh)
  return 2.0 * (std::cosh(2.0 * kh) - 1.0) / (std::sinh(2.0 * kh) + 2.0 * kh);
}

double piston_stroke(double H, double T, double depth, double g) {
  require_positive(H, "H");
  const double k = RegularWave{H, T, depth, g}.k();
  return H / piston_transfer(k * depth);
}

// Phase: with X1 = (S0/2) sin ωt the paddle velocity (S0 ω/2) cos ωt is in phase with the
// horizontal particle velocity u ∝ cos(kx − ωt) under η = (H/2) cos(kx − ωt) at x = 0, so the
// first-order wave has its crest at the paddle at t = 0. The bound Stokes harmonic
// a2 cos 2(kx − ωt) has u2 ∝ + cos 2(kx − ωt), so it needs paddle velocity ∝ + cos 2ωt, that is a
// displacement ∝ + sin 2ωt: in shallow water, where 3 cosh kh / sinh³ kh dominates and X2 > 0,
// Madsen's term sin(2ωt + 2δ) has exactly that phase (2δ, not δ, keeps it locked to the first
// order). The −2/m1 part cancels the free harmonic that the first-order paddle's own motion
// generates; X2 → 0 in deep water (∝ 1/h).
double piston_second_order_amplitude(double H, double T, double depth, double g) {
  require_positive(H, "H");
  require_positive(depth, "depth");
  if (std::isinf(depth)) return 0.0;
  const double kh = RegularWave{H, T, depth, g}.k() * depth;
  const double m1 = piston_transfer(kh);
  const double sh = std::sinh(kh);
  const double bound = kh > 20.0 ? 0.0 : 3.0 * std::cosh(kh) / (sh * sh * sh);
  return H * H / (32.0 * depth) * (bound - 2.0 / m1);
}

double PistonMotion::displacement(double t) const {
  const double w = 2.0 * pi / T;
  double x = 0.5 * piston_stroke(H, T, depth, g) * std::sin(w * t + phase);
  if (second_order)
    x += piston_second_order_amplitude(H, T, depth, g) * std::sin(2.0 * (w * t + phase));
  return x;
}

double PistonMotion::velocity(double t) const {
  const double w = 2.0 * pi / T;
  double v = 0.5 * piston_stroke(H, T, depth, g) * w * std::cos(w * t + phase);
  if (second_order)
    v += piston_second_order_amplitude(H, T, depth, g) * 2.0 * w * std::cos(2.0 * (w * t + phase));
  return v;
}

double piston_displacement(double H, double T, double depth, double t, bool second_order,
                           double g) {
  return PistonMotion{H, T, depth, 0.0, g, second_order}.displacement(t);
}

}  // namespace wec::waves
