#!/usr/bin/env python3
"""Checks that warm starts are exact on the suite: N + N iterations from a
saved plan equal 2 N iterations in one solve.

For each problem of the tier, each method and each N of --iterations
(default 100 and 5: the augmented Lagrangian converges in fewer than 100
outer iterations on most problems):

  vigil solve S -o A --straight-line --max-iterations N
  vigil solve S -o B --initial A     --max-iterations N
  vigil solve S -o C --straight-line --max-iterations 2N

and B must equal C: the same status, every position and the objective
within --tolerance (absolute), and B's solver state used (no warm-start
warning).  A problem whose first solve ends before N iterations (converged,
infeasible, ...) has nothing to continue: it is counted as "ended" and
skipped, as is one the loader refuses.  Needs Python 3 with PyYAML (python3-yaml) and a vigil binary.

  bench/suite/check_warm_start.py --vigil build/release/tools/vigil/vigil

Exit code 1 when any problem mismatches or a solve fails.
"""

import argparse
import json
import os
import sys
import tempfile

import yaml

import run_suite

METHODS = ("admm", "augmented_lagrangian")
FAILED_EXITS = {"timeout"}


def with_method(scenario, method, work):
    """A copy of the scenario that solves with `method`."""
    with open(scenario) as f:
        data = yaml.safe_load(f)
    data.setdefault("solver", {})["method"] = method
    path = os.path.join(work, f"{os.path.basename(scenario)}.{method}.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(data, f)
    return path


def read_plan(path):
    with open(path) as f:
        return json.load(f)


def max_position_difference(a, b):
    worst = 0.0
    for agent_a, agent_b in zip(a["agents"], b["agents"]):
        for pa, pb in zip(agent_a["positions"], agent_b["positions"]):
            worst = max(worst, max(abs(x - y) for x, y in zip(pa, pb)))
    return worst


def solve(vigil, scenario, out, iterations, initial=None):
    cmd = [vigil, "solve", scenario, "-o", out, "--threads", "1",
           "--max-iterations", str(iterations)]
    cmd += ["--initial", initial] if initial else ["--straight-line"]
    rc, _, err, _, _ = run_suite.run(cmd, timeout=600)
    return rc, err


def check(vigil, scenario, method, work, n, tolerance):
    """(verdict, detail): "same", "ended", "mismatch" or "failed"."""
    path = with_method(scenario, method, work)
    first, resumed, whole = (os.path.join(work, x + ".plan")
                             for x in ("first", "resumed", "whole"))
    rc, err = solve(vigil, path, first, n)
    if rc == run_suite.EXIT_BAD_SCENARIO:
        return "ended", "refused at load"
    if rc not in (0, 1):
        return "failed", f"first solve exited {rc}: {err.strip()[-200:]}"
    a = read_plan(first)
    if a.get("status") != "MAX_ITERATIONS" or a.get("iterations") != n:
        return "ended", f"{a.get('status')} at {a.get('iterations')}"
    rc, err = solve(vigil, path, resumed, n, initial=first)
    if rc not in (0, 1):
        return "failed", f"resumed solve exited {rc}: {err.strip()[-200:]}"
    if "warm start" in err and "warning" in err:
        return "mismatch", "state not used: " + err.strip()[-200:]
    rc, err = solve(vigil, path, whole, 2 * n)
    if rc not in (0, 1):
        return "failed", f"whole solve exited {rc}: {err.strip()[-200:]}"
    b, c = read_plan(resumed), read_plan(whole)
    dq = max_position_difference(b, c)
    df = abs(b["objective"] - c["objective"])
    same = (b.get("status") == c.get("status") and dq <= tolerance and
            df <= tolerance and b.get("iterations") == c.get("iterations"))
    detail = (f"{b.get('status')}/{c.get('status')} iterations "
              f"{b.get('iterations')}/{c.get('iterations')} positions {dq:.3g} "
              f"objective {df:.3g}")
    return ("same" if same else "mismatch"), detail


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--vigil", required=True, help="path of the vigil binary")
    ap.add_argument("--tier", choices=run_suite.TIERS, default="small")
    ap.add_argument("--manifest",
                    default=os.path.join(run_suite.HERE, "manifest.json"))
    ap.add_argument("--only", help="only the problems whose id contains this")
    ap.add_argument("--method", choices=METHODS, help="one method (default both)")
    ap.add_argument("--iterations", default="100,5",
                    help="N: the first solve's iterations, comma-separated "
                         "(default 100,5)")
    ap.add_argument("--tolerance", type=float, default=1e-9)
    args = ap.parse_args()
    problems = [p for p in run_suite.load_manifest(args.manifest)
                if run_suite.in_tier(p, args.tier) and
                (not args.only or args.only in p["id"])]
    methods = [args.method] if args.method else list(METHODS)
    splits = [int(n) for n in args.iterations.split(",")]
    counts = {}
    bad = []
    with tempfile.TemporaryDirectory() as work:
        for problem in problems:
            try:
                scenario = run_suite.scenario_path(problem, args.vigil, work)
            except RuntimeError as error:
                bad.append((problem["id"], "-", "failed", str(error)))
                continue
            for method in methods:
                for n in splits:
                    verdict, detail = check(args.vigil, scenario, method, work,
                                            n, args.tolerance)
                    counts[verdict] = counts.get(verdict, 0) + 1
                    print(f"{problem['id']:36s} {method:20s} {n:4d} "
                          f"{verdict:9s} {detail}", flush=True)
                    if verdict in ("mismatch", "failed"):
                        bad.append((problem["id"], method, str(n), verdict,
                                    detail))
    print("\n" + ", ".join(f"{k}: {v}" for k, v in sorted(counts.items())))
    for row in bad:
        print("  ".join(row))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
