"""Plans: files and JSON round trips keep every bit."""

import numpy as np
import pytest

import vigil


def solved_plan(scenario):
    result = vigil.solve(scenario.problem, scenario.solver)
    plan = vigil.make_plan(scenario.problem, result.trajectory, result.summary,
                           result.state, name=scenario.name, dt=scenario.dt)
    return result, plan


def test_plan_file_round_trip_is_exact(small, tmp_path):
    result, plan = solved_plan(small)
    path = tmp_path / "small.plan.json"
    vigil.write_plan(plan, path)
    back = vigil.read_plan(path)
    assert np.array_equal(back.trajectory, result.trajectory)
    assert back.status == "CONVERGED"
    assert back.iterations == result.summary.iterations
    assert back.agent_names == ["a", "b"]
    assert back.objective == plan.objective
    np.testing.assert_array_equal(back.state.z, result.state.z)


def test_json_text_round_trip_is_exact(small):
    _, plan = solved_plan(small)
    back = vigil.Plan.from_json(plan.to_json())
    assert np.array_equal(back.trajectory, plan.trajectory)
    assert back.to_json() == plan.to_json()


def test_plan_warm_starts_a_solve_with_its_state():
    # No union constraint (meeting, waypoint): their plan state layout
    # differs from the ADMM rows and the state is not reused.
    problem = vigil.Problem(2, 20, 0.8)
    problem.add_agent("a", [0, 0], goal=[8, 0])
    problem.add_zone("rock", vigil.ConvexZone.box([3, -1], [5, 1]))
    problem.add_information_objective(vigil.InformationOptions(
        grid=vigil.MapGrid([0, -2], [8, 2], 1.0)))
    first = vigil.solve(problem)
    plan = vigil.make_plan(problem, first.trajectory, first.summary,
                           first.state)
    again = vigil.solve(problem, initial=plan)
    assert again.summary.warm_start == "used"
    assert again.summary.status == vigil.SolverStatus.CONVERGED


def test_plan_built_from_an_array_records_its_shape():
    plan = vigil.Plan()
    plan.trajectory = np.arange(2 * 5 * 3, dtype=float).reshape(2, 5, 3)
    assert (plan.horizon, plan.dimension) == (4, 3)


def test_unreadable_plan_raises_plan_error(tmp_path):
    with pytest.raises(vigil.PlanError):
        vigil.read_plan(tmp_path / "absent.json")
    with pytest.raises(vigil.PlanError):
        vigil.Plan.from_json("{\"format\": \"vigil-plan/1\"")


def test_csv_has_a_row_per_agent_and_step(small):
    _, plan = solved_plan(small)
    rows = plan.to_csv().strip().splitlines()
    assert len(rows) == 1 + 2 * (small.problem.horizon + 1)
