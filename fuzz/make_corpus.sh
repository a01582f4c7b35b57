#!/usr/bin/env bash
# Seed corpora for the fuzz targets, from the shipped scenarios, the
# committed solver-option seeds and plans written by the library.
# Usage: fuzz/make_corpus.sh SOURCE_DIR CORPUS_DIR SEED_PLANS_PROGRAM
set -euo pipefail
src=$1 corpus=$2 seed_plans=$3
mkdir -p "$corpus"/scenario "$corpus"/plan "$corpus"/solver_options
find "$src"/scenarios -name '*.yaml' -o -name '*.json' |
  grep -v '\.plan\.json$' | while read -r f; do
    cp "$f" "$corpus/scenario/$(basename "$(dirname "$f")")-$(basename "$f")"
  done
cp "$src"/fuzz/seeds/solver_options/* "$corpus"/solver_options/
cp "$src"/fuzz/regressions/scenario/* "$corpus"/scenario/ 2>/dev/null || true
cp "$src"/fuzz/regressions/plan/* "$corpus"/plan/ 2>/dev/null || true
cp "$src"/fuzz/regressions/solver_options/* "$corpus"/solver_options/ \
  2>/dev/null || true
# Scenarios that load without an initial plan (test3 needs test2's plan).
ASAN_OPTIONS=detect_leaks=0 "$seed_plans" "$corpus"/plan \
  "$src"/scenarios/paper/test1.yaml "$src"/scenarios/examples/small.json \
  "$src"/scenarios/examples/drones-3d.yaml \
  "$src"/scenarios/security/patrol.yaml >/dev/null
