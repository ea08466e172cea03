#pragma once
// The fixed blocks that per-particle sums over a half neighbour list are cut into (the pair
// loop, particle shifting): block b holds the particles i in [b kPairBlock, (b + 1) kPairBlock)
// and sums into its own buffer over those i and every j > i they reach; the buffers are then
// added up in block order. The blocks do not depend on the thread count, so neither do the sums.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/core/neighbour_list.hpp"
#include "sph/core/pair_loop.hpp"

namespace wec::sph {

// block_end[b]: one past the last particle that blocks 0..b add to (a running maximum, so the
// blocks covering a particle are consecutive); block b's buffer spans [b kPairBlock, block_end[b]).
inline void pair_block_ends(const NeighbourList& list, std::size_t n,
                            std::vector<std::size_t>& block_end) {
  const std::size_t blocks = (n + kPairBlock - 1) / kPairBlock;
  const std::uint32_t* index = list.index.data();
  block_end.assign(blocks, 0);
  const std::ptrdiff_t sblocks = static_cast<std::ptrdiff_t>(blocks);
#pragma omp parallel for schedule(static) if (n > 256)
  for (std::ptrdiff_t sb = 0; sb < sblocks; ++sb) {
    const std::size_t b = static_cast<std::size_t>(sb);
    const std::size_t lo = b * kPairBlock, hi = std::min(n, lo + kPairBlock);
    std::size_t end = hi;
    for (std::size_t i = lo; i < hi; ++i)
      if (list.begin[i + 1] > list.begin[i])
        end = std::max<std::size_t>(end, index[list.begin[i + 1] - 1] + 1);  // ascending
    block_end[b] = end;
  }
  for (std::size_t b = 1; b < blocks; ++b) block_end[b] = std::max(block_end[b], block_end[b - 1]);
}

// The first block whose buffer holds particle k (the last is k's own, k / kPairBlock).
inline std::size_t first_block_covering(std::size_t k, const std::vector<std::size_t>& block_end) {
  std::size_t first = k / kPairBlock;
  while (first > 0 && block_end[first - 1] > k) --first;
  return first;
}

// The one driver of a blocked pair sum over n particles with per-particle sums of type Sums (a
// struct of doubles, zero when value-initialised):
//   block(lo, hi, sums)   adds block [lo, hi)'s pairs, sums[k - lo] for k in [lo, block_end);
//   combine(total, part)  adds one block's part of a particle's sums to its total;
//   finish(k, total)      takes particle k's total over its blocks, added in block order.
// Threads share the blocks (dynamic), then the particles (static); neither changes a sum.
template <class Sums, class Block, class Combine, class Finish>
void sum_over_pair_blocks(const NeighbourList& list, std::size_t n, PairScratch& scratch,
                          Block&& block, Combine&& combine, Finish&& finish) {
  static_assert(sizeof(Sums) % sizeof(double) == 0);
  constexpr std::size_t kWords = sizeof(Sums) / sizeof(double);
  const std::size_t blocks = (n + kPairBlock - 1) / kPairBlock;
  pair_block_ends(list, n, scratch.block_end);
  if (scratch.block_sums.size() < blocks) scratch.block_sums.resize(blocks);
  const std::ptrdiff_t sblocks = static_cast<std::ptrdiff_t>(blocks);
  const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel if (n > 256)
  {
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t sb = 0; sb < sblocks; ++sb) {
      const std::size_t b = static_cast<std::size_t>(sb);
      const std::size_t lo = b * kPairBlock, hi = std::min(n, lo + kPairBlock);
      auto& words = scratch.block_sums[b];
      words.assign((scratch.block_end[b] - lo) * kWords, 0.0);
      block(lo, hi, reinterpret_cast<Sums*>(words.data()));
    }
#pragma omp for schedule(static)
    for (std::ptrdiff_t sk = 0; sk < sn; ++sk) {
      const std::size_t k = static_cast<std::size_t>(sk);
      const std::size_t own = k / kPairBlock;
      Sums total{};
      for (std::size_t b = first_block_covering(k, scratch.block_end); b <= own; ++b)
        combine(total,
                reinterpret_cast<const Sums*>(scratch.block_sums[b].data())[k - b * kPairBlock]);
      finish(k, total);
    }
  }
}

}  // namespace wec::sph
