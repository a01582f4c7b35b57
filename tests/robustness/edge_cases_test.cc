// Degenerate but legal (or clearly illegal) problems.  Each one
// either solves, and then the independent verifier confirms the result, or
// is rejected with a message naming the field or the constraint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "vigil/scenario.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

struct Outcome {
  SolverSummary summary;
  VerificationReport report;
  Trajectory q;
  double tolerance = 0.0;
};

Outcome SolveText(const std::string& yaml) {
  Scenario s = ParseScenario(yaml, "edge.yaml");
  Outcome out;
  out.q = s.problem.StraightLine();
  Solve(s.solver, &s.problem, &out.q, &out.summary);
  out.report = Verify(s.problem, out.q);
  out.tolerance = s.solver.feasibility_tolerance;
  return out;
}

bool AllFinite(const Trajectory& q) {
  for (double v : q.data()) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Converged, and the verifier agrees.
void ExpectSolved(const Outcome& out) {
  EXPECT_EQ(out.summary.status, SolverStatus::kConverged)
      << out.summary.BriefReport() << "\n"
      << out.summary.message;
  EXPECT_TRUE(AllFinite(out.q));
  EXPECT_LE(out.report.worst, out.tolerance) << out.report.Table(out.tolerance);
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Infeasible, naming `culprit`.
void ExpectInfeasible(const Outcome& out, const std::string& culprit) {
  EXPECT_EQ(out.summary.status, SolverStatus::kInfeasible)
      << out.summary.BriefReport();
  EXPECT_TRUE(Contains(out.summary.infeasible_constraints, culprit))
      << out.summary.FullReport();
  EXPECT_TRUE(AllFinite(out.q));
}

// Rejected by the loader with a message containing every `part`.
void ExpectRejected(const std::string& yaml,
                    std::initializer_list<const char*> parts) {
  try {
    ParseScenario(yaml, "edge.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    for (const char* part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << message;
    }
  }
}

constexpr char kHeader[] = "format: vigil-scenario/1\ndimension: 2\n";

TEST(EdgeCases, HorizonOneWithEveryPositionFixed) {
  // No optimisation variable at all.
  ExpectSolved(SolveText(std::string(kHeader) + R"(horizon: 1
max_step: 1.0
agents: [{name: a, start: [0, 0], goal: [0.5, 0]}]
)"));
}

TEST(EdgeCases, HorizonOneWithAFreeEnd) {
  const Outcome out = SolveText(std::string(kHeader) + R"(horizon: 1
max_step: 1.0
agents: [{name: a, start: [0, 0]}]
map: {grid: {min: [0, 0], max: [2, 2], spacing: 1.0}, sigma: 1.0}
bounds: {min: [0, 0], max: [2, 2]}
)");
  ExpectSolved(out);
}

TEST(EdgeCases, HorizonOneWithAnUnreachableGoalIsInfeasible) {
  // 2 m in one step of at most 1 m: nothing to optimise, travel violated,
  // and still the culprit is named.
  const Outcome out = SolveText(std::string(kHeader) + R"(horizon: 1
max_step: 1.0
agents: [{name: a, start: [0, 0], goal: [2, 0]}]
)");
  EXPECT_EQ(out.summary.status, SolverStatus::kInfeasible);
  EXPECT_NE(out.summary.message.find("no free positions"), std::string::npos)
      << out.summary.message;
  EXPECT_GT(out.report.worst, 0.9);
  const auto& culprits = out.summary.infeasible_constraints;
  EXPECT_NE(std::find(culprits.begin(), culprits.end(), "travel/a"),
            culprits.end());
}

TEST(EdgeCases, StartEqualToGoal) {
  ExpectSolved(SolveText(std::string(kHeader) + R"(horizon: 10
max_step: 0.5
agents: [{name: a, start: [1, 1], goal: [1, 1]}]
map: {grid: {min: [0, 0], max: [4, 4], spacing: 1.0}, sigma: 1.0}
bounds: {min: [0, 0], max: [4, 4]}
)"));
}

TEST(EdgeCases, ZeroLengthSegmentsNearAZoneAndAnotherAgent) {
  // Both agents parked: every segment of the start has length zero, and
  // the zone and separation measures see degenerate segments.
  ExpectSolved(SolveText(std::string(kHeader) + R"(horizon: 6
max_step: 0.5
agents:
  - {name: a, start: [1, 1], goal: [1, 1]}
  - {name: b, start: [3, 1], goal: [3, 1]}
obstacles: [{name: box, box: {min: [1.5, 0], max: [2.5, 2]}}]
separation: 0.5
)"));
}

TEST(EdgeCases, PathAlongAZoneEdgeFromVertexToVertex) {
  // Zones are open sets: the boundary is allowed.  The straight line runs
  // exactly along the bottom edge of the box, from corner to corner.
  ExpectSolved(SolveText(std::string(kHeader) + R"(horizon: 6
max_step: 1.0
agents: [{name: a, start: [2, 2], goal: [4, 2]}]
obstacles: [{name: box, box: {min: [2, 2], max: [4, 4]}}]
)"));
}

TEST(EdgeCases, StartOnAPolygonVertexAndGoalOnAFace) {
  ExpectSolved(SolveText(std::string(kHeader) + R"(horizon: 8
max_step: 1.0
agents: [{name: a, start: [0, 0], goal: [1, 2]}]
obstacles: [{name: tri, polygon: [[0, 0], [2, 0], [1, 2]]}]
)"));
}

TEST(EdgeCases, StartExactlyOnAMarginBoundaryIsAccepted) {
  // Margin 0.5 around the box [1,2]x[0,1]: (0.5, 0.5) is at exactly 0.5.
  ExpectSolved(SolveText(std::string(kHeader) + R"(horizon: 6
max_step: 1.0
agents: [{name: a, start: [0.5, 0.5], goal: [0.5, 3]}]
obstacles: [{name: box, box: {min: [1, 0], max: [2, 1]}, margin: 0.5}]
)"));
}

TEST(EdgeCases, CoincidentAgentsWithoutSeparation) {
  ExpectSolved(SolveText(std::string(kHeader) + R"(horizon: 8
max_step: 1.0
agents:
  - {name: a, start: [0, 0], goal: [4, 0]}
  - {name: b, start: [0, 0], goal: [4, 0]}
meetings: [{name: m, agents: [a, b], window: [3, 5], distance: 0.0}]
map: {grid: {min: [0, -2], max: [4, 2], spacing: 1.0}, sigma: 1.0}
)"));
}

TEST(EdgeCases, CoincidentStartsWithSeparationAreRejectedOrInfeasible) {
  const std::string yaml = std::string(kHeader) + R"(horizon: 8
max_step: 1.0
agents:
  - {name: a, start: [0, 0], goal: [4, 0]}
  - {name: b, start: [0, 0], goal: [4, 1]}
separation: 0.5
solver: {max_iterations: 300}
)";
  try {
    ExpectInfeasible(SolveText(yaml), "separation");
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("separation"), std::string::npos)
        << error.what();
  }
}

TEST(EdgeCases, MeetingOfAnAgentWithItselfIsRejected) {
  ExpectRejected(std::string(kHeader) + R"(horizon: 8
max_step: 1.0
agents: [{name: a, start: [0, 0], goal: [4, 0]}]
meetings: [{name: m, agents: [a, a], window: [3, 5], distance: 0.1}]
)",
                 {"meetings[0].agents", "itself"});
  Problem problem(2, 8, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0), {}});
  EXPECT_THROW(problem.AddMeeting("m", 0, 0, {3, 5}, 0.1), ProblemError);
}

TEST(EdgeCases, WindowsAtStepZeroAndAtTheHorizon) {
  // Met at step 0 by their starts and at T by their goals; the waypoint is
  // the goal itself at T.
  ExpectSolved(SolveText(std::string(kHeader) + R"(horizon: 10
max_step: 1.0
agents:
  - {name: a, start: [0, 0], goal: [5, 0]}
  - {name: b, start: [0, 0.05], goal: [5, 0.05]}
meetings:
  - {name: at0, agents: [a, b], window: [0, 0], distance: 0.1}
  - {name: atT, agents: [a, b], window: [10, 10], distance: 0.1}
waypoints: [{name: w, point: [5, 0], radius: 0.0, window: [10, 10]}]
map: {grid: {min: [0, -2], max: [5, 2], spacing: 1.0}, sigma: 1.0}
)"));
}

TEST(EdgeCases, MeetingAtStepZeroOfAgentsApartIsInfeasible) {
  ExpectInfeasible(SolveText(std::string(kHeader) + R"(horizon: 10
max_step: 1.0
agents:
  - {name: a, start: [0, 0], goal: [5, 0]}
  - {name: b, start: [0, 3], goal: [5, 3]}
meetings: [{name: at0, agents: [a, b], window: [0, 0], distance: 0.1}]
)"),
                   "at0");
}

TEST(EdgeCases, EmptyMapIsRejectedOrHarmless) {
  const std::string yaml = std::string(kHeader) + R"(horizon: 6
max_step: 1.0
agents: [{name: a, start: [0, 0], goal: [3, 0]}]
map: {locations: [], sigma: 1.0}
)";
  try {
    const Outcome out = SolveText(yaml);
    ExpectSolved(out);
    EXPECT_TRUE(std::isfinite(out.summary.final_objective));
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("map.locations"),
              std::string::npos)
        << error.what();
  }
}

TEST(EdgeCases, SingleMapLocation) {
  const Outcome out = SolveText(std::string(kHeader) + R"(horizon: 8
max_step: 1.0
agents: [{name: a, start: [0, 0], goal: [4, 0]}]
map: {locations: [[2, 2]], sigma: 1.0}
)");
  ExpectSolved(out);
  EXPECT_TRUE(std::isfinite(out.summary.final_objective));
  // The only location pulls the agent towards it.
  double closest = 1e9;
  for (int t = 0; t <= out.q.horizon(); ++t) {
    closest = std::min(closest,
                       (out.q.position(0, t) - Eigen::Vector2d(2, 2)).norm());
  }
  EXPECT_LT(closest, 2.0);
}

TEST(EdgeCases, SingleMapLocationAsADegenerateGrid) {
  const std::string yaml = std::string(kHeader) + R"(horizon: 8
max_step: 1.0
agents: [{name: a, start: [0, 0], goal: [4, 0]}]
map: {grid: {min: [2, 2], max: [2, 2], spacing: 1.0}, sigma: 1.0}
)";
  try {
    ExpectSolved(SolveText(yaml));
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("map.grid"), std::string::npos)
        << error.what();
  }
}

// The same two-agent problem (zone, meeting, waypoint, bounds, map) with
// every length multiplied by `scale`; the feasibility tolerance scales too
// (1e-6 of the problem's unit).  The waypoint is at (1, 6) (feasible) or
// at `waypoint` (e.g. outside the bounds [-1, 9]^2: infeasible).
std::string ScaledScenario(double scale, double offset,
                           Eigen::Vector2d waypoint = {1, 6}) {
  auto x = [&](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v * scale + offset;
    return s.str();
  };
  auto len = [&](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v * scale;
    return s.str();
  };
  auto point = [&](double a, double b) {
    return "[" + x(a) + ", " + x(b) + "]";
  };
  std::ostringstream y;
  y << kHeader << "horizon: 30\nmax_step: " << len(0.8) << "\n"
    << "agents:\n"
    << "  - {name: a, start: " << point(0, 0) << ", goal: " << point(8, 8)
    << "}\n"
    << "  - {name: b, start: " << point(8, 0) << ", goal: " << point(0, 8)
    << "}\n"
    << "obstacles: [{name: box, box: {min: " << point(3, 5)
    << ", max: " << point(5, 6) << "}}]\n"
    << "meetings: [{name: m, agents: [a, b], window: [12, 18], distance: "
    << len(0.2) << "}]\n"
    << "waypoints: [{name: w, point: " << point(waypoint.x(), waypoint.y())
    << ", radius: " << len(0.3) << "}]\n"
    << "bounds: {min: " << point(-1, -1) << ", max: " << point(9, 9) << "}\n"
    << "map: {grid: {min: " << point(0, 0) << ", max: " << point(8, 8)
    << ", spacing: " << len(2.0) << "}, sigma: " << len(1.5)
    << "}\n"
    // Every option measured in metres scales with the problem.
    << "solver: {feasibility_tolerance: " << len(1e-6)
    << ", primal_tolerance_abs: " << len(1e-5)
    << ", dual_tolerance_abs: " << len(1e-5) << ", polish_margin: " << len(1e-5)
    << ", infeasibility_threshold: " << len(1e-3) << "}\n";
  return y.str();
}

class ScaledCoordinates
    : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ScaledCoordinates, SolvesFeasibly) {
  const auto [scale, offset] = GetParam();
  ExpectSolved(SolveText(ScaledScenario(scale, offset)));
}

