#!/usr/bin/python3
"""Figures and tables of docs/benchmarks.md from a suite run.

    /usr/bin/python3 bench/suite/plot_suite.py bench/results/small/results.jsonl \
        [--references bench/results/references.json] [--figures docs/figures]

Writes, in the figures folder:

* suite-profile.png: Dolan-More performance profiles of Vigil and IPOPT on
  the feasible problems with a reference.  The measure t(p, s) is the CPU
  time solver s needs to reach a verified feasible point within 1 % of the
  reference objective (Vigil: its whole solve when its final plan qualifies,
  else infinity; IPOPT: the CPU time of its first formulation-feasible
  iterate that qualifies, in the fastest of its runs, where a run started
  from Vigil's plan is charged Vigil's solve as well).  rho_s(tau) is the
  fraction of problems with t(p, s) <= tau min_s t(p, s).
* suite-ratios.png: the distribution of Vigil's objective / reference on the
  problems where Vigil's plan verifies.
* suite-iterations.png: the distribution of Vigil's iterations.

and prints the per-class table and a summary in Markdown.  Needs Debian's
matplotlib (python3-matplotlib).
"""

import argparse
import json
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from run_suite import NEAR_REFERENCE as NEAR  # noqa: E402
from run_suite import ratio_and_improvement  # noqa: E402


def rescore(rows, refs):
    """Ratios and improvements against the references given (a run made
    before the references were computed has none)."""
    for r in rows:
        ref = refs.get(r["id"], {})
        r["reference"] = ref.get("objective")
        r["start_objective"] = ref.get("start_objective")
        ratio, imp = ratio_and_improvement(
            r.get("objective") if r.get("verified") else None,
            r["start_objective"], r["reference"])
        r["ratio"], r["improvement"] = ratio, imp


def target(reference):
    return reference + NEAR * abs(reference)


def times(rows, refs):
    """{problem: (vigil seconds, ipopt seconds)} over problems with a reference."""
    out = {}
    for r in rows:
        ref = refs.get(r["id"], {})
        if r["expect"] != "feasible" or ref.get("objective") is None:
            continue
        ok = r.get("verified") and r.get("objective") is not None and \
            r["objective"] <= target(ref["objective"])
        tv = max(r["cpu_seconds"], 1e-3) if ok else math.inf
        ti = ref.get("ipopt_cpu_to_reference")
        ti = max(ti, 1e-3) if ti is not None else math.inf
        out[r["id"]] = (tv, ti)
    return out


