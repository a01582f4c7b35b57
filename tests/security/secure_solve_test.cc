// SecureSolve as a library call: the result passes an independent audit and
// the verifier, the meetings split the gaps they answer, and the stopping
// rules (budget, already secure, invalid options).
#include "vigil/secure_solve.h"

#include <gtest/gtest.h>

#include <set>

#include "support/patrol_problem.h"
#include "vigil/audit.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

constexpr double kObserve = 1.0;

ObservationModel Model() {
  ObservationModel model;
  model.distance = kObserve;
  model.start_checkpoint = model.goal_checkpoint = true;
  return model;
}

class PatrolMethod : public ::testing::TestWithParam<SecureMethod> {};

TEST_P(PatrolMethod, BecomesSecureAndFeasible) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  const int constraints_before = problem.num_constraints();
  Trajectory q = problem.StraightLine();
  // Insecure as planned without meetings.
  ASSERT_FALSE(AuditPlan(problem, q, Model(), zones).secure);
  SecureSolveOptions options;
  options.method = GetParam();
  SecureSolveSummary summary;
  SecureSolve(SolverOptions{}, Model(), zones, options, &problem, &q, &summary);
  ASSERT_TRUE(summary.Succeeded()) << summary.message;
  EXPECT_EQ(summary.message, "secure");
  EXPECT_TRUE(AuditPlan(problem, q, Model(), zones).secure);
  EXPECT_TRUE(Verify(problem, q).Feasible(1e-6));
  ASSERT_FALSE(summary.meetings.empty());
  EXPECT_LE(static_cast<int>(summary.meetings.size()),
            SecureSolveOptions{}.budget);
  EXPECT_EQ(summary.solves, static_cast<int>(summary.meetings.size()) + 1);
  EXPECT_EQ(
      problem.num_constraints(),
      constraints_before + static_cast<int>(summary.meetings.size() +
                                            summary.reach_constraints.size()));
  // kBoth: one-step windows, and every reach set it added holds.
  if (GetParam() == SecureMethod::kBoth) {
    EXPECT_FALSE(summary.reach_constraints.empty());
    for (const SecureMeeting& m : summary.meetings) {
      EXPECT_EQ(m.window.first, m.window.last) << m.name;
    }
    const VerificationReport report = Verify(problem, q);
    for (const std::string& name : summary.reach_constraints) {
      ASSERT_NE(problem.FindConstraint(name), nullptr) << name;
      EXPECT_EQ(problem.FindConstraint(name)->type(), "reach");
    }
    EXPECT_TRUE(report.Feasible(1e-6));
  } else {
    EXPECT_TRUE(summary.reach_constraints.empty());
  }
  std::set<std::string> names;
  for (const SecureMeeting& m : summary.meetings) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    const auto* added =
        dynamic_cast<const MeetingConstraint*>(problem.FindConstraint(m.name));
    ASSERT_NE(added, nullptr) << m.name;
    EXPECT_EQ(added->window(), m.window);
    EXPECT_DOUBLE_EQ(m.distance, 0.9 * kObserve);
    EXPECT_NE(m.agent_a, m.agent_b);
    EXPECT_EQ(m.zone, "vault");
    // Strictly inside the gap it splits.
    if (m.gap_from >= 0) {
      EXPECT_GT(m.window.first, m.gap_from) << m.name;
    }
    if (m.gap_to >= 0) {
      EXPECT_LT(m.window.last, m.gap_to) << m.name;
    }
    // The plan meets it within the distance at some step of the window.
    double closest = 1e300;
    for (int j = m.window.first; j <= m.window.last; ++j) {
      closest = std::min(
          closest,
          (q.position(m.agent_a, j) - q.position(m.agent_b, j)).norm());
    }
    EXPECT_LE(closest, m.distance + 1e-6) << m.name;
  }
  EXPECT_NE(summary.MeetingsReport(problem).find("secure/1: courier and guard"),
            std::string::npos)
      << summary.MeetingsReport(problem);
}

INSTANTIATE_TEST_SUITE_P(SecureSolve, PatrolMethod,
                         ::testing::Values(SecureMethod::kMeetings,
                                           SecureMethod::kBoth),
                         [](const auto& info) {
                           return std::string(ToString(info.param));
                         });

// kReach alone cannot secure patrol: its only scheduled gap is the whole
// mission between fixed start and goal.  The solve reports it (no meeting
// is added), and the reach sets it added name the gaps.
TEST(SecureSolve, ReachAloneReportsAnImpossibleGap) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  Trajectory q = problem.StraightLine();
  SecureSolveOptions options;
  options.method = SecureMethod::kReach;
  SecureSolveSummary summary;
  SecureSolve(SolverOptions{}, Model(), zones, options, &problem, &q, &summary);
  EXPECT_FALSE(summary.Succeeded());
  EXPECT_EQ(summary.solves, 1);
  EXPECT_TRUE(summary.meetings.empty());
  const std::vector<std::string> expected = {"secure/reach/courier/0-20",
                                             "secure/reach/guard/0-20"};
  EXPECT_EQ(summary.reach_constraints, expected);
}

