// The safeguarded augmented Lagrangian's penalties, their limits and its
// verdicts do not depend on the problem's units: the same problem drawn
// with every length times a, or with its objective times c, takes the same
// outer iterations to the same status and names the same culprits.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "solver_test_problems.h"

namespace vigil {
namespace {

using testing::AddPathEnergy;
using testing::MakeAgent;

struct Scale {
  double length = 1.0;     // a
  double objective = 1.0;  // c
};

// One agent that must visit (x a, 0) by step 6 from (0, 0), steps of 0.5 a.
Problem WaypointProblem(double x, Scale s) {
  const double a = s.length;
  Problem problem(2, 10, 0.5 * a);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(a, 0)));
  problem.AddWaypoint("visit", Eigen::Vector2d(x * a, 0), 0.1 * a,
                      StepWindow{4, 6});
  AddPathEnergy(&problem, s.objective);
  return problem;
}

// Two agents round a box, meeting on the way, closer than they may be:
// infeasible when `separation` exceeds the meeting distance 0.2.
Problem DetourProblem(double separation, Scale s) {
  const double a = s.length;
  Problem problem(2, 30, 0.5 * a);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(8 * a, 0)));
  problem.AddAgent(MakeAgent("b", {0, 2 * a}, Eigen::Vector2d(8 * a, 3 * a)));
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector2d(3 * a, -a),
                                         Eigen::Vector2d(5 * a, a)));
  problem.AddMeeting("meet", 0, 1, StepWindow{12, 18}, 0.2 * a);
  if (separation > 0.0) problem.AddSeparation("apart", separation * a);
  AddPathEnergy(&problem, s.objective);
  return problem;
}

// The user's tolerances are lengths too: they are given in the same unit.
SolverSummary SolveScaled(Problem problem, double a, bool presolve) {
  SolverOptions options;
  options.method = SolverMethod::kAugmentedLagrangian;
  options.presolve = presolve;
  options.feasibility_tolerance *= a;
  options.polish_margin *= a;
  options.infeasibility_threshold *= a;
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  return summary;
}

// Powers of two keep the scaled arithmetic exact: with x10 or x1000 the
// round-off of a converged iterate (violations of 1e-15 relative) can tip
// the last stationarity test by one outer iteration.
const std::vector<Scale>& Scales() {
  static const std::vector<Scale> scales = {
      {1.0, 1.0}, {8.0, 1.0}, {1024.0, 1.0}, {1.0, 16.0}, {1024.0, 16.0}};
  return scales;
}

template <typename MakeProblem>
void ExpectTheSameAtEveryScale(MakeProblem make, bool presolve,
                               SolverStatus expected) {
  const SolverSummary base = SolveScaled(make(Scale{}), 1.0, presolve);
  ASSERT_EQ(base.status, expected) << base.FullReport();
  for (const Scale& s : Scales()) {
    const SolverSummary scaled = SolveScaled(make(s), s.length, presolve);
    SCOPED_TRACE("length x" + std::to_string(s.length) + ", objective x" +
                 std::to_string(s.objective));
    EXPECT_EQ(scaled.status, base.status) << scaled.FullReport();
    EXPECT_EQ(scaled.iterations, base.iterations) << scaled.FullReport();
    EXPECT_EQ(scaled.infeasible_constraints, base.infeasible_constraints);
  }
}

TEST(SafeguardedScaling, ReachableWaypointConvergesAlike) {
  ExpectTheSameAtEveryScale([](Scale s) { return WaypointProblem(2.5, s); },
                            true, SolverStatus::kConverged);
}

// Without the presolve the detector decides, after the penalty has grown
// to its limit: the limit must scale as the penalty does.
TEST(SafeguardedScaling, UnreachableWaypointIsReportedAlike) {
  ExpectTheSameAtEveryScale([](Scale s) { return WaypointProblem(4.5, s); },
                            false, SolverStatus::kInfeasible);
}

TEST(SafeguardedScaling, DetourWithAMeetingConvergesAlike) {
  ExpectTheSameAtEveryScale([](Scale s) { return DetourProblem(0.0, s); }, true,
                            SolverStatus::kConverged);
}

}  // namespace
}  // namespace vigil
