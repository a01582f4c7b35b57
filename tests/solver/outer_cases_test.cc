// Scenarios a new user wrote from the documentation on which the solver
// once misbehaved (copies in tests/solver/cases): two feasible ones called
// INFEASIBLE (each with a witness plan proving feasibility) and a zero
// waypoint radius with a zero meeting distance that diverged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
  return summary;
}

class WitnessedCase : public ::testing::TestWithParam<const char*> {};

TEST_P(WitnessedCase, TheWitnessIsFeasible) {
  Scenario s = LoadScenario(CasePath(std::string(GetParam()) + ".yaml"));
  const Plan witness =
      ReadPlan(CasePath(std::string(GetParam()) + ".witness.json"));
  EXPECT_LE(Verify(s.problem, witness.trajectory).worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Cases, WitnessedCase,
                         ::testing::Values("three-d-separation",
                                           "separation-free-end"));

class FeasibleCase : public ::testing::TestWithParam<const char*> {};

TEST_P(FeasibleCase, ConvergesWithTheAugmentedLagrangian) {
  Scenario s = LoadScenario(CasePath(std::string(GetParam()) + ".yaml"));
  SolverOptions options = s.solver;
  options.method = SolverMethod::kAugmentedLagrangian;
  Trajectory q;
  const SolverSummary summary = SolveCase(GetParam(), options, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.message;
  EXPECT_LE(Verify(s.problem, q).worst, 1e-6);
}

// separation-free-end: the free-end agent reaches the waypoint's radius
// at step 19 at the earliest; the segment 18..19, whose near end (step 18)
// is out of reach, pulled that end and stalled against the travel bound
// (INFEASIBLE).  The presolve keeps the segment to its reachable part.
INSTANTIATE_TEST_SUITE_P(Cases, FeasibleCase,
                         ::testing::Values("three-d-separation",
                                           "zero-radius-distance",
                                           "separation-free-end"));

// Whatever the method, a long ADMM run of the zero-radius case never
// returns an iterate that left the problem: it ends kDiverged with the
// best iterate, or returns a plan no worse than the best feasible seen.
TEST(ZeroRadiusCase, AdmmNeverReturnsADivergentIterate) {
  Scenario s = LoadScenario(CasePath("zero-radius-distance.yaml"));
  SolverOptions options = s.solver;
  options.method = SolverMethod::kAdmm;
  options.max_iterations = 3000;
  double best_feasible = std::numeric_limits<double>::infinity();
  options.callbacks.push_back([&](const IterationSummary& it) {
    if (it.worst_violation <= options.feasibility_tolerance) {
      best_feasible = std::min(best_feasible, it.objective);
    }
    return CallbackResult::kContinue;
  });
  Trajectory q = s.problem.StraightLine();
  SolverSummary summary;
  Solve(options, &s.problem, &q, &summary);
  const double violation = Verify(s.problem, q).worst;
  if (std::isfinite(best_feasible)) {
    EXPECT_LE(violation, 1e-6) << ToString(summary.status);
    EXPECT_LE(summary.final_objective, best_feasible + 1e-12);
  } else {
    EXPECT_LE(violation, 10.0 * 0.5) << ToString(summary.status);
  }
}

// From the straight line both agents of three-d-separation run through the
// middle of the cube at the same step; u1 leaves it on the side from which
// its waypoint is out of reach and the detector certifies that local
// infeasibility (travel/u1, cube, high).  The schedule start
// (lib/solver/schedule_restart.h) overrules the verdict.
TEST(ThreeDSeparationCase, AdmmConvergesFromTheScheduleStart) {
  Scenario s = LoadScenario(CasePath("three-d-separation.yaml"));
  Trajectory q;
  const SolverSummary summary = SolveCase("three-d-separation", s.solver, &q);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.message;
  EXPECT_LE(Verify(s.problem, q).worst, 1e-6);
}

// With the tangential curvature the straight line's solve ends INFEASIBLE
// at every initial_penalty_factor tried (5 to 50), in place and shifted
// by (100, -50, 20) m.
TEST(ThreeDSeparationCase, TheCurvedModelConvergesInPlaceAndShifted) {
  for (const char* name :
       {"three-d-separation", "three-d-separation-shifted"}) {
    Scenario s = LoadScenario(CasePath(std::string(name) + ".yaml"));
    SolverOptions options = s.solver;
    options.method = SolverMethod::kAugmentedLagrangian;
    options.ball_tangential_curvature = true;
    Trajectory q;
    const SolverSummary summary = SolveCase(name, options, &q);
    EXPECT_EQ(summary.status, SolverStatus::kConverged)
        << name << ": " << summary.message;
    EXPECT_LE(Verify(s.problem, q).worst, 1e-6) << name;
  }
}

}  // namespace
}  // namespace vigil
