#!/usr/bin/env bash
# clang-tidy over src/ with the project's .clang-tidy (every finding is an error). Needs the
# build's compile_commands.json and generated headers: run scripts/build.sh first.
# Usage: scripts/tidy.sh [BUILD_DIR]   (default build/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
if [ ! -f "$build/compile_commands.json" ]; then
  echo "tidy: no $build/compile_commands.json; run scripts/build.sh first" >&2
  exit 2
fi
"$root/scripts/setup.sh" --tidy
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
# run-clang-tidy exits non-zero on any finding (WarningsAsErrors: '*').
if run-clang-tidy -p "$build" -j "$(nproc)" -quiet "$root/src/" >"$log" 2>&1; then
  echo "tidy: $(grep -c '^clang-tidy' "$log") files clean"
else
  grep -E "(warning|error):" "$log" | sed -E 's/\x1b\[[0-9;]*m//g' | sort -u >&2
  echo "tidy: findings above (checks in .clang-tidy)" >&2
  exit 1
fi
