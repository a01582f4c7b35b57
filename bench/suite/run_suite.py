#!/usr/bin/python3
"""Runs the solver benchmark suite against a `vigil` binary.

    bench/suite/run_suite.py --vigil build/release/tools/vigil/vigil --tier small

Every problem of the tier (manifest.json: smoke < small < full) is solved
from the straight line with default options and one thread
(`vigil solve SCENARIO -o PLAN --straight-line --threads 1`, plus
`--method M` when given); the plan is
then checked by the independent verifier (`vigil verify`).  One JSON row per
problem goes to OUT/results.jsonl and OUT/results.csv (default
bench/results/<tier>/), and a table per problem class to stdout.

The exit code is non-zero when a check fails: a crash or an unexpected exit
code, a plan that claims CONVERGED but does not verify, a feasible problem
marked `must_converge` that does not converge, an INFEASIBLE report on a
problem with a witness plan (a false INFEASIBLE), or an infeasible problem
reported INFEASIBLE without naming one of its culprits.  Everything else
(convergence elsewhere, objectives against the references) is reported, not
asserted: the suite measures, the smoke guards.
"""

import argparse
import csv
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
TIERS = ("smoke", "small", "full")
TOLERANCE = 1e-6  # metres, the verifier's default tolerance
NEAR_REFERENCE = 0.01  # "reference quality": within 1 % of the reference
FIELDS = ("id", "class", "expect", "status", "exit_code", "iterations",
          "cpu_seconds", "wall_seconds", "violation", "verified", "objective",
          "start_objective", "reference", "ratio", "improvement",
          "reported_culprits", "culprit_named", "check")


# `vigil solve`'s exit code for a scenario it refuses (docs/cli.md), and the
# status a row gets when an infeasible problem is refused at load.
EXIT_BAD_SCENARIO = 65
REJECTED = "REJECTED_AT_LOAD"


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd, timeout=None):
    """(exit code, stdout, stderr, cpu seconds, wall seconds) of cmd."""
    cpu0, wall0 = child_cpu(), time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        rc, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, out, err = "timeout", e.stdout or "", e.stderr or ""
    return rc, out, err, child_cpu() - cpu0, time.monotonic() - wall0


def load_manifest(path):
    with open(path) as f:
        manifest = json.load(f)
    if manifest.get("format") != "vigil-suite/1":
        sys.exit(f"{path}: format: expected vigil-suite/1")
    return manifest["problems"]


def load_references(path):
    if not path or not os.path.exists(path):
        return {}
    with open(path) as f:
        return json.load(f).get("problems", {})


def in_tier(problem, tier):
    return TIERS.index(problem.get("tier", "full")) <= TIERS.index(tier)


def scenario_path(problem, vigil, work):
    """The scenario file of a problem: in the repository, or generated."""
    if "scenario" in problem:
        return os.path.normpath(os.path.join(HERE, problem["scenario"]))
    g = problem["generate"]
    path = os.path.join(work, problem["id"] + ".yaml")
    cmd = [vigil, "generate", "--agents", str(g["agents"]), "--steps",
           str(g["steps"]), "--seed", str(g["seed"]), "-o", path] + g["flags"]
    rc, _, err, _, _ = run(cmd)
    if rc != 0:
        raise RuntimeError(f"vigil generate failed ({rc}): {err.strip()}")
    return path


def ratio_and_improvement(objective, start, reference):
    if objective is None or reference is None:
        return None, None
    ratio = objective / reference if reference != 0 else None
    gain = start - reference if start is not None else None
    improvement = (start - objective) / gain if gain and gain > 0 else None
    return ratio, improvement


def check(problem, row):
    """The smoke's assertions; '' when they hold, else what failed."""
    if row["status"] == REJECTED:
        return "" if row["culprit_named"] else (
            "refused at load without naming a culprit " +
            str(problem["culprits"]))
    if row["exit_code"] not in (0, 1):
        return f"vigil solve exited {row['exit_code']}"
    if row["status"] == "CONVERGED" and not row["verified"]:
        return f"CONVERGED but the verifier measures {row['violation']:.3g} m"
    if problem["expect"] == "feasible":
        if problem.get("must_converge") and not (row["status"] == "CONVERGED"
                                                 and row["verified"]):
            return f"must converge, ended {row['status']}"
        if row["status"] == "INFEASIBLE" and problem.get("witness"):
            return "false INFEASIBLE (the witness plan is feasible)"
    elif row["status"] == "INFEASIBLE" and not row["culprit_named"]:
        return "INFEASIBLE without naming a culprit " + str(problem["culprits"])
    return ""


