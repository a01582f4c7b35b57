#!/usr/bin/env python3
"""Summarises the iterate histories of ipopt_peer_bench.

Usage: summarize.py DIR [VIGIL_JSON]
  DIR        the VIGIL_IPOPT_HISTORY_DIR of a run
  VIGIL_JSON optional --benchmark_out of a later ipopt_peer_bench run: for the
             pin-0 histories in DIR, also prints IPOPT's first iterate that
             matches THAT run's Vigil (objective <= vigil_objective, violation
             <= max(1e-6 m, vigil_violation), the benchmark's rule).  Valid for
             pin 0 only: its IPOPT problem does not depend on Vigil's solution,
             so a new Vigil can be compared with an IPOPT run already made.

For each peer_<agents>x<steps>_pin<p>.csv prints Vigil's final point and, for
IPOPT, the first iterate that is feasible to 1e-6 m, the first iterate that is
feasible to 1e-6 m AND at or below Vigil's final objective (the strict match,
whatever Vigil's own feasibility), and IPOPT's last iterate.  Times are
wall / CPU seconds.  Standard library only.
"""
import csv
import glob
import json
import os
import re
import sys

FEASIBLE = 1e-6


def load(path):
    rows = {"vigil": [], "ipopt": []}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            rows[r["solver"]].append({
                "iteration": int(r["iteration"]),
                "wall": float(r["seconds"]),
                "cpu": float(r["cpu_seconds"]),
                "objective": float(r["objective"]),
                "violation": float(r["violation"]),
            })
    return rows


def describe(r):
    if r is None:
        return "never"
    return "it %d at %.2f / %.2f s, f %.5f, viol %.2g" % (
        r["iteration"], r["wall"], r["cpu"], r["objective"], r["violation"])


def first(rows, predicate):
    return next((r for r in rows if predicate(r)), None)


def later_vigil(path):
    """(agents, steps) -> (objective, violation, cpu seconds) of VIGIL_JSON."""
    with open(path) as f:
        runs = json.load(f)["benchmarks"]
    size = re.compile(r"BM_IpoptPeer/agents:(\d+)/steps:(\d+)/")
    out = {}
    for r in runs:
        m = size.match(r["name"])
        if m:
            out[(int(m.group(1)), int(m.group(2)))] = (
                r["vigil_objective"], r["vigil_violation"],
                r["vigil_cpu_seconds"])
    return out


def main(directory, vigil_json=None):
    later = later_vigil(vigil_json) if vigil_json else {}
    pattern = os.path.join(directory, "peer_*x*_pin*.csv")
    def key(path):
        return [int(n) for n in re.findall(r"\d+", os.path.basename(path))]
    for path in sorted(glob.glob(pattern), key=key):
        rows = load(path)
        if not rows["vigil"] or not rows["ipopt"]:
            continue
        vigil, ipopt = rows["vigil"][-1], rows["ipopt"]
        f_v = vigil["objective"]
        print(os.path.basename(path))
        print("  vigil final          ", describe(vigil))
        print("  ipopt first feasible ",
              describe(first(ipopt, lambda r: r["violation"] <= FEASIBLE)))
        print("  ipopt strict match   ",
              describe(first(ipopt, lambda r: r["violation"] <= FEASIBLE and
                             r["objective"] <= f_v)))
        print("  ipopt last           ", describe(ipopt[-1]))
        agents, steps, pin = key(path)
        if pin == 0 and (agents, steps) in later:
            f, w, cpu = later[(agents, steps)]
            hit = first(ipopt, lambda r: r["objective"] <= f and
                        r["violation"] <= max(FEASIBLE, w))
            print("  later vigil           f %.5f, viol %.2g, %.2f s CPU" %
                  (f, w, cpu))
            print("  ipopt match of later ", describe(hit),
                  "" if hit is None else "ratio_cpu %.2f" % (hit["cpu"] / cpu))


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(*sys.argv[1:])
