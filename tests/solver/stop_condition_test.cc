// Ending a solve early: the stop condition itself, a stop flag set before
// and during a solve (SolverOptions::stop_flag), and the factorisation
// figures the time limit is checked against.
#include "solver/stop_condition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <memory>

#include "solver/q_step.h"
#include "solver/sparse_cholesky.h"
#include "solver_test_problems.h"
#include "stop_plan_checks.h"
#include "support/solver_methods.h"

namespace vigil {
namespace {

using internal::StopCondition;
using internal::StopReason;
using testing::ExpectCompletePlan;

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

TEST(StopCondition, NothingToStopForWithoutFlagOrLimit) {
  StopCondition stop(StopCondition::Clock::now(), kNoLimit, nullptr);
  EXPECT_EQ(stop.Check(), StopReason::kNone);
  EXPECT_FALSE(stop.WouldOverrun(1e300, "work"));
  EXPECT_EQ(stop.reason(), StopReason::kNone);
  EXPECT_TRUE(stop.message().empty());
}

TEST(StopCondition, FlagStopsAndTheStopStays) {
  std::atomic<bool> flag{false};
  StopCondition stop(StopCondition::Clock::now(), kNoLimit, &flag);
  EXPECT_EQ(stop.Check(), StopReason::kNone);
  flag = true;
  EXPECT_EQ(stop.Check(), StopReason::kUserStop);
  flag = false;
  EXPECT_EQ(stop.Check(), StopReason::kUserStop);
  EXPECT_TRUE(stop.WouldOverrun(0.0, "work"));
  EXPECT_FALSE(stop.message().empty());
}

TEST(StopCondition, PassedLimitStops) {
  const auto start = StopCondition::Clock::now() - std::chrono::seconds(10);
  StopCondition stop(start, 5.0, nullptr);
  EXPECT_EQ(stop.Check(), StopReason::kTimeLimit);
}

// The time kept back for ending the solve moves every check earlier.
TEST(StopCondition, ReserveStopsEarlier) {
  StopCondition stop(StopCondition::Clock::now(), 60.0, nullptr);
  EXPECT_FALSE(stop.WouldOverrun(30.0, "work"));
  stop.set_reserve(40.0);
  EXPECT_TRUE(stop.WouldOverrun(30.0, "work"));
  StopCondition reserved(StopCondition::Clock::now(), 60.0, nullptr);
  EXPECT_EQ(reserved.Check(), StopReason::kNone);
  reserved.set_reserve(60.0);
  EXPECT_EQ(reserved.Check(), StopReason::kTimeLimit);
}

// Work predicted to end past the limit is refused before it starts; work
// that fits is not.
TEST(StopCondition, RefusesWorkThatWouldOverrun) {
  StopCondition stop(StopCondition::Clock::now(), 3600.0, nullptr);
  EXPECT_FALSE(stop.WouldOverrun(1.0, "a factorisation"));
  EXPECT_EQ(stop.Check(), StopReason::kNone);
  EXPECT_TRUE(stop.WouldOverrun(7200.0, "a factorisation"));
  EXPECT_EQ(stop.reason(), StopReason::kTimeLimit);
  EXPECT_NE(stop.message().find("a factorisation"), std::string::npos);
}

// Path energy that counts its evaluations and sets a flag at the n-th.
class FlaggingEnergy : public ObjectiveTerm {
 public:
  FlaggingEnergy(std::unique_ptr<ObjectiveTerm> inner, std::atomic<bool>* flag,
                 int flag_at)
      : inner_(std::move(inner)), flag_(flag), flag_at_(flag_at) {}
  std::string name() const override { return "flagging energy"; }
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& options) const override {
    ++evaluations_;
    if (*flag_) ++after_flag_;
    if (evaluations_ == flag_at_) *flag_ = true;
    return inner_->Evaluate(q, gradient, options);
  }
  void AddCurvature(const Trajectory& q, double* blocks,
                    const EvaluateOptions& options) const override {
    inner_->AddCurvature(q, blocks, options);
  }
  const StencilFunction* residuals() const override {
    return inner_->residuals();
  }
  int evaluations() const { return evaluations_; }
  int after_flag() const { return after_flag_; }

 private:
  std::unique_ptr<ObjectiveTerm> inner_;
  std::atomic<bool>* flag_;
  int flag_at_;
  mutable int evaluations_ = 0, after_flag_ = 0;
};

// Two agents round a box, meeting on the way, with a flagging energy.
Problem DetourProblem(std::atomic<bool>* flag, int flag_at,
                      const FlaggingEnergy** energy) {
  Problem problem = testing::DetourConstraints();
  auto inner = std::make_unique<testing::PathEnergy>(
      "energy", testing::StepResidual{}, 1.0);
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 1; j <= problem.horizon(); ++j) {
      inner->AddStencil({PositionRef{a, j - 1}, PositionRef{a, j}});
    }
  }
  auto term = std::make_unique<FlaggingEnergy>(std::move(inner), flag, flag_at);
  *energy = term.get();
  problem.AddObjectiveTerm(std::move(term));
  return problem;
}

