"""Shared fixtures of the Python tests: paths from ctest's environment."""

import os
import pathlib

import pytest

import vigil

SOURCE_DIR = pathlib.Path(os.environ.get(
    "VIGIL_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SMALL = SOURCE_DIR / "scenarios" / "examples" / "small.json"


@pytest.fixture
def small():
    """A two-agent scenario (zone, waypoint, map) that converges quickly."""
    return vigil.load_scenario(SMALL)


@pytest.fixture
def cli():
    """The vigil command, when ctest names it."""
    path = os.environ.get("VIGIL_CLI")
    if not path:
        pytest.skip("VIGIL_CLI is not set (run through ctest)")
    return path


def meeting_problem():
    """Two agents that must meet, built in code."""
    problem = vigil.Problem(dimension=2, horizon=20, max_step=0.8)
    problem.add_agent("a", start=[0, 0], goal=[8, 0])
    problem.add_agent("b", start=[0, 6], goal=[8, 6])
    problem.add_bounds("area", [-1, -1], [9, 7])
    problem.add_zone("rock", vigil.ConvexZone.box([3, 2], [5, 4]))
    problem.add_meeting("meet", "a", "b", window=(8, 12), distance=0.2)
    problem.add_information_objective(vigil.InformationOptions(
        grid=vigil.MapGrid([0, 0], [8, 6], 1.0), sensor_range=3.0))
    return problem
