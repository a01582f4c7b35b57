#include "vigil/problem.h"

#include <gtest/gtest.h>

#include <memory>

#include "vigil/information_objective.h"

namespace vigil {
namespace {

Eigen::VectorXd V(double x, double y) { return Eigen::Vector2d(x, y); }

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
