#include "sph/waves/piston_wavemaker.hpp"

#include <cmath>
#include <numbers>

#include "common/waves/piston_transfer.hpp"
#include "common/waves/wave_theory.hpp"

namespace wec::waves {

std::shared_ptr<const sph::RampedHarmonics> piston_paddle_law(const PistonWavemakerSpec& s) {
  if (!(s.ramp_periods >= 0.0) || !std::isfinite(s.ramp_periods))
    throw WaveError("piston wave maker: ramp_periods must be finite and not negative");
  check_breaking(s.H, s.T, s.depth, s.allow_breaking, s.g);
  const double omega = 2.0 * std::numbers::pi / s.T;
  std::vector<sph::Harmonic> terms{{0.5 * piston_stroke(s.H, s.T, s.depth, s.g), 1, s.phase}};
  if (s.second_order)
    terms.push_back({piston_second_order_amplitude(s.H, s.T, s.depth, s.g), 2, 2.0 * s.phase});
  return std::make_shared<sph::RampedHarmonics>(omega, std::move(terms),
                                                sph::Ramp{s.ramp, s.ramp_periods * s.T}, s.start);
}

}  // namespace wec::waves
