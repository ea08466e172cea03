#pragma once
// The inner part of the pair loop: the pairs of one block of particles i, summed into that block's
// buffer (see pair_loop.hpp). It is built twice, for the baseline x86-64 (pair_block.cpp) and for
// AVX2 (pair_block_avx2.cpp), each into its own namespace, and the pair loop picks one at run
// time. Both round every term the same way (no FMA), so their results are bit-identical.
#include <cstddef>

#include "sph/core/neighbour_list.hpp"
#include "sph/core/pair_loop.hpp"
#include "sph/core/pair_models.hpp"

namespace wec::sph {

// One particle's sums over its pairs, as a block of i accumulates them (56 bytes in 3D).
template <int Dim>
struct PairSums {
  double drho, diff, vmax;
  double acc[Dim];
  double near_wall;  // 1 when a fluid particle has a non-fluid neighbour
};

// One block: particles [lo, hi) and their sums, sums[k - lo] for every k they reach.
template <int Dim>
struct PairBlock {
  const NeighbourList* list = nullptr;
  const PairInput* in = nullptr;
  const PairModel* model = nullptr;
  std::size_t lo = 0, hi = 0;
  PairSums<Dim>* sums = nullptr;
  // optional mirror images (sph/core/mirror_halo.hpp): halo_list->begin[i] .. begin[i + 1] index
  // the fields of `halo`; their pairs add to i only (the image's own sums belong to its source)
  const NeighbourList* halo_list = nullptr;
  const PairInput* halo = nullptr;
};

template <int Dim>
using PairBlockFunction = void (*)(const PairBlock<Dim>&);

// Variable: the fields carry each particle's mass and smoothing length (variable resolution).
namespace baseline {
template <int Dim, DensityDiffusion D, Viscosity V, bool Variable>
void pair_block(const PairBlock<Dim>& block);
}  // namespace baseline
namespace avx2 {
template <int Dim, DensityDiffusion D, Viscosity V, bool Variable>
void pair_block(const PairBlock<Dim>& block);
}  // namespace avx2

}  // namespace wec::sph
