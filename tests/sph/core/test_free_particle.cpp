// A single particle under gravity follows the exact parabola through the symplectic integrator
// (constant acceleration: the predictor-corrector is exact up to round-off).
#include <gtest/gtest.h>

#include <cmath>

#include "sph/core/simulation.hpp"

using namespace wec::sph;

TEST(FreeParticle, FollowsParabola) {
  for (int dim : {2, 3}) {
    SolverSettings s;
    s.dim = dim;
    s.dp = 0.01;
    s.h = 1.2 * std::sqrt(double(dim)) * s.dp;
    s.eos = TaitEos{1000.0, 20.0, 7.0};
    s.gravity = {0.0, 0.0, 0.0};
    s.gravity[dim - 1] = -9.81;
    s.grid_lower = {0, 0, 0};  // the particle leaves the grid: clamping keeps it correct
    s.grid_upper = {0.2, 0.2, 0.2};
    Particles p;
    p.dim = dim;
    const double x0[3] = {0.1, 0.2, 0.3}, v0[3] = {1.5, -0.5, 2.0};
    p.add(x0, v0, 1000.0, ParticleKind::fluid, -1);
    Simulation sim(s, p, {}, {});
    double max_err = 0.0;
    for (int k = 0; k < 2000; ++k) {
      sim.step();
      const double t = sim.time();
      for (int d = 0; d < dim; ++d) {
        const double g = s.gravity[d];
        const double x = x0[d] + v0[d] * t + 0.5 * g * t * t;
        const double v = v0[d] + g * t;
        max_err = std::max(max_err, std::abs(sim.particles().position[d] - x));
        max_err = std::max(max_err, std::abs(sim.particles().velocity[d] - v));
      }
    }
    EXPECT_GT(sim.time(), 0.05);
    EXPECT_LT(max_err, 1e-11) << "dim " << dim;
    EXPECT_DOUBLE_EQ(sim.particles().density[0], 1000.0);
  }
}
