"""Problems built in code; verify, audit, secure solve, generate, render."""

import numpy as np
import pytest

import vigil
from conftest import SOURCE_DIR, meeting_problem


def test_problem_built_in_code_solves_feasible():
    problem = meeting_problem()
    problem.add_zone("triangle", vigil.ConvexZone.polygon(
        [[6, 2.5], [7, 2.5], [6.5, 3.5]]), margin=0.05)
    problem.add_zone("slab", vigil.ConvexZone.halfspaces(
        [[1, 0], [-1, 0], [0, 1], [0, -1]], [1.5, -1.0, 6.5, -5.5]))
    problem.add_waypoint("visit", [2, 3], radius=0.3, window=(3, 17), agent=0)
    problem.add_separation("apart", 0.1)
    assert [c.type for c in problem.constraints] == [
        "travel", "travel", "bounds", "zone", "meeting", "zone", "zone",
        "waypoint", "separation"]
    result = vigil.solve(problem)
    assert result.summary.status == vigil.SolverStatus.CONVERGED
    report = vigil.verify(problem, result.trajectory)
    assert report.feasible(1e-6)
    assert {row.name for row in report.constraints} >= {"meet", "visit", "slab"}


def test_zone_geometry():
    box = vigil.ConvexZone.box([0, 0], [2, 1])
    assert box.num_faces == 4
    assert box.depth([1, 0.5]) == pytest.approx(0.5)
    assert not box.contains([3, 0])
    assert box.inflated(0.5).contains([2.2, 0.5])
    with pytest.raises(ValueError):
        vigil.ConvexZone.box([0, 0], [0, 1])


def test_audit_and_secure_solve_of_the_patrol():
    scenario = vigil.load_scenario(
        SOURCE_DIR / "scenarios" / "security" / "patrol.yaml")
    plain = vigil.solve(scenario.problem, scenario.solver)
    audit = vigil.audit_scenario(scenario, plain.trajectory)
    assert audit is not None and not audit.secure
    assert audit.breaches and audit.breaches[0].zone == "vault"
    secure = vigil.secure_solve(scenario.problem, scenario.observation,
                                scenario.protected_zones, scenario.solver)
    assert secure.summary.succeeded()
    again = vigil.audit(scenario.problem, secure.trajectory,
                        scenario.observation, scenario.protected_zones)
    assert again.secure


def test_generated_scenario_parses_and_its_reference_is_feasible():
    generated = vigil.generate_scenario(
        vigil.GeneratorOptions(agents=3, steps=20, seed=5))
    scenario = vigil.parse_scenario(generated.yaml, "generated.yaml")
    assert generated.reference.shape == (3, 21, 2)
    assert vigil.verify(scenario.problem, generated.reference).feasible(1e-6)
    with pytest.raises(ValueError, match="agents"):
        vigil.GeneratorOptions(agents=0)


def test_render_to_string_and_file(small, tmp_path):
    q = vigil.solve(small.problem, small.solver).trajectory
    svg = vigil.render_svg(small.problem, q, vigil.RenderOptions(title="small"))
    assert svg.startswith("<?xml") or svg.startswith("<svg")
    assert "small" in svg
    path = tmp_path / "small.svg"
    vigil.write_svg(small.problem, q, path)
    assert path.read_text() == vigil.render_svg(small.problem, q)


def test_information_options_validate():
    with pytest.raises(ValueError, match="sigma"):
        vigil.InformationOptions(grid=vigil.MapGrid([0, 0], [1, 1]), sigma=-1)
    options = vigil.InformationOptions(locations=np.array([[0.0, 0], [1, 1]]))
    assert len(options.locations) == 2
