"""Errors: scenario errors carry their field paths; options raise
ValueError with the library's message; infeasibility is a status."""

import pytest

import vigil

SCENARIO = """format: vigil-scenario/1
dimension: 2
horizon: 10
max_step: 1.0
agents:
  - {name: a, start: [0, 0], goal: [5, 0]}
  - {name: b, start: [0, 3], goal: [5, 3]}
"""


def scenario_error(text, source="bad.yaml"):
    with pytest.raises(vigil.ScenarioError) as caught:
        vigil.parse_scenario(text, source)
    return caught.value


def test_wrong_size_names_the_field_line_and_column():
    error = scenario_error(SCENARIO.replace("goal: [5, 3]", "goal: [5, 3, 1]"))
    assert error.field_path == "agents[1].goal"
    assert error.file == "bad.yaml"
    assert error.line == 7
    assert error.column == error.column and error.column > 1
    assert error.kind == "bad_data"
    assert str(error).startswith("bad.yaml:7:")
    assert isinstance(error, ValueError)


def test_unknown_agent_in_a_meeting_names_the_nested_field():
    text = SCENARIO + ("meetings:\n  - {name: m, agents: [a, zz], window: [4, 6],"
                       " distance: 0.1}\n")
    error = scenario_error(text)
    assert error.field_path == "meetings[0].agents[1]"
    assert error.line == 9


def test_missing_scenario_file_is_a_scenario_error(tmp_path):
    with pytest.raises(vigil.ScenarioError) as caught:
        vigil.load_scenario(tmp_path / "absent.yaml")
    assert caught.value.kind == "missing_file"
    assert caught.value.file == str(tmp_path / "absent.yaml")


def test_invalid_options_raise_value_error_naming_the_field():
    with pytest.raises(ValueError, match=r"^max_iterations = 0"):
        vigil.SolverOptions(max_iterations=0)
    options = vigil.SolverOptions()
    options.rho_tau = 0.5
    with pytest.raises(ValueError, match=r"^rho_tau = 0\.5"):
        options.validate()
    with pytest.raises(ValueError, match=r"rho_tau"):
        vigil.solve(vigil.parse_scenario(SCENARIO).problem, options)
    with pytest.raises(TypeError):
        vigil.SolverOptions(max_iteration=10)


def test_options_keep_the_library_defaults():
    options = vigil.SolverOptions()
    assert options.max_iterations == 500
    assert options.feasibility_tolerance == 1e-6
    assert vigil.SolverOptions(max_iterations=7).max_iterations == 7


def test_bad_problem_data_raises_value_error():
    problem = vigil.Problem(2, 10, 1.0)
    problem.add_agent("a", [0, 0])
    with pytest.raises(ValueError):
        problem.add_agent("a", [1, 1])  # duplicate name
    with pytest.raises(ValueError):
        problem.add_agent("c", [1, 1, 1])  # wrong dimension
    with pytest.raises(ValueError):
        problem.add_meeting("m", "a", "nobody", (2, 3), 0.1)


def test_infeasible_problem_is_a_status_naming_the_culprit():
    problem = vigil.parse_scenario(SCENARIO).problem
    # a and b start 3 m apart and move 1 m per step: no meeting at step 1.
    problem.add_meeting("too-soon", "a", "b", (1, 1), 0.1)
    result = vigil.solve(problem)
    assert result.summary.status == vigil.SolverStatus.INFEASIBLE
    assert "too-soon" in result.summary.infeasible_constraints