def profile(ts, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    ratios = {0: [], 1: []}
    for tv, ti in ts.values():
        best = min(tv, ti)
        for s, t in ((0, tv), (1, ti)):
            ratios[s].append(t / best if math.isfinite(best) and math.isfinite(t)
                             else math.inf)
    top = max([r for v in ratios.values() for r in v if math.isfinite(r)] + [2])
    taus = [2 ** (k / 20) for k in range(0, int(20 * math.log2(top)) + 21)]
    for s, name in ((0, "Vigil"), (1, "IPOPT")):
        n = len(ratios[s])
        ax.step([math.log2(t) for t in taus],
                [sum(r <= t for r in ratios[s]) / n for t in taus],
                where="post", label=name)
    ax.set_xlabel("log2 tau (CPU time / best solver's)")
    ax.set_ylabel("fraction of problems")
    ax.set_ylim(0, 1.02)
    ax.set_title(f"Time to a feasible point within 1 % of the reference "
                 f"({len(ts)} problems)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def histogram(values, xlabel, title, path, log=False):
    fig, ax = plt.subplots(figsize=(6, 3.5))
    if log:
        lo, hi = min(values), max(values)
        bins = [lo * (hi / lo) ** (k / 30) for k in range(31)] if hi > lo else 10
        ax.set_xscale("log")
    else:
        bins = 30
    ax.hist(values, bins=bins, color="#3b75af")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("problems")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def med(v):
    return statistics.median(v) if v else None


def f(x, spec):
    return "-" if x is None else format(x, spec)


def class_table(rows, refs):
    classes = {}
    for r in rows:
        classes.setdefault(r["class"], []).append(r)
    print("| class | problems | converged, verified | INFEASIBLE, culprit named "
          "| median iterations | median CPU (s) | with reference | median ratio "
          "| worst ratio | median improvement | within 1 % |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, rs in classes.items():
        feas = [r for r in rs if r["expect"] == "feasible"]
        inf = [r for r in rs if r["expect"] == "infeasible"]
        conv = sum(r.get("status") == "CONVERGED" and r.get("verified")
                   for r in feas)
        named = sum(r.get("status") == "INFEASIBLE" and bool(r.get("culprit_named"))
                    for r in inf)
        withref = [r for r in feas if refs.get(r["id"], {}).get("objective")
                   is not None]
        ratios = [r["ratio"] for r in withref if r.get("ratio") is not None]
        imps = [r["improvement"] for r in withref if r.get("improvement") is not None]
        near = sum(r.get("verified") and r.get("objective") is not None and
                   r["objective"] <= target(refs[r["id"]]["objective"])
                   for r in withref)
        its = [r["iterations"] for r in rs if r.get("iterations") is not None]
        cpu = [r["cpu_seconds"] for r in rs if r.get("cpu_seconds") is not None]
        print(f"| {name} | {len(rs)} | {f'{conv}/{len(feas)}' if feas else '-'} | "
              f"{f'{named}/{len(inf)}' if inf else '-'} | {f(med(its), '.0f')} | "
              f"{f(med(cpu), '.3g')} | {f'{len(withref)}' if feas else '-'} | "
              f"{f(med(ratios), '.3f')} | {f(max(ratios) if ratios else None, '.3f')} | "
              f"{f(med(imps), '.2f')} | {f'{near}/{len(withref)}' if withref else '-'} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("--references",
                    default=os.path.join(REPO, "bench", "results", "references.json"))
    ap.add_argument("--figures", default=os.path.join(REPO, "docs", "figures"))
    args = ap.parse_args()
    with open(args.results) as fh:
        rows = [json.loads(line) for line in fh if line.strip()]
    with open(args.references) as fh:
        refs = json.load(fh)["problems"]
    os.makedirs(args.figures, exist_ok=True)
    rescore(rows, refs)
    ts = times(rows, refs)
    if ts:
        profile(ts, os.path.join(args.figures, "suite-profile.png"))
    ratios = [r["ratio"] for r in rows if r.get("ratio") is not None]
    if ratios:
        histogram(ratios, "Vigil objective / reference", "Objective ratios "
                  f"({len(ratios)} verified plans with a reference)",
                  os.path.join(args.figures, "suite-ratios.png"))
    its = [r["iterations"] for r in rows if r.get("iterations")]
    if its:
        histogram(its, "iterations", f"Vigil's iterations ({len(its)} problems)",
                  os.path.join(args.figures, "suite-iterations.png"), log=True)
    class_table(rows, refs)
    feas = [r for r in rows if r["expect"] == "feasible"]
    inf = [r for r in rows if r["expect"] == "infeasible"]
    conv = sum(r.get("status") == "CONVERGED" and r.get("verified") for r in feas)
    false_inf = sum(r.get("status") == "INFEASIBLE" for r in feas)
    named = sum(r.get("status") == "INFEASIBLE" and bool(r.get("culprit_named"))
                for r in inf)
    vigil_wins = sum(tv < ti for tv, ti in ts.values())
    ipopt_wins = sum(ti < tv for tv, ti in ts.values())
    print()
    print(f"- feasible problems converged with a verified plan: {conv}/{len(feas)}; "
          f"reported INFEASIBLE: {false_inf}")
    print(f"- infeasible problems reported INFEASIBLE naming a culprit: "
          f"{named}/{len(inf)}")
    if ratios:
        print(f"- objective / reference over {len(ratios)} verified plans: median "
              f"{med(ratios):.3f}, worst {max(ratios):.3f}, best {min(ratios):.3f}; "
              f"within 2 %: {sum(r <= 1.02 for r in ratios)}, within 10 %: "
              f"{sum(r <= 1.10 for r in ratios)}, below the reference: "
              f"{sum(r < 1.0 for r in ratios)}")
    print(f"- performance profile: {len(ts)} problems; Vigil first to 1 % of the "
          f"reference on {vigil_wins}, IPOPT on {ipopt_wins}; never reached: "
          f"Vigil {sum(math.isinf(tv) for tv, _ in ts.values())}, IPOPT "
          f"{sum(math.isinf(ti) for _, ti in ts.values())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
