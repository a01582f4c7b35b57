#!/usr/bin/python3
"""Writes the benchmark suite's hand-written problems and its manifest.

The scenarios follow docs/scenario-format.md.  Each is small and written out
in full under problems/ (the files, not this script, are the suite: they are
committed and read by run_suite.py).  This script only keeps the families
consistent: the same map, the same base speeds, a 2-D and a 3-D variant.

    bench/suite/make_problems.py      # rewrites problems/*.yaml, manifest.json

Near-infeasible problems are feasible by a 1 cm slack; each gets a witness
plan (a trajectory that satisfies every constraint, built here by hand) and
an infeasible twin where the slack is -1 cm.  Infeasible problems list the
constraints at fault (`culprits`): the runner checks that the solver's
report names at least one of them.
"""

import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
PROBLEMS = os.path.join(HERE, "problems")
SLACK = 0.01  # metres, the near-infeasible margin


def fmt(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        s = f"{v:.6f}".rstrip("0").rstrip(".")
        return s if s not in ("-0", "") else "0"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(fmt(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {fmt(x)}" for k, x in v.items()) + "}"
    return str(v)


def scenario_yaml(name, doc, s):
    """s: dict with dimension, horizon, max_step, agents, and optional kinds."""
    lines = [f"# {doc}", "format: vigil-scenario/1", f"name: {name}",
             f"dimension: {s['dim']}", f"horizon: {s['T']}",
             f"max_step: {fmt(s['v'])}", "agents:"]
    for a in s["agents"]:
        lines.append(f"  - {fmt(a)}")
    if s.get("map", True):
        lines.append("map:")
        if s["dim"] == 2:
            lines.append("  grid: {min: [0, 0], max: [10, 10], spacing: 1}")
        else:
            lines.append("  grid: {min: [0, 0, 0], max: [8, 8, 3], spacing: 1}")
        lines += ["  sigma: 1", "  fusion: joint", "  sensor_range: 3"]
    for key in ("obstacles", "waypoints", "meetings"):
        if s.get(key):
            lines.append(f"{key}:")
            for item in s[key]:
                lines.append(f"  - {fmt(item)}")
    if "bounds" in s:
        lines.append(f"bounds: {fmt(s['bounds'])}")
    if "separation" in s:
        lines.append(f"separation: {fmt(s['separation'])}")
    return "\n".join(lines) + "\n"


def p(dim, *xy):
    """A point in the plane, lifted to z = 1.5 in 3-D."""
    return [float(c) for c in xy] + ([1.5] if dim == 3 else [])


def box_bounds(dim):
    if dim == 2:
        return {"min": [0, 0], "max": [10, 10]}
    return {"min": [0, 0, 0], "max": [8, 8, 3]}


def side(dim):
    return 10.0 if dim == 2 else 8.0


def three_agents(dim):
    s = side(dim)
    return [
        {"name": "r1", "start": p(dim, 0.5, 0.5), "goal": p(dim, s - 0.5, s - 0.5)},
        {"name": "r2", "start": p(dim, s - 0.5, 0.5), "goal": p(dim, 0.5, s - 0.5)},
        {"name": "r3", "start": p(dim, s / 2, 0.5), "goal": p(dim, s / 2, s - 0.5)},
    ]


def base(dim, T=30, v=0.6):
    return {"dim": dim, "T": T, "v": v, "agents": three_agents(dim)}


def zone_box(dim, name, lo, hi, **kw):
    if dim == 2:
        z = {"name": name, "box": {"min": list(lo), "max": list(hi)}}
    else:
        z = {"name": name, "box": {"min": list(lo) + [-1], "max": list(hi) + [4]}}
    z.update(kw)
    return z


def rotated_zone(dim, name, c, half):
    """A square rotated by 45 degrees, as half-spaces (inside: n.p < o)."""
    import math
    r = math.sqrt(0.5)
    normals = [(r, r), (-r, r), (-r, -r), (r, -r)]
    hs = []
    for nx, ny in normals:
        n = [nx, ny] + ([0.0] if dim == 3 else [])
        off = nx * c[0] + ny * c[1] + half
        hs.append({"normal": [round(x, 6) for x in n], "offset": round(off, 6)})
    if dim == 3:
        hs.append({"normal": [0.0, 0.0, 1.0], "offset": 2.5})
        hs.append({"normal": [0.0, 0.0, -1.0], "offset": -0.5})
    return {"name": name, "halfspaces": hs}


# ----------------------------------------------------------------- feasible


def kinds(dim):
    """Each constraint kind alone, and all mixed (generous speeds)."""
    s = side(dim)
    c = s / 2
    out = []
    b = base(dim)
    out.append(("travel", "the map and travel bounds only", b))
    b = base(dim)
    b["bounds"] = box_bounds(dim)
    b["agents"][0]["goal"] = p(dim, s - 0.5, 0.5 + 1)
    out.append(("bounds", "a keep-in box", b))
    b = base(dim)
    b["obstacles"] = [zone_box(dim, "block", (c - 1.5, c - 1.5), (c + 1.5, c + 1.5))]
    out.append(("zone-box", "a box in the way of every agent", b))
    b = base(dim)
    if dim == 2:
        b["obstacles"] = [{"name": "poly", "polygon": [[3, 3.5], [6.5, 3], [7, 6], [4, 7]]}]
    else:
        b["obstacles"] = [rotated_zone(dim, "diamond", (c, c), 1.2)]
    out.append(("zone-rotated", "a rotated convex zone", b))
    b = base(dim)
    b["obstacles"] = [zone_box(dim, "pad", (c - 1, c - 1), (c + 1, c + 1), margin=0.3)]
    out.append(("zone-margin", "a zone with a margin", b))
    b = base(dim)
    b["waypoints"] = [{"name": "w1", "point": p(dim, 1.5, s - 1.5), "radius": 0.3,
                       "window": [10, 20], "agent": "r1"}]
    out.append(("waypoint", "an agent's waypoint off its path", b))
    b = base(dim)
    b["waypoints"] = [{"name": "wany", "point": p(dim, s - 1.5, c), "radius": 0.3}]
    out.append(("waypoint-any", "a waypoint for any agent", b))
    b = base(dim)
    b["meetings"] = [{"name": "m12", "agents": ["r1", "r2"], "window": [12, 18],
                      "distance": 0.3}]
    out.append(("meeting", "one meeting", b))
    b = base(dim)
    b["separation"] = 0.5
    out.append(("separation", "separation between crossing agents", b))
    b = base(dim)
    b["bounds"] = box_bounds(dim)
    b["obstacles"] = [zone_box(dim, "west", (1.5, c - 0.5), (3, c + 1)),
                      zone_box(dim, "east", (s - 3, c - 1), (s - 1.5, c + 0.5))]
    b["waypoints"] = [{"name": "w1", "point": p(dim, c, c), "radius": 0.3,
                       "window": [10, 20], "agent": "r3"}]
    b["meetings"] = [{"name": "m12", "agents": ["r1", "r2"], "window": [12, 18],
                      "distance": 0.3},
                     {"name": "m23", "agents": ["r2", "r3"], "window": [20, 25],
                      "distance": 0.5}]
    b["separation"] = 0.25
    out.append(("mixed", "every kind at once", b))
    return out


def special(dim):
    s = side(dim)
    c = s / 2
    out = []
    b = {"dim": dim, "T": 30, "v": 0.6, "agents": [
        {"name": "n", "start": p(dim, c, s - 1), "goal": p(dim, c, 1)},
        {"name": "s", "start": p(dim, c, 1), "goal": p(dim, c, s - 1)},
        {"name": "e", "start": p(dim, s - 1, c), "goal": p(dim, 1, c)},
        {"name": "w", "start": p(dim, 1, c), "goal": p(dim, s - 1, c)}],
        "separation": 0.8, "bounds": box_bounds(dim)}
    out.append(("crossing", "four agents crossing at the centre, separated", b))
    b = base(dim)
    del b["agents"][1]["goal"]
    del b["agents"][2]["goal"]
    b["waypoints"] = [{"name": "w2", "point": p(dim, s - 1, s - 1), "radius": 0.3,
                       "agent": "r2", "window": [15, 25]}]
    b["meetings"] = [{"name": "m13", "agents": ["r1", "r3"], "window": [20, 26],
                      "distance": 0.4}]
    b["separation"] = 0.3
    out.append(("free-ends", "two free ends, a waypoint and a meeting", b))
    b = base(dim)
    b["waypoints"] = [{"name": "w0", "point": p(dim, 2, 6), "radius": 0.0,
                       "agent": "r1", "window": [8, 16]}]
    out.append(("zero-radius", "a waypoint of radius 0", b))
    b = base(dim)
    b["meetings"] = [{"name": "m0", "agents": ["r2", "r3"], "window": [10, 16],
                      "distance": 0.0}]
    out.append(("zero-distance", "a meeting at distance 0", b))
    b = base(dim)
    b["waypoints"] = [{"name": "w1", "point": p(dim, 3, 3), "radius": 0.3,
                       "agent": "r1", "window": [9, 9]}]
    b["meetings"] = [{"name": "m23", "agents": ["r2", "r3"], "window": [15, 15],
                      "distance": 0.5}]
    out.append(("one-step", "one-step windows for a waypoint and a meeting", b))
    return out


# Near-infeasible families: (name, doc, scenario builder(slack), witness).


def ni_travel(dim, slack):
    T, v = 18, 0.5
    y = 5.0 if dim == 2 else 4.0
    x0 = 0.5
    x1 = x0 + T * v - slack
    sc = {"dim": dim, "T": T, "v": v, "agents": [
        {"name": "r1", "start": p(dim, x0, y), "goal": p(dim, x1, y)}],
        "bounds": {"min": [0] * dim, "max": [10] * dim} if dim == 2 else
        {"min": [0, 0, 0], "max": [10, 8, 3]}}
    wit = {"r1": [p(dim, x0 + (x1 - x0) * k / T, y) for k in range(T + 1)]}
    return sc, wit, ["travel/r1"]


def ni_waypoint(dim, slack):
    T, v, k, r = 30, 0.5, 10, 0.5
    y = 1.0
    dist = k * v + r - slack   # distance from the start to the point
    sc = {"dim": dim, "T": T, "v": v, "agents": [
        {"name": "r1", "start": p(dim, 1, y), "goal": p(dim, 1, y)},
        {"name": "r2", "start": p(dim, 1, 6), "goal": p(dim, 7, 6)}],
        "waypoints": [{"name": "reach", "point": p(dim, 1 + dist, y), "radius": r,
                       "agent": "r1", "window": [k, k]}]}
    far = 1 + k * v
    r1 = [p(dim, 1 + v * j, y) for j in range(k + 1)]
    r1 += [p(dim, far - (far - 1) * j / (T - k), y) for j in range(1, T - k + 1)]
    r2 = [p(dim, 1 + 6 * j / T, 6) for j in range(T + 1)]
    return sc, {"r1": r1, "r2": r2}, ["reach", "travel/r1"]


def ni_meeting(dim, slack):
    T, v, k = 30, 0.5, 7
    y = 4.0
    gap = 8.0 - 2 * k * v    # closest the two can be at step k
    d = gap + slack
    sc = {"dim": dim, "T": T, "v": v, "agents": [
        {"name": "r1", "start": p(dim, 0, y), "goal": p(dim, 0, y)},
        {"name": "r2", "start": p(dim, 8, y), "goal": p(dim, 8, y)}],
        "meetings": [{"name": "rendezvous", "agents": ["r1", "r2"],
                      "window": [k, k], "distance": round(d, 6)}]}

    def there_and_back(x0, sign):
        out = [p(dim, x0 + sign * v * j, y) for j in range(k + 1)]
        far = x0 + sign * v * k
        out += [p(dim, far + (x0 - far) * j / (T - k), y) for j in range(1, T - k + 1)]
        return out
    return sc, {"r1": there_and_back(0, 1), "r2": there_and_back(8, -1)}, \
        ["rendezvous", "travel/r1", "travel/r2"]


def ni_corridor(dim, slack):
    T, v = 30, 0.5
    y = 5.0
    margin = round((0.4 - slack) / 2, 6)  # gap 0.4 between the boxes
    sc = {"dim": dim, "T": T, "v": v, "agents": [
        {"name": "r1", "start": p(dim, 1, y), "goal": p(dim, 9, y)}],
        "obstacles": [zone_box(dim, "south", (4.5, -1), (5.5, y - 0.2), margin=margin),
                      zone_box(dim, "north", (4.5, y + 0.2), (5.5, 11), margin=margin)],
        "bounds": {"min": [0] * dim, "max": [10] * dim} if dim == 2 else
        {"min": [0, 0, 0], "max": [10, 10, 3]}}
    wit = {"r1": [p(dim, 1 + 8 * j / T, y) for j in range(T + 1)]}
    return sc, wit, ["south", "north", "bounds", "travel/r1"]


def ni_separated_meeting(dim, slack):
    T, v, k = 30, 0.5, 12
    y = 4.0
    d = 0.5
    sc = {"dim": dim, "T": T, "v": v, "agents": [
        {"name": "r1", "start": p(dim, 1, y), "goal": p(dim, 1, y)},
        {"name": "r2", "start": p(dim, 7, y), "goal": p(dim, 7, y)}],
        "meetings": [{"name": "close", "agents": ["r1", "r2"], "window": [k, k],
                      "distance": d}],
        "separation": round(d - slack, 6)}

    def go(x0, x1):
        out = [p(dim, x0 + (x1 - x0) * j / k, y) for j in range(k + 1)]
        out += [p(dim, x1 + (x0 - x1) * j / (T - k), y) for j in range(1, T - k + 1)]
        return out
    return sc, {"r1": go(1, 3.75), "r2": go(7, 4.25)}, ["close", "separation"]


NEAR = [("travel", "start-goal distance 1 cm under the travel budget", ni_travel),
        ("waypoint", "a one-step waypoint 1 cm inside reach", ni_waypoint),
        ("meeting", "a one-step meeting 1 cm inside reach", ni_meeting),
        ("corridor", "a gap 1 cm wider than the zones' margins", ni_corridor),
        ("separated-meeting", "meeting distance 1 cm above the separation",
         ni_separated_meeting)]


# --------------------------------------------------------------- infeasible


def infeasible(dim):
    s = side(dim)
    out = []
    for T in (8, 12):
        sc = {"dim": dim, "T": T, "v": 0.5, "agents": [
            {"name": "r1", "start": p(dim, 0.5, 2), "goal": p(dim, s - 0.5, 2)},
            {"name": "r2", "start": p(dim, 0.5, 6), "goal": p(dim, 2, 6)}]}
        out.append((f"goal-unreachable-t{T}", "the goal is beyond the travel budget",
                    sc, ["travel/r1"]))
    for agent in ("r1", None):
        sc = base(dim, T=20, v=0.5)
        w = {"name": "wfar", "point": p(dim, s - 1, s - 1), "radius": 0.3,
             "window": [0, 5]}
        if agent:
            w["agent"] = agent
        sc["waypoints"] = [w]
        cul = ["wfar", "travel/r1"] + ([] if agent else ["travel/r2", "travel/r3"])
        out.append((f"waypoint-unreachable{'' if agent else '-any'}",
                    "a waypoint out of reach in its window", sc, cul))
    for win in ([0, 4], [4, 4]):
        sc = {"dim": dim, "T": 30, "v": 0.5, "agents": [
            {"name": "r1", "start": p(dim, 0.5, 4), "goal": p(dim, 0.5, 5)},
            {"name": "r2", "start": p(dim, s - 0.5, 4), "goal": p(dim, s - 0.5, 5)}],
            "meetings": [{"name": "mfar", "agents": ["r1", "r2"], "window": win,
                          "distance": 0.5}]}
        out.append((f"meeting-unreachable-w{win[1] - win[0] + 1}",
                    "a meeting out of reach in its window", sc,
                    ["mfar", "travel/r1", "travel/r2"]))
    sc = base(dim, T=30, v=0.6)
    sc["meetings"] = [{"name": "mclose", "agents": ["r1", "r2"], "window": [10, 20],
                       "distance": 0.2}]
    sc["separation"] = 0.5
    out.append(("meeting-below-separation", "a meeting closer than the separation",
                sc, ["mclose", "separation"]))
    sc = {"dim": dim, "T": 30, "v": 0.6, "agents": [
        {"name": "r1", "start": p(dim, 1, 2), "goal": p(dim, s - 1, 2)},
        {"name": "r2", "start": p(dim, 1, 7), "goal": p(dim, 3, 7)}],
        "obstacles": [zone_box(dim, "wall", (s / 2 - 0.5, -1), (s / 2 + 0.5, s + 1))],
        "bounds": box_bounds(dim)}
    out.append(("zone-wall", "a zone across the keep-in box between start and goal",
                sc, ["wall", "bounds"]))
    sc = base(dim, T=30, v=0.6)
    sc["waypoints"] = [
        {"name": "wa", "point": p(dim, 1, s - 1), "radius": 0.3, "window": [15, 15],
         "agent": "r3"},
        {"name": "wb", "point": p(dim, s - 1, s - 1), "radius": 0.3, "window": [15, 15],
         "agent": "r3"}]
    out.append(("two-waypoints-one-step", "one agent at two far places at one step",
                sc, ["wa", "wb"]))
    sc = {"dim": dim, "T": 20, "v": 0.6, "agents": [
        {"name": "r1", "start": p(dim, 1, 1), "goal": p(dim, 5, 5)},
        {"name": "r2", "start": p(dim, 7, 1), "goal": p(dim, 5.2, 5)}],
        "separation": 0.5}
    out.append(("goals-too-close", "goals closer than the separation", sc,
                ["separation"]))
    return out


# ---------------------------------------------------------------- manifest


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def plan_json(T, dim, positions):
    agents = [{"name": n, "positions": [[round(c, 9) for c in q] for q in qs]}
              for n, qs in positions.items()]
    return json.dumps({"format": "vigil-plan/1", "horizon": T, "dimension": dim,
                       "agents": agents}, indent=1) + "\n"


def generated():
    """Generator invocations: (sizes, seeds, flags, class)."""
    rows = []
    for (a, t, n) in ((3, 40, 30), (10, 100, 15), (30, 300, 5), (100, 1000, 2)):
        for seed in range(1, n + 1):
            rows.append({"id": f"gen-{a}x{t}-s{seed:02d}", "class": f"generated {a}x{t}",
                         "generate": {"agents": a, "steps": t, "seed": seed, "flags": []}})
    for flags, tag in ((["--no-zones", "--no-waypoints"], "meetings"),
                       (["--no-meetings", "--no-waypoints"], "zones"),
                       (["--no-zones", "--no-meetings"], "waypoints")):
        for seed in range(1, 6):
            rows.append({"id": f"gen-3x40-{tag}-s{seed:02d}",
                         "class": f"generated 3x40 {tag} only",
                         "generate": {"agents": 3, "steps": 40, "seed": seed,
                                      "flags": flags}})
    for a, t in ((3, 40), (10, 100), (30, 300)):
        rows.append({"id": f"gen-{a}x{t}-meetings-s2026",
                     "class": "generated meetings only (seed 2026)",
                     "generate": {"agents": a, "steps": t, "seed": 2026,
                                  "flags": ["--no-zones", "--no-waypoints"]}})
    for r in rows:
        r["expect"] = "feasible"
        g = r["generate"]
        steps = g["agents"] * g["steps"]
        r["tier"] = "small" if steps <= 3 * 40 else ("small" if (steps <= 1000 and g["seed"] <= 3) else "full")
    return rows


def main():
    rows = []
    dims = (2, 3)
    for dim in dims:
        for folder, family in (("kinds", kinds(dim)), ("special", special(dim))):
            for name, doc, sc in family:
                pid = f"{name}-{dim}d"
                rel = f"problems/{folder}/{pid}.yaml"
                write(os.path.join(HERE, rel), scenario_yaml(pid, doc, sc))
                cls = {"kinds": "kind alone", "special": "special"}[folder]
                if name == "mixed":
                    cls = "kinds mixed"
                rows.append({"id": pid, "class": f"{cls} {dim}-D", "scenario": rel,
                             "expect": "feasible", "tier": "small"})
        for name, doc, build in NEAR:
            for slack, tag in ((SLACK, "near"), (-SLACK, "over")):
                sc, wit, cul = build(dim, slack)
                pid = f"{tag}-{name}-{dim}d"
                rel = f"problems/near/{pid}.yaml"
                d = doc if tag == "near" else doc.replace("1 cm", "-1 cm") + \
                    " (infeasible by 1 cm)"
                write(os.path.join(HERE, rel), scenario_yaml(pid, d, sc))
                row = {"id": pid, "scenario": rel, "tier": "small"}
                if tag == "near":
                    wrel = f"problems/near/{pid}.witness.json"
                    write(os.path.join(HERE, wrel), plan_json(sc["T"], dim, wit))
                    row.update({"class": f"near-infeasible {dim}-D", "expect": "feasible",
                                "witness": wrel})
                else:
                    row.update({"class": f"infeasible by 1 cm {dim}-D",
                                "expect": "infeasible", "culprits": cul})
                rows.append(row)
        for name, doc, sc, cul in infeasible(dim):
            pid = f"{name}-{dim}d"
            rel = f"problems/infeasible/{pid}.yaml"
            write(os.path.join(HERE, rel), scenario_yaml(pid, doc, sc))
            rows.append({"id": pid, "class": f"infeasible {dim}-D", "scenario": rel,
                         "expect": "infeasible", "culprits": cul, "tier": "small"})
    # The paper chain: each test from the straight line, and tests 2 and 3
    # warm-started from the previous test's plan as in the paper.
    for k in (1, 2, 3):
        rows.append({"id": f"paper-test{k}", "class": "paper",
                     "scenario": f"../../scenarios/paper/test{k}.yaml",
                     "expect": "feasible", "tier": "small"})
    for k in (2, 3):
        rows.append({"id": f"paper-chain-test{k}", "class": "paper chain",
                     "scenario": f"../../scenarios/paper/test{k}.yaml",
                     "initial_from": f"paper{'-chain' if k == 3 else ''}-test{k - 1}",
                     "expect": "feasible", "tier": "small"})
    for case in ("zero-radius-distance", "three-d-separation", "separation-free-end"):
        row = {"id": f"case-{case}", "class": "regression cases",
               "scenario": f"problems/cases/{case}.yaml", "expect": "feasible",
               "tier": "small"}
        if os.path.exists(os.path.join(PROBLEMS, "cases", f"{case}.witness.json")):
            row["witness"] = f"problems/cases/{case}.witness.json"
        rows.append(row)
    rows += generated()
    # The smoke tier: a handful of the smallest problems, seconds in all.
    # `must_converge` marks the feasible ones whose convergence the smoke
    # asserts; the rest of the smoke only asserts what any correct solver
    # guarantees (a converged plan verifies; an infeasible report names a
    # culprit; statuses are reported).
    smoke = {"travel-2d": True, "meeting-2d": True, "waypoint-2d": True,
             "zone-box-2d": False, "near-travel-2d": True, "paper-test1": True,
             "case-zero-radius-distance": False, "gen-3x40-s02": False,
             "goal-unreachable-t8-2d": False, "meeting-unreachable-w5-2d": False}
    for r in rows:
        if r["id"] in smoke:
            r["tier"] = "smoke"
            if r["expect"] == "feasible":
                r["must_converge"] = smoke[r["id"]]
    manifest = {"format": "vigil-suite/1",
                "about": "Problems of the solver benchmark suite: see README.md. "
                         "Written by make_problems.py.",
                "problems": rows}
    write(os.path.join(HERE, "manifest.json"), json.dumps(manifest, indent=1) + "\n")
    nf = sum(r["expect"] == "feasible" for r in rows)
    print(f"{len(rows)} problems: {nf} feasible, {len(rows) - nf} infeasible")


if __name__ == "__main__":
    main()
