#!/usr/bin/env bash
# Sets everything up (Debian packages, configure, build) and runs the quick test suite (no `validation` label).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
echo "== running tests"
ctest --test-dir build -LE validation --output-on-failure -j 2 "$@"
