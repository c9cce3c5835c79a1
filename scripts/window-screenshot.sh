#!/usr/bin/env bash
# Makes docs/images/sharksim-window.png: the main window on the bundled sample, mid-track, under
# Xvfb. Look at the picture before committing it. Usage: scripts/window-screenshot.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
xvfb-run -a -s "-screen 0 1920x1080x24" "$build/src/app/sharksim" \
  "$root/data/sample_leopard_shark_auv.csv" --time 300 --window-size 1440x900 \
  --screenshot "$root/docs/images/sharksim-window.png"
echo "wrote docs/images/sharksim-window.png"
