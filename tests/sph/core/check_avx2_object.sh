#!/bin/sh
# PairLoop.Avx2CodeStaysInItsFile: the object built with -mavx2 (sph/core/pair_block_avx2.cpp) may
# define global symbols only in wec::sph::avx2. Any other one (an inline function or template the
# compiler emitted out of line, a weak symbol) could be picked by the linker for the baseline
# code too and fault on a CPU without AVX2.
# Usage: check_avx2_object.sh NM OBJECT...
nm=$1
shift
obj=
for o in "$@"; do
  case "$o" in *pair_block_avx2*) obj=$o ;; esac
done
[ -n "$obj" ] || { echo "no pair_block_avx2 object among the $# objects given"; exit 1; }
globals=$("$nm" -C --defined-only "$obj" | awk '$2 ~ /^[A-Z]$|^[uvw]$/')
own=$(printf '%s\n' "$globals" | grep -c 'wec::sph::avx2::')
others=$(printf '%s\n' "$globals" | grep -v 'wec::sph::avx2::' | grep -v '^$')
echo "$obj: $own global symbols in wec::sph::avx2"
if [ -n "$others" ]; then
  echo "defined outside wec::sph::avx2:"
  printf '%s\n' "$others"
  exit 1
fi
[ "$own" -ge 18 ] || { echo "expected the 18 pair_block instantiations"; exit 1; }
