"""Prints the main job's table from the plans of the three paper tests."""
import json
import sys

# Information min / max published in the paper (section VII).
PUBLISHED = {"paper-test1": (1.8, 5.5), "paper-test2": (1.4, 7.2),
             "paper-test3": (1.3, 10.0)}


def main(paths):
    header = ("test", "status", "iters", "time s", "worst viol m",
              "info min", "info max", "paper min", "paper max")
    rows = [header]
    for path in paths:
        with open(path) as f:
            plan = json.load(f)
        info = plan.get("information", {})
        paper = PUBLISHED.get(plan["scenario"], ("-", "-"))
        rows.append((plan["scenario"], plan["status"], str(plan["iterations"]),
                     "%.3f" % plan["timing"]["total"],
                     "%.2e" % plan["violations"]["worst"],
                     "%.3f" % info.get("min", float("nan")),
                     "%.3f" % info.get("max", float("nan")),
                     str(paper[0]), str(paper[1])))
    widths = [max(len(r[i]) for r in rows) for i in range(len(header))]
    for r in rows:
        print("  ".join(c.rjust(w) for c, w in zip(r, widths)))


if __name__ == "__main__":
    main(sys.argv[1:])
