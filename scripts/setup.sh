#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages hemosph needs (only those missing; quiet when all are there)
# and configures + builds a Release build into build/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libbullet-dev libbullet-extras-dev libhdf5-dev libyaml-cpp-dev
  libgtest-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libbenchmark-dev libmuparser-dev libxsimd-dev
  libopenmpi-dev openmpi-bin libhdf5-openmpi-dev
  python3-numpy python3-h5py python3-matplotlib
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing missing Debian packages: ${missing[*]}" >&2
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo_cmd=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs="$(nproc 2>/dev/null || echo 2)"
mkdir -p build
log=build/setup.log
if ! { cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${HEMOSPH_CMAKE_ARGS:-} &&
       cmake --build build -j "$jobs"; } >"$log" 2>&1; then
  tail -n 60 "$log" >&2
  echo "setup: configure/build failed; the full log is $log" >&2
  exit 1
fi
