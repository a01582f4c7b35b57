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

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SOLVER_SOLVER_TEST_PROBLEMS_H_
