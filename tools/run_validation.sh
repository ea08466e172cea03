#!/usr/bin/env bash
# Sets everything up and runs the long validation runs (ctest label `validation`; hours on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
ctest --test-dir build -L validation --output-on-failure "$@"
