"""The GIL is released during a solve: another Python thread runs while the
solver iterates, without waiting for a callback."""

import sys
import threading

import vigil
from conftest import meeting_problem


def test_another_thread_runs_during_a_solve():
    # With a switch interval of 1000 s, a thread holding the GIL keeps it:
    # the main thread can only set `ran` while the solve thread has released
    # the GIL. The solve's callback stops it as soon as `ran` is set; had
    # the solver kept the GIL, the solve would run to its iteration limit.
    problem = meeting_problem()
    options = vigil.SolverOptions(max_iterations=60)
    ran = threading.Event()
    entered = threading.Event()
    outcome = {}

    def stop_when_main_ran(iteration):
        return ran.is_set()

    def run():
        entered.set()
        outcome["result"] = vigil.solve(problem, options,
                                        callback=stop_when_main_ran)

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker = threading.Thread(target=run)
        worker.start()
        entered.wait()  # releases the GIL until the worker has started
        ran.set()
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    summary = outcome["result"].summary
    assert summary.status == vigil.SolverStatus.USER_STOP
    assert summary.iterations < options.max_iterations
