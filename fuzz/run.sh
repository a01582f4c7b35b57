#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset, clang) and runs each for
# SECONDS seconds (default 20) from the seed corpus.  A crash, leak, timeout
# or sanitizer report fails the run and leaves the input in
# build/fuzz/artifacts/: copy it to fuzz/regressions/<target>/ so that the
# fuzz_regressions test keeps it (docs/robustness.md).
# Usage: fuzz/run.sh [SECONDS] [extra libFuzzer flags]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
build=${VIGIL_FUZZ_BUILD_DIR:-build/fuzz}

cmake --preset fuzz -B "$build" >/dev/null
cmake --build "$build" -j "$(nproc)" >/dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_corpus >/dev/null
corpus=$build/fuzz/corpus
mkdir -p "$build"/artifacts
for target in scenario plan solver_options; do
  # Grown corpora go to a scratch folder: the seeds stay as built.
  work=$build/fuzz/work/$target
  mkdir -p "$work"
  set +e
  ASAN_OPTIONS=detect_leaks=1 "$build/fuzz/fuzz_$target" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$target-" "$@" \
    "$work" "$corpus/$target" 2>&1 |
    grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==|SUMMARY|.*(Crash|crash|leak|Test unit written))' |
    sed "s/^/fuzz_$target: /"
  status=${PIPESTATUS[0]}
  set -e
  if [[ $status -ne 0 ]]; then
    echo "fuzz_$target: FAILED (exit $status); inputs in $build/artifacts" >&2
    exit 1
  fi
done