def check_manifest(problems, vigil):
    """What is wrong with the manifest: ids, fields, files, witnesses."""
    errors, ids = [], set()
    for p in problems:
        pid = p.get("id", "?")
        if pid in ids:
            errors.append(f"{pid}: id given twice")
        ids.add(pid)
        if p.get("tier") not in TIERS:
            errors.append(f"{pid}: tier: expected one of {', '.join(TIERS)}")
        if p.get("expect") not in ("feasible", "infeasible"):
            errors.append(f"{pid}: expect: expected feasible or infeasible")
        if p.get("expect") == "infeasible" and not p.get("culprits"):
            errors.append(f"{pid}: culprits: an infeasible problem names them")
        if ("scenario" in p) == ("generate" in p):
            errors.append(f"{pid}: give either scenario or generate")
        if p.get("initial_from") and p["initial_from"] not in ids:
            errors.append(f"{pid}: initial_from: {p['initial_from']} is not an "
                          "earlier problem")
        for key in ("scenario", "witness"):
            if key in p and not os.path.exists(os.path.join(HERE, p[key])):
                errors.append(f"{pid}: {key}: no file {p[key]}")
        files = [os.path.join(HERE, p[k]) for k in ("scenario", "witness") if k in p]
        if p.get("witness") and len(files) == 2 and all(map(os.path.exists, files)):
            rc, out, _, _, _ = run([vigil, "verify"] + files +
                                   ["--tolerance", str(TOLERANCE)])
            if rc != 0:
                errors.append(f"{pid}: witness: vigil verify exits {rc}: "
                              f"{out.strip()[-300:]}")
    return errors


def solve(problem, vigil, work, plans, references, args):
    scenario = scenario_path(problem, vigil, work)
    plan = os.path.join(work, problem["id"] + ".plan.json")
    cmd = [vigil, "solve", scenario, "-o", plan, "--threads", "1"]
    if problem.get("initial_from"):
        if problem["initial_from"] not in plans:
            raise RuntimeError(f"no plan of {problem['initial_from']} to start from")
        cmd += ["--initial", plans[problem["initial_from"]]]
    else:
        cmd += ["--straight-line"]
    if args.time_limit:
        cmd += ["--time-limit", str(args.time_limit)]
    if args.method:
        cmd += ["--method", args.method]
    rc, out, err, cpu, wall = run(cmd, timeout=args.timeout)
    row = {"id": problem["id"], "class": problem["class"],
           "expect": problem["expect"], "exit_code": rc, "status": None,
           "iterations": None, "cpu_seconds": round(cpu, 4),
           "wall_seconds": round(wall, 4), "violation": None,
           "verified": False, "objective": None, "reported_culprits": [],
           "culprit_named": None}
    if os.path.exists(plan):
        plans[problem["id"]] = plan
        with open(plan) as f:
            p = json.load(f)
        row["status"] = p.get("status")
        row["iterations"] = p.get("iterations")
        row["objective"] = p.get("objective")
        row["reported_culprits"] = p.get("infeasible", [])
        vrc, _, _, _, _ = run([vigil, "verify", scenario, plan, "--tolerance",
                               str(TOLERANCE)])
        row["verified"] = vrc == 0
        row["violation"] = (p.get("violations") or {}).get("worst")
    else:
        # Paths relative to the checkout, so that rows do not depend on
        # where it lies.
        row["stderr"] = err.strip().replace(REPO + os.sep, "")[-500:]
        if rc == EXIT_BAD_SCENARIO and problem["expect"] == "infeasible":
            # Refused at load (e.g. goals closer than the separation): the
            # error message names the field at fault.
            row["status"] = REJECTED
            row["reported_culprits"] = [c for c in problem["culprits"]
                                        if c in row["stderr"]]
    if problem["expect"] == "infeasible":
        row["culprit_named"] = bool(set(row["reported_culprits"]) &
                                    set(problem["culprits"]))
    ref = references.get(problem["id"], {})
    row["reference"] = ref.get("objective")
    row["start_objective"] = ref.get("start_objective")
    ratio, imp = ratio_and_improvement(
        row["objective"] if row["verified"] else None, row["start_objective"],
        row["reference"])
    row["ratio"] = None if ratio is None else round(ratio, 6)
    row["improvement"] = None if imp is None else round(imp, 6)
    row["check"] = check(problem, row)
    return row


def fmt(x, spec):
    return "-" if x is None else format(x, spec)


