// Solve()'s contract: validation, callbacks, limits, determinism, warm
// starts, numerical failure and the reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "paper_scenarios.h"
#include "support/small_problems.h"
#include "support/solver_methods.h"

namespace vigil {
namespace {

using testing::AddPathEnergy;
using testing::DetourProblem;
using testing::EveryMethod;
using testing::InformationDetourProblem;
using testing::MakeAgent;

TEST(SolverOptions, DefaultsAreValid) {
  EXPECT_EQ(SolverOptions().Validate(), "");
}

TEST(SolverOptions, MessagesNameFieldValueAndRule) {
  SolverOptions options;
  options.max_iterations = 0;
  EXPECT_EQ(options.Validate(), "max_iterations = 0: must be >= 1");
  options = SolverOptions();
  options.rho_tau = 1.0;
  EXPECT_EQ(options.Validate(), "rho_tau = 1: must be finite and > 1");
  options = SolverOptions();
  options.max_rho = 1e-9;
  EXPECT_EQ(options.Validate().rfind("max_rho = ", 0), 0u);
  options = SolverOptions();
  options.feasibility_tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(options.Validate().rfind("feasibility_tolerance = nan", 0), 0u);
  options = SolverOptions();
  options.num_threads = 0;
  EXPECT_EQ(options.Validate(), "num_threads = 0: must be >= 1");
  options = SolverOptions();
  options.callbacks.push_back(
      [](const IterationSummary&) { return CallbackResult::kContinue; });
  options.callbacks.push_back(nullptr);
  EXPECT_EQ(options.Validate(), "callbacks[1] = empty: must not be empty");
}

TEST(Solve, InvalidOptionsLeaveTheTrajectoryAlone) {
  Problem problem = DetourProblem();
  SolverOptions options;
  options.initial_damping = -1.0;
  Trajectory q = problem.StraightLine();
  const Trajectory before = q;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kInvalidInput);
  EXPECT_FALSE(summary.IsSolutionUsable());
  EXPECT_NE(summary.message.find("initial_damping = -1"), std::string::npos);
  EXPECT_EQ(q.data(), before.data());
}

TEST(Solve, WrongTrajectoryShapeIsInvalidInput) {
  Problem problem = DetourProblem();
  Trajectory q(2, 10, 2);
  SolverSummary summary;
  Solve(SolverOptions(), &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kInvalidInput);
}

TEST(Solve, ConvergesFeasiblyAndReports) {
  Problem problem = DetourProblem();
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  std::ostringstream log;
  SolverOptions options;
  options.log = &log;
  Solve(options, &problem, &q, &summary);
  ASSERT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
  EXPECT_TRUE(summary.IsSolutionUsable());
  // One log line per iteration after the header.
  int lines = 0;
  for (const char c : log.str()) lines += c == '\n';
  EXPECT_EQ(lines, summary.iterations + 1);
  EXPECT_EQ(static_cast<int>(summary.objective_history.size()),
            summary.iterations);
  EXPECT_EQ(summary.violation_history.size(), summary.rho_history.size());
  EXPECT_EQ(summary.BriefReport().find('\n'), std::string::npos);
  EXPECT_NE(summary.BriefReport().find("CONVERGED"), std::string::npos);
  const std::string full = summary.FullReport();
  EXPECT_NE(full.find("Termination: CONVERGED"), std::string::npos);
  EXPECT_NE(full.find("meet"), std::string::npos);
  EXPECT_GT(summary.num_factorizations, 0);
  EXPECT_EQ(summary.num_analyses, 1);
  EXPECT_EQ(summary.constraints.size(),
            static_cast<size_t>(problem.num_constraints()));
}

// The contracts that end a solve part-way, under either method.
class SolveByMethod : public EveryMethod {};

TEST_P(SolveByMethod, CallbackCanStop) {
  Problem problem = InformationDetourProblem();
  Trajectory q = problem.StraightLine();
  SolverOptions options = Options();
  int calls = 0;
  options.callbacks.push_back([&](const IterationSummary& it) {
    ++calls;
    EXPECT_EQ(it.iteration, calls);
    EXPECT_NE(it.trajectory, nullptr);
    return it.iteration == 3 ? CallbackResult::kStop
                             : CallbackResult::kContinue;
  });
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kUserStop);
  EXPECT_EQ(summary.iterations, 3);
  EXPECT_EQ(calls, 3);
  EXPECT_TRUE(summary.IsSolutionUsable());
}

