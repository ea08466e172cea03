#!/bin/bash
# Machine memory bandwidth with 1 and 2 threads (STREAM-like; see stream_bandwidth.cpp).
# usage: bash tools/bench/stream_bandwidth.sh [ELEMENTS] [REPEATS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$(mktemp /tmp/stream_bandwidth.XXXXXX)
trap 'rm -f "$exe"' EXIT
g++ -O3 -march=native -fopenmp -std=c++20 "$here/stream_bandwidth.cpp" -o "$exe"
lscpu | grep -E '^Model name|^L3|^Socket|^Core|^Thread' || true
for t in 1 2; do OMP_NUM_THREADS=$t OMP_PROC_BIND=true "$exe" "${1:-20000000}" "${2:-10}"; done
