#!/usr/bin/env bash
# Installs wecsph's Debian packages (as root, Debian 12), configures with CMake and builds into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(g++ cmake ninja-build git pkg-config
  libeigen3-dev libnlopt-cxx-dev libsundials-dev libhdf5-dev libgtest-dev libcli11-dev
  libtomlplusplus-dev libfmt-dev libspdlog-dev
  python3 python3-numpy python3-h5py python3-matplotlib)
missing=()
for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "== configuring and building (Release) in build/"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
