#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan; build-fuzz/) and runs each.
#   scripts/fuzz.sh [SECONDS]       fuzz each target for SECONDS (default 60), seeded from
#                                   data/, tests/data/ and tests/fuzz/corpus/
#   scripts/fuzz.sh --regression    run the checked-in corpus once through each target
#   scripts/fuzz.sh --ci            the regression run, then a fixed number of runs per target
#                                   from seed 1: the same search every time (CI)
# A finding aborts with the input saved as build-fuzz/crash-*; add it to tests/fuzz/corpus/ once
# fixed, so it stays a regression test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
"$root/scripts/setup.sh" --fuzz  # the project's packages, clang and libFuzzer
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" "${generator[@]}" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHARKSIM_FUZZ=ON
fi
cmake --build "$build" --parallel "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
# A reader may use at most 300 MB on any input (docs/reliability.md).
limits=(-rss_limit_mb=300 -malloc_limit_mb=300 -timeout=5)
csv_seeds=("$root/tests/fuzz/corpus/csv")
mat_seeds=("$root/tests/fuzz/corpus/mat")
regression() {
  for target in fuzz_csv_reader fuzz_pipeline; do
    "$build/tests/fuzz/$target" "${limits[@]}" -runs=0 "${csv_seeds[@]}"
  done
  "$build/tests/fuzz/fuzz_mat_reader" "${limits[@]}" -runs=0 "${mat_seeds[@]}"
}
work="$build/corpus"
# Per target: time, or for --ci a fixed number of runs from seed 1 (the same search every time,
# about 45 s each on 2 cores).
csv_run=() pipeline_run=() mat_run=()
case "${1:-}" in
  --regression)
    regression
    exit 0
    ;;
  --ci)
    regression
    rm -rf "$work"
    csv_run=(-seed=1 -runs=100000)
    pipeline_run=(-seed=1 -runs=40000)
    mat_run=(-seed=1 -runs=150000)
    ;;
  *)
    seconds="${1:-60}"
    csv_run=(-max_total_time="$seconds")
    pipeline_run=(-max_total_time="$seconds")
    mat_run=(-max_total_time="$seconds")
    ;;
esac
mkdir -p "$work/csv" "$work/pipeline" "$work/mat"
# Seeds: the bundled tracks' first 4 KiB (whole files make every run slow), and the corpus.
for f in "$root"/data/*.csv "$root"/tests/data/*.csv; do
  [ -f "$f" ] && head -c 4096 "$f" > "$work/csv/$(basename "$f")"
done
cp "$work"/csv/* "$work/pipeline/"
cd "$build"
"$build/tests/fuzz/fuzz_csv_reader" "${limits[@]}" "${csv_run[@]}" \
  -dict="$root/tests/fuzz/csv.dict" "$work/csv" "${csv_seeds[@]}"
"$build/tests/fuzz/fuzz_pipeline" "${limits[@]}" "${pipeline_run[@]}" \
  -dict="$root/tests/fuzz/csv.dict" "$work/pipeline" "${csv_seeds[@]}"
"$build/tests/fuzz/fuzz_mat_reader" "${limits[@]}" "${mat_run[@]}" -max_len=4096 \
  "$work/mat" "${mat_seeds[@]}"
