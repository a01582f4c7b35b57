"""The same scenario gives the same positions in Python and in the CLI."""

import subprocess

import numpy as np

import vigil
from conftest import SMALL


def cli_positions(cli, scenario_path, tmp_path):
    plan_path = tmp_path / "cli.plan.json"
    subprocess.run([cli, "solve", str(scenario_path), "-o", str(plan_path),
                    "--straight-line"], check=True, capture_output=True)
    return vigil.read_plan(plan_path).trajectory


def test_small_scenario_bit_for_bit(cli, tmp_path):
    scenario = vigil.load_scenario(SMALL)
    python = vigil.solve(scenario.problem, scenario.solver).trajectory
    assert np.array_equal(python, cli_positions(cli, SMALL, tmp_path))