// A constraint of the problem already named like a reach set SecureSolve
// adds: the reach set gets a free name instead of failing the run with
// "defined twice".
TEST(SecureSolve, ReachSetNamesAvoidTakenNames) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  problem.AddMeeting("secure/reach/courier/0-20", 0, 1, {0, 20}, 5.0);
  Trajectory q = problem.StraightLine();
  SecureSolveOptions options;
  options.method = SecureMethod::kReach;
  SecureSolveSummary summary;
  SecureSolve(SolverOptions{}, Model(), zones, options, &problem, &q, &summary);
  const std::vector<std::string> expected = {"secure/reach/courier/0-20#2",
                                             "secure/reach/guard/0-20"};
  EXPECT_EQ(summary.reach_constraints, expected);
  for (const std::string& name : expected) {
    ASSERT_NE(problem.FindConstraint(name), nullptr) << name;
    EXPECT_EQ(problem.FindConstraint(name)->type(), "reach") << name;
  }
}

// kReach with one-step meetings that split the mission: secure by
// construction in one solve.
TEST(SecureSolve, ReachWithScheduledMeetingsIsSecureInOneSolve) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  problem.AddMeeting("m6", 0, 1, {6, 6}, 0.8);
  problem.AddMeeting("m14", 0, 1, {14, 14}, 0.8);
  Trajectory q = problem.StraightLine();
  SecureSolveOptions options;
  options.method = SecureMethod::kReach;
  SecureSolveSummary summary;
  SecureSolve(SolverOptions{}, Model(), zones, options, &problem, &q, &summary);
  ASSERT_TRUE(summary.Succeeded()) << summary.message;
  EXPECT_EQ(summary.solves, 1);
  EXPECT_EQ(summary.reach_constraints.size(), 6u);
  EXPECT_TRUE(AuditPlan(problem, q, Model(), zones).secure);
  EXPECT_TRUE(Verify(problem, q).Feasible(1e-6));
}

// With a separation s close to the observation distance D, the
// meetings ask for s + 0.9 (D - s), not 0.9 D < s (which is infeasible).
TEST(SecureSolve, MeetingsRespectTheSeparation) {
  for (SecureMethod method : {SecureMethod::kMeetings, SecureMethod::kBoth}) {
    SCOPED_TRACE(ToString(method));
    std::vector<ProtectedZone> zones;
    Problem problem = testing::PatrolProblem(&zones);
    problem.AddSeparation("separation", 0.95);
    Trajectory q = problem.StraightLine();
    SecureSolveOptions options;
    options.method = method;
    SecureSolveSummary summary;
    SecureSolve(SolverOptions{}, Model(), zones, options, &problem, &q,
                &summary);
    ASSERT_FALSE(summary.meetings.empty());
    for (const SecureMeeting& m : summary.meetings) {
      EXPECT_NEAR(m.distance, 0.95 + 0.9 * 0.05, 1e-12) << m.name;
    }
    EXPECT_TRUE(summary.Succeeded()) << summary.BriefReport(problem);
    EXPECT_TRUE(Verify(problem, q).Feasible(1e-6));
  }
}

// When no solve gave a usable trajectory there is no audit,
// and the report does not claim one.
TEST(SecureSolve, NoAuditWhenTheSolveIsRefused) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  Trajectory q = problem.StraightLine();
  SolverOptions solver;
  solver.max_memory_bytes = 1;  // refused before any work
  SecureSolveSummary summary;
  SecureSolve(solver, Model(), zones, SecureSolveOptions{}, &problem, &q,
              &summary);
  EXPECT_EQ(summary.solver.status, SolverStatus::kMemoryLimit);
  EXPECT_FALSE(summary.audit.has_value());
  EXPECT_FALSE(summary.Succeeded());
  const std::string brief = summary.BriefReport(problem);
  EXPECT_NE(brief.find("audit: none"), std::string::npos) << brief;
  EXPECT_EQ(brief.find("audit: secure"), std::string::npos) << brief;
}

TEST(SecureSolve, MethodNames) {
  for (SecureMethod m :
       {SecureMethod::kMeetings, SecureMethod::kReach, SecureMethod::kBoth}) {
    EXPECT_EQ(ParseSecureMethod(ToString(m)), m);
  }
  EXPECT_FALSE(ParseSecureMethod("Both").has_value());
}

