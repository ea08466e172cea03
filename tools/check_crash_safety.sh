#!/usr/bin/env bash
# Kills `wec run` with SIGKILL at random instants and counts the run.h5 files that h5py cannot
# open or whose series are not increasing in time (docs/OUTPUT.md, "Crash safety"). The run is the
# 2D dam break at a/10 with a row every 0.2 ms, a snapshot (and so a flush) every 2 ms of
# simulated time and a checkpoint every 20 ms of wall time, so that a kill often lands in a flush.
#
#   bash tools/check_crash_safety.sh [WEC] [KILLS] [FIRST_S] [LAST_S]
#
# WEC defaults to build/tools/wec, KILLS to 40; each kill comes at a uniformly random time in
# [FIRST_S, LAST_S) seconds after the start (default 0 to 2). A run.h5 that does not exist yet
# counts as "not started"; an unreadable one is copied to /tmp/wecsph_crash_bad_N for a look.
set -uo pipefail
cd "$(dirname "$0")/.."
wec=${1:-build/tools/wec}
kills=${2:-40}
first=${3:-0}
last=${4:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
bad=0
absent=0
for i in $(seq 1 "$kills"); do
  rm -rf "$out/run"
  "$wec" run cases/dam_break_2d.toml --quiet --threads 1 --set domain.dp=0.0057150 \
    --set output.series_interval=0.0002 --set output.snapshot_interval=0.002 \
    --set output.checkpoint_interval=0.02 --end-time 100 --out "$out/run" > /dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v a="$first" -v b="$last" -v r="$RANDOM" 'BEGIN { printf "%.3f", a + (b - a) * r / 32768 }')"
  kill -9 "$pid"
  wait "$pid" 2> /dev/null
  if [ ! -e "$out/run/run.h5" ]; then
    absent=$((absent + 1))
    continue
  fi
  if ! /usr/bin/python3 - "$out/run/run.h5" 2> "$out/err.txt" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    s = f["series"]
    t = s["time"][...]
    assert (t[1:] > t[:-1]).all(), "time does not increase"
    for k in s:
        s[k][...]
    for g in f["snapshots"]:
        f["snapshots"][g]["density"][...]
PY
  then
    bad=$((bad + 1))
    cp -r "$out/run" "/tmp/wecsph_crash_bad_$i"
    tail -1 "$out/err.txt"
  fi
done
echo "kills: $kills in [$first, $last) s, without run.h5 (not started): $absent, unreadable: $bad"
[ "$bad" -eq 0 ]
