#!/usr/bin/env bash
# First command of the README: install what is missing, build, and open the desktop application
# on the bundled synthetic leopard shark track. Extra arguments go to the application.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
sample="$root/data/sample_leopard_shark_auv.csv"
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run-sample: no display found; set DISPLAY, or run it inside xvfb-run for a headless check." >&2
  exit 2
fi
exec "$root/build/src/app/sharksim" "$sample" "$@"
