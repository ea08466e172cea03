#pragma once
// A 2D block of fluid (25 x 15 particles, dp 0.02 m) on a wall row, each fluid particle with a
// random velocity of components in [-speed, speed]: particles move across cells, so the neighbour
// lists are rebuilt and the cell sorts permute them.
#include <cmath>
#include <random>

#include "sph/core/simulation.hpp"

namespace wec::sph::coretest {

inline Simulation random_fluid_block(unsigned seed, double speed) {
  SolverSettings s;
  s.dim = 2;
  s.dp = 0.02;
  s.h = 1.2 * std::sqrt(2.0) * s.dp;
  s.eos = TaitEos{1000.0, 20.0, 7.0};
  s.gravity = {0.0, -9.81, 0.0};
  s.grid_lower = {-0.1, -0.1, 0.0};
  s.grid_upper = {0.6, 0.6, 0.0};
  Particles p;
  p.dim = 2;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-speed, speed);
  for (int i = -3; i < 28; ++i)
    for (int j = -3; j < 0; ++j) {
      const double x[2] = {i * s.dp, j * s.dp}, v[2] = {0.0, 0.0};
      p.add(x, v, 1000.0, ParticleKind::wall, -1);
    }
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 15; ++j) {
      const double x[2] = {i * s.dp, j * s.dp}, v[2] = {u(rng), u(rng)};
      p.add(x, v, 1000.0, ParticleKind::fluid, -1);
    }
  return Simulation(s, p, {}, {});
}

}  // namespace wec::sph::coretest
