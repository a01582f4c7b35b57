"""Trajectories cross the binding as float64 arrays (agents, T + 1, dim)."""

import numpy as np
import pytest

import vigil
from conftest import meeting_problem


def test_solve_returns_agents_steps_dimension_float64(small):
    result = vigil.solve(small.problem, small.solver)
    problem = small.problem
    assert result.trajectory.shape == (problem.num_agents, problem.horizon + 1,
                                       problem.dimension)
    assert result.trajectory.dtype == np.float64
    assert result.trajectory.flags.c_contiguous


def test_straight_line_layout_is_agent_step_coordinate():
    problem = meeting_problem()
    q = problem.straight_line()
    assert q.shape == (2, 21, 2)
    np.testing.assert_array_equal(q[1, 0], [0, 6])    # agent b's start
    np.testing.assert_array_equal(q[1, 20], [8, 6])   # and goal
    np.testing.assert_allclose(q[0, 10], [4, 0])      # halfway, uniform speed


def test_initial_guess_of_another_shape_is_rejected_with_both_shapes():
    problem = meeting_problem()
    with pytest.raises(ValueError, match=r"\(2, 21, 2\).*\(2, 20, 2\)"):
        vigil.solve(problem, initial=np.zeros((2, 20, 2)))


def test_fortran_order_and_integer_arrays_are_converted():
    problem = meeting_problem()
    q = problem.straight_line()
    expected = vigil.verify(problem, q).worst
    assert expected > 0  # the meeting is missed
    assert vigil.verify(problem, np.asfortranarray(q)).worst == expected
    integer = np.rint(q).astype(np.int64)
    assert (vigil.verify(problem, integer).worst ==
            vigil.verify(problem, integer.astype(np.float64)).worst)


def test_histories_are_arrays_of_one_entry_per_iteration(small):
    summary = vigil.solve(small.problem, small.solver).summary
    for history in (summary.objective_history, summary.primal_residual_history,
                    summary.violation_history):
        assert history.dtype == np.float64
        assert history.shape == (summary.iterations,)


def test_final_information_has_one_value_per_location(small):
    q = vigil.solve(small.problem, small.solver).trajectory
    locations, information = small.problem.final_information(q)
    assert locations.shape == (35, 2)  # grid 0..6 x 0..4, spacing 1
    assert information.shape == (35,)
    stats = small.problem.information_statistics(q)
    assert stats.min == pytest.approx(information.min())
    assert stats.max == pytest.approx(information.max())
