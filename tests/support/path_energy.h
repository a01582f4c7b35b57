// The path energy sum_a sum_j |q_{a,j} - q_{a,j-1}|^2 of a 2-D problem: a
// smooth least-squares objective for solver tests that do not need the
// information objective.
#ifndef VIGIL_TESTS_SUPPORT_PATH_ENERGY_H_
#define VIGIL_TESTS_SUPPORT_PATH_ENERGY_H_

#include <memory>

#include "vigil/autodiff_objective.h"
#include "vigil/problem.h"

namespace vigil::testing {

// r = x1 - x0 for one agent's consecutive positions x0, x1.
struct StepResidual {
  template <typename T>
  void operator()(const T* x, T* r) const {
    r[0] = x[2] - x[0];
    r[1] = x[3] - x[1];
  }
};

using PathEnergy = AutoDiffObjectiveTerm<StepResidual, 2, 2, 2>;

// Adds weight x the path energy of every agent, as one term "energy".
inline void AddPathEnergy(Problem* problem, double weight = 1.0) {
  auto term = std::make_unique<PathEnergy>("energy", StepResidual{}, weight);
  for (int a = 0; a < problem->num_agents(); ++a) {
    for (int j = 1; j <= problem->horizon(); ++j) {
      term->AddStencil({PositionRef{a, j - 1}, PositionRef{a, j}});
    }
  }
  problem->AddObjectiveTerm(std::move(term));
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SUPPORT_PATH_ENERGY_H_
