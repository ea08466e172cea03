#include "sph/core/pair_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "sph/core/pair_block.hpp"
#include "sph/core/pair_blocks.hpp"
#include "sph/core/particles.hpp"

namespace wec::sph {

std::string to_string(DensityDiffusion d) {
  switch (d) {
    case DensityDiffusion::none:
      return "none";
    case DensityDiffusion::molteni2009:
      return "molteni2009";
    case DensityDiffusion::fourtakas2019:
      return "fourtakas2019";
  }
  return "?";
}
std::string to_string(Viscosity v) {
  switch (v) {
    case Viscosity::none:
      return "none";
    case Viscosity::monaghan1992:
      return "monaghan1992";
    case Viscosity::lo_shao2002:
      return "lo_shao2002";
  }
  return "?";
}

bool pair_loop_uses_avx2() {
#if defined(WECSPH_PAIR_LOOP_AVX2)
  static const bool cpu_has_avx2 = __builtin_cpu_supports("avx2");
  const char* choice = std::getenv("WECSPH_PAIR_LOOP");
  return cpu_has_avx2 && !(choice && std::string_view(choice) == "baseline");
#else
  return false;
#endif
}

namespace {

constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
constexpr int kBody = static_cast<int>(ParticleKind::body);

template <int Dim, DensityDiffusion D, Viscosity V, bool Variable>
void pair_loop(const NeighbourList& list, const PairInput& in, const PairModel& model,
               PairScratch& scratch, PairOutput& out, const PairHalo* halo) {
#if defined(WECSPH_PAIR_LOOP_AVX2)
  const PairBlockFunction<Dim> pair_block = pair_loop_uses_avx2()
                                                ? &avx2::pair_block<Dim, D, V, Variable>
                                                : &baseline::pair_block<Dim, D, V, Variable>;
#else
  const PairBlockFunction<Dim> pair_block = &baseline::pair_block<Dim, D, V, Variable>;
#endif
  if (Variable != (in.particle_mass != nullptr) ||
      (Variable && (!in.smoothing_length || (halo && !halo->fields.particle_mass))))
    throw std::invalid_argument(
        "pair loop: per-particle masses and smoothing lengths go with the variable-resolution "
        "loop only");
  // As DualSPHysics: Molteni's term is dropped for a fluid particle with a wall neighbour.
  constexpr bool drop_near_walls = D == DensityDiffusion::molteni2009;
  const std::size_t n = in.n;
  using Sums = PairSums<Dim>;

  // Each unordered pair is evaluated once (the list holds j > i only) and adds to both ends, in
  // the fixed blocks of pair_blocks.hpp: the results do not depend on the thread count.
  sum_over_pair_blocks<Sums>(
      list, n, scratch,
      [&](std::size_t lo, std::size_t hi, Sums* sums) {
        pair_block(PairBlock<Dim>{&list, &in, &model, lo, hi, sums, halo ? halo->list : nullptr,
                                  halo ? &halo->fields : nullptr});
      },
      [](Sums& total, const Sums& part) {
        total.drho += part.drho;
        total.diff += part.diff;
        total.vmax = std::max(total.vmax, part.vmax);
        for (int d = 0; d < Dim; ++d) total.acc[d] += part.acc[d];
        total.near_wall = std::max(total.near_wall, part.near_wall);
      },
      [&](std::size_t k, Sums& total) {
        if constexpr (drop_near_walls) {
          if (total.near_wall > 0.0) total.diff = 0.0;
        }
        out.density_rate[k] = total.drho + total.diff;
        out.viscous_rate[k] = total.vmax;
        const int kind_k = in.kind[k];
        const bool force_k = kind_k == kFluid || kind_k == kBody;
        for (int d = 0; d < Dim; ++d) out.acceleration[k * Dim + d] = force_k ? total.acc[d] : 0.0;
      });
}

template <int Dim, DensityDiffusion D, bool Variable>
PairLoopFunction<Dim> select_viscosity(Viscosity v) {
  switch (v) {
    case Viscosity::none:
      return &pair_loop<Dim, D, Viscosity::none, Variable>;
    case Viscosity::monaghan1992:
      return &pair_loop<Dim, D, Viscosity::monaghan1992, Variable>;
    case Viscosity::lo_shao2002:
      return &pair_loop<Dim, D, Viscosity::lo_shao2002, Variable>;
  }
  throw std::invalid_argument("select_pair_loop: unknown viscosity model");
}

template <int Dim, bool Variable>
PairLoopFunction<Dim> select_diffusion(const PairModel& model) {
  switch (model.diffusion) {
    case DensityDiffusion::none:
      return select_viscosity<Dim, DensityDiffusion::none, Variable>(model.viscosity);
    case DensityDiffusion::molteni2009:
      return select_viscosity<Dim, DensityDiffusion::molteni2009, Variable>(model.viscosity);
    case DensityDiffusion::fourtakas2019:
      return select_viscosity<Dim, DensityDiffusion::fourtakas2019, Variable>(model.viscosity);
  }
  throw std::invalid_argument("select_pair_loop: unknown density diffusion model");
}

}  // namespace

template <int Dim>
PairLoopFunction<Dim> select_pair_loop(const PairModel& model, bool variable) {
  return variable ? select_diffusion<Dim, true>(model) : select_diffusion<Dim, false>(model);
}

template PairLoopFunction<2> select_pair_loop<2>(const PairModel&, bool);
template PairLoopFunction<3> select_pair_loop<3>(const PairModel&, bool);

}  // namespace wec::sph