TEST(Solve, TimeLimitStops) {
  Problem problem = DetourProblem();
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.time_limit_seconds = 1e-9;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kTimeLimit);
  // Spent before the set-up's first check: the start is returned.
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(summary.num_factorizations, 0);
  EXPECT_TRUE(summary.IsSolutionUsable());
}

TEST_P(SolveByMethod, MaxIterationsStops) {
  Problem problem = InformationDetourProblem();
  Trajectory q = problem.StraightLine();
  SolverOptions options = Options();
  options.max_iterations = 4;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kMaxIterations);
  EXPECT_EQ(summary.iterations, 4);
}

INSTANTIATE_TEST_SUITE_P(Methods, SolveByMethod, testing::kEveryMethod,
                         testing::MethodName);

// The summary records the method that ran, valid options or not, and the
// brief reports of the two methods differ in their label (before the
// status).
TEST(SolveReport, NamesTheMethodThatRan) {
  Problem problem = DetourProblem();
  std::vector<std::string> labels;
  for (const SolverMethod method :
       {SolverMethod::kAdmm, SolverMethod::kAugmentedLagrangian}) {
    SolverOptions options;
    options.method = method;
    Trajectory q = problem.StraightLine();
    SolverSummary summary;
    Solve(options, &problem, &q, &summary);
    EXPECT_EQ(summary.method, method);
    const std::string brief = summary.BriefReport();
    labels.push_back(brief.substr(0, brief.find(':')));
    options.max_iterations = 0;
    Solve(options, &problem, &q, &summary);
    EXPECT_EQ(summary.status, SolverStatus::kInvalidInput);
    EXPECT_EQ(summary.method, method);
  }
  EXPECT_NE(labels[0], labels[1]);
}

Trajectory SolveWithThreads(int threads, int iterations) {
  Problem problem = testing::PaperBaseline();
  testing::AddPaperTest2(&problem);
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.num_threads = threads;
  options.max_iterations = iterations;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  return q;
}

TEST(Solve, BitIdenticalForOneAndTwoThreadsAndAcrossRuns) {
  const Trajectory one = SolveWithThreads(1, 30);
  const Trajectory again = SolveWithThreads(1, 30);
  const Trajectory two = SolveWithThreads(2, 30);
  EXPECT_EQ(one.data(), again.data());
  EXPECT_EQ(one.data(), two.data());
}

TEST(Solve, WarmStartResumesWithFewerIterations) {
  Problem problem = DetourProblem();
  Trajectory q = problem.StraightLine();
  SolverState state;
  SolverSummary cold;
  Solve(SolverOptions(), &problem, &q, &cold, &state);
  ASSERT_EQ(cold.status, SolverStatus::kConverged) << cold.FullReport();
  EXPECT_FALSE(state.empty());
  SolverSummary warm;
  Solve(SolverOptions(), &problem, &q, &warm, &state);
  EXPECT_EQ(warm.status, SolverStatus::kConverged) << warm.FullReport();
  EXPECT_EQ(warm.warm_start_status, WarmStartStatus::kResumed);
  // The count continues the first solve's.
  EXPECT_LT(warm.iterations - cold.iterations, cold.iterations);
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
}

TEST(Solve, MismatchedWarmStartIsIgnoredAndSaid) {
  Problem problem = DetourProblem();
  Trajectory q = problem.StraightLine();
  SolverState state;
  state.z = {1.0, 2.0};
  state.u = {0.0, 0.0};
  state.rho = {1.0};
  SolverOptions options;
  options.max_iterations = 3;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary, &state);
  EXPECT_EQ(summary.warm_start_status, WarmStartStatus::kIgnored);
  EXPECT_FALSE(summary.warm_start.empty());
}

