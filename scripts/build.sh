#!/usr/bin/env bash
# Configures and builds SharkSim. Usage: scripts/build.sh [--asan] [BUILD_DIR]
# --asan builds with AddressSanitizer + UBSan (default directory build-asan).
# SHARKSIM_WERROR=ON in the environment makes warnings errors (CI does).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sanitize=OFF
build_type=RelWithDebInfo
if [ "${1:-}" = "--asan" ]; then
  sanitize=ON
  build_type=Debug
  shift
  build_dir="${1:-$root/build-asan}"
else
  build_dir="${1:-$root/build}"
fi
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE="$build_type" \
    -DSHARKSIM_SANITIZE="$sanitize" -DSHARKSIM_WERROR="${SHARKSIM_WERROR:-OFF}"
fi
cmake --build "$build_dir" --parallel "$(nproc)"
