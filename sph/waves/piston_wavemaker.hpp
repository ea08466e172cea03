#pragma once
// Piston wave maker: the paddle's prescribed displacement along x,
//   X(t) = r(t) [ (S0/2) sin(ωt + δ) + X2 sin(2ωt + 2δ) ],
// with the first-order stroke S0 and Madsen's (1971) second-order amplitude X2 from
// common/waves/piston_transfer, and a start-up ramp r(t) over a whole number of periods. Waves past
// Miche's breaking limit are refused unless allow_breaking is set.
#include <memory>

#include "sph/bodies/motion_law.hpp"

namespace wec::waves {

struct PistonWavemakerSpec {
  double H = 0.0, T = 0.0, depth = 0.0;  // target wave height, period, still-water depth
  double phase = 0.0;                    // δ, rad
  bool second_order = true;              // add Madsen's correction
  double ramp_periods = 2.0;             // ramp length in wave periods (0: none)
  sph::Ramp::Kind ramp = sph::Ramp::Kind::Cosine;
  double start = 0.0;  // s: the paddle rests before this time
  bool allow_breaking = false;
  double g = 9.81;
};

// The paddle law (m along the paddle's direction of motion). Throws WaveError for bad or
// breaking waves.
std::shared_ptr<const sph::RampedHarmonics> piston_paddle_law(const PistonWavemakerSpec& spec);

}  // namespace wec::waves
