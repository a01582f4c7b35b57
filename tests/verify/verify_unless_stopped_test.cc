// The verifier with a stop check: it checks before every constraint and
// every kRowsPerStopCheck agents, gives up at once when told to, and
// otherwise returns Verify()'s report row for row.
#include "verify/verify_unless_stopped.h"

#include <gtest/gtest.h>

#include <string>

#include "vigil/constraints.h"
#include "vigil/geometry.h"
#include "vigil/problem.h"

namespace vigil {
namespace {

using internal::kRowsPerStopCheck;
using internal::VerifyUnlessStopped;

// More agents than one block of start rows, each crossing the box; a
// meeting and the travel bounds violated by a jump.
Problem ManyAgents(int agents) {
  Problem problem(2, 4, 0.6);
  for (int a = 0; a < agents; ++a) {
    Agent agent;
    agent.name = "r";
    agent.name += std::to_string(a);
    agent.start = Eigen::Vector2d(0.0, 0.01 * a);
    agent.goal = Eigen::VectorXd(Eigen::Vector2d(2.0, 0.01 * a));
    problem.AddAgent(agent);
  }
  problem.AddZone("box", ConvexZone::Box(Eigen::Vector2d(0.8, -1),
                                         Eigen::Vector2d(1.2, 100)));
  problem.AddMeeting("meet", 0, 1, StepWindow{1, 3}, 0.001);
  return problem;
}

int Checks(const Problem& problem) {
  const int blocks =
      (problem.num_agents() + kRowsPerStopCheck - 1) / kRowsPerStopCheck;
  return blocks + problem.num_constraints();
}

TEST(VerifyUnlessStopped, WithoutAStopIsVerify) {
  const Problem problem = ManyAgents(kRowsPerStopCheck + 5);
  Trajectory q = problem.StraightLine();
  q.at(3, 2)[0] += 5.0;  // a jump: travel violated too
  int checks = 0;
  const auto report =
      VerifyUnlessStopped(problem, q, [&] { return ++checks, false; });
  ASSERT_TRUE(report.has_value());
  EXPECT_EQ(checks, Checks(problem));
  const VerificationReport expected = Verify(problem, q);
  EXPECT_GT(expected.worst, 0.0);
  EXPECT_EQ(report->worst, expected.worst);
  EXPECT_EQ(report->worst_name, expected.worst_name);
  ASSERT_EQ(report->constraints.size(), expected.constraints.size());
  for (size_t i = 0; i < expected.constraints.size(); ++i) {
    EXPECT_EQ(report->constraints[i].name, expected.constraints[i].name);
    EXPECT_EQ(report->constraints[i].violation,
              expected.constraints[i].violation);
    EXPECT_EQ(report->constraints[i].agent, expected.constraints[i].agent);
    EXPECT_EQ(report->constraints[i].step, expected.constraints[i].step);
  }
}

// A stop at the n-th check, for every n: nothing is returned and no check
// follows it.
TEST(VerifyUnlessStopped, StopsAtTheCheckThatSaysSo) {
  const Problem problem = ManyAgents(kRowsPerStopCheck + 5);
  const Trajectory q = problem.StraightLine();
  for (int n = 1; n <= Checks(problem); ++n) {
    int checks = 0;
    const auto report =
        VerifyUnlessStopped(problem, q, [&] { return ++checks == n; });
    EXPECT_FALSE(report.has_value()) << n;
    EXPECT_EQ(checks, n);
  }
}

}  // namespace
}  // namespace vigil
