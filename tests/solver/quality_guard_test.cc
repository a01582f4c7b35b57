// Solution quality on a generated problem, against a reference that is not
// Vigil's own output: IPOPT's objective on the same problem.
#include <gtest/gtest.h>

#include <iostream>

#include "vigil/vigil.h"

namespace vigil {
namespace {

// bench/ipopt (README, "Results"): IPOPT 3.11.9 from the straight line on
// GenerateScenario(agents 3, steps 40, seed 2026, zones and waypoints off),
// with each meeting pinned at the step where Vigil's plan met (pin 1; a
// smaller feasible set than Vigil's "some step of the window"): final
// objective 2.8721, feasible to 1e-6 m.  With the middle step pinned
// (pin 0) it ends at 2.9419.
constexpr double kIpoptObjective3x40 = 2.8721;

TEST(QualityGuard, Generated3x40WithinReachOfIpopt) {
  GeneratorOptions generator;
  generator.agents = 3;
  generator.steps = 40;
  generator.seed = 2026;
  generator.zones = false;
  generator.waypoints = false;
  Scenario scenario =
      ParseScenario(GenerateScenario(generator).yaml, "generated.yaml");
  Trajectory q = scenario.problem.StraightLine();
  SolverSummary summary;
  Solve(scenario.solver, &scenario.problem, &q, &summary);
  std::cout << summary.BriefReport()
            << "\n  IPOPT (bench/ipopt): " << kIpoptObjective3x40 << "\n";
  ASSERT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(scenario.problem, q).worst, 1e-6);
  // The straight line costs 3.918; with initial_rho = 0.1 (0.1.x) the solve
  // converged to the local optimum next to it, 3.77 = 1.31 x IPOPT's.  The
  // penalty continuation (rho_0 = initial_rho / L^2, docs/algorithm.md)
  // reaches 3.2036 = 1.115 x (unchanged by the initial repair: no zones);
  // the bound fails if the solve falls back into that basin.  Smaller
  // proximal weights reach 2.90 here but break the paper chain
  // (docs/algorithm.md, "Measured").  10 x 100 still ends MAX_ITERATIONS
  // (no convergence guard).
  EXPECT_LE(summary.final_objective, 1.15 * kIpoptObjective3x40);
}

}  // namespace
}  // namespace vigil
