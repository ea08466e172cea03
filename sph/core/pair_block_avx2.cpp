// The pair loop's per-block part built for AVX2 (only this file gets -mavx2, sph/CMakeLists.txt;
// see pair_block_impl.hpp). Empty where the build has no AVX2 variant.
#if defined(WECSPH_PAIR_LOOP_AVX2)
#define WECSPH_PAIR_ISA avx2
#include "sph/core/pair_block_impl.hpp"
#endif
