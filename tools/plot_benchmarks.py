#!/usr/bin/python3
"""Turns Google Benchmark JSON output of bench/ into the scaling figures of
docs/benchmarks.md.  Needs Debian's matplotlib (python3-matplotlib):

  /usr/bin/python3 tools/plot_benchmarks.py OUT_DIR results/bench/*.json
"""
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SIZE = re.compile(r"^(BM_\w+)/agents:(\d+)/steps:(\d+)")
LABELS = {
    "BM_ObjectiveGradient": "objective value + gradient",
    "BM_JacobianEvaluation": "constraint Jacobian",
    "BM_NormalAssembly": "normal matrix assembly",
    "BM_CholmodFactorization": "CHOLMOD numeric factorisation",
    "BM_CholmodAnalysis": "CHOLMOD analysis (once)",
}


def load(paths):
    """The iteration runs of every file (aggregates such as _mean dropped)."""
    runs = []
    for path in paths:
        with open(path) as f:
            runs.extend(r for r in json.load(f)["benchmarks"]
                        if r.get("run_type", "iteration") == "iteration")
    return runs


def median(values):
    values = sorted(values)
    mid = len(values) // 2
    return values[mid] if len(values) % 2 else 0.5 * (values[mid - 1] +
                                                       values[mid])


def scaling_series(runs):
    """name -> [(agent-steps, CPU ns per agent-step)], the median of the
    runs of a size when it was measured several times (repetitions or
    several files)."""
    samples = {}
    for run in runs:
        match = SIZE.match(run["name"])
        if not match or "s_per_agent_step" not in run:
            continue
        name, agents, steps = match.group(1), int(match.group(2)), int(match.group(3))
        samples.setdefault((name, agents * steps), []).append(
            run["s_per_agent_step"] * 1e9)
    series = {}
    for (name, agent_steps), values in samples.items():
        series.setdefault(name, []).append((agent_steps, median(values)))
    return {k: sorted(v) for k, v in series.items()}


def plot_scaling(series, out_dir):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for name, points in series.items():
        xs = [p[0] for p in points]
        ys = [p[1] for p in points]
        ax.plot(xs, ys, marker="o", label=LABELS.get(name, name))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("agents x steps")
    ax.set_ylabel("CPU time per agent-step [ns]")
    ax.set_title("Cost per agent-step (flat = linear scaling)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, "bench-scaling." + ext), dpi=110)


def plot_map_growth(runs, out_dir):
    points = []
    for run in runs:
        if run["name"].startswith("BM_ObjectiveMapGrowth/"):
            # CPU time: the shared machine's wall time depends on its load.
            points.append((run["map_side_factor"], run["cpu_time"],
                           run["locations"]))
    if not points:
        return
    points.sort()
    fig, ax = plt.subplots(figsize=(5, 3.4))
    ax.plot([p[0] for p in points], [p[1] for p in points], marker="o")
    for side, t, locations in points:
        ax.annotate("%d locations" % locations, (side, t),
                    textcoords="offset points", xytext=(4, 6), fontsize=8)
    ax.set_xlabel("map side (x the base map)")
    ax.set_ylabel("value + gradient, CPU [ms]")
    ax.set_ylim(bottom=0)
    ax.set_title("30 agents x 300 steps, sensor range 3 m")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, "bench-map-growth." + ext), dpi=110)


def main(argv):
    out_dir, paths = argv[1], argv[2:]
    os.makedirs(out_dir, exist_ok=True)
    runs = load(paths)
    plot_scaling(scaling_series(runs), out_dir)
    plot_map_growth(runs, out_dir)


if __name__ == "__main__":
    main(sys.argv)
