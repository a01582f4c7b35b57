#!/usr/bin/env bash
# The main job: sets up the machine, builds Vigil and solves the paper's three
# experiments in order, each started from the previous plan.  Plans and SVG
# figures go to the folder given as $1 (default: results/paper).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/paper}

tools/setup.sh
log=$(mktemp)
if ! { cmake --preset release && cmake --build --preset release \
         --target vigil_cli -j "$(nproc)"; } >"$log" 2>&1; then
  tail -n 40 "$log" >&2
  echo "run_paper: the build failed (full log: $log)" >&2
  exit 1
fi
rm -f "$log"
vigil=build/release/tools/vigil/vigil
mkdir -p "$out"

previous=""
for test in test1 test2 test3; do
  args=(solve "scenarios/paper/$test.yaml" -o "$out/$test.plan.json"
        --svg "$out/$test.svg" --csv "$out/$test.csv")
  [[ -n "$previous" ]] && args+=(--initial "$previous")
  "$vigil" "${args[@]}" || echo "warning: $test did not converge" >&2
  previous="$out/$test.plan.json"
done

# The published figures: paper section VII (test 1 and 2 agree with the
# authors' saved runs, see ../shared/fixtures/README.md).
python3 tools/paper_table.py "$out"/test1.plan.json "$out"/test2.plan.json \
  "$out"/test3.plan.json
echo "plans and figures: $out/"