INSTANTIATE_TEST_SUITE_P(TinyToHuge, ScaledCoordinates,
                         ::testing::Values(std::pair{1e-3, 0.0},
                                           std::pair{1.0, 0.0},
                                           std::pair{1e3, 0.0},
                                           std::pair{1e6, 0.0},
                                           std::pair{1.0, 1e6}));
// Micrometres: the ADMM solve does not converge yet (max_rho = 1e8 is 1e-4
// in unit-scale terms, too weak against the objective), but it must not
// call the problem infeasible either (nor 1e6 m from the origin): the
// detector's evidence is unit-free and translation invariant.
class ScaledCoordinatesNoFalseAlarm
    : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ScaledCoordinatesNoFalseAlarm, IsNeverReportedInfeasible) {
  const auto [scale, offset] = GetParam();
  const Outcome out = SolveText(ScaledScenario(scale, offset));
  EXPECT_NE(out.summary.status, SolverStatus::kInfeasible)
      << out.summary.FullReport();
  EXPECT_TRUE(AllFinite(out.q));
}

INSTANTIATE_TEST_SUITE_P(TinyAndFar, ScaledCoordinatesNoFalseAlarm,
                         ::testing::Values(std::pair{1e-6, 0.0},
                                           std::pair{1.0, 1e6}));