// Finite for its first `finite_calls` evaluations, then NaN.
class FailingObjective : public ObjectiveTerm {
 public:
  explicit FailingObjective(int finite_calls) : finite_calls_(finite_calls) {}
  std::string name() const override { return "failing"; }
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& = {}) const override {
    const bool fail = ++calls_ > finite_calls_;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (gradient) {
      for (size_t i = 0; i < q.data().size(); ++i) {
        gradient[i] += fail ? nan : 0.01 * q.data()[i];
      }
    }
    double cost = 0.0;
    for (const double x : q.data()) cost += 0.005 * x * x;
    return fail ? nan : cost;
  }

 private:
  int finite_calls_;
  mutable int calls_ = 0;
};

TEST(Solve, NonFiniteObjectiveStopsWithTheLastFiniteIterate) {
  for (const int finite_calls : {0, 12}) {
    Problem problem(2, 10, 0.5);
    problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(3, 0)));
    problem.AddZone(
        "box", ConvexZone::Box(Eigen::Vector2d(1, -1), Eigen::Vector2d(2, 1)));
    problem.AddObjectiveTerm(std::make_unique<FailingObjective>(finite_calls));
    Trajectory q = problem.StraightLine();
    SolverSummary summary;
    Solve(SolverOptions(), &problem, &q, &summary);
    EXPECT_EQ(summary.status, SolverStatus::kNumericalFailure)
        << finite_calls << ": " << summary.FullReport();
    for (const double x : q.data()) EXPECT_TRUE(std::isfinite(x));
    EXPECT_TRUE(summary.IsSolutionUsable());
  }
}

// |x| <= 100 (never active), whose value turns NaN after `finite_calls`
// evaluations of any term: a user constraint that breaks mid-solve.
struct FailingRadius {
  std::shared_ptr<int> calls;
  int finite_calls = 0;
  template <typename T>
  void operator()(const T* x, T* d) const {
    const bool fail = ++*calls > finite_calls;
    d[0] = sqrt(x[0] * x[0] + x[1] * x[1] + T(1e-12));
    if (fail) d[0] = d[0] * std::numeric_limits<double>::quiet_NaN();
  }
  void Project(const double* v, double* z) const {
    z[0] = std::min(v[0], 100.0);
  }
};

TEST(Solve, NonFiniteConstraintStopsWithTheLastFiniteIterate) {
  // 0: broken from the start; else after some evaluations of its 9 terms.
  for (const int finite_calls : {0, 9, 27, 45}) {
    Problem problem(2, 10, 0.5);
    problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(3, 0)));
    testing::AddPathEnergy(&problem);
    auto radius = std::make_unique<AutoDiffConstraint<FailingRadius, 2, 1, 1>>(
        "radius", "radius",
        FailingRadius{std::make_shared<int>(0), finite_calls});
    for (int j = 1; j < problem.horizon(); ++j) {
      radius->AddTerm({PositionRef{0, j}});
    }
    problem.AddConstraint(std::move(radius));
    // A start off the straight line, so the solve needs iterations.
    Trajectory q = problem.StraightLine();
    for (int j = 1; j < problem.horizon(); ++j) q.at(0, j)[1] = 0.3 * (j % 3);
    SolverOptions options;
    options.detect_infeasibility = false;
    SolverSummary summary;
    Solve(options, &problem, &q, &summary);
    EXPECT_EQ(summary.status, SolverStatus::kNumericalFailure)
        << finite_calls << ": " << summary.FullReport();
    for (const double x : q.data()) EXPECT_TRUE(std::isfinite(x));
    EXPECT_TRUE(summary.IsSolutionUsable());
    if (finite_calls > 0) {
      EXPECT_GT(summary.iterations, 0);
    }
  }
}

// Separation appends terms as agents come near (UpdateTerms): the meeting
// pulls two agents whose straight lines are 2 m apart within 0.3 m, so the
// structure is rebuilt and analysed again mid-solve.
TEST(Solve, ReanalysesWhenConstraintsAppendTerms) {
  Problem problem(2, 10, 0.6);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(4, 0)));
  problem.AddAgent(MakeAgent("b", {0, 2}, Eigen::Vector2d(4, 2)));
  problem.AddMeeting("meet", 0, 1, StepWindow{4, 6}, 0.3);
  problem.AddSeparation("apart", 0.2);
  testing::AddPathEnergy(&problem);
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(SolverOptions(), &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_GT(summary.num_analyses, 1);
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
}

