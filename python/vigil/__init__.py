"""Vigil: multi-agent trajectory planning under observation schedules.

Robots must meet at given places and time windows (observation schedules)
while they map an area; Vigil plans their trajectories with a generalised
ADMM and checks plans with an independent verifier and a security audit.

    import vigil
    scenario = vigil.load_scenario("scenarios/paper/test2.yaml")
    result = vigil.solve(scenario.problem, scenario.solver)
    print(result.summary.brief_report())
    result.trajectory          # numpy array (agents, T + 1, dimension)

docs/python.md is the manual; every name below has a docstring.
"""

from ._vigil import *  # noqa: F401,F403
from ._vigil import __version__  # noqa: F401