// The same problem with the waypoint outside the bounds is infeasible at
// every scale and offset; the report names the waypoint or the bounds.
// (At 1e-6 the penalties cannot reach the needed size, max_rho = 1e8 being
// 1e-4 in unit-scale terms: the solve ends MAX_ITERATIONS, a miss.)
class ScaledInfeasible
    : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ScaledInfeasible, IsReportedNamingTheWaypointOrTheBounds) {
  const auto [scale, offset] = GetParam();
  const Outcome out =
      SolveText(ScaledScenario(scale, offset, Eigen::Vector2d(10.5, 4)));
  EXPECT_EQ(out.summary.status, SolverStatus::kInfeasible)
      << out.summary.BriefReport();
  const std::vector<std::string>& named = out.summary.infeasible_constraints;
  EXPECT_TRUE(Contains(named, "w") || Contains(named, "bounds"))
      << out.summary.FullReport();
}

INSTANTIATE_TEST_SUITE_P(MilliToMega, ScaledInfeasible,
                         ::testing::Values(std::pair{1e-3, 0.0},
                                           std::pair{1.0, 0.0},
                                           std::pair{1e3, 0.0},
                                           std::pair{1e6, 0.0},
                                           std::pair{1.0, 1e6}));

TEST(EdgeCases, NonFiniteInitialTrajectoryIsRefusedOrNeverComesBack) {
  Scenario s = ParseScenario(ScaledScenario(1.0, 0.0), "edge.yaml");
  Trajectory q = s.problem.StraightLine();
  q.position(0, 5)[0] = std::nan("");
  q.position(1, 7)[1] = INFINITY;
  SolverSummary summary;
  Solve(s.solver, &s.problem, &q, &summary);
  if (summary.status == SolverStatus::kInvalidInput) {
    // Refused before iterating: the message says why; q is the caller's.
    EXPECT_NE(summary.message.find("non-finite"), std::string::npos)
        << summary.message;
    EXPECT_FALSE(summary.IsSolutionUsable());
  } else {
    EXPECT_TRUE(AllFinite(q)) << summary.BriefReport();
  }
}

}  // namespace
}  // namespace vigil
