#!/usr/bin/python3
"""Time, peak memory and iterations of `vigil solve` against problem size.

    /usr/bin/python3 bench/scale_curves.py --vigil build/release/tools/vigil/vigil \
        [--sizes 3x40,10x100,30x300,100x1000,300x1000,1000x1000] \
        [--threads 2] [--time-limit 600] [--method admm|augmented_lagrangian] \
        [--out bench/results/scale] [--figure docs/figures/scale-curves.png]
    /usr/bin/python3 bench/scale_curves.py --table   # the Markdown table

For each size AGENTSxSTEPS: `vigil generate --agents A --steps T --seed
2026`, then `vigil solve --straight-line -v --threads N --time-limit L`
(with `solver: method: ...` appended to the scenario when --method is
given).  Measured per solve: wall seconds, user + system CPU seconds and
peak RSS of the solve process (wait4), its status, iterations, objective
evaluations, the verifier's worst violation and the objectives, from the
plan and the solver's full report.  Appends one JSON row per size to
OUT/results.jsonl (rows of an earlier run of the same size, method and
threads are replaced) and redraws the figure from every row.  Needs only
Python 3 to measure and Debian's python3-matplotlib to plot.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)


def run_measured(args, stdout, stderr):
    """Runs args; returns (exit code, wall s, CPU s, peak RSS bytes)."""
    start = time.monotonic()
    child = subprocess.Popen(args, stdout=stdout, stderr=stderr)
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - start
    cpu = usage.ru_utime + usage.ru_stime
    return child.returncode, wall, cpu, usage.ru_maxrss * 1024


def report_count(report, label):
    """The integer after `label` in the solver's full report, or None."""
    match = re.search(r"^" + re.escape(label) + r"\s+(\d+)\s*$", report,
                      re.MULTILINE)
    return int(match.group(1)) if match else None


def measure(vigil, agents, steps, threads, time_limit, method, work):
    load_before = os.getloadavg()[0]
    scenario = os.path.join(work, "scenario.yaml")
    plan = os.path.join(work, "plan.json")
    subprocess.run([vigil, "generate", "--agents", str(agents), "--steps",
                    str(steps), "--seed", "2026", "-o", scenario], check=True)
    if method:
        with open(scenario, "a", encoding="utf-8") as f:
            f.write("solver:\n  method: %s\n" % method)
    log = os.path.join(work, "solve.log")
    with open(log, "w", encoding="utf-8") as err, \
            open(os.devnull, "w", encoding="utf-8") as out:
        code, wall, cpu, rss = run_measured(
            [vigil, "solve", scenario, "-o", plan, "--straight-line", "-v",
             "--threads", str(threads), "--time-limit", str(time_limit)],
            out, err)
    with open(log, encoding="utf-8") as f:
        report = f.read()
    row = {"agents": agents, "steps": steps, "threads": threads,
           "method": method or "default", "time_limit": time_limit,
           "exit_code": code, "wall_seconds": wall, "cpu_seconds": cpu,
           "peak_rss_bytes": rss, "load_before": load_before}
    if os.path.exists(plan):
        with open(plan, encoding="utf-8") as f:
            p = json.load(f)
        row.update({"status": p["status"], "iterations": p["iterations"],
                    "objective": p["objective"],
                    "worst_violation": p["violations"]["worst"],
                    "solver_seconds": p["timing"]["total"]})
        os.remove(plan)
    row["objective_evaluations"] = report_count(report,
                                                "Objective evaluations")
    row["initial_objective"] = None
    match = re.search(r"^Initial objective\s+(\S+)", report, re.MULTILINE)
    if match:
        row["initial_objective"] = float(match.group(1))
    row["load_after"] = os.getloadavg()[0]
    return row


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def same_run(a, b):
    keys = ("agents", "steps", "threads", "method")
    return all(a.get(k) == b.get(k) for k in keys)


def print_table(rows):
    """The rows as the Markdown table of docs/benchmarks.md."""
    print("| size | method | status | iterations | evaluations / iteration "
          "| wall | CPU | peak RSS | worst violation | objective |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in sorted(rows, key=lambda r: (r["method"], r["agents"] * r["steps"])):
        it = r.get("iterations") or 0
        ev = r.get("objective_evaluations")
        per = "%.1f" % (ev / it) if ev and it else "-"
        objective = ("%.4g -> %.4g" % (r["initial_objective"], r["objective"])
                     if r.get("initial_objective") is not None
                     and r.get("objective") is not None else "-")
        print("| %dx%d | %s | %s | %d | %s | %.1f s | %.1f s | %.0f MiB | %.2g m "
              "| %s |" % (r["agents"], r["steps"], r["method"],
                          r.get("status", "-"), it, per, r["wall_seconds"],
                          r["cpu_seconds"], r["peak_rss_bytes"] / 2**20,
                          r.get("worst_violation", float("nan")), objective))


def plot(rows, figure):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for method in sorted({r["method"] for r in rows}):
        mine = sorted((r for r in rows if r["method"] == method),
                      key=lambda r: r["agents"] * r["steps"])
        x = [r["agents"] * r["steps"] for r in mine]
        axes[0].loglog(x, [r["cpu_seconds"] for r in mine], "o-",
                       label=method + " CPU")
        axes[0].loglog(x, [r["wall_seconds"] for r in mine], "s--",
                       label=method + " wall")
        axes[1].loglog(x, [r["peak_rss_bytes"] / 2**20 for r in mine], "o-",
                       label=method)
        axes[2].semilogx(x, [r.get("iterations", 0) for r in mine], "o-",
                         label=method)
        for r, xi in zip(mine, x):
            if r.get("status") != "CONVERGED":
                axes[2].annotate(r.get("status", "?").lower(),
                                 (xi, r.get("iterations", 0)), fontsize=7)
    axes[0].set_ylabel("seconds")
    axes[1].set_ylabel("peak RSS (MiB)")
    axes[2].set_ylabel("iterations")
    for ax, title in zip(axes, ("time", "memory", "iterations")):
        ax.set_xlabel("agents x steps")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figure, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--vigil", default="")
    parser.add_argument("--sizes",
                        default="3x40,10x100,30x300,100x1000,300x1000,"
                                "1000x1000")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--time-limit", type=float, default=600.0)
    parser.add_argument("--method", default="")
    parser.add_argument("--out", default=os.path.join(REPO, "bench", "results",
                                                      "scale"))
    parser.add_argument("--figure", default=os.path.join(
        REPO, "docs", "figures", "scale-curves.png"))
    parser.add_argument("--table", action="store_true",
                        help="print the Markdown table of OUT/results.jsonl "
                             "and exit")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    results = os.path.join(args.out, "results.jsonl")
    if args.table:
        print_table(read_rows(results))
        return 0
    if not args.vigil:
        parser.error("--vigil is required to measure")
    for size in args.sizes.split(","):
        agents, steps = (int(v) for v in size.lower().split("x"))
        with tempfile.TemporaryDirectory() as work:
            row = measure(os.path.abspath(args.vigil), agents, steps,
                          args.threads, args.time_limit, args.method, work)
        print(json.dumps(row), flush=True)
        rows = [r for r in read_rows(results) if not same_run(r, row)]
        rows.append(row)
        with open(results, "w", encoding="utf-8") as f:
            for r in sorted(rows, key=lambda r: (r["method"],
                                                 r["agents"] * r["steps"])):
                f.write(json.dumps(r) + "\n")
        try:
            plot(rows, args.figure)
        except ImportError:
            print("scale_curves: no matplotlib, figure not drawn",
                  file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
