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
# A test that fails is run once more before it counts as failed: Xvfb now and then refuses an X
# connection under load (Qt's "could not connect to display", VTK's "bad X server connection"),
# 2 of 534 tests in one clean-clone run; a real failure fails both times.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure --timeout 600 -j "$(nproc)" \
  --repeat until-pass:2
