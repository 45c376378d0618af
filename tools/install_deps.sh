#!/usr/bin/env bash
# Installs every Debian package Singletrack needs to build, test and play.
# Idempotent: packages already present are skipped. Runs apt-get as root, or through sudo.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev          # rigid-body physics
  libembree-dev          # ray queries (probing, baking)
  libglfw3-dev libglew-dev libglm-dev   # window, GL loader, maths
  libassimp-dev          # mesh import
  libtomlplusplus-dev    # TOML content and scenario files
  libcli11-dev           # command lines
  nlohmann-json3-dev     # summary JSON
  libspng-dev            # 16-bit PNG heightmaps
  libstb-dev             # image helpers
  libimgui-dev           # HUD, menus and panels of play
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev          # eigenvalues and least squares in the physics tests
  clang-format
  xvfb xauth libgl1-mesa-dri mesa-utils  # headless rendering tests
  gnuplot-nox            # tools/plot_telemetry
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
  python3-pandas python3-distributed                     # its sweeps: tables, Dask clusters
  python3-torch                                          # examples/train_lap.py and its test
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install_deps: error: missing packages (${missing[*]}) and not root, and sudo is not available." >&2
  echo "install_deps: run as root: apt-get install -y ${missing[*]}" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
