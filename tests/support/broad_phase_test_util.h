// Shared pieces of the broad-phase tests (zones, waypoints, separation):
// random-walk scenes and the "a solve with lazily added terms is feasible"
// check.
#ifndef VIGIL_TESTS_SUPPORT_BROAD_PHASE_TEST_UTIL_H_
#define VIGIL_TESTS_SUPPORT_BROAD_PHASE_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "support/path_energy.h"
#include "vigil/autodiff_objective.h"
#include "vigil/problem.h"
#include "vigil/solver.h"
#include "vigil/trajectory.h"
#include "vigil/verifier.h"

namespace vigil::testing {

// Random walks: starts uniform in [-side, side]^dim, then per step each
// coordinate moves uniformly within +-max_step / sqrt(dim) (so no step is
// longer than max_step).
inline Trajectory RandomWalks(int agents, int horizon, int dim, double side,
                              double max_step, unsigned seed) {
  Trajectory q(agents, horizon, dim);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int a = 0; a < agents; ++a) {
    for (int i = 0; i < dim; ++i) q.at(a, 0)[i] = side * u(rng);
    for (int j = 1; j <= horizon; ++j) {
      for (int i = 0; i < dim; ++i) {
        q.at(a, j)[i] = q.at(a, j - 1)[i] + max_step / std::sqrt(dim) * u(rng);
      }
    }
  }
  return q;
}

// Minimises the path energy from straight lines (one thread, so that the
// run is reproducible) and checks that the solve converged and that the
// verifier, which measures every unit whether it has a term or not, finds
// the result feasible.  Constraints with a broad phase get their terms only
// from UpdateTerms during the solve, in the solver's copy: returns the
// layout block of constraint `name` there (its terms, those appended).
inline StateBlock ExpectLazySolveFeasible(Problem* problem,
                                          const std::string& name) {
  AddPathEnergy(problem);
  Trajectory q = problem->StraightLine();
  SolverOptions options;
  options.num_threads = 1;
  Solver solver;
  EXPECT_EQ(solver.Setup(options, problem), "");
  SolverSummary summary;
  solver.Solve(&q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(*problem, q).worst, 1e-6);
  for (const StateBlock& block : solver.layout()) {
    if (block.name == name) return block;
  }
  ADD_FAILURE() << "no constraint '" << name << "'";
  return {};
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SUPPORT_BROAD_PHASE_TEST_UTIL_H_
