#!/usr/bin/env bash
# Builds wecsph with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and runs the
# quick test suite there (every test executable and every `wec` the tests start is instrumented).
#
#   bash tools/run_sanitizers.sh            # the unit-test part: the quick-suite tests that take
#                                           # at most WECSPH_ASAN_MAX_COST seconds (default 5) in
#                                           # the Release build (its ctest cost file, build/Testing/
#                                           # Temporary/CTestCostData.txt, or WECSPH_COST_FILE);
#                                           # without that file, the quick suite less the tests
#                                           # with a COST in tests/long_tests.cmake
#   bash tools/run_sanitizers.sh --all      # the whole quick suite (ctest -LE validation)
#   bash tools/run_sanitizers.sh -R REGEX   # further ctest arguments are passed on
#
# Any report fails the test that caused it: ASan aborts on the first error, UBSan is made fatal
# (-fno-sanitize-recover=all). WECSPH_ASAN_DIR overrides the build folder, WECSPH_JOBS the -j.
#
# Not run by CI: it is a second full build (-O1 with instrumentation; its compile steps took
# about twice the CPU time of the Release ones here: 12.1 min of CPU for the 71 library and wec
# objects) and the instrumented tests run several times slower, so CI's 8 minutes would pass the
# 30-minute budget. Run it by hand before a release and after changing a reader or the solver.
# Build it from a tree nobody edits meanwhile: objects compiled before and after a header changed
# disagree on its layout, which ASan then reports as memory errors.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${WECSPH_ASAN_DIR:-build-asan}
jobs=${WECSPH_JOBS:-2}
all=0
if [ "${1:-}" = "--all" ]; then all=1; shift; fi

# -Wno-maybe-uninitialized: with the sanitizers GCC 12 reports false maybe-uninitialized warnings
# inside libstdc++ (<regex>, std::function), which -Werror would turn into errors
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -Wno-maybe-uninitialized"
if [ ! -f "$dir/CMakeCache.txt" ]; then
  # -O1 -g: the level the sanitizer documentation recommends (readable stacks)
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
fi
echo "== building (address, undefined) in $dir/"
nice -n 15 cmake --build "$dir" -j "$jobs"

# detect_leaks: a leak is a report like any other; OpenMP's and HDF5's process-lifetime
# allocations are not leaks (still reachable at exit), so none are suppressed.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exclude=()
if [ "$all" = 0 ]; then
  # Instrumented at -O1, an SPH scene runs 30-100x slower than in Release: the 2.9 s half-tank dam
  # break did not end in 10 min beside another job. So the default part is what Release runs in
  # 5 s or less: 340 of 365 tests at 2404318, 571 s of wall on 2 jobs beside a 2-thread SPH run.
  cost_file=${WECSPH_COST_FILE:-build/Testing/Temporary/CTestCostData.txt}
  max_cost=${WECSPH_ASAN_MAX_COST:-5}
  if [ -f "$cost_file" ]; then
    long=$(awk -v max="$max_cost" 'NF == 3 && $3 > max { print $1 }' "$cost_file" | paste -sd '|')
    echo "== without the $(echo "$long" | tr '|' '\n' | grep -c .) tests over ${max_cost} s in $cost_file"
  else
    # the names that tests/long_tests.cmake gives a COST: SPH runs of a minute or more in Release
    long=$(sed -n 's/^set_tests_properties(\([A-Za-z0-9_.]*\) .*COST.*/\1/p;s/^set_tests_properties(\([A-Za-z0-9_.]*\)$/\1/p' \
      tests/long_tests.cmake | paste -sd '|')
    echo "== no $cost_file (run the Release suite first): without the long tests of tests/long_tests.cmake"
  fi
  [ -n "$long" ] && exclude=(-E "^($long)\$")
fi
echo "== running the quick suite under the sanitizers${exclude:+ (without the long SPH runs)}"
nice -n 15 ctest --test-dir "$dir" -LE validation "${exclude[@]}" --output-on-failure -j "$jobs" "$@"
