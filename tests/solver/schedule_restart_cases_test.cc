// The schedule start overrules false INFEASIBLE verdicts on
// three-d-separation (tests/solver/cases): from the straight line both
// agents run through the middle of the cube at the same step, u1 leaves it
// on the side from which its waypoint is out of reach, and the detector
// certifies that local infeasibility (travel/u1, cube, high).
#include <gtest/gtest.h>

#include <string>

#include "vigil/vigil.h"

namespace vigil {
namespace {

std::string CasePath(const std::string& file) {
  return std::string(VIGIL_SOURCE_DIR) + "/tests/solver/cases/" + file;
}

SolverSummary SolveCase(const std::string& name, const SolverOptions& options,
                        Trajectory* q) {
  Scenario s = LoadScenario(CasePath(name + ".yaml"));
  *q = s.problem.StraightLine();
  SolverSummary summary;
  Solve(options, &s.problem, q, &summary);
  EXPECT_LE(Verify(s.problem, *q).worst, options.feasibility_tolerance)
      << summary.message;
  return summary;
}

TEST(ScheduleStartCases, AdmmConvergesOnThreeDSeparation) {
  SolverOptions options;
  Trajectory q;
  const SolverSummary summary = SolveCase("three-d-separation", options, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.message;
}

// With the tangential curvature the straight line's solve ends INFEASIBLE
// at every initial_penalty_factor tried (5 to 50), in place as shifted.
TEST(ScheduleStartCases, TheCurvedModelConvergesOnThreeDSeparationAnywhere) {
  SolverOptions options;
  options.method = SolverMethod::kAugmentedLagrangian;
  options.ball_tangential_curvature = true;
  for (const char* name :
       {"three-d-separation", "three-d-separation-shifted"}) {
    Trajectory q;
    const SolverSummary summary = SolveCase(name, options, &q);
    EXPECT_EQ(summary.status, SolverStatus::kConverged)
        << name << ": " << summary.message;
  }
}

}  // namespace
}  // namespace vigil
