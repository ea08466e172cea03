#pragma once
// The fused pair loop: every particle's density rate (continuity + optional diffusion), its
// acceleration (pressure + optional viscosity, no gravity) and the largest
// |h v_ij.r_ij/(r^2+eta^2)| over its neighbours for the time step. Each pair is evaluated once
// and adds to both of its particles (equal and opposite forces: momentum is conserved to
// round-off). The sums run over fixed blocks of particles in the cell list's order and are added
// up in block order, so results do not depend on the number of threads. Within a block the pair
// terms are computed a batch of neighbours at a time by a vectorised pass (pair_block.hpp), built
// for the baseline x86-64 and for AVX2 with the same rounding.
#include <cstddef>
#include <cstdint>
#include <vector>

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
  // variable resolution (sph/core/resolution.hpp): each particle's mass and smoothing length;
  // null in a uniform scene, whose particles all have `mass` and `h`
  const double* particle_mass = nullptr;
  const double* smoothing_length = nullptr;
  double mass = 0.0;  // uniform: of every particle
  double h = 0.0;     // uniform: of every particle; variable: of level 0 (the largest)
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

// Mirror images of particles (sph/core/mirror_halo.hpp) that the particles interact with
// besides each other: list.begin[i] .. list.begin[i + 1] are i's image neighbours, indices into
// `fields` (same layout as PairInput, n = the image count). A pair with an image adds to i only.
struct PairHalo {
  const NeighbourList* list = nullptr;
  PairInput fields;
};

// Particles per block of the pair loop: fixed (not per thread), so results do not depend on the
// thread count; small enough for two threads to share the blocks of a 20 000-particle scene
// evenly, large enough that a block's buffer (its particles plus the neighbours j > i they
// reach, about one plane of cells further on) is mostly its own particles in 3D.
inline constexpr std::size_t kPairBlock = 4096;

// Buffers the pair loop keeps between calls (so an evaluation does not allocate).
struct PairScratch {
  std::vector<std::vector<double>> block_sums;  // per block: per-particle sums
  std::vector<std::size_t> block_end;           // per block: one past the last particle it adds to
};

template <int Dim>
using PairLoopFunction = void (*)(const NeighbourList&, const PairInput&, const PairModel&,
                                  PairScratch&, PairOutput&, const PairHalo* halo);

// Whether the pair loop's vector pass uses AVX2: when the CPU has it, unless the environment sets
// WECSPH_PAIR_LOOP=baseline. The results are bit-identical either way (no FMA); the switch is for
// tests and benchmarks.
bool pair_loop_uses_avx2();

// The compiled pair loop for this model combination (chosen once, when a simulation is built);
// `variable`: for PairInput with per-particle masses and smoothing lengths.
template <int Dim>
PairLoopFunction<Dim> select_pair_loop(const PairModel& model, bool variable = false);

}  // namespace wec::sph
