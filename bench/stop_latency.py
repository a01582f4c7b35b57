#!/usr/bin/python3
"""How long `vigil solve` takes to end after its time limit or a signal.

    /usr/bin/python3 bench/stop_latency.py --vigil build/release/tools/vigil/vigil \
        --scenario big.yaml [--threads 2] [--time-limits 20,60] \
        [--sigterm-at 5,15,40] [--signal-limit 600]

Each run is `vigil solve SCENARIO --straight-line -v --threads N`, one at a
time: with `--time-limit L` for every L of --time-limits, and with
`--time-limit --signal-limit` and SIGTERM sent S seconds after the start
for every S of --sigterm-at.  Prints one JSON row per run: the status and
iterations of the plan, the wall seconds from the start (limit) or from
the signal to the solve's return and to the process's exit, the solver's
total and untimed seconds (its phase clocks' share of its wall time), the
command's own phase clocks (load, solve, plan, write) and the peak RSS.
"""

import argparse
import json
import os
import re
import signal
import subprocess
import tempfile
import time


def command_phases(log):
    """{phase: wall seconds} from `vigil solve: time: ...` (-v)."""
    match = re.search(r"^vigil solve: time: (.*)$", log, re.MULTILINE)
    if not match:
        return {}
    phases = {}
    for part in match.group(1).split(", "):
        found = re.match(r"(\S+) ([0-9.e+-]+) s", part)
        if found:
            phases[found.group(1)] = float(found.group(2))
    return phases


def report_seconds(log, label):
    match = re.search(r"^\s*" + re.escape(label) + r"\s+([0-9.e+-]+)\s*$",
                      log, re.MULTILINE)
    return float(match.group(1)) if match else None


def run(vigil, scenario, threads, time_limit, signal_at, work):
    plan = os.path.join(work, "plan.json")
    if os.path.exists(plan):
        os.remove(plan)
    log_path = os.path.join(work, "solve.log")
    load = os.getloadavg()[0]
    with open(log_path, "w", encoding="utf-8") as err, \
            open(os.devnull, "w", encoding="utf-8") as out:
        start = time.monotonic()
        child = subprocess.Popen(
            [vigil, "solve", scenario, "-o", plan, "--straight-line", "-v",
             "--threads", str(threads), "--time-limit", str(time_limit)],
            stdout=out, stderr=err)
        sent = None
        if signal_at is not None:
            try:
                child.wait(timeout=signal_at)
            except subprocess.TimeoutExpired:
                child.send_signal(signal.SIGTERM)
                sent = time.monotonic()
        _, status, usage = os.wait4(child.pid, 0)
        end = time.monotonic()
    with open(log_path, encoding="utf-8") as f:
        log = f.read()
    phases = command_phases(log)
    # The solve returned when the command's clocks say so: load, start and
    # solve are its first phases.
    solve_end = start + sum(phases.get(p, 0.0)
                            for p in ("load", "start", "solve", "secure"))
    origin = sent if sent is not None else start
    row = {"time_limit": time_limit, "sigterm_at": signal_at,
           "signal_sent": sent is not None,
           "exit_code": os.waitstatus_to_exitcode(status),
           "to_solve_return": solve_end - origin, "to_exit": end - origin,
           "solver_total": report_seconds(log, "Total"),
           "solver_untimed": report_seconds(log, "Untimed"),
           "command_phases": phases,
           "peak_rss_bytes": usage.ru_maxrss * 1024, "load_before": load}
    if os.path.exists(plan):
        with open(plan, encoding="utf-8") as f:
            p = json.load(f)
        row.update({"status": p["status"], "iterations": p["iterations"],
                    "worst_violation": p["violations"]["worst"]})
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vigil", required=True)
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--time-limits", default="20,60")
    parser.add_argument("--sigterm-at", default="5,15,40")
    parser.add_argument("--signal-limit", type=float, default=600.0)
    args = parser.parse_args()
    limits = [float(x) for x in args.time_limits.split(",") if x]
    signals = [float(x) for x in args.sigterm_at.split(",") if x]
    with tempfile.TemporaryDirectory() as work:
        for limit in limits:
            print(json.dumps(run(args.vigil, args.scenario, args.threads,
                                 limit, None, work)), flush=True)
        for at in signals:
            print(json.dumps(run(args.vigil, args.scenario, args.threads,
                                 args.signal_limit, at, work)), flush=True)


if __name__ == "__main__":
    main()
