// Small problems for the solver's behaviour tests.
#ifndef VIGIL_TESTS_SOLVER_SOLVER_TEST_PROBLEMS_H_
#define VIGIL_TESTS_SOLVER_SOLVER_TEST_PROBLEMS_H_

#include <memory>
#include <string>

#include "support/path_energy.h"
#include "vigil/vigil.h"

namespace vigil::testing {

inline Agent MakeAgent(const std::string& name, Eigen::Vector2d start,
                       std::optional<Eigen::Vector2d> goal) {
  Agent agent;
  agent.name = name;
  agent.start = start;
  if (goal) agent.goal = Eigen::VectorXd(*goal);
  return agent;
}

// Two agents round a box, meeting on the way; no objective.
inline Problem DetourConstraints() {
  Problem problem(2, 30, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(8, 0)));
  problem.AddAgent(MakeAgent("b", {0, 2}, Eigen::Vector2d(8, 3)));
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(3, -1), Eigen::Vector2d(5, 1)));
  problem.AddMeeting("meet", 0, 1, StepWindow{12, 18}, 0.2);
  return problem;
}

// The same with the path-energy objective.
inline Problem DetourProblem() {
  Problem problem = DetourConstraints();
  AddPathEnergy(&problem);
  return problem;
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SOLVER_SOLVER_TEST_PROBLEMS_H_
