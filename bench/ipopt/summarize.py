#!/usr/bin/env python3
"""Summarises the iterate histories of ipopt_peer_bench.

Usage: summarize.py DIR   (DIR = the VIGIL_IPOPT_HISTORY_DIR of a run)

For each peer_<agents>x<steps>_pin<p>.csv prints Vigil's final point and, for
IPOPT, the first iterate that is feasible to 1e-6 m, the first iterate that is
feasible to 1e-6 m AND at or below Vigil's final objective (the strict match,
whatever Vigil's own feasibility), and IPOPT's last iterate.  Times are
wall / CPU seconds.  Standard library only.
"""
import csv
import glob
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


def main(directory):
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


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
