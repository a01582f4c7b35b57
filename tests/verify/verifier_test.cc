// Verify() end to end on hand-made trajectories whose violations are worked
// out by hand in each test.
#include "vigil/verifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "vigil/constraints.h"
#include "vigil/geometry.h"
#include "vigil/problem.h"

namespace vigil {
namespace {

constexpr double kTol = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::VectorXd V(std::initializer_list<double> values) {
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

Agent MakeAgent(const std::string& name, const Eigen::VectorXd& start) {
  Agent agent;
  agent.name = name;
  agent.start = start;
  return agent;
}

// "a3" (built by appending: GCC 12 warns falsely on "a" + to_string).
std::string Numbered(const char* prefix, int i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

// A copy, so that Row(Verify(...), name) holds no dangling reference.
ConstraintViolation Row(const VerificationReport& report,
                        const std::string& name) {
  for (const ConstraintViolation& row : report.constraints) {
    if (row.name == name) return row;
  }
  ADD_FAILURE() << "no row " << name;
  return {};
}

// Sets agent a's positions to `points` (one per step).
void SetPath(Trajectory* q, int a, const std::vector<Eigen::VectorXd>& points) {
  ASSERT_EQ(static_cast<int>(points.size()), q->num_steps());
  for (int j = 0; j < q->num_steps(); ++j) q->position(a, j) = points[j];
}

TEST(VerifierTest, FixedStartAndGoal) {
  Problem problem(2, 2, 10.0);
  Agent a = MakeAgent("a", V({0, 0}));
  a.goal = V({2, 0});
  problem.AddAgent(a);
  problem.AddAgent(MakeAgent("b", V({5, 5})));
  Trajectory q = problem.StraightLine();
  q.position(0, 0) = V({0.3, 0.4});
  const VerificationReport report = Verify(problem, q);
  EXPECT_NEAR(Row(report, "start/a").violation, 0.5, kTol);
  EXPECT_EQ(Row(report, "start/a").type, "fixed");
  EXPECT_EQ(Row(report, "start/a").step, 0);
  EXPECT_EQ(Row(report, "goal/a").violation, 0.0);
  EXPECT_EQ(Row(report, "goal/a").step, 2);
  EXPECT_EQ(Row(report, "start/b").violation, 0.0);
  for (const ConstraintViolation& row : report.constraints) {
    EXPECT_NE(row.name, "goal/b") << "b has no goal";
  }
  EXPECT_NEAR(report.worst, 0.5, kTol);
  EXPECT_EQ(report.worst_name, "start/a");
}

TEST(VerifierTest, TravelStepOf07AgainstBound05) {
  Problem problem(2, 3, 0.5);
  problem.AddAgent(MakeAgent("a", V({0, 0})));
  Agent fast = MakeAgent("fast", V({0, 1}));
  fast.max_step = 1.0;
  problem.AddAgent(fast);
  Trajectory q = problem.NewTrajectory();
  SetPath(&q, 0, {V({0, 0}), V({0.5, 0}), V({1.2, 0}), V({1.6, 0})});
  SetPath(&q, 1, {V({0, 1}), V({0.5, 1}), V({1.2, 1}), V({1.6, 1})});
  const VerificationReport report = Verify(problem, q);
  const ConstraintViolation slow = Row(report, "travel/a");
  EXPECT_NEAR(slow.violation, 0.2, kTol);
  EXPECT_EQ(slow.type, "travel");
  EXPECT_EQ(slow.agent, 0);
  EXPECT_EQ(slow.step, 2);
  EXPECT_EQ(Row(report, "travel/fast").violation, 0.0);
}

TEST(VerifierTest, SegmentCrossingTheUnitSquareDiagonally) {
  Problem problem(2, 1, 10.0);
  problem.AddAgent(MakeAgent("a", V({-0.5, -0.5})));
  const ConvexZone box = ConvexZone::Box(V({0, 0}), V({1, 1}));
  problem.AddZone("box", box);
  problem.AddZone("box_positions", box, {.margin = 0.0, .segments = false});
  problem.AddZone("box_margin", box, {.margin = 0.1, .segments = true});
  Trajectory q = problem.NewTrajectory();
  SetPath(&q, 0, {V({-0.5, -0.5}), V({1.5, 1.5})});
  const VerificationReport report = Verify(problem, q);
  // Through the centre: 0.5 from every face, 0.6 with the margin.
  EXPECT_NEAR(Row(report, "box").violation, 0.5, kTol);
  EXPECT_EQ(Row(report, "box").type, "zone");
  EXPECT_EQ(Row(report, "box").agent, 0);
  EXPECT_EQ(Row(report, "box").step, 0);
  EXPECT_EQ(Row(report, "box_positions").violation, 0.0);
  EXPECT_NEAR(Row(report, "box_margin").violation, 0.6, kTol);
}

TEST(VerifierTest, CornerCutWithMargin) {
  Problem problem(2, 2, 10.0);
  problem.AddAgent(MakeAgent("a", V({0.6, 1.2})));
  problem.AddAgent(MakeAgent("b", V({5, 5})));
  const ConvexZone box = ConvexZone::Box(V({0, 0}), V({1, 1}));
  problem.AddZone("box", box);
  problem.AddZone("box_margin", box, {.margin = 0.25});
  Trajectory q = problem.StraightLine();
  // Step 1 -> 2 cuts the corner (1,1), deepest at (0.9,0.9).
  SetPath(&q, 0, {V({0.6, 1.2}), V({0.6, 1.2}), V({1.2, 0.6})});
  const VerificationReport report = Verify(problem, q);
  EXPECT_NEAR(Row(report, "box").violation, 0.1, kTol);
  EXPECT_EQ(Row(report, "box").step, 1);
  EXPECT_NEAR(Row(report, "box_margin").violation, 0.35, kTol);
}

TEST(VerifierTest, TriangleZoneDeepestAtItsIncentre) {
  // Right triangle with legs 2: the diagonal y = x passes the incentre
  // (r, r), r = 2 - sqrt(2).
  Problem problem(2, 1, 10.0);
  problem.AddAgent(MakeAgent("a", V({-1, -1})));
  problem.AddZone("triangle", ConvexZone::Polygon({Eigen::Vector2d(0, 0),
                                                   Eigen::Vector2d(2, 0),
                                                   Eigen::Vector2d(0, 2)}));
  Trajectory q = problem.NewTrajectory();
  SetPath(&q, 0, {V({-1, -1}), V({2, 2})});
  EXPECT_NEAR(Verify(problem, q).worst, 2.0 - std::sqrt(2.0), kTol);
}

TEST(VerifierTest, ZonesIn3d) {
  Problem problem(3, 2, 10.0);
  problem.AddAgent(MakeAgent("a", V({0.6, 1.2, 0.5})));
  problem.AddAgent(MakeAgent("b", V({0.5, 0.5, 1.1})));
  const ConvexZone cube = ConvexZone::Box(V({0, 0, 0}), V({1, 1, 1}));
  problem.AddZone("cube", cube);
  problem.AddZone("cube_positions", cube, {.margin = 0.3, .segments = false});
  Trajectory q = problem.NewTrajectory();
  // a cuts the edge x = y = 1 (depth 0.1); b stays 0.1 above the top face.
  SetPath(&q, 0, {V({0.6, 1.2, 0.5}), V({1.2, 0.6, 0.5}), V({2, 2, 2})});
  SetPath(&q, 1, {V({0.5, 0.5, 1.1}), V({0.4, 0.5, 1.1}), V({0.3, 0.5, 1.1})});
  const VerificationReport report = Verify(problem, q);
  EXPECT_NEAR(Row(report, "cube").violation, 0.1, kTol);
  EXPECT_EQ(Row(report, "cube").agent, 0);
  // Positions only, margin 0.3: b is 0.2 inside the grown cube at every
  // step; a's positions are 0.1 inside (1.3 - 1.2) and (2,2,2) is out.
  EXPECT_NEAR(Row(report, "cube_positions").violation, 0.2, kTol);
  EXPECT_EQ(Row(report, "cube_positions").agent, 1);
}

TEST(VerifierTest, MeetingMissedByExactly03) {
  Problem problem(2, 3, 10.0);
  problem.AddAgent(MakeAgent("a", V({0, 0})));
  problem.AddAgent(MakeAgent("b", V({0, 0.1})));
  problem.AddMeeting("meet", 0, 1, {1, 2}, 0.5);
  Trajectory q = problem.NewTrajectory();
  SetPath(&q, 0, {V({0, 0}), V({1, 0}), V({2, 0}), V({3, 0})});
  // Apart by 0.1 outside the window, 1.0 and 0.8 inside it.
  SetPath(&q, 1, {V({0, 0.1}), V({1, 1.0}), V({2, 0.8}), V({3, 0.1})});
  const ConstraintViolation row = Row(Verify(problem, q), "meet");
  EXPECT_NEAR(row.violation, 0.3, kTol);
  EXPECT_EQ(row.type, "meeting");
  EXPECT_EQ(row.step, 2);
}

TEST(VerifierTest, WaypointReachedOnlyEnRoute) {
  Problem problem(2, 2, 10.0);
  problem.AddAgent(MakeAgent("a", V({0, 0})));
  const Eigen::VectorXd point = V({1, 0.1});
  problem.AddWaypoint("en_route", point, 0.2, {0, 1}, 0);
  problem.AddWaypoint("tight", point, 0.05, {0, 1}, 0);
  problem.AddWaypoint("late", point, 0.2, {1, 2}, 0);
  problem.AddWaypoint("at_step_1", point, 0.2, {1, 1}, 0);
  Trajectory q = problem.NewTrajectory();
  SetPath(&q, 0, {V({0, 0}), V({2, 0}), V({4, 0})});
  const VerificationReport report = Verify(problem, q);
  // Both positions are ~1 away; the segment 0 -> 1 passes 0.1 away.
  EXPECT_EQ(Row(report, "en_route").violation, 0.0);
  EXPECT_EQ(Row(report, "en_route").type, "waypoint");
  EXPECT_NEAR(Row(report, "tight").violation, 0.05, kTol);
  EXPECT_EQ(Row(report, "tight").step, 0);
  // Segment 1 -> 2 is closest at its start (2, 0).
  EXPECT_NEAR(Row(report, "late").violation, std::sqrt(1.01) - 0.2, kTol);
  EXPECT_NEAR(Row(report, "at_step_1").violation, std::sqrt(1.01) - 0.2, kTol);
}

TEST(VerifierTest, AnyAgentWaypointTakesTheClosestAgent3d) {
  Problem problem(3, 1, 10.0);
  problem.AddAgent(MakeAgent("a", V({0, 0, 0})));
  problem.AddAgent(MakeAgent("b", V({0, 0, 1})));
  problem.AddWaypoint("visit", V({1, 0, 1.5}), 0.2, {0, 1});
  Trajectory q = problem.NewTrajectory();
  SetPath(&q, 0, {V({0, 0, 0}), V({2, 0, 0})});
  SetPath(&q, 1, {V({0, 0, 1}), V({2, 0, 1})});
  const ConstraintViolation row = Row(Verify(problem, q), "visit");
  EXPECT_NEAR(row.violation, 0.3, kTol);
  EXPECT_EQ(row.agent, 1);
}

TEST(VerifierTest, BoundsDistanceOutsideTheBox) {
  Problem problem(2, 2, 10.0);
  problem.AddAgent(MakeAgent("a", V({0.5, 0.5})));
  problem.AddAgent(MakeAgent("b", V({0.5, 0.5})));
  problem.AddBounds("keep_in", V({0, 0}), V({1, 1}));
  Trajectory q = problem.StraightLine();
  q.position(0, 1) = V({-0.3, 0.5});
  q.position(1, 2) = V({1.3, 1.4});  // corner region: sqrt(0.09 + 0.16)
  const ConstraintViolation row = Row(Verify(problem, q), "keep_in");
  EXPECT_NEAR(row.violation, 0.5, kTol);
  EXPECT_EQ(row.type, "bounds");
  EXPECT_EQ(row.agent, 1);
  EXPECT_EQ(row.step, 2);

  Problem cube(3, 1, 10.0);
  cube.AddAgent(MakeAgent("a", V({0.5, 0.5, 0.5})));
  cube.AddBounds("keep_in", V({0, 0, 0}), V({1, 1, 1}));
  Trajectory r = cube.StraightLine();
  r.position(0, 1) = V({0.5, 0.5, 1.2});
  EXPECT_NEAR(Verify(cube, r).worst, 0.2, kTol);
}

TEST(VerifierTest, SeparationOfAgentsCrossingBetweenSteps) {
  Problem problem(2, 1, 10.0);
  problem.AddAgent(MakeAgent("a", V({0, 0})));
  problem.AddAgent(MakeAgent("b", V({1.3, -1})));
  problem.AddAgent(MakeAgent("far", V({50, 50})));
  problem.AddSeparation("apart", 0.5);
  Trajectory q = problem.StraightLine();
  q.position(0, 1) = V({2, 0});
  q.position(1, 1) = V({1.3, 1});
  // Relative position (2s - 1.3, 1 - 2s) is shortest at 2s = 1.15.
  const ConstraintViolation row = Row(Verify(problem, q), "apart");
  EXPECT_NEAR(row.violation, 0.5 - 0.15 * std::sqrt(2.0), kTol);
  EXPECT_EQ(row.type, "separation");
  EXPECT_EQ(row.agent, 0);
  EXPECT_EQ(row.step, 0);
}

TEST(VerifierTest, SeparationSatisfiedIn3d) {
  Problem problem(3, 2, 10.0);
  for (int a = 0; a < 5; ++a) {
    problem.AddAgent(MakeAgent(Numbered("a", a), V({a * 1.0, 0, 0})));
  }
  problem.AddSeparation("apart", 0.9);
  Trajectory q = problem.StraightLine();
  EXPECT_EQ(Row(Verify(problem, q), "apart").violation, 0.0);
  // Raising the bound to 1.25 leaves every neighbouring pair 0.25 short.
  Problem tighter(3, 2, 10.0);
  for (int a = 0; a < 5; ++a) {
    tighter.AddAgent(MakeAgent(Numbered("a", a), V({a * 1.0, 0, 0})));
  }
  tighter.AddSeparation("apart", 1.25);
  EXPECT_NEAR(Verify(tighter, q).worst, 0.25, kTol);
}

// x of agent 0 at step 1 must stay at most `cap`: D = x, Z = (-inf, cap].
class XCapConstraint : public Constraint {
 public:
  XCapConstraint(std::string name, std::vector<PositionRef> where, double cap)
      : Constraint(std::move(name), 2), cap_(cap) {
    for (const PositionRef& p : where) AddTerm({&p, 1}, 1);
  }
  std::string type() const override { return "x_cap"; }
  void EvaluateTerm(int, const double* x, double* d,
                    double* jacobian) const override {
    d[0] = x[0];
    if (jacobian) {
      jacobian[0] = 1.0;
      jacobian[1] = 0.0;
    }
  }
  void Project(const double* v, double* z) const override {
    for (int r = 0; r < num_rows(); ++r) z[r] = std::min(v[r], cap_);
  }

 private:
  double cap_;
};

TEST(VerifierTest, UserConstraintMeasuredByItsOwnProjection) {
  Problem problem(2, 2, 10.0);
  problem.AddAgent(MakeAgent("a", V({0, 0})));
  problem.AddConstraint(std::make_unique<XCapConstraint>(
      "cap", std::vector<PositionRef>{{0, 1}, {0, 2}}, 1.0));
  Trajectory q = problem.NewTrajectory();
  SetPath(&q, 0, {V({0, 0}), V({1.3, 0}), V({1.4, 0})});
  const ConstraintViolation row = Row(Verify(problem, q), "cap");
  // Euclidean over the whole D: |(0.3, 0.4)| = 0.5.
  EXPECT_NEAR(row.violation, 0.5, kTol);
  EXPECT_EQ(row.type, "x_cap");
  EXPECT_NE(
      row.detail.find("measured by the constraint's own D and projection"),
      std::string::npos);
  EXPECT_EQ(row.step, 2);  // the larger term
}

TEST(VerifierTest, NonFinitePositionsGiveInfinityNeverNan) {
  Problem problem(2, 4, 1.0);
  problem.AddAgent(MakeAgent("a", V({0, 0})));
  problem.AddAgent(MakeAgent("b", V({0, 3})));
  problem.AddZone("box", ConvexZone::Box(V({10, 10}), V({11, 11})));
  problem.AddBounds("keep_in", V({-5, -5}), V({5, 5}));
  problem.AddSeparation("apart", 0.5);
  problem.AddMeeting("early", 0, 1, {0, 1}, 5.0);
  problem.AddMeeting("late", 0, 1, {2, 3}, 5.0);
  problem.AddWaypoint("visit", V({0, 0}), 0.5, {0, 1}, 0);
  problem.AddConstraint(std::make_unique<XCapConstraint>(
      "cap", std::vector<PositionRef>{{0, 2}}, 1.0));
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), kInf}) {
    Trajectory q = problem.StraightLine();
    q.at(0, 2)[1] = bad;
    const VerificationReport report = Verify(problem, q);
    for (const ConstraintViolation& row : report.constraints) {
      EXPECT_FALSE(std::isnan(row.violation)) << row.name;
    }
    for (const char* name :
         {"travel/a", "box", "keep_in", "apart", "late", "cap"}) {
      EXPECT_EQ(Row(report, name).violation, kInf) << name;
      EXPECT_EQ(Row(report, name).step, 2) << name;
    }
    for (const char* name : {"start/a", "travel/b", "early", "visit"}) {
      EXPECT_EQ(Row(report, name).violation, 0.0) << name;
    }
    EXPECT_EQ(report.worst, kInf);
    EXPECT_FALSE(report.worst_name.empty());
    EXPECT_FALSE(report.Feasible(1e300));
  }
}

TEST(VerifierTest, FeasibleTrajectoryHasNoWorstName) {
  Problem problem(2, 4, 1.0);
  Agent a = MakeAgent("a", V({0, 0}));
  a.goal = V({2, 0});
  problem.AddAgent(a);
  problem.AddZone("box", ConvexZone::Box(V({0.5, 1}), V({1.5, 2})));
  problem.AddBounds("keep_in", V({-1, -1}), V({3, 3}));
  const VerificationReport report = Verify(problem, problem.StraightLine());
  EXPECT_EQ(report.worst, 0.0);
  EXPECT_TRUE(report.worst_name.empty());
  EXPECT_TRUE(report.Feasible(0.0));
  // start, goal, travel, zone, bounds.
  EXPECT_EQ(report.constraints.size(), 5u);
}

TEST(VerifierTest, TableIsAlignedAndMarksViolations) {
  Problem problem(2, 3, 0.5);
  problem.AddAgent(MakeAgent("a", V({0, 0})));
  problem.AddAgent(MakeAgent("longer_name", V({0, 5})));
  Trajectory q = problem.StraightLine();
  q.position(0, 2) = V({0.7, 0});  // 0.2 over the bound, twice
  const VerificationReport report = Verify(problem, q);
  ASSERT_NEAR(report.worst, 0.2, kTol);
  EXPECT_EQ(report.worst_name, "travel/a");
  const std::string table = report.Table(1e-6);
  std::istringstream lines(table);
  std::string header, line;
  std::getline(lines, header);
  const size_t status = header.find("status");
  ASSERT_NE(status, std::string::npos);
  int ok = 0, violated = 0;
  while (std::getline(lines, line) && line.rfind("worst:", 0) != 0) {
    if (line.compare(status, 2, "OK") == 0) ++ok;
    if (line.compare(status, 8, "VIOLATED") == 0) ++violated;
  }
  // start/a, start/longer_name, travel/longer_name OK; travel/a violated.
  EXPECT_EQ(ok, 3);
  EXPECT_EQ(violated, 1);
  EXPECT_NE(line.find("INFEASIBLE"), std::string::npos);
  EXPECT_NE(report.Table(0.5).find("feasible"), std::string::npos);
  EXPECT_EQ(report.Table(0.5).find("VIOLATED"), std::string::npos);
}

TEST(VerifierTest, WrongShapeThrows) {
  Problem problem(2, 3, 0.5);
  problem.AddAgent(MakeAgent("a", V({0, 0})));
  EXPECT_THROW(Verify(problem, Trajectory(1, 4, 2)), ProblemError);
  EXPECT_THROW(Verify(problem, Trajectory(2, 3, 2)), ProblemError);
}

}  // namespace
}  // namespace vigil
