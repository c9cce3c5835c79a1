#!/usr/bin/env bash
# Second command of the README (and all that CI runs): install what is missing, build, and run the
# whole test suite under a virtual X display (VTK needs one to render).
# Usage: scripts/test.sh [--asan]   (--asan: AddressSanitizer + UBSan build in build-asan)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
build_dir="$root/build"
if [ "${1:-}" = "--asan" ]; then
  build_dir="$root/build-asan"
  "$root/scripts/build.sh" --asan "$build_dir"
  export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
else
  "$root/scripts/build.sh" "$build_dir"
fi
cd "$build_dir"
# -noreset: an X server resets when its last client leaves and refuses connections meanwhile;
# test processes come and go, so without it one can meet the reset (docs/build.md).
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --output-on-failure --timeout 600 \
  -j "$(nproc)"
