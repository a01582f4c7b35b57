// Small problems for the solver's behaviour tests.
#ifndef VIGIL_TESTS_SOLVER_SOLVER_TEST_PROBLEMS_H_
#define VIGIL_TESTS_SOLVER_SOLVER_TEST_PROBLEMS_H_

#include <memory>
#include <string>

#include "vigil/vigil.h"

namespace vigil::testing {

// r = x1 - x0: the sum of squared step lengths (path energy).
struct StepResidual {
  template <typename T>
  void operator()(const T* x, T* r) const {
    r[0] = x[2] - x[0];
    r[1] = x[3] - x[1];
  }
};

using PathEnergy = AutoDiffObjectiveTerm<StepResidual, 2, 2, 2>;

inline void AddPathEnergy(Problem* problem, double weight = 1.0) {
  auto term = std::make_unique<PathEnergy>("energy", StepResidual{}, weight);
  for (int a = 0; a < problem->num_agents(); ++a) {
    for (int j = 1; j <= problem->horizon(); ++j) {
      term->AddStencil({PositionRef{a, j - 1}, PositionRef{a, j}});
    }
  }
  problem->AddObjectiveTerm(std::move(term));
}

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
