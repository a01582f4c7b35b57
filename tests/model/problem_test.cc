#include "vigil/problem.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>

#include "vigil/information_objective.h"

namespace vigil {
namespace {

Eigen::VectorXd V(double x, double y) { return Eigen::Vector2d(x, y); }

// prefix + i (appended: GCC 12 misreads "literal" + std::string as an
// overlapping copy at -O3).
std::string Numbered(const char* prefix, int i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

Problem TwoAgents() {
  Problem p(2, 10, 0.5);
  p.AddAgent({"a", V(0, 0), V(4, 0), std::nullopt});
  p.AddAgent({"b", V(0, 1), std::nullopt, 0.25});
  return p;
}

TEST(ProblemTest, FixedPositionsAreStartsAndGivenGoals) {
  Problem p = TwoAgents();
  EXPECT_TRUE(p.IsFixed(0, 0));
  EXPECT_TRUE(p.IsFixed(0, 10));
  EXPECT_FALSE(p.IsFixed(0, 5));
  EXPECT_TRUE(p.IsFixed(1, 0));
  EXPECT_FALSE(p.IsFixed(1, 10));  // free end position
}

TEST(ProblemTest, VariablesAreFreePositionsAgentMajor) {
  Problem p = TwoAgents();
  // Agent a: steps 1..9 free; agent b: steps 1..10 free.
  EXPECT_EQ(p.num_variables(), (9 + 10) * 2);
  EXPECT_EQ(p.VariableIndex(0, 0), -1);
  EXPECT_EQ(p.VariableIndex(0, 1), 0);
  EXPECT_EQ(p.VariableIndex(0, 9), 16);
  EXPECT_EQ(p.VariableIndex(0, 10), -1);
  EXPECT_EQ(p.VariableIndex(1, 1), 18);
  EXPECT_EQ(p.VariableIndex(1, 10), 36);
}

TEST(ProblemTest, EachAgentGetsItsTravelBound) {
  Problem p = TwoAgents();
  ASSERT_EQ(p.num_constraints(), 2);
  EXPECT_EQ(p.constraint(0).name(), "travel/a");
  EXPECT_EQ(p.constraint(1).type(), "travel");
  EXPECT_DOUBLE_EQ(p.max_step(0), 0.5);
  EXPECT_DOUBLE_EQ(p.max_step(1), 0.25);
  const auto& travel =
      dynamic_cast<const TravelBoundConstraint&>(p.constraint(1));
  EXPECT_DOUBLE_EQ(travel.max_step(), 0.25);
  EXPECT_EQ(travel.num_terms(), 10);
}

TEST(ProblemTest, StraightLineMovesAtUniformSpeed) {
  Problem p = TwoAgents();
  Trajectory q = p.StraightLine();
  for (int j = 0; j <= 10; ++j) {
    EXPECT_NEAR(q.at(0, j)[0], 0.4 * j, 1e-15);
    EXPECT_EQ(q.at(0, j)[1], 0.0);
    EXPECT_EQ(q.at(1, j)[0], 0.0);  // no goal: stays at start
    EXPECT_EQ(q.at(1, j)[1], 1.0);
  }
}

TEST(ProblemTest, ApplyFixedPositionsRestoresStartsAndGoals) {
  Problem p = TwoAgents();
  Trajectory q = p.NewTrajectory();
  for (double& v : q.data()) v = 7.0;
  p.ApplyFixedPositions(&q);
  EXPECT_EQ(q.position(0, 0), V(0, 0));
  EXPECT_EQ(q.position(0, 10), V(4, 0));
  EXPECT_EQ(q.position(1, 0), V(0, 1));
  EXPECT_EQ(q.position(1, 10), V(7, 7));  // free end untouched
  Trajectory wrong(2, 9, 2);
  EXPECT_THROW(p.ApplyFixedPositions(&wrong), ProblemError);
}

TEST(ProblemTest, RejectsBadShapeAndAgents) {
  EXPECT_THROW(Problem(4, 10, 0.5), ProblemError);
  EXPECT_THROW(Problem(2, 0, 0.5), ProblemError);
  EXPECT_THROW(Problem(2, 10, -1.0), ProblemError);
  Problem p = TwoAgents();
  EXPECT_THROW(p.AddAgent({"a", V(1, 1), std::nullopt, std::nullopt}),
               ProblemError);  // duplicate
  EXPECT_THROW(
      p.AddAgent({"c", Eigen::Vector3d(1, 1, 1), std::nullopt, std::nullopt}),
      ProblemError);  // wrong dimension
  EXPECT_THROW(p.AddAgent({"d", V(NAN, 1), std::nullopt, std::nullopt}),
               ProblemError);
  EXPECT_THROW(p.AddAgent({"e", V(1, 1), std::nullopt, 0.0}), ProblemError);
}

TEST(ProblemTest, RejectsBadConstraintData) {
  Problem p = TwoAgents();
  EXPECT_THROW(p.AddMeeting("m", 0, 0, {1, 2}, 0.1), ProblemError);
  EXPECT_THROW(p.AddMeeting("m", 0, 1, {5, 11}, 0.1), ProblemError);
  EXPECT_THROW(p.AddMeeting("m", 0, 1, {6, 5}, 0.1), ProblemError);
  EXPECT_THROW(p.AddMeeting("m", 0, 1, {1, 2}, -0.1), ProblemError);
  EXPECT_THROW(p.AddWaypoint("w", V(1, 1), -1.0, {0, 10}), ProblemError);
  EXPECT_THROW(p.AddWaypoint("w", V(1, 1), 0.1, {0, 10}, 5), ProblemError);
  EXPECT_THROW(p.AddBounds("b", V(1, 1), V(0, 2)), ProblemError);
  p.AddMeeting("m", 0, 1, {1, 2}, 0.1);
  EXPECT_THROW(p.AddMeeting("m", 0, 1, {1, 2}, 0.1), ProblemError);  // name
  EXPECT_EQ(p.FindConstraint("m")->type(), "meeting");
  EXPECT_EQ(p.FindConstraint("nope"), nullptr);
}

TEST(ProblemTest, FindsEveryAgentAndConstraintByName) {
  Problem p(2, 4, 1.0);
  constexpr int kAgents = 50;
  for (int a = 0; a < kAgents; ++a) {
    EXPECT_EQ(
        p.AddAgent({Numbered("r", a), V(a, 0), std::nullopt, std::nullopt}), a);
  }
  for (int a = 1; a < kAgents; ++a) {
    p.AddMeeting(Numbered("m", a), a - 1, a, {1, 3}, 0.5);
  }
  for (int a = 0; a < kAgents; ++a) {
    EXPECT_EQ(p.FindAgent(Numbered("r", a)), a);
    const Constraint* travel = p.FindConstraint(Numbered("travel/r", a));
    ASSERT_NE(travel, nullptr);
    EXPECT_EQ(travel, &p.constraint(a));  // travel bounds come first
  }
  for (int c = 0; c < p.num_constraints(); ++c) {
    EXPECT_EQ(p.FindConstraint(p.constraint(c).name()), &p.constraint(c));
  }
  EXPECT_EQ(p.FindAgent("r50"), -1);
  EXPECT_EQ(p.FindAgent(""), -1);
  EXPECT_EQ(p.FindConstraint("m0"), nullptr);
}

// A lookup survives the problem being moved (the names index what moved).
TEST(ProblemTest, LookupsSurviveAMove) {
  Problem moved = TwoAgents();
  moved.AddMeeting("m", 0, 1, {1, 2}, 0.1);
  Problem p = std::move(moved);
  EXPECT_EQ(p.FindAgent("b"), 1);
  ASSERT_NE(p.FindConstraint("m"), nullptr);
  EXPECT_EQ(p.FindConstraint("m"), &p.constraint(2));
}

// An agent whose travel-bound name is taken is refused whole: no agent
// without its bound is left behind.
TEST(ProblemTest, RefusedAgentLeavesTheProblemUnchanged) {
  Problem p = TwoAgents();
  p.AddMeeting("travel/c", 0, 1, {1, 2}, 0.1);
  const int variables = p.num_variables();
  EXPECT_THROW(p.AddAgent({"c", V(1, 1), std::nullopt, std::nullopt}),
               ProblemError);
  EXPECT_EQ(p.num_agents(), 2);
  EXPECT_EQ(p.FindAgent("c"), -1);
  EXPECT_EQ(p.num_variables(), variables);
  EXPECT_EQ(p.num_constraints(), 3);
}

TEST(ProblemTest, AgentsMustComeBeforeMultiAgentConstraints) {
  Problem p = TwoAgents();
  p.AddBounds("box", V(-1, -1), V(5, 5));
  EXPECT_THROW(p.AddAgent({"late", V(1, 1), std::nullopt, std::nullopt}),
               ProblemError);
}

TEST(ProblemTest, FindsTheInformationObjective) {
  Problem p = TwoAgents();
  EXPECT_EQ(p.information(), nullptr);
  InformationOptions options;
  options.locations = {V(0, 0), V(1, 1)};
  p.AddObjectiveTerm(std::make_unique<InformationObjective>(options));
  ASSERT_NE(p.information(), nullptr);
  EXPECT_EQ(p.information()->name(), "information");
}

// (horizon + 1) x dimension coordinates of one agent must fit an int (the
// AddAgent check for n agents is the same test; it cannot be run without
// allocating gigabytes for the first agent).
TEST(ProblemTest, RejectsAHorizonBeyondIntIndices) {
  EXPECT_THROW(Problem(2, 2147483647, 1.0), ProblemError);
  EXPECT_THROW(Problem(2, 1073741823, 1.0), ProblemError);
  EXPECT_THROW(Problem(3, 715827882, 1.0), ProblemError);
  EXPECT_NO_THROW(Problem(2, 1073741822, 1.0));
}

}  // namespace
}  // namespace vigil
