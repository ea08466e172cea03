#pragma once
// The fused pair loop: for every particle, gather over its neighbours the density rate
// (continuity + optional diffusion), the acceleration (pressure + optional viscosity, no gravity)
// and the largest |h v_ij.r_ij/(r^2+eta^2)| for the time step. Each particle writes only its own
// outputs and visits its neighbours in the cell list's fixed order, so results do not depend on
// the number of threads.
#include <cstddef>
#include <cstdint>

#include "sph/core/neighbour_list.hpp"
#include "sph/core/pair_models.hpp"

namespace wec::sph {

// Fields in cell-sorted order.
struct PairInput {
  std::size_t n = 0;
  const double* position = nullptr;  // n*Dim
  const double* velocity = nullptr;  // n*Dim
  const double* density = nullptr;
  const double* pressure = nullptr;
  const double* inv_density = nullptr;  // 1 / density, so the pair terms need no division by rho
  const double* sound_speed = nullptr;
  const int* kind = nullptr;  // ParticleKind
  double mass = 0.0;          // every particle has the same mass
  double h = 0.0;
  double c0 = 0.0;
  double rho0 = 0.0;
  double eos_b = 0.0;               // Tait B
  double eos_gamma = 7.0;           // Tait gamma
  std::array<double, 3> gravity{};  // first Dim components used
};

struct PairOutput {
  double* density_rate = nullptr;  // n
  double* acceleration = nullptr;  // n*Dim; boundary particles of kind `body` only
  double* viscous_rate = nullptr;  // n: max_j |h v_ij.r_ij / (r^2 + eta^2)|
};

template <int Dim>
using PairLoopFunction = void (*)(const NeighbourList&, const PairInput&, const PairModel&,
                                  PairOutput&);

// The compiled pair loop for this model combination (chosen once, when a simulation is built).
template <int Dim>
PairLoopFunction<Dim> select_pair_loop(const PairModel& model);

}  // namespace wec::sph
