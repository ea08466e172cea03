#!/usr/bin/env bash
# Issue 4 benchmark of the reduced-order model (ROM), not a test. Prints the median of RUNS runs of
#  (1) one regular-wave power evaluation at the optimum (H = 0.25 m, T = 2.8 s: ramp 3 T, transient
#      >= 5 T, then 30 periods averaged — the defaults of `wec optimise`),
#  (2) one full optimisation (`wec optimise`, scan + BOBYQA),
#  (3) a 10 x 10 irregular power matrix (JONSWAP, 200 peak periods per sea state, OpenMP).
# Times are the library calls measured inside `wec` (JSON fields), not process start-up.
# Usage: bash tools/bench/bench_rom.sh [DEVICE] [RUNS] [MATRIX_RUNS]
# Record the output in docs/PERFORMANCE.md (ROM section) with the machine and the load it saw.
set -euo pipefail
cd "$(dirname "$0")/../.."
WEC=${WEC:-build/tools/wec}
DEVICE=${1:-cases/wavestar_1to10.linear-theory.toml}
RUNS=${2:-7}
MATRIX_RUNS=${3:-3}
FIDELITY=${FIDELITY:-nonlinear-hydrostatics}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
py=/usr/bin/python3

"$WEC" optimise "$DEVICE" --fidelity "$FIDELITY" --H 0.25 --T 2.8 --out "$out/opt0" -q >/dev/null
C=$($py -c "import json,sys; print(json.load(open(sys.argv[1]))['C_opt'])" "$out/opt0/optimum.json")

for i in $(seq "$RUNS"); do
  "$WEC" sweep "$DEVICE" --fidelity "$FIDELITY" --over C --values "$C" --H 0.25 --T 2.8 \
    --out "$out/eval$i" -q >/dev/null
  "$WEC" optimise "$DEVICE" --fidelity "$FIDELITY" --H 0.25 --T 2.8 --out "$out/opt$i" -q >/dev/null
done
Hs=0.04,0.08,0.12,0.16,0.2,0.24,0.28,0.32,0.36,0.4
Tp=1.6,1.9,2.2,2.5,2.8,3.1,3.4,3.7,4.0,4.3
for i in $(seq "$MATRIX_RUNS"); do
  "$WEC" power-matrix "$DEVICE" --fidelity "$FIDELITY" --Hs "$Hs" --Tp "$Tp" --record-periods 200 \
    --out "$out/pm$i" -q >/dev/null
done

$py - "$out" "$RUNS" "$MATRIX_RUNS" "$DEVICE" "$FIDELITY" <<'PY'
import json, os, statistics, sys
out, runs, mruns, device, fidelity = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
load = lambda p: json.load(open(os.path.join(out, p)))
ev = [load(f"eval{i}/sweep.json")["points"][0]["seconds"] for i in range(1, runs + 1)]
opt = [load(f"opt{i}/optimum.json") for i in range(1, runs + 1)]
ot = [o["optimise_seconds"] for o in opt]
pm = [load(f"pm{i}/power_matrix.json") for i in range(1, mruns + 1)]
pt = [p["wall_seconds"] for p in pm]
o = opt[0]
print(f"device {device}, fidelity {fidelity}, OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}")
print(f"optimum: C_opt = {o['C_opt']:.5g} {o['pto_units']} ({o['C_opt_rotational']:.5g} N·m·s/rad), "
      f"P_opt = {o['P_opt']:.5g} W, CWR = {o['cwr_deep']:.4f} (deep) / {o['cwr_finite_depth']:.4f} (finite depth)")
print(f"(1) one regular-wave evaluation:   median {1e3*statistics.median(ev):8.2f} ms  (min {1e3*min(ev):.2f}, max {1e3*max(ev):.2f}; {runs} runs)")
print(f"(2) one optimisation ({o['evaluations']} evals): median {1e3*statistics.median(ot):8.1f} ms  (min {1e3*min(ot):.1f}, max {1e3*max(ot):.1f}; {runs} runs)")
print(f"(3) 10x10 power matrix, 200 Tp:    median {statistics.median(pt):8.2f} s   (min {min(pt):.2f}, max {max(pt):.2f}; {mruns} runs; {pm[0]['evaluations']} sea states)")
PY
