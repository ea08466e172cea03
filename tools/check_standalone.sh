#!/usr/bin/env bash
# Checks that the repository needs nothing beside it (issue 19, part 1).
#
#   bash tools/check_standalone.sh --references   # no tracked source, test, tool, scene or CMake file
#                                                 # names a path outside the repository (ctest runs this)
#   bash tools/check_standalone.sh                # git-clones HEAD into an empty temporary folder (no
#                                                 # folder beside it), configures, builds wec,
#                                                 # test_common, test_sph and test_rom, runs the four
#                                                 # tests that used to read data beside the
#                                                 # repository, and runs the main job's optimisation
#   bash tools/check_standalone.sh --full         # the same clone, then the README's two commands
#                                                 # (tools/run_tests.sh and tools/run_main.sh) in it
#
# The clone is of the committed HEAD: uncommitted changes are not in it. Builds run at nice 15 with
# -j 2 (WECSPH_JOBS overrides). The temporary folder is removed on exit (WECSPH_KEEP=1 keeps it).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-clone}

# Paths to reference data outside the repository, as the code once spelled them (the parent
# folder's reference-data directory, its environment variable, its absolute path). Assembled
# from parts, so that this script, which reads nothing outside, does not spell them itself.
outside=shar
outside+=ed
pattern="\\.\\./$outside|WECSPH_${outside^^}_DIR|/work/$outside"
if [ "$mode" = "--references" ]; then
  cd "$src"
  # docs/ may name where a table was copied from
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    hits=$(git grep -nE "$pattern" -- . ':!docs/' || true)
  else
    hits=$(grep -rnIE "$pattern" --exclude-dir=docs --exclude-dir='build*' . || true)
  fi
  if [ -n "$hits" ]; then
    echo "files that read or name data outside the repository (copy the table into data/ instead):"
    echo "$hits"
    exit 1
  fi
  echo "no file outside docs/ names a path beside the repository"
  exit 0
fi

tmp=$(mktemp -d)
if [ "${WECSPH_KEEP:-0}" = 1 ]; then echo "== keeping $tmp"; else trap 'rm -rf "$tmp"' EXIT; fi
git clone -q "$src" "$tmp/wecsph"
[ ! -e "$tmp/$outside" ] || { echo "$tmp/$outside exists"; exit 1; }
cd "$tmp/wecsph"
echo "== clone of $(git rev-parse --short=12 HEAD) in $tmp/wecsph"
if [ "$mode" = "--full" ]; then
  bash tools/run_tests.sh
  bash tools/run_main.sh
  exit 0
fi
jobs=${WECSPH_JOBS:-2}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
if grep -q "CMake Warning" build.log; then cat build.log; echo "configure warned"; exit 1; fi
nice -n 15 cmake --build build -j "$jobs" --target wec test_common test_sph test_rom > build.log 2>&1 ||
  { tail -50 build.log; exit 1; }
tests='PistonWavemaker.AmplitudesMatchTheSharedTable|WaveTheory.AgreesWithTheWavemakerTheoryTable'
tests+='|HydrostaticsDeviceFiles.ShippedFilesAreWhatTheGeneratorWrites'
tests+='|HydrostaticsDeviceFiles.GeneratorFormulasReachTheirKnownLimits'
ctest --test-dir build -R "^($tests)\$" --output-on-failure -j "$jobs" | tee ctest.log
# exactly the four ran (a renamed test would otherwise pass by running none)
grep -q "100% tests passed, 0 tests failed out of 4" ctest.log
echo "== the main job's optimisation (tools/run_main.sh without the package install and full build)"
mkdir -p out/main
build/tools/wec optimise cases/wavestar_1to10.sph.toml --wave regular --H 0.25 --T 2.8 --out out/main
/usr/bin/python3 tools/plot_power_curve.py out/main --output out/main/power_curve.png
test -s out/main/power_curve.png
echo "== standalone clone: configured, built, 4 tests passed, main job ran"
