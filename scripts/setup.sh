#!/usr/bin/env bash
# Installs every Debian 12 package SharkSim needs to build, test and run.
# Idempotent: skips apt entirely when everything is already installed.
# Usage: scripts/setup.sh [--fuzz] [--tidy] [--bench]
#   --fuzz: also clang and libFuzzer, for scripts/fuzz.sh; --tidy: clang-tidy, for scripts/tidy.sh;
#   --bench: SciPy, for the peer baseline bench/pandas_pchip_baseline.py
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libvtk9-qt-dev libqt5charts5-dev libqt5svg5-dev qtbase5-dev libqt5opengl5-dev
  libgeographiclib-dev libglm-dev libmatio-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev libfast-float-dev
  libcli11-dev nlohmann-json3-dev libgdal-dev libgeos-dev
  qgis-common  # Natural Earth 1:10m countries (world_map.gpkg): the land under lon/lat tracks
  xvfb xauth libgl1-mesa-dri mesa-utils ffmpeg imagemagick
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest  # the Python module
  python3-distributed  # sharksim.dask (and dask)
)
for option in "$@"; do
  case "$option" in
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    --tidy) packages+=(clang-tidy) ;;
    --bench) packages+=(python3-scipy) ;;
    *) echo "setup: unknown option $option (expected --fuzz, --tidy or --bench)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