// A flag set before the solve: the first q-step ends before its first
// factorisation, with the start as the plan.
TEST(StopFlag, SetBeforeTheSolveEndsBeforeAnyTrial) {
  std::atomic<bool> flag{true};
  const FlaggingEnergy* energy = nullptr;
  Problem problem = DetourProblem(&flag, -1, &energy);
  Trajectory q = problem.StraightLine();
  const Trajectory start = q;
  SolverOptions options;
  options.route_around_zones = false;  // the plan is then the start itself
  options.stop_flag = &flag;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kUserStop);
  EXPECT_LE(summary.iterations, 1);
  EXPECT_EQ(summary.num_factorizations, 0);
  EXPECT_EQ(summary.inner_iterations, 0);
  EXPECT_EQ(q.data(), start.data());
  ExpectCompletePlan(problem, q, summary);
}

// A flag raised inside the q-step (here by the objective, as a signal
// would): no further trial point is evaluated, only the final summary's
// objective.  Without the check the q-step would go on to its inner limit
// and the solve to max_iterations.  Under either method; the set-up
// evaluates the start first (and, for the augmented Lagrangian, the
// gradient scale there), so the first q-step's evaluations come after.
class StopFlagByMethod : public testing::EveryMethod {};

TEST_P(StopFlagByMethod, RaisedDuringAQStepEndsItAtTheNextCheck) {
  const int first_q_step_evaluation = GetParam() == SolverMethod::kAdmm ? 2 : 3;
  for (const int offset : {0, 1, 3, 6}) {
    const int flag_at = first_q_step_evaluation + offset;
    std::atomic<bool> flag{false};
    const FlaggingEnergy* energy = nullptr;
    Problem problem = DetourProblem(&flag, flag_at, &energy);
    Trajectory q = problem.StraightLine();
    SolverOptions options = Options();
    options.route_around_zones = false;  // the start is then the guess
    options.stop_flag = &flag;
    options.max_inner_iterations = 50;
    const Trajectory start = q;
    SolverSummary summary;
    Solve(options, &problem, &q, &summary);
    ASSERT_TRUE(flag) << flag_at;
    EXPECT_EQ(summary.status, SolverStatus::kUserStop) << flag_at;
    // Finish's objective, unless the plan is still the start, whose
    // objective the set-up evaluated.
    const int final_objective = q.data() == start.data() ? 0 : 1;
    EXPECT_EQ(energy->after_flag(), final_objective) << flag_at;
    EXPECT_EQ(energy->evaluations(), flag_at + final_objective) << flag_at;
    ExpectCompletePlan(problem, q, summary);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, StopFlagByMethod, testing::kEveryMethod,
                         testing::MethodName);

TEST(StopFlag, UnsetFlagChangesNothing) {
  std::atomic<bool> flag{false};
  const FlaggingEnergy* energy = nullptr;
  Problem with = DetourProblem(&flag, -1, &energy);
  Problem without = DetourProblem(&flag, -1, &energy);
  Trajectory q_with = with.StraightLine(), q_without = without.StraightLine();
  SolverOptions options;
  SolverSummary s_with, s_without;
  Solve(options, &without, &q_without, &s_without);
  options.stop_flag = &flag;
  Solve(options, &with, &q_with, &s_with);
  EXPECT_EQ(s_with.status, s_without.status);
  EXPECT_EQ(s_with.iterations, s_without.iterations);
  EXPECT_EQ(q_with.data(), q_without.data());
}

// The symbolic analysis' figures, which the time limit is checked against
// before each factorisation: a tridiagonal matrix has no fill.
TEST(SparseCholeskyFigures, AnalysisPredictsFlopsAndFill) {
  constexpr int n = 50;
  std::vector<int> col_ptr{0}, rows;
  std::vector<double> values;
  for (int j = 0; j < n; ++j) {
    if (j > 0) rows.push_back(j - 1), values.push_back(-1.0);
    rows.push_back(j), values.push_back(4.0);
    col_ptr.push_back(static_cast<int>(rows.size()));
  }
  for (const internal::Ordering ordering :
       {internal::Ordering::kDefault, internal::Ordering::kAmd,
        internal::Ordering::kMetis, internal::Ordering::kNesdis,
        internal::Ordering::kNatural, internal::Ordering::kBest}) {
    internal::SparseCholesky cholesky;
    ASSERT_TRUE(cholesky.Analyze(n, col_ptr.data(), rows.data(), ordering));
    const internal::FactorFigures& f = cholesky.figures();
    EXPECT_GE(f.factor_nonzeros, 2 * n - 1);
    EXPECT_GT(f.flops, 0.0);
    EXPECT_FALSE(f.ordering.empty());
    EXPECT_GT(cholesky.PredictedFactorSeconds(), 0.0);
    ASSERT_EQ(cholesky.Factorize(values.data()),
              internal::FactorizationResult::kSuccess);
    // A x = b with x = 1: (4 - 1 - 1) inside, 3 at both ends.
    std::vector<double> b(n, 2.0);
    b.front() = b.back() = 3.0;
    ASSERT_TRUE(cholesky.Solve(b.data(), b.data()));
    for (const double x : b) EXPECT_NEAR(x, 1.0, 1e-12);
  }
  internal::SparseCholesky natural;
  ASSERT_TRUE(natural.Analyze(n, col_ptr.data(), rows.data(),
                              internal::Ordering::kNatural));
  EXPECT_EQ(natural.figures().factor_nonzeros, 2 * n - 1);  // no fill
}

// The analysis' own estimate, checked before an analysis starts: the
// assumed rate until one was timed, then the measured one, proportional to
// the pattern's entries either way.
TEST(SparseCholeskyFigures, PredictsTheAnalysisFromItsEntries) {
  constexpr int n = 200;
  std::vector<int> col_ptr{0}, rows;
  for (int j = 0; j < n; ++j) {
    if (j > 0) rows.push_back(j - 1);
    rows.push_back(j);
    col_ptr.push_back(static_cast<int>(rows.size()));
  }
  internal::SparseCholesky cholesky;
  EXPECT_EQ(cholesky.PredictedAnalysisSeconds(1e8),
            1e8 / internal::SparseCholesky::kAssumedNonzerosPerSecond);
  ASSERT_TRUE(cholesky.Analyze(n, col_ptr.data(), rows.data()));
  const double one = cholesky.PredictedAnalysisSeconds(rows.size());
  EXPECT_GT(one, 0.0);
  EXPECT_DOUBLE_EQ(cholesky.PredictedAnalysisSeconds(2.0 * rows.size()),
                   2.0 * one);
}

// The upper triangle of the 5-point Laplacian (+ shift) of a k x k grid.
struct Grid {
  explicit Grid(int k) {
    col_ptr.push_back(0);
    for (int j = 0; j < k * k; ++j) {
      if (j >= k) rows.push_back(j - k);  // sorted: j - k < j - 1 < j
      if (j % k > 0) rows.push_back(j - 1);
      rows.push_back(j);
      col_ptr.push_back(static_cast<int>(rows.size()));
    }
  }
  int size() const { return static_cast<int>(col_ptr.size()) - 1; }
  std::vector<int> col_ptr, rows;
};

// kBest keeps the fewest flops of the orderings it tries (CHOLMOD alone
// keeps the smallest nnz(L)).
TEST(SparseCholeskyFigures, BestHasTheFewestFlops) {
  const Grid grid(40);
  double fewest = std::numeric_limits<double>::infinity();
  for (const internal::Ordering ordering :
       {internal::Ordering::kAmd, internal::Ordering::kMetis,
        internal::Ordering::kNesdis}) {
    internal::SparseCholesky cholesky;
    ASSERT_TRUE(cholesky.Analyze(grid.size(), grid.col_ptr.data(),
                                 grid.rows.data(), ordering));
    fewest = std::min(fewest, cholesky.figures().flops);
  }
  internal::SparseCholesky best;
  ASSERT_TRUE(best.Analyze(grid.size(), grid.col_ptr.data(), grid.rows.data(),
                           internal::Ordering::kBest));
  EXPECT_EQ(best.figures().flops, fewest);
}

// A given permutation is used as given, and one of the wrong size refused.
TEST(SparseCholeskyFigures, GivenPermutation) {
  constexpr int n = 4;
  const std::vector<int> col_ptr{0, 1, 3, 5, 7}, rows{0, 0, 1, 1, 2, 2, 3};
  internal::SparseCholesky cholesky;
  EXPECT_FALSE(cholesky.Analyze(n, col_ptr.data(), rows.data(),
                                internal::Ordering::kGiven, {0, 1}));
  ASSERT_TRUE(cholesky.Analyze(n, col_ptr.data(), rows.data(),
                               internal::Ordering::kGiven, {3, 2, 1, 0}));
  EXPECT_EQ(cholesky.figures().ordering, "given");
}

}  // namespace
}  // namespace vigil
