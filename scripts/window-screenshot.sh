#!/usr/bin/env bash
# Makes docs/images/sharksim-window.png: the main window on the bundled sample, mid-track, under
# Xvfb. Look at the picture before committing it. Usage: scripts/window-screenshot.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
# From the repository root with relative paths: the status bar names the file as it was given.
cd "$root"
xvfb-run -a -s "-screen 0 1920x1080x24" "$build/src/app/sharksim" \
  data/sample_leopard_shark_auv.csv --time 300 --window-size 1440x900 \
  --screenshot docs/images/sharksim-window.png
echo "wrote docs/images/sharksim-window.png"
# A real Argos track, in the map view it opens in.
xvfb-run -a -s "-screen 0 1920x1080x24" "$build/src/app/sharksim" \
  data/bearded_seal_argos_alaska.csv --individual EB2011_3001 --time 9000000 \
  --window-size 1440x900 --screenshot docs/images/sharksim-window-seal.png
echo "wrote docs/images/sharksim-window-seal.png"
