#!/usr/bin/env bash
# The SPH spot-check of the resolved 3D device (issue 18 part 4): the PTO-damped float in the
# seed's wave (H 0.25 m, T 2.8 s) at C_opt/2, C_opt and 2 C_opt, in the calibration's half tank
# at its dp of 0.1 m, the ROM driven by the wave that tank delivers at the float (--incident).
#
#   bash tools/spotcheck_resolved_3d.sh RUNS [more wec spotcheck options]
#
# RUNS is a folder outside the repository. Two steps, each reused or continued when rerun:
# 1. RUNS/empty_T2.8: the empty half tank to 21.2 s, the resolved plan's empty_T2.8 run
#    (cases/wavestar_1to10_half_dp01.plan.toml: the same scene and edits, time.end 15.2 s) run on
#    with --end-time 21.2. Copy that run's folder to RUNS/empty_T2.8 first and it is continued from
#    its checkpoint (~0.7 h at 2 threads here) instead of made from t = 0 (~2.4 h).
# 2. wec spotcheck to 21.2 s, the power averaged over the last 2 periods (15.6-21.2 s): the PTO
#    transient is still in the calibration's own window (9.6-15.2 s): at dp 0.2 m the power there
#    is 2.9% below the 15.6-24 s one, and 15.6-21.2 s is within 0.3% of it (docs/RESULTS.md).
#    Three runs of ~1.75 h at 2 threads here.
# DEVICE overrides the device file (default cases/wavestar_1to10.sph.toml), WEC the executable
# (default build/tools/wec), THREADS the threads per run (default 2). LAMINAR=1 checks the laminar
# device (default cases/wavestar_1to10_laminar.sph.toml) in laminar SPH: every run, the empty tank
# included, gets the laminar plan's viscosity (cases/wavestar_1to10_half_dp01_laminar.plan.toml);
# its empty tank is that plan's empty_T2.8, copied to RUNS/empty_T2.8.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 1 ]; then
  echo "usage: bash tools/spotcheck_resolved_3d.sh RUNS [wec spotcheck options]" >&2
  exit 2
fi
runs=$1
shift
viscosity=()
if [ "${LAMINAR:-0}" = 1 ]; then
  viscosity=(--set 'effects.viscosity={model="lo_shao2002", nu=1.0e-6}')
  device=${DEVICE:-cases/wavestar_1to10_laminar.sph.toml}
else
  device=${DEVICE:-cases/wavestar_1to10.sph.toml}
fi
wec=${WEC:-build/tools/wec}
threads=${THREADS:-2}
end=21.2
half=(--set 'domain.symmetry="y"' --set 'tank.lower=[-3.0, 0.0, -3.0]'
  --set 'fluid.blocks.0.lower=[-3.0, 0.0, -3.0]')
empty=$runs/empty_T2.8
mkdir -p "$runs"

# where the empty tank got to (0 when it has no end-of-run summary)
reached=0
if [ -f "$empty/run.h5" ]; then
  reached=$(/usr/bin/python3 -c 'import sys, h5py
with h5py.File(sys.argv[1], "r") as f: print(float(f.attrs.get("end_time", 0.0)))' \
    "$empty/run.h5" 2>/dev/null || echo 0)
fi
if /usr/bin/python3 -c "import sys; sys.exit(0 if float('$reached') >= $end - 1e-9 else 1)"; then
  echo "empty tank: $empty reached t = $reached s, reused"
elif [ -f "$empty/checkpoint.h5" ]; then
  echo "empty tank: continuing $empty from its checkpoint to t = $end s"
  "$wec" run cases/wave_tank_relax_3d.toml --resume "$empty" --end-time "$end" --threads "$threads"
else
  echo "empty tank: making $empty to t = $end s"
  "$wec" run cases/wave_tank_relax_3d.toml --set domain.dp=0.1 "${viscosity[@]}" "${half[@]}" \
    --set effects.wave_relaxation_zone.H=0.25 --set effects.wave_relaxation_zone.T=2.8 \
    --set time.end=15.2 --end-time "$end" --out "$empty" --threads "$threads"
fi

exec "$wec" spotcheck "$device" --scene cases/wavestar_pto_relax_3d.toml "${half[@]}" \
  --set domain.dp=0.1 "${viscosity[@]}" --H 0.25 --T 2.8 --end-time "$end" --periods 2 --incident "$empty" \
  --gauge eta_x5 --jobs 1 --threads "$threads" --runs "$runs" --out "$runs/out" "$@"
