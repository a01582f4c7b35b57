#!/usr/bin/python3
"""Computes the suite's references with IPOPT (bench/ipopt/ipopt_reference).

    nice -n 10 bench/suite/compute_references.py \
        --reference-tool build/release/bench/ipopt/ipopt_reference \
        [--max-size 9000] [--only SUBSTRING] [--redo]

For every feasible problem of the manifest up to --max-size agent-steps
(agents x steps; default 9000, i.e. up to 30x300), one problem at a time,
runs the tool with a CPU cap per IPOPT run (4 s up to 120 agent-steps and
for the hand-written problems, 20 s up to 1000, 60 s up to 9000, 300 s
beyond; both pinnings up to 120, the closest pinning only beyond) and stores its JSON under the problem's id in
bench/results/references.json, after each problem (an interrupted run keeps
what it finished; without --redo, problems already there are skipped).
"""

import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def size(problem):
    g = problem.get("generate")
    return g["agents"] * g["steps"] if g else 0


def cpu_cap(problem):
    s = size(problem)
    return 4 if s <= 120 else 20 if s <= 1000 else 60 if s <= 9000 else 300


def command(tool, problem):
    cmd = [tool]
    if "generate" in problem:
        g = problem["generate"]
        cmd += ["--generate", str(g["agents"]), str(g["steps"]), str(g["seed"])]
        cmd += g["flags"]
    else:
        cmd.append(os.path.normpath(os.path.join(HERE, problem["scenario"])))
        if problem.get("witness"):
            cmd += ["--witness", os.path.join(HERE, problem["witness"])]
    pins = "both" if size(problem) <= 120 else "closest"
    return cmd + ["--cpu-limit", str(cpu_cap(problem)), "--pins", pins]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--reference-tool", required=True)
    ap.add_argument("--manifest", default=os.path.join(HERE, "manifest.json"))
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results",
                                                  "references.json"))
    ap.add_argument("--max-size", type=int, default=9000)
    ap.add_argument("--only")
    ap.add_argument("--redo", action="store_true")
    args = ap.parse_args()
    with open(args.manifest) as f:
        problems = json.load(f)["problems"]
    refs = {"format": "vigil-suite-references/1",
            "about": "IPOPT's best feasible objective per feasible problem "
                     "(bench/ipopt/README.md); written by compute_references.py",
            "command": "nice -n 10 bench/suite/compute_references.py "
                       "--reference-tool build/release/bench/ipopt/ipopt_reference",
            "problems": {}}
    if os.path.exists(args.out):
        with open(args.out) as f:
            refs["problems"] = json.load(f).get("problems", {})
    todo = [p for p in problems if p["expect"] == "feasible"
            and size(p) <= args.max_size
            and (not args.only or args.only in p["id"])
            and (args.redo or p["id"] not in refs["problems"])]
    todo.sort(key=size)
    for i, p in enumerate(todo):
        t0 = time.monotonic()
        r = subprocess.run(command(args.reference_tool, p), capture_output=True,
                           text=True)
        if r.returncode != 0:
            print(f"[{i + 1}/{len(todo)}] {p['id']}: tool failed ({r.returncode}): "
                  f"{r.stderr.strip()[-300:]}", flush=True)
            continue
        row = json.loads(r.stdout)
        refs["problems"][p["id"]] = row
        os.makedirs(os.path.dirname(args.out), exist_ok=True)
        tmp = args.out + ".tmp"
        with open(tmp, "w") as f:
            json.dump(refs, f, indent=1, sort_keys=True)
            f.write("\n")
        os.replace(tmp, args.out)
        print(f"[{i + 1}/{len(todo)}] {p['id']}: reference {row['objective']} "
              f"start {row['start_objective']} ({time.monotonic() - t0:.0f} s)",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
