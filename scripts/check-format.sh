#!/usr/bin/env bash
# Fails when any C++ file the project tracks differs from what clang-format (.clang-format)
# makes of it; CI runs it first. Fix with: clang-format -i FILE...
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
"$(dirname "${BASH_SOURCE[0]}")/setup.sh" >/dev/null
git ls-files -z '*.cpp' '*.h' '*.c' | xargs -0 clang-format --dry-run -Werror
echo "format: $(git ls-files '*.cpp' '*.h' '*.c' | wc -l) files clean"
