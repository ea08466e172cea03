#!/usr/bin/env bash
# The 3D accuracy-against-resolution study of docs/ACCURACY_3D.md (issue 18 part 1): the half-tank
# free decay of the 1:10 float at dp 0.2 / 0.14 / 0.1 / 0.07 m and its forced pitch at T = 2.8 s,
# θa = 0.1 rad in the calibration plan's half tank at dp 0.2 / 0.14 / 0.1 m (the plan's
# forced_T2.8_a10 run: the dp 0.1 one is the resolved plan's own).
#
#   bash tools/study_accuracy_3d.sh RUNS [more wec study accuracy options, e.g. --no-run --doc docs/ACCURACY_3D.md]
#   bash tools/study_accuracy_3d.sh --laminar RUNS [...]   (docs/ACCURACY_3D_LAMINAR.md, issue 18 part 3)
#
# --laminar: the same study with laminar viscosity (Lo & Shao 2002, nu = 1e-6 m^2/s) in place of
# the artificial viscosity, at the decay dp 0.2 / 0.14 / 0.1 m and the forced dp 0.2 / 0.17 / 0.14 m
# (three spacings, each run within reach here: 2.6 CPU hours for the decays and forced runs on
# 2 threads, the dp 0.17 one on 1 thread for most of its 11.2 s).
#
# RUNS is a folder outside the repository for the SPH runs (4.4 CPU hours in all on 2 threads
# here; the dp 0.07 decay alone 0.9, the dp 0.1 forced run 2.3); a run that is there and matches is
# reused, and one stopped with SIGTERM (it checkpoints) is resumed by the same command. WEC overrides
# the executable (default build/tools/wec).
set -euo pipefail
cd "$(dirname "$0")/.."
laminar=0
if [ "${1:-}" = "--laminar" ]; then laminar=1; shift; fi
if [ $# -lt 1 ]; then
  echo "usage: bash tools/study_accuracy_3d.sh [--laminar] RUNS [wec study accuracy options]" >&2
  exit 2
fi
runs=$1
shift
wec=${WEC:-build/tools/wec}
half_tank=(--forced-set 'domain.symmetry="y"' --forced-set 'tank.lower=[-3.0, 0.0, -3.0]'
  --forced-set 'tank.upper=[16.0, 2.0, 0.6]' --forced-set 'fluid.blocks.0.lower=[-3.0, 0.0, -3.0]'
  --forced-set 'fluid.blocks.0.upper=[16.0, 2.0, 0.0]' --forced-set 'effects.damping_zone.start=6.5'
  --forced-set 'effects.damping_zone.end=16.0' --forced-set 'effects.damping_zone_upwave.start=-3.0'
  --forced-set 'effects.damping_zone_upwave.end=1.5' --forced-set 'effects.damping_zone_upwave.max_rate=30.0')
decay_dp=0.2,0.14,0.1,0.07 forced_dp=0.2,0.14,0.1 viscosity=()
if [ "$laminar" = 1 ]; then
  lam='effects.viscosity={model="lo_shao2002", nu=1.0e-6}'
  decay_dp=0.2,0.14,0.1 forced_dp=0.2,0.17,0.14 viscosity=(--decay-set "$lam" --forced-set "$lam")
fi
exec "$wec" study accuracy --device cases/wavestar_1to10.linear-theory.toml \
  --decay-scene cases/wavestar_decay_half_3d.toml --dp "$decay_dp" --decay-end 3.2 \
  --decay-extrema 3 --reference-period 1.9 --no-wave \
  --forced-scene cases/wavestar_forced_3d.toml --forced-T 2.8 --forced-amplitude 0.1 \
  --forced-dp "$forced_dp" "${half_tank[@]}" "${viscosity[@]}" --reference-c-opt 2e4 \
  --out "$runs/study" --runs "$runs" --threads 2 "$@"
