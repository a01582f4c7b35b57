// Small problems for the solver's contract and rule tests, built through
// the public API only.
#ifndef VIGIL_TESTS_SUPPORT_SMALL_PROBLEMS_H_
#define VIGIL_TESTS_SUPPORT_SMALL_PROBLEMS_H_

#include <cmath>
#include <memory>
#include <string>

#include "support/path_energy.h"
#include "vigil/vigil.h"

namespace vigil::testing {

inline Agent MakeAgent(const std::string& name, Eigen::Vector2d start,
                       Eigen::Vector2d goal) {
  Agent agent;
  agent.name = name;
  agent.start = start;
  agent.goal = Eigen::VectorXd(goal);
  return agent;
}

// Four separable constraints (travel of a and b, keep-in bounds, a box
// zone), so that the ADMM rows are the stacked rows (J~ = J).
inline Problem SeparableProblem() {
  Problem problem(2, 8, 0.7);
  problem.AddAgent(MakeAgent("a", {0, 0}, {4, 4}));
  problem.AddAgent(MakeAgent("b", {4, 0}, {0, 4}));
  problem.AddBounds("map", Eigen::Vector2d(-1, -1), Eigen::Vector2d(5, 5));
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector2d(1.5, 1.5),
                                         Eigen::Vector2d(2.5, 2.5)));
  return problem;
}

// Two agents around a box, meeting on the way, inside keep-in bounds.
inline Problem DetourProblem() {
  Problem problem(2, 30, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, {8, 0}));
  problem.AddAgent(MakeAgent("b", {0, 2}, {8, 3}));
  problem.AddBounds("map", Eigen::Vector2d(-2, -3), Eigen::Vector2d(10, 5));
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(3, -1), Eigen::Vector2d(5, 1)));
  problem.AddMeeting("meet", 0, 1, StepWindow{12, 18}, 0.2);
  AddPathEnergy(&problem);
  return problem;
}

// The paper's information objective on a small map (a non-least-squares
// term with curvature blocks).
inline void AddInformation(Problem* problem, Eigen::Vector2d lo,
                           Eigen::Vector2d hi) {
  InformationOptions info;
  info.grid = MapGrid{lo, hi, 1.0};
  info.fusion = Fusion::kPerAgent;
  problem->AddObjectiveTerm(std::make_unique<InformationObjective>(info));
}

// The "tunnel" of docs/algorithm.md ("Known limitations"): one agent from
// (0, 0) to (10, 0) past a 2 m box centred on its straight line, with room
// to go round it.
inline Problem TunnelProblem(int horizon, double max_step,
                             ZoneOptions zone = {}) {
  Problem problem(2, horizon, max_step);
  problem.AddAgent(MakeAgent("a", {0, 0}, {10, 0}));
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(4, -1), Eigen::Vector2d(6, 1)),
      zone);
  AddPathEnergy(&problem);
  return problem;
}

// The detour with the information objective too: its solve needs more
// than ten outer iterations under either method, so the contracts that end
// a solve part-way (callbacks, limits, warm starts) run on it.
inline Problem InformationDetourProblem() {
  Problem problem = DetourProblem();
  AddInformation(&problem, {0, -1}, {8, 3});
  return problem;
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SUPPORT_SMALL_PROBLEMS_H_