def class_table(rows):
    """One line per problem class: counts, medians, worst."""
    classes = {}
    for r in rows:
        classes.setdefault(r["class"], []).append(r)
    head = ("| class | n | converged+verified | infeasible named | median it "
            "| median CPU s | median ratio | worst ratio | median improvement |")
    lines = [head, "|" + "---|" * 9]
    for name, rs in classes.items():
        ok = sum(r["status"] == "CONVERGED" and r["verified"] for r in rs)
        inf = [r for r in rs if r["expect"] == "infeasible"]
        named = sum(r["status"] in ("INFEASIBLE", REJECTED) and
                    bool(r["culprit_named"]) for r in inf)
        its = [r["iterations"] for r in rs if r["iterations"] is not None]
        cpu = [r["cpu_seconds"] for r in rs]
        ratios = [r["ratio"] for r in rs if r["ratio"] is not None]
        imps = [r["improvement"] for r in rs if r["improvement"] is not None]
        med = lambda v: statistics.median(v) if v else None  # noqa: E731
        lines.append(
            f"| {name} | {len(rs)} | {ok if not inf else '-'} | "
            f"{f'{named}/{len(inf)}' if inf else '-'} | {fmt(med(its), '.0f')} | "
            f"{fmt(med(cpu), '.3g')} | {fmt(med(ratios), '.4f')} | "
            f"{fmt(max(ratios) if ratios else None, '.4f')} | "
            f"{fmt(med(imps), '.3f')} |")
    return "\n".join(lines)


def write_rows(rows, out):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "results.jsonl"), "w") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")
    with open(os.path.join(out, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (";".join(v) if isinstance(v, list) else v)
                        for k, v in r.items()})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--vigil", required=True, help="path of the vigil binary")
    ap.add_argument("--tier", choices=TIERS, default="small")
    ap.add_argument("--manifest", default=os.path.join(HERE, "manifest.json"))
    ap.add_argument("--references",
                    default=os.path.join(REPO, "bench", "results", "references.json"))
    ap.add_argument("--out", help="results folder (default bench/results/<tier>)")
    ap.add_argument("--only", help="run only the problems whose id contains this")
    ap.add_argument("--time-limit", type=float,
                    help="solver time limit per problem, seconds (the same for all)")
    ap.add_argument("--method", choices=("admm", "augmented_lagrangian"),
                    help="solver method for every problem (vigil solve "
                    "--method; default: each scenario's solver.method)")
    ap.add_argument("--timeout", type=float,
                    help="kill a solve after this many wall seconds")
    ap.add_argument("--keep", help="keep generated scenarios and plans in this folder")
    ap.add_argument("--check-manifest", action="store_true",
                    help="only check the manifest (fields, files, witness plans)")
    args = ap.parse_args()
    vigil = os.path.abspath(args.vigil)
    if not os.access(vigil, os.X_OK):
        sys.exit(f"--vigil {args.vigil}: not an executable file")
    if args.check_manifest:
        errors = check_manifest(load_manifest(args.manifest), vigil)
        for e in errors:
            print(f"{args.manifest}: {e}")
        print(f"{args.manifest}: {len(errors)} errors")
        return 1 if errors else 0
    problems = [p for p in load_manifest(args.manifest) if in_tier(p, args.tier)]
    if args.only:
        keep = {p["id"] for p in problems if args.only in p["id"]}
        # A warm-started problem needs the problem it starts from.
        for p in problems:
            if p["id"] in keep and p.get("initial_from"):
                keep.add(p["initial_from"])
        problems = [p for p in problems if p["id"] in keep]
    references = load_references(args.references)
    out = args.out or os.path.join(REPO, "bench", "results", args.tier)
    work = args.keep or tempfile.mkdtemp(prefix="vigil-suite-")
    os.makedirs(work, exist_ok=True)
    rows, plans = [], {}
    try:
        for i, p in enumerate(problems):
            try:
                row = solve(p, vigil, work, plans, references, args)
            except RuntimeError as e:
                row = {"id": p["id"], "class": p["class"], "expect": p["expect"],
                       "check": str(e)}
            rows.append(row)
            print(f"[{i + 1}/{len(problems)}] {p['id']}: {row.get('status')} "
                  f"it {row.get('iterations')} cpu {fmt(row.get('cpu_seconds'), '.2f')} s "
                  f"f {fmt(row.get('objective'), '.5g')} ref {fmt(row.get('reference'), '.5g')}"
                  f"{'  CHECK FAILED: ' + row['check'] if row['check'] else ''}",
                  flush=True)
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    write_rows(rows, out)
    print()
    print(class_table([r for r in rows if "status" in r]))
    failed = [r for r in rows if r["check"]]
    feas = [r for r in rows if r["expect"] == "feasible"]
    conv = sum(r.get("status") == "CONVERGED" and r.get("verified") for r in feas)
    inf = [r for r in rows if r["expect"] == "infeasible"]
    named = sum(r.get("status") in ("INFEASIBLE", REJECTED) and
                bool(r.get("culprit_named")) for r in inf)
    ratios = [r["ratio"] for r in rows if r.get("ratio") is not None]
    print(f"\n{len(rows)} problems; feasible converged and verified {conv}/{len(feas)}; "
          f"infeasible reported with a culprit {named}/{len(inf)}; "
          f"median ratio to reference {fmt(statistics.median(ratios) if ratios else None, '.4f')}"
          f" over {len(ratios)}; rows in {out}")
    for r in failed:
        print(f"CHECK FAILED {r['id']}: {r['check']}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
