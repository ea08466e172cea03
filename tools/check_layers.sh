#!/usr/bin/env bash
# Checks that each library includes only from the libraries below it (issue 19, part 5):
#
#   common/        nothing of wecsph (device geometry, wave theory, the checked TOML reader)
#   sph/  rom/     common/ and themselves: the ROM builds without the SPH solver and back
#   calibration/   common/, sph/, rom/ (it turns SPH runs into the device files the ROM reads)
#   tools/         anything
#
# and that tests/<lib>/ keeps to what its library may include (plus tests/<lib>/ itself).
#
#   bash tools/check_layers.sh [ROOT]     # scans ROOT (default: the repository); ctest runs this
#   bash tools/check_layers.sh --self-test  # a tree with one violation of each kind must fail
#
# It reads every `#include "X/..."` and `#include <X/...>` line of the .hpp/.cpp/.h files.
set -euo pipefail

allowed_for() {  # the top-level folders a file under $1 may include from
  case "$1" in
    common | tests/common) echo "common" ;;
    sph | tests/sph) echo "common sph" ;;
    rom | tests/rom) echo "common rom" ;;
    calibration | tests/calibration) echo "common sph rom calibration" ;;
  esac
}
libs="common sph rom calibration tools"

check() {  # one grep over every file, one awk over its lines
  local root=$1 dir rules=""
  local -a dirs=()
  for dir in common sph rom calibration tests/common tests/sph tests/rom tests/calibration; do
    [ -d "$root/$dir" ] || continue
    dirs+=("$dir")
    rules+="$dir=$(allowed_for "$dir");"
  done
  [ "${#dirs[@]}" -gt 0 ] || return 0
  (cd "$root" && grep -rnE --include='*.hpp' --include='*.cpp' --include='*.h' \
     '^[[:space:]]*#[[:space:]]*include' "${dirs[@]}" || true) |
    awk -v rules="$rules" -v libs="$libs" '
      BEGIN {
        n = split(rules, r, ";")
        for (i = 1; i <= n; ++i) if (r[i] != "") { split(r[i], kv, "="); allow[kv[1]] = kv[2] }
        split(libs, l, " "); for (i in l) lib[l[i]] = 1
      }
      {
        file = $0; sub(/:.*/, "", file)
        text = $0; sub(/^[^:]*:[0-9]*:/, "", text)
        inc = text
        if (!sub(/^[[:space:]]*#[[:space:]]*include[[:space:]]*["<]/, "", inc)) next
        sub(/[">].*/, "", inc)
        if (index(inc, "/") == 0) next                  # <vector>, "local.hpp"
        split(inc, part, "/"); top = part[1]
        if (top == "tests") top = part[2]              # a shared test helper
        if (!(top in lib)) next                        # <Eigen/Dense>, <toml++/toml.h>
        dir = file; sub(/\/.*/, "", dir)
        if (dir == "tests") { split(file, fp, "/"); dir = "tests/" fp[2] }
        if ((" " allow[dir] " ") ~ (" " top " ")) next
        printf "%s: %s  (%s/ may include only from: %s)\n", file, text, dir, allow[dir]
        bad = 1
      }
      END { exit bad }'
}

if [ "${1:-}" = "--self-test" ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp"/{common,sph,rom,calibration,tests/rom}
  echo '#include <vector>' > "$tmp/common/a.hpp"
  echo '#include "common/a.hpp"' > "$tmp/sph/b.hpp"
  echo '#include "common/a.hpp"' > "$tmp/rom/c.hpp"
  printf '#include "sph/b.hpp"\n#include "rom/c.hpp"\n' > "$tmp/calibration/d.cpp"
  check "$tmp" > /dev/null || { echo "self-test: a clean tree was refused"; exit 1; }
  for bad in 'rom/e.cpp:#include "sph/b.hpp"' 'rom/e.cpp:#include <calibration/d.hpp>' \
             'sph/e.cpp:#include "rom/c.hpp"' 'sph/e.cpp:  #  include "calibration/d.hpp"' \
             'common/e.hpp:#include "sph/b.hpp"' 'tests/rom/t.cpp:#include "tests/sph/x.hpp"' \
             'rom/e.cpp:#include "tools/wec/json.hpp"'; do
    f=$tmp/${bad%%:*}
    echo "${bad#*:}" > "$f"
    if check "$tmp" > /dev/null; then echo "self-test: not caught: $bad"; exit 1; fi
    rm "$f"
  done
  echo "self-test: every violation caught, the clean tree accepted"
  exit 0
fi

root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
if ! check "$root"; then
  echo "includes that cross the layers above (move the shared piece to common/ instead)"
  exit 1
fi
echo "every library includes only from the libraries below it"
