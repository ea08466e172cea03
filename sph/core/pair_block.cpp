// The pair loop's per-block part for the baseline x86-64 (see pair_block_impl.hpp).
#define WECSPH_PAIR_ISA baseline
#include "sph/core/pair_block_impl.hpp"
