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
  // The straight line costs 3.918.  The bound is loose (this solver reaches
  // 3.77, a local optimum of this nonconvex objective; IPOPT finds a better
  // basin), but it fails when the solve stops at the straight line, as the
  // acceptable-level stop without stationarity once did (3.80 after 81
  // iterations with the objective still falling).
  EXPECT_LE(summary.final_objective, 1.32 * kIpoptObjective3x40);
}

}  // namespace
}  // namespace vigil
