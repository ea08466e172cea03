#!/usr/bin/env bash
# Issue 21 benchmark of the ROM's frequency-domain linear level and control optimisation, not a
# test. Prints the median of RUNS runs of
#  (1) one regular-wave optimisation of C at the linear level (H 0.25 m, T 2.8 s; the default
#      scan(13)+BOBYQA), and (2) the same with --control damping+stiffness (13 x 9 grid + BOBYQA);
#  (3) a 10 x 10 irregular power matrix at the linear level, C optimised in every sea state
#      (--damping optimise: scan(9)+BOBYQA), JONSWAP 200 Tp per sea state (754 components);
#  (4) the numpy peer of (3) (tools/bench/numpy_power_matrix.py, same sea states and components,
#      vectorised), in the same run, with its largest difference from wec's matrix;
#  (5) (3) with --control damping+stiffness;
#  (6) the 10 x 10 matrix at nonlinear-hydrostatics with C optimised per sea state (MATRIX_RUNS);
#      with PEER_WEC=<a wec built at an earlier commit> the same matrix by it too, alternating,
#      its median beside ours and tools/bench/rom_matrix_compare.py of the two first matrices
#      (e.g. PEER_WEC=<build of 02bd486>/tools/wec: the CVODE-BDF-only path before the explicit
#      integrator).
# Times: wec's own JSON fields (optimise_seconds; power_matrix.json wall_seconds, which includes
# reading the device file), so process start-up is not counted; numpy: time.perf_counter around
# the matrix after reading its inputs.
# Usage: bash tools/bench/bench_rom_control.sh [DEVICE] [RUNS] [MATRIX_RUNS]  (MATRIX_RUNS 0: skip (6))
set -euo pipefail
cd "$(dirname "$0")/../.."
WEC=${WEC:-build/tools/wec}
DEVICE=${1:-cases/wavestar_1to10.linear-theory.toml}
RUNS=${2:-7}
MATRIX_RUNS=${3:-1}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
py=/usr/bin/python3
Hs=0.04,0.08,0.12,0.16,0.2,0.24,0.28,0.32,0.36,0.4
Tp=1.6,1.9,2.2,2.5,2.8,3.1,3.4,3.7,4.0,4.3

for i in $(seq "$RUNS"); do
  "$WEC" optimise "$DEVICE" --fidelity linear --H 0.25 --T 2.8 --out "$out/opt$i" -q >/dev/null
  "$WEC" optimise "$DEVICE" --fidelity linear --H 0.25 --T 2.8 --control damping+stiffness \
    --out "$out/optk$i" -q >/dev/null
  "$WEC" power-matrix "$DEVICE" --fidelity linear --Hs "$Hs" --Tp "$Tp" --damping optimise \
    --out "$out/pm$i" -q >/dev/null
  "$WEC" power-matrix "$DEVICE" --fidelity linear --Hs "$Hs" --Tp "$Tp" --damping optimise \
    --control damping+stiffness --out "$out/pmk$i" -q >/dev/null
done
$py tools/bench/numpy_power_matrix.py "$DEVICE" "$out/opt1/optimum.json" --Hs "$Hs" --Tp "$Tp" \
  --repeats "$RUNS" --compare "$out/pm1/power_matrix.json" >"$out/numpy.txt"
for i in $(seq "$MATRIX_RUNS"); do
  "$WEC" power-matrix "$DEVICE" --fidelity nonlinear-hydrostatics --Hs "$Hs" --Tp "$Tp" \
    --damping optimise --out "$out/pmn$i" -q >/dev/null
  if [ -n "${PEER_WEC:-}" ]; then
    "$PEER_WEC" power-matrix "$DEVICE" --fidelity nonlinear-hydrostatics --Hs "$Hs" --Tp "$Tp" \
      --damping optimise --out "$out/pmp$i" -q >/dev/null
  fi
done

$py - "$out" "$RUNS" "$MATRIX_RUNS" "$DEVICE" <<'PY'
import json, os, statistics, sys
out, runs, mruns, device = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
load = lambda p: json.load(open(os.path.join(out, p)))
def line(name, xs, unit, scale, extra=""):
    print(f"{name}: median {scale*statistics.median(xs):9.3f} {unit} (min {scale*min(xs):.3f}, "
          f"max {scale*max(xs):.3f}; {len(xs)} runs){extra}")
print(f"device {device}, OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}, "
      f"load average before the summary {os.getloadavg()[0]:.1f}")
o = [load(f"opt{i}/optimum.json") for i in range(1, runs + 1)]
k = [load(f"optk{i}/optimum.json") for i in range(1, runs + 1)]
line("(1) regular optimisation, damping (linear)", [x["optimise_seconds"] for x in o], "ms", 1e3,
     f"; {o[0]['evaluations']} evaluations, C {o[0]['C_opt']:.5g}, P {o[0]['P_opt']:.5g} W")
line("(2) regular optimisation, damping+stiffness", [x["optimise_seconds"] for x in k], "ms", 1e3,
     f"; {k[0]['evaluations']} evaluations, C {k[0]['C_opt']:.5g}, K_pto {k[0]['K_pto']:.5g}, "
     f"P {k[0]['P_opt']:.5g} W")
pm = [load(f"pm{i}/power_matrix.json") for i in range(1, runs + 1)]
line("(3) 10x10 matrix, linear, C optimised", [x["wall_seconds"] for x in pm], "ms", 1e3,
     f"; {pm[0]['evaluations']} evaluations")
print("(4) " + open(os.path.join(out, "numpy.txt")).read().rstrip())
pk = [load(f"pmk{i}/power_matrix.json") for i in range(1, runs + 1)]
line("(5) 10x10 matrix, linear, C and K_pto optimised", [x["wall_seconds"] for x in pk], "ms", 1e3,
     f"; {pk[0]['evaluations']} evaluations")
pn = [load(f"pmn{i}/power_matrix.json") for i in range(1, mruns + 1)]
if pn: line("(6) 10x10 matrix, nonlinear-hydrostatics, C optimised", [x["wall_seconds"] for x in pn], "s",
     1, f"; {pn[0]['evaluations']} evaluations")
pp = [load(f"pmp{i}/power_matrix.json") for i in range(1, mruns + 1)
      if os.path.exists(os.path.join(out, f"pmp{i}/power_matrix.json"))]
if pp:
    ratio = statistics.median(x["wall_seconds"] for x in pp) / statistics.median(
        x["wall_seconds"] for x in pn)
    line("(6) peer PEER_WEC", [x["wall_seconds"] for x in pp], "s", 1,
         f"; {pp[0]['evaluations']} evaluations; peer / wec x{ratio:.2f}")
PY
if [ -n "${PEER_WEC:-}" ] && [ "$MATRIX_RUNS" -gt 0 ]; then
  echo "(6) wec against the peer, cell by cell:"
  $py tools/bench/rom_matrix_compare.py "$out/pmp1/power_matrix.json" "$out/pmn1/power_matrix.json"
fi
