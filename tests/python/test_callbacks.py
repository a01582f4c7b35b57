"""Callbacks see every iteration and can stop the solve; Ctrl-C stops it
with USER_STOP; a callback's exception is raised again.  Under either
method, on a problem that needs more than five iterations under each."""

import os
import signal
import sys
import threading

import numpy as np
import pytest

import vigil
from conftest import meeting_problem


@pytest.fixture(params=[vigil.SolverMethod.ADMM,
                        vigil.SolverMethod.AUGMENTED_LAGRANGIAN],
                ids=["admm", "augmented_lagrangian"])
def options(request):
    """Default options with the method under test."""
    return vigil.SolverOptions(method=request.param)


@pytest.fixture
def meeting():
    """Two agents meeting round a rock while they map."""
    return meeting_problem()


def test_callback_sees_each_iteration_and_its_trajectory(meeting, options):
    seen = []

    def record(iteration):
        seen.append(iteration.iteration)
        assert iteration.trajectory.shape == (2, 21, 2)
        assert np.isfinite(iteration.objective)

    result = vigil.solve(meeting, options, callback=record)
    assert result.summary.method == options.method
    assert result.summary.iterations > 5
    # Every iteration but the one that converges (it ends the solve first).
    assert seen == list(range(1, result.summary.iterations))


@pytest.mark.parametrize("stop", [True, vigil.CallbackResult.STOP])
def test_callback_stops_the_solve(meeting, options, stop):
    result = vigil.solve(meeting, options,
                         callback=lambda it: stop if it.iteration == 5 else None)
    assert result.summary.status == vigil.SolverStatus.USER_STOP
    assert result.summary.iterations == 5


def test_callback_returning_continue_does_not_stop(meeting, options):
    result = vigil.solve(meeting, options,
                         callback=lambda it: vigil.CallbackResult.CONTINUE)
    assert result.summary.status == vigil.SolverStatus.CONVERGED


def test_exception_in_callback_stops_and_is_raised(meeting, options):
    def fail(iteration):
        if iteration.iteration == 3:
            raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        vigil.solve(meeting, options, callback=fail)


def test_ctrl_c_stops_with_user_stop(meeting, options):
    def interrupt(iteration):
        if iteration.iteration == 4:
            os.kill(os.getpid(), signal.SIGINT)

    result = vigil.solve(meeting, options, callback=interrupt)
    assert result.summary.status == vigil.SolverStatus.USER_STOP
    assert result.summary.iterations <= 5
    assert np.isfinite(result.trajectory).all()


def test_ctrl_c_during_the_solver_stops_without_a_python_callback(meeting,
                                                                  options):
    # The signal arrives while the solver runs C++ (GIL released): the
    # check the binding makes at each iteration turns it into USER_STOP.
    # With a switch interval of 1000 s the helper thread can only run once
    # the solve has released the GIL.
    unstopped = vigil.solve(meeting, options).summary
    gate = threading.Lock()
    gate.acquire()

    def interrupt_when_solving():
        with gate:
            os.kill(os.getpid(), signal.SIGINT)

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        helper = threading.Thread(target=interrupt_when_solving)
        helper.start()
        gate.release()
        result = vigil.solve(meeting, options)
        helper.join()
    finally:
        sys.setswitchinterval(interval)
    assert result.summary.status == vigil.SolverStatus.USER_STOP
    assert result.summary.iterations < unstopped.iterations


def test_python_objective_gets_value_and_gradient(small, options):
    """A cost on agent a's last free position pulls it towards (6, 0)."""
    small.solver.method = options.method
    calls = []

    def pull(q):
        calls.append(q.shape)
        target = np.array([6.0, 0.0])
        d = q[0, -2] - target
        gradient = np.zeros_like(q)
        gradient[0, -2] = 10 * d
        return 5 * d @ d, gradient

    before = vigil.solve(small.problem, small.solver).trajectory[0, -2]
    small.problem.add_objective("pull", pull)
    after = vigil.solve(small.problem, small.solver)
    assert calls and calls[0] == (2, 13, 2)
    target = np.array([6.0, 0.0])
    assert (np.linalg.norm(after.trajectory[0, -2] - target) <
            np.linalg.norm(before - target))


def test_exception_in_python_objective_is_raised(small, options):
    small.solver.method = options.method

    def broken(q):
        raise KeyError("no cost")

    small.problem.add_objective("broken", broken)
    with pytest.raises(KeyError):
        vigil.solve(small.problem, small.solver)