TEST(SecureSolve, ZeroBudgetStopsAfterTheFirstAudit) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  Trajectory q = problem.StraightLine();
  SecureSolveOptions secure;
  secure.budget = 0;
  SecureSolveSummary summary;
  SecureSolve(SolverOptions{}, Model(), zones, secure, &problem, &q, &summary);
  EXPECT_FALSE(summary.Succeeded());
  EXPECT_EQ(summary.solves, 1);
  EXPECT_TRUE(summary.meetings.empty());
  ASSERT_TRUE(summary.audit.has_value());
  EXPECT_FALSE(summary.audit->secure);
  EXPECT_EQ(summary.message, "budget of 0 meetings spent");
  EXPECT_NE(summary.BriefReport(problem).find("NOT secure"), std::string::npos);
}

TEST(SecureSolve, SecureFromTheStartAddsNothing) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  Trajectory q = problem.StraightLine();
  ObservationModel wide = Model();
  wide.distance = 2.0;  // the lanes are 1.6 m apart: always observed
  SecureSolveSummary summary;
  SecureSolve(SolverOptions{}, wide, zones, SecureSolveOptions{}, &problem, &q,
              &summary);
  EXPECT_TRUE(summary.Succeeded());
  EXPECT_EQ(summary.solves, 1);
  EXPECT_TRUE(summary.meetings.empty());
}

TEST(SecureSolve, StopsWhenNoMeetingCanHelp) {
  // The lanes are 9 m apart and agents make 0.5 m steps: no meeting fits.
  Problem problem(2, 12, 0.5);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 9), Eigen::Vector2d(5, 9), {}});
  const ConvexZone vault =
      ConvexZone::Box(Eigen::Vector2d(2, -2), Eigen::Vector2d(3, -1));
  problem.AddZone("vault", vault);
  Trajectory q = problem.StraightLine();
  SecureSolveSummary summary;
  SecureSolve(SolverOptions{}, Model(), {{"vault", vault}},
              SecureSolveOptions{}, &problem, &q, &summary);
  EXPECT_FALSE(summary.Succeeded());
  EXPECT_EQ(summary.solves, 1);
  EXPECT_NE(summary.message.find("no meeting can split"), std::string::npos)
      << summary.message;
}

TEST(SecureSolve, InvalidOptionsAreRejected) {
  std::vector<ProtectedZone> zones;
  Problem problem = testing::PatrolProblem(&zones);
  Trajectory q = problem.StraightLine();
  SecureSolveSummary summary;
  for (auto edit :
       {+[](SecureSolveOptions* o) { o->budget = -1; },
        +[](SecureSolveOptions* o) { o->distance_factor = 0; },
        +[](SecureSolveOptions* o) { o->distance_factor = 1.5; },
        +[](SecureSolveOptions* o) { o->window_half_width = -2; },
        +[](SecureSolveOptions* o) { o->reach_margin = 0; },
        +[](SecureSolveOptions* o) { o->reach_margin = INFINITY; }}) {
    SecureSolveOptions secure;
    edit(&secure);
    EXPECT_FALSE(secure.Validate().empty());
    EXPECT_THROW(SecureSolve(SolverOptions{}, Model(), zones, secure, &problem,
                             &q, &summary),
                 ProblemError);
  }
  EXPECT_TRUE(SecureSolveOptions{}.Validate().empty());
}

// An invalid observation model or zone is refused before anything runs: it
// used to surface from the first audit, after a full solve had moved q and
// (reach) reach-set constraints had been added to the problem.
TEST(SecureSolve, InvalidObservationModelIsRejectedBeforeSolving) {
  std::vector<ProtectedZone> zones;
  const Problem patrol = testing::PatrolProblem(&zones);
  const Trajectory start = patrol.StraightLine();
  ObservationModel zero = Model(), nan = Model();
  zero.distance = 0.0;
  nan.distance = NAN;
  const std::vector<ProtectedZone> flat = {
      {"cube",
       ConvexZone::Box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1))}};
  struct Case {
    ObservationModel model;
    std::vector<ProtectedZone> zones;
  };
  for (const Case& c :
       {Case{zero, zones}, Case{nan, zones}, Case{Model(), flat}}) {
    for (SecureMethod method : {SecureMethod::kReach, SecureMethod::kBoth}) {
      std::vector<ProtectedZone> unused;
      Problem problem = testing::PatrolProblem(&unused);
      Trajectory q = start;
      SecureSolveOptions secure;
      secure.method = method;
      SecureSolveSummary summary;
      EXPECT_THROW(SecureSolve(SolverOptions{}, c.model, c.zones, secure,
                               &problem, &q, &summary),
                   ProblemError);
      EXPECT_EQ(summary.solves, 0);
      EXPECT_EQ(problem.num_constraints(), patrol.num_constraints());
      EXPECT_EQ(q.data(), start.data());
    }
  }
}

}  // namespace
}  // namespace vigil
