#!/usr/bin/env bash
# Sets everything up (Debian packages, configure, build) and runs the main job: PTO damping
# optimisation of the default 1:10 device with its shipped calibration, plus the P(C) curve.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
# the shipped resolved 3D SPH calibration (dp 0.1 m, docs/CALIBRATION.md); WECSPH_DEVICE=cases/wavestar_1to10_dp02.sph.toml
# gives the dp 0.2 m one, WECSPH_DEVICE=cases/wavestar_1to10.linear-theory.toml
# gives the linear-theory estimate instead
device=${WECSPH_DEVICE:-cases/wavestar_1to10.sph.toml}
mkdir -p out/main
echo "== optimising PTO damping of ${device} (regular wave H = 0.25 m, T = 2.8 s)"
build/tools/wec optimise "${device}" --wave regular --H 0.25 --T 2.8 --out out/main
/usr/bin/python3 tools/plot_power_curve.py out/main --output out/main/power_curve.png
echo "== results in out/main/ (optimum.json, power_curve.csv, power_curve.png)"