TEST(Solve, SkipsReanalysisWhenAppendedTermsKeepThePattern) {
  // Broad-phase zone terms couple positions j and j + 1 of one agent, which
  // the travel terms already couple: the structure is rebuilt, the
  // symbolic factorisation kept.
  Problem problem(2, 20, 0.6);
  problem.AddAgent(MakeAgent("a", {0, 0}, Eigen::Vector2d(8, 0)));
  ZoneOptions zone;
  zone.all_terms_up_to = ZoneOptions::kBroadPhase;
  // The straight line (y = 0) is beyond the broad phase's reach of the box
  // (2 x 0.4 m); the waypoint pulls the path to within it mid-solve.
  ZoneConstraint& box = problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(3, 1.5), Eigen::Vector2d(5, 2.5)),
      zone);
  problem.AddWaypoint("w", Eigen::Vector2d(4, 1.2), 0.05, StepWindow{0, 20});
  testing::AddPathEnergy(&problem);
  Trajectory q = problem.StraightLine();
  ASSERT_FALSE(box.UpdateTerms(q));  // no term at the straight line
  SolverSummary summary;
  Solver solver;
  ASSERT_EQ(solver.Setup(SolverOptions(), &problem), "");
  solver.Solve(&q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  // The terms went to the solver's copy of the zone.
  const std::vector<StateBlock> layout = solver.layout();
  const auto solved =
      std::find_if(layout.begin(), layout.end(),
                   [](const StateBlock& block) { return block.name == "box"; });
  ASSERT_NE(solved, layout.end());
  EXPECT_GT(solved->terms, 0);
  EXPECT_EQ(summary.num_analyses, 1);
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
}

// A box centred on the straight line (the tunnel): the initial repair
// reroutes the guess round it before the solver starts; without a proximal
// drag nothing else keeps the two halves of the path from being pushed out
// through opposite faces.
Problem TunnelProblem() { return testing::TunnelProblem(20, 0.8); }

TEST(Solve, RoutesAGuessThroughAZoneRoundItFirst) {
  Problem problem = TunnelProblem();
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.proximal_weight = 0.0;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.initial_detours, 1);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
  // One side for the whole path: no position below y = 0 and one above.
  double lowest = 0.0, highest = 0.0;
  for (int j = 0; j <= 20; ++j) {
    lowest = std::min(lowest, q.position(0, j).y());
    highest = std::max(highest, q.position(0, j).y());
  }
  EXPECT_LT(std::min(-lowest, highest), 1e-6) << lowest << " " << highest;
}

TEST(Solve, InitialRepairCanBeTurnedOffAndSkipsWarmStates) {
  Problem problem = TunnelProblem();
  SolverOptions options;
  options.route_around_zones = false;
  options.max_iterations = 1;
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.initial_detours, 0);
  // A warm state belongs to the guess as given: no repair either.
  SolverState state;
  options.route_around_zones = true;
  Trajectory straight = problem.StraightLine();
  Solve(options, &problem, &straight, &summary, &state);
  EXPECT_EQ(summary.initial_detours, 1);
  ASSERT_FALSE(state.empty());
  Trajectory again = problem.StraightLine();
  Solve(options, &problem, &again, &summary, &state);
  EXPECT_EQ(summary.initial_detours, 0);
}

TEST(ToString, NamesEveryStatus) {
  EXPECT_STREQ(ToString(SolverStatus::kConverged), "CONVERGED");
  EXPECT_STREQ(ToString(SolverStatus::kInfeasible), "INFEASIBLE");
  EXPECT_STREQ(ToString(SolverStatus::kMaxIterations), "MAX_ITERATIONS");
  EXPECT_STREQ(ToString(SolverStatus::kTimeLimit), "TIME_LIMIT");
  EXPECT_STREQ(ToString(SolverStatus::kUserStop), "USER_STOP");
  EXPECT_STREQ(ToString(SolverStatus::kNumericalFailure), "NUMERICAL_FAILURE");
  EXPECT_STREQ(ToString(SolverStatus::kInvalidInput), "INVALID_INPUT");
}

}  // namespace
}  // namespace vigil
