// The parts of Solve()'s contract that no other test proved, checked through
// the public API as a user would, with feasibility measured by vigil::Verify
// on the returned trajectory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/small_problems.h"
#include "support/solver_methods.h"

namespace vigil {
namespace {

using testing::AddPathEnergy;
using testing::DetourProblem;
using testing::EveryMethod;
using testing::InformationDetourProblem;
using testing::MakeAgent;

// One parsed line of the per-iteration progress log.
struct LogLine {
  int iteration = 0, inner = 0;
  double objective = 0, primal = 0, dual = 0, rho = 0, violation = 0,
         seconds = 0;
};

std::vector<LogLine> ParseLog(const std::string& text) {
  std::vector<LogLine> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    LogLine l;
    if (std::sscanf(line.c_str(), "%d %lf %lf %lf %lf %lf %d %lf", &l.iteration,
                    &l.objective, &l.primal, &l.dual, &l.rho, &l.violation,
                    &l.inner, &l.seconds) == 8) {
      lines.push_back(l);
    }
  }
  return lines;
}

bool Near(double printed, double exact, double relative) {
  return std::abs(printed - exact) <= relative * std::abs(exact) + 1e-300;
}

// The log has one line per outer iteration whose columns are the
// iteration, objective, primal and dual residual, rho, worst violation and
// time that the summary's histories record, under either method.
class SolveLogByMethod : public EveryMethod {};

TEST_P(SolveLogByMethod, EveryIterationLineCarriesTheDocumentedFields) {
  Problem problem = InformationDetourProblem();
  Trajectory q = problem.StraightLine();
  std::ostringstream log;
  SolverOptions options = Options();
  options.log = &log;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  ASSERT_GT(summary.iterations, 5) << summary.FullReport();
  const std::vector<LogLine> lines = ParseLog(log.str());
  ASSERT_EQ(static_cast<int>(lines.size()), summary.iterations) << log.str();
  double previous_seconds = 0.0;
  for (int k = 0; k < summary.iterations; ++k) {
    const LogLine& l = lines[k];
    EXPECT_EQ(l.iteration, k + 1);
    // %12.6e and %11.4e: 7 and 5 significant digits.
    EXPECT_TRUE(Near(l.objective, summary.objective_history[k], 1e-6)) << k;
    EXPECT_TRUE(Near(l.primal, summary.primal_residual_history[k], 1e-4)) << k;
    EXPECT_TRUE(Near(l.dual, summary.dual_residual_history[k], 1e-4)) << k;
    EXPECT_TRUE(Near(l.rho, summary.rho_history[k], 1e-4)) << k;
    EXPECT_TRUE(Near(l.violation, summary.violation_history[k], 1e-4)) << k;
    EXPECT_GE(l.seconds, previous_seconds) << k;  // monotone, not a duration
    previous_seconds = l.seconds;
  }
  EXPECT_EQ(lines.back().inner, summary.inner_iterations);
}

INSTANTIATE_TEST_SUITE_P(Methods, SolveLogByMethod, testing::kEveryMethod,
                         testing::MethodName);

// The library prints nothing unless the caller gives a sink.
TEST(SolveLog, OffByDefault) {
  Problem problem = DetourProblem();
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  Solve(SolverOptions(), &problem, &q, &summary);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(SolverOptions().log, nullptr);
  EXPECT_GT(summary.iterations, 0);
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

// Each phase of an iteration is timed (structure only: every phase that
// ran has a positive time, and the phases, which do not overlap, fit in
// the total); the factorisation count covers every accepted step.
TEST(SolveSummary, TimePerPhaseAndFactorisationCount) {
  Problem problem = DetourProblem();
  testing::AddInformation(&problem, {0, -1}, {8, 3});
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(SolverOptions(), &problem, &q, &summary);
  ASSERT_GT(summary.iterations, 0);
  EXPECT_GT(summary.objective_seconds, 0.0);
  EXPECT_GT(summary.jacobian_seconds, 0.0);
  EXPECT_GT(summary.factorization_seconds, 0.0);
  EXPECT_GT(summary.projection_seconds, 0.0);
  EXPECT_GT(summary.analysis_seconds, 0.0);
  const double phases = summary.objective_seconds + summary.jacobian_seconds +
                        summary.factorization_seconds +
                        summary.projection_seconds + summary.analysis_seconds;
  EXPECT_LE(phases, summary.total_seconds);
  EXPECT_GE(summary.num_factorizations, summary.inner_iterations);
  EXPECT_GT(summary.inner_iterations, 0);
  const std::string full = summary.FullReport();
  for (const char* phase :
       {"Objective", "Jacobian", "Factorization", "Projection", "Total"}) {
    EXPECT_NE(full.find(phase), std::string::npos) << phase;
  }
}

// The inexact q-step: max_inner_iterations bounds the accepted
// Levenberg-Marquardt steps of every ADMM iteration, and changes the run.
TEST(SolveQStep, InnerIterationOptionBoundsEachQStep) {
  std::vector<int> totals;
  for (const int inner : {1, 3}) {
    Problem problem = DetourProblem();
    Trajectory q = problem.StraightLine();
    SolverOptions options;
    // ADMM's inexact q-step; the augmented Lagrangian's inner solve runs to
    // its own tolerance (max_outer_inner_iterations).
    options.method = SolverMethod::kAdmm;
    options.max_inner_iterations = inner;
    options.max_iterations = 40;
    int previous = 0;
    bool bounded = true;
    std::ostringstream log;
    options.log = &log;
    SolverSummary summary;
    Solve(options, &problem, &q, &summary);
    for (const LogLine& l : ParseLog(log.str())) {
      bounded &= l.inner - previous <= inner && l.inner >= previous;
      previous = l.inner;
    }
    EXPECT_TRUE(bounded) << inner << "\n" << log.str();
    EXPECT_LE(summary.inner_iterations, inner * summary.iterations);
    totals.push_back(summary.inner_iterations);
  }
  EXPECT_NE(totals[0], totals[1]);
}

// The callback sees the current iterate: what it reports is the verifier's
// measure of that trajectory and the histories' entry, and the trajectory
// returned after a stop is the one it saw, under either method.
class SolveCallbackByMethod : public EveryMethod {};

TEST_P(SolveCallbackByMethod, SeesTheIterateAndItsVerifiedViolation) {
  Problem problem = InformationDetourProblem();
  Trajectory q = problem.StraightLine();
  SolverOptions options = Options();
  Trajectory seen;
  std::vector<double> reported, verified, objectives;
  options.callbacks.push_back([&](const IterationSummary& it) {
    seen = *it.trajectory;
    reported.push_back(it.worst_violation);
    verified.push_back(Verify(problem, *it.trajectory).worst);
    objectives.push_back(it.objective);
    return it.iteration == 6 ? CallbackResult::kStop
                             : CallbackResult::kContinue;
  });
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  ASSERT_EQ(summary.status, SolverStatus::kUserStop);
  ASSERT_EQ(summary.iterations, 6);
  EXPECT_EQ(q.data(), seen.data());
  ASSERT_EQ(reported.size(), 6u);
  for (size_t k = 0; k < reported.size(); ++k) {
    EXPECT_EQ(reported[k], verified[k]) << k;
    EXPECT_EQ(summary.violation_history[k], verified[k]) << k;
    EXPECT_EQ(summary.objective_history[k], objectives[k]) << k;
  }
  EXPECT_EQ(summary.worst_violation, Verify(problem, q).worst);
}

INSTANTIATE_TEST_SUITE_P(Methods, SolveCallbackByMethod, testing::kEveryMethod,
                         testing::MethodName);

// Pulls every free position toward y = 1 (a least-squares term): the
// straight line along y = 0 satisfies every constraint but is not optimal.
struct TowardYOne {
  template <typename T>
  void operator()(const T* x, T* r) const {
    r[0] = x[1] - T(1.0);
  }
};

Problem FeasibleButNotOptimalStart() {
  Problem problem(2, 12, 1.0);
  problem.AddAgent(MakeAgent("a", {0, 0}, {4, 0}));
  problem.AddBounds("map", Eigen::Vector2d(-1, -1), Eigen::Vector2d(5, 3));
  auto pull = std::make_unique<AutoDiffObjectiveTerm<TowardYOne, 2, 1, 1>>(
      "toward_y1", TowardYOne{});
  for (int j = 1; j < problem.horizon(); ++j) pull->AddStencil({{{0, j}}});
  problem.AddObjectiveTerm(std::move(pull));
  return problem;
}

// The pitfall: with every residual zero at a feasible start, only
// the stationarity check keeps a q-step that has not finished from looking
// converged.
TEST(SolveStopping, FeasibleStartIsNotTakenForASolution) {
  Problem problem = FeasibleButNotOptimalStart();
  Trajectory q = problem.StraightLine();
  ASSERT_LE(Verify(problem, q).worst, 0.0);
  SolverSummary summary;
  Solve(SolverOptions(), &problem, &q, &summary);
  ASSERT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_GT(summary.iterations, 1);
  EXPECT_LE(Verify(problem, q).worst, 1e-6);
  // The optimum puts every free position at y = 1 (reachable: steps of
  // at most 1 m); the straight line costs 11 / 2.
  EXPECT_LT(summary.final_objective, 0.05 * summary.initial_objective)
      << summary.FullReport();
  for (int j = 3; j <= 9; ++j) EXPECT_NEAR(q.position(0, j)[1], 1.0, 1e-2);
}

// A warm start takes z, u and rho from the state: the first iteration runs
// with the saved penalties (not rho_0), and the resumed solve differs from
// one restarted from the same trajectory alone, under either method.
class SolveWarmStartByMethod : public EveryMethod {};

TEST_P(SolveWarmStartByMethod, StateSuppliesZUAndRho) {
  Problem problem = InformationDetourProblem();
  // Stop the first solve half-way through a whole cold solve, which takes
  // a different number of iterations under each method.
  Trajectory whole = problem.StraightLine();
  SolverSummary cold;
  Solve(Options(), &problem, &whole, &cold);
  ASSERT_EQ(cold.status, SolverStatus::kConverged) << cold.FullReport();
  const int half = std::min(10, cold.iterations / 2);
  ASSERT_GE(half, 2) << cold.FullReport();
  Trajectory q = problem.StraightLine();
  SolverOptions first = Options();
  first.max_iterations = half;
  SolverState state;
  SolverSummary part;
  Solve(first, &problem, &q, &part, &state);
  ASSERT_EQ(part.status, SolverStatus::kMaxIterations) << part.FullReport();
  ASSERT_EQ(state.rho.size(), static_cast<size_t>(problem.num_constraints()));
  double log_sum = 0.0;
  for (const double r : state.rho) log_sum += std::log(r);
  const double saved_mean =
      std::exp(log_sum / static_cast<double>(state.rho.size()));
  // The penalties moved away from their common start in `half` iterations.
  ASSERT_NE(*std::min_element(state.rho.begin(), state.rho.end()),
            *std::max_element(state.rho.begin(), state.rho.end()));

  Trajectory resumed = q, restarted = q;
  SolverSummary with_state, without_state;
  SolverState copy = state;
  Solve(Options(), &problem, &resumed, &with_state, &copy);
  Solve(Options(), &problem, &restarted, &without_state);
  EXPECT_EQ(with_state.warm_start, "used");
  EXPECT_EQ(without_state.warm_start, "");
  // The histories continue the first solve's.
  const auto resumed_at = static_cast<size_t>(half);
  ASSERT_GT(with_state.rho_history.size(), resumed_at);
  EXPECT_DOUBLE_EQ(with_state.rho_history[resumed_at], saved_mean);
  EXPECT_NE(without_state.rho_history[0], saved_mean);
  EXPECT_NE(with_state.objective_history[resumed_at],
            without_state.objective_history[0]);
  ASSERT_EQ(with_state.status, SolverStatus::kConverged)
      << with_state.FullReport();
  EXPECT_LE(Verify(problem, resumed).worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Methods, SolveWarmStartByMethod, testing::kEveryMethod,
                         testing::MethodName);

// Options that make ADMM's own tests pass while the verifier still sees
// a violation, so that polishing must run.
SolverOptions LooseAdmmTolerances(bool polish) {
  SolverOptions options;
  options.primal_tolerance_abs = 1e-3;
  options.primal_tolerance_rel = 1e-2;
  options.dual_tolerance_abs = 1e-3;
  options.dual_tolerance_rel = 1e-1;
  options.acceptable_iterations = 0;
  options.polish = polish;
  return options;
}

// Polishing: the summary says it ran and what it changed.  The same solve
// without polishing, stopped at the same iteration, gives the iterate
// before the polish (the runs are deterministic): from it the figures are
// recomputed independently.
TEST(SolvePolish, SummaryReportsWhatPolishingChanged) {
  Problem problem = DetourProblem();
  Trajectory polished = problem.StraightLine();
  SolverSummary with;
  Solve(LooseAdmmTolerances(true), &problem, &polished, &with);
  ASSERT_EQ(with.status, SolverStatus::kConverged) << with.FullReport();
  ASSERT_TRUE(with.polish_ran) << with.FullReport();
  ASSERT_TRUE(with.polish_succeeded) << with.FullReport();
  EXPECT_LE(Verify(problem, polished).worst, 1e-6);

  Problem same = DetourProblem();
  Trajectory before = same.StraightLine();
  SolverOptions options = LooseAdmmTolerances(false);
  options.max_iterations = with.iterations;
  SolverSummary without;
  Solve(options, &same, &before, &without);
  ASSERT_EQ(without.status, SolverStatus::kMaxIterations);
  EXPECT_FALSE(without.polish_ran);
  // The same path up to the polish (else the comparison below is void).
  ASSERT_EQ(without.objective_history, with.objective_history);
  // Polishing was needed, and delivered the tolerance exactly.
  EXPECT_GT(Verify(same, before).worst, 1e-6);
  double displacement = 0.0;
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 0; j <= problem.horizon(); ++j) {
      displacement =
          std::max(displacement,
                   (polished.position(a, j) - before.position(a, j)).norm());
    }
  }
  EXPECT_DOUBLE_EQ(with.polish_max_displacement, displacement);
  EXPECT_GT(displacement, 0.0);
  // A minimum-change step: far below a travel step.
  EXPECT_LT(displacement, 0.05);
  EXPECT_DOUBLE_EQ(with.polish_objective_change,
                   with.final_objective - without.final_objective);
  const std::string full = with.FullReport();
  EXPECT_NE(full.find("succeeded"), std::string::npos) << full;
  EXPECT_NE(full.find("objective change"), std::string::npos) << full;
  EXPECT_EQ(without.FullReport().find("objective change"), std::string::npos);
}

// One agent that must visit (4.5, 0) by step 6 from (0, 0) with steps of
// 0.5: out of reach of the travel bound.
Problem UnreachableWaypoint() {
  Problem problem(2, 10, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, {1, 0}));
  problem.AddWaypoint("visit", Eigen::Vector2d(4.5, 0), 0.1, StepWindow{4, 6});
  AddPathEnergy(&problem);
  return problem;
}

const ConstraintReport* Row(const SolverSummary& summary,
                            const std::string& name) {
  for (const ConstraintReport& c : summary.constraints) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

// The constraints at fault are listed by name with their figures: the
// verifier's violation and the detector's dual growth above its threshold.
TEST(SolveInfeasibility, CulpritIsListedWithItsFigures) {
  Problem problem = UnreachableWaypoint();
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.presolve = false;  // the detector, not the presolve
  options.max_iterations = 1000;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  ASSERT_NE(std::find(summary.infeasible_constraints.begin(),
                      summary.infeasible_constraints.end(), "visit"),
            summary.infeasible_constraints.end());
  const ConstraintReport* visit = Row(summary, "visit");
  ASSERT_NE(visit, nullptr);
  const double violation = Verify(problem, q).worst;
  EXPECT_GT(violation, 0.1);
  EXPECT_GT(visit->violation, 0.1);
  EXPECT_GT(visit->dual_growth, options.infeasibility_threshold);
  EXPECT_GT(visit->primal_residual, 0.0);
  EXPECT_GT(visit->rho, 0.0);
  const std::string full = summary.FullReport();
  EXPECT_NE(full.find("Constraints at fault: "), std::string::npos) << full;
  EXPECT_NE(full.find("visit"), std::string::npos) << full;
}

// The presolve path names the culprit with its figures too.
TEST(SolveInfeasibility, PresolveCulpritHasItsNoteAndViolation) {
  Problem problem = UnreachableWaypoint();
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(SolverOptions(), &problem, &q, &summary);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(summary.infeasible_constraints, std::vector<std::string>{"visit"});
  const ConstraintReport* visit = Row(summary, "visit");
  ASSERT_NE(visit, nullptr);
  EXPECT_FALSE(visit->presolve_note.empty());
  EXPECT_NEAR(visit->violation, Verify(problem, q).worst, 1e-12);
  EXPECT_GT(visit->violation, 3.0);
}

// Two agents 10 m apart with a closing speed of 0.6 m/step must meet
// within 0.1 m in steps 5-8 (9.9 m > 4.8 m): reported by the detector too,
// and its look-alike with a reachable window converges.
TEST(SolveInfeasibility, MeetingThatCannotBeMadeInTimeIsNamed) {
  for (const double max_step : {0.3, 1.0}) {
    Problem problem(2, 20, max_step);
    problem.AddAgent(MakeAgent("a", {0, 0}, {0, 1}));
    problem.AddAgent(MakeAgent("b", {10, 0}, {10, 1}));
    problem.AddMeeting("meet", 0, 1, StepWindow{5, 8}, 0.1);
    AddPathEnergy(&problem);
    Trajectory q = problem.StraightLine();
    SolverOptions options;
    options.presolve = false;
    options.max_iterations = 1000;
    SolverSummary summary;
    Solve(options, &problem, &q, &summary);
    if (max_step < 0.5) {
      ASSERT_EQ(summary.status, SolverStatus::kInfeasible)
          << summary.FullReport();
      EXPECT_NE(std::find(summary.infeasible_constraints.begin(),
                          summary.infeasible_constraints.end(), "meet"),
                summary.infeasible_constraints.end());
      EXPECT_GT(Verify(problem, q).worst, 0.1);
      EXPECT_GT(Row(summary, "meet")->dual_growth,
                options.infeasibility_threshold);
    } else {
      ASSERT_EQ(summary.status, SolverStatus::kConverged)
          << summary.FullReport();
      EXPECT_LE(Verify(problem, q).worst, 1e-6);
    }
  }
}

// The tunnel pitfall: a zone centred on the straight initial path, passed
// round with a detour of about 0.5 m within 10 m of travel.
void ExpectPassedRound(bool segments) {
  ZoneOptions zone;
  zone.segments = segments;
  Problem problem = testing::TunnelProblem(40, 0.5, zone);
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.max_iterations = 1000;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_LE(Verify(problem, q).worst, 1e-6) << Verify(problem, q).Table(1e-6);
}

TEST(SolveTunnel, ZoneOnSegmentsCentredOnTheInitialPathIsPassedRound) {
  ExpectPassedRound(/*segments=*/true);
}

// The tunnel proper: the zone on positions only, centred on the straight
// line.  Without the initial repair this feasible problem ended INFEASIBLE
// with the travel bound violated by 0.5 m (the halves of the path pushed
// out through opposite faces); the repair routes the guess round the zone.
TEST(SolveTunnel, ZoneOnPositionsCentredOnTheInitialPathIsPassedRound) {
  ExpectPassedRound(/*segments=*/false);
}

// Another kind made infeasible on purpose: a meeting within 0.2 m of two
// agents that must keep 0.3 m apart.
TEST(SolveInfeasibility, MeetingCloserThanTheSeparationIsNamed) {
  Problem problem = DetourProblem();
  problem.AddSeparation("apart", 0.3);
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.max_iterations = 1000;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  ASSERT_EQ(summary.status, SolverStatus::kInfeasible) << summary.FullReport();
  EXPECT_GT(Verify(problem, q).worst, 1e-2);
  const auto& names = summary.infeasible_constraints;
  EXPECT_TRUE(std::find(names.begin(), names.end(), "meet") != names.end() ||
              std::find(names.begin(), names.end(), "apart") != names.end())
      << summary.FullReport();
}

// Adds -curvature on every position's diagonal: a (contract-breaking)
// indefinite model that makes the normal matrix not positive definite, and
// pulls every free position toward y = 1.
class IndefiniteObjective : public ObjectiveTerm {
 public:
  explicit IndefiniteObjective(double curvature) : curvature_(curvature) {}
  std::string name() const override { return "indefinite"; }
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& = {}) const override {
    double cost = 0.0;
    for (int j = 1; j < q.horizon(); ++j) {
      const double dy = q.at(0, j)[1] - 1.0;
      cost += 0.5 * dy * dy;
      if (gradient) gradient[q.Offset(0, j) + 1] += dy;
    }
    return cost;
  }
  void AddCurvature(const Trajectory& q, double* blocks,
                    const EvaluateOptions& = {}) const override {
    const int dim = q.dimension();
    for (int j = 1; j < q.horizon(); ++j) {
      double* block = blocks + q.Offset(0, j) * dim;
      for (int c = 0; c < dim; ++c) block[c * dim + c] -= curvature_;
    }
  }

 private:
  double curvature_;
};

Problem IndefiniteProblem(double curvature) {
  Problem problem(2, 12, 1.0);
  problem.AddAgent(MakeAgent("a", {0, 0}, {4, 0}));
  problem.AddBounds("map", Eigen::Vector2d(-1, -1), Eigen::Vector2d(5, 3));
  problem.AddObjectiveTerm(std::make_unique<IndefiniteObjective>(curvature));
  return problem;
}

// CHOLMOD_NOT_POSDEF raises the damping until the factorisation succeeds:
// the solve still makes progress (accepted steps, a lower objective), and
// the retries show in the factorisation count.
TEST(SolveDamping, NotPositiveDefiniteRaisesTheDamping) {
  Problem problem = IndefiniteProblem(0.5);
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.max_iterations = 20;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_NE(summary.status, SolverStatus::kNumericalFailure)
      << summary.FullReport();
  EXPECT_GT(summary.inner_iterations, 0) << summary.FullReport();
  EXPECT_LT(summary.final_objective, summary.initial_objective);
  // At least one NOT_POSDEF retry before each q-step's first accepted step
  // (every q-step starts with damping <= 1, too little for -0.5).
  EXPECT_GE(summary.num_factorizations,
            summary.inner_iterations + summary.iterations)
      << summary.FullReport();
}

// The retries are bounded: with a curvature no damping can outweigh, each
// q-step factorises exactly max_damping_retries + 1 times and gives up.
TEST(SolveDamping, RetriesAreBoundedByMaxDampingRetries) {
  for (const int retries : {0, 3}) {
    Problem problem = IndefiniteProblem(1e14);
    Trajectory q = problem.StraightLine();
    SolverOptions options;
    options.max_iterations = 4;
    options.max_damping_retries = retries;
    options.polish = false;
    SolverSummary summary;
    Solve(options, &problem, &q, &summary);
    EXPECT_EQ(summary.inner_iterations, 0) << summary.FullReport();
    EXPECT_EQ(summary.num_factorizations, (retries + 1) * summary.iterations)
        << summary.FullReport();
    for (const double x : q.data()) EXPECT_TRUE(std::isfinite(x));
  }
}

// A q-step whose every factorisation failed took no step: the start was
// never shown to be stationary, so the solve must not end kConverged with
// the objective's gradient still large (counting such a q-step as
// stationary ended the solve CONVERGED after 1 iteration).  The curvature here
// breaks AddCurvature's PSD contract, which is what makes every factorisation
// fail.
TEST(SolveDamping, FailedFactorisationsAreNotStationarity) {
  Problem problem = IndefiniteProblem(1e14);
  Trajectory q = problem.StraightLine();
  const Trajectory start = q;
  SolverOptions options;
  options.max_iterations = 4;
  options.max_damping_retries = 2;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_NE(summary.status, SolverStatus::kConverged) << summary.FullReport();
  EXPECT_EQ(summary.status, SolverStatus::kNumericalFailure)
      << summary.FullReport();
  EXPECT_NE(summary.message.find("NOT_POSDEF"), std::string::npos)
      << summary.message;
  EXPECT_EQ(q.data(), start.data());  // the last finite iterate: the start
}

// num_threads reaches the objective (its own parallelism) and the
// Jacobian assembly runs its terms on more than one thread.
class ThreadRecordingObjective : public ObjectiveTerm {
 public:
  explicit ThreadRecordingObjective(int* max_threads)
      : max_threads_(max_threads) {}
  std::string name() const override { return "recording"; }
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& options) const override {
    *max_threads_ = std::max(*max_threads_, options.num_threads);
    double cost = 0.0;
    for (int j = 1; j < q.horizon(); ++j) {
      const double dy = q.at(0, j)[1] - 0.5;
      cost += 0.5 * dy * dy;
      if (gradient) gradient[q.Offset(0, j) + 1] += dy;
    }
    return cost;
  }

 private:
  int* max_threads_;
};

// x <= 100 on every position (never active); records the evaluating
// threads.
struct RecordThreads {
  std::shared_ptr<std::set<std::thread::id>> ids;
  std::shared_ptr<std::mutex> mutex;
  template <typename T>
  void operator()(const T* x, T* d) const {
    {
      std::lock_guard<std::mutex> lock(*mutex);
      ids->insert(std::this_thread::get_id());
    }
    d[0] = x[0];
  }
  void Project(const double* v, double* z) const {
    z[0] = std::min(v[0], 100.0);
  }
};

TEST(SolveThreads, ObjectiveAndJacobianGetTheThreads) {
  Problem problem(2, 300, 1.0);
  problem.AddAgent(MakeAgent("a", {0, 0}, {30, 0}));
  int max_threads = 0;
  problem.AddObjectiveTerm(
      std::make_unique<ThreadRecordingObjective>(&max_threads));
  RecordThreads record{std::make_shared<std::set<std::thread::id>>(),
                       std::make_shared<std::mutex>()};
  auto limit = std::make_unique<AutoDiffConstraint<RecordThreads, 2, 1, 1>>(
      "limit", "limit", record);
  for (int j = 1; j < problem.horizon(); ++j) limit->AddTerm({{{0, j}}});
  problem.AddConstraint(std::move(limit));
  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.num_threads = 2;
  options.max_iterations = 2;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_EQ(max_threads, 2);
  EXPECT_GE(record.ids->size(), 2u);
}

// Bit-identical results for 1, 2 and 3 threads and from run to run, on a
// full solve with zones, a meeting, separation (terms appended mid-solve)
// and the information objective: trajectories and every history.
SolverSummary SolveDetourWithThreads(int threads, Trajectory* q) {
  Problem problem = DetourProblem();
  problem.AddSeparation("apart", 0.1);
  testing::AddInformation(&problem, {0, -1}, {8, 3});
  *q = problem.StraightLine();
  SolverOptions options;
  options.num_threads = threads;
  SolverSummary summary;
  Solve(options, &problem, q, &summary);
  return summary;
}

TEST(SolveThreads, FullSolveIsBitIdenticalAcrossThreadsAndRuns) {
  Trajectory one, again, two, three;
  const SolverSummary s1 = SolveDetourWithThreads(1, &one);
  const SolverSummary s1b = SolveDetourWithThreads(1, &again);
  const SolverSummary s2 = SolveDetourWithThreads(2, &two);
  const SolverSummary s3 = SolveDetourWithThreads(3, &three);
  ASSERT_EQ(s1.status, SolverStatus::kConverged) << s1.FullReport();
  for (const auto* other : {&s1b, &s2, &s3}) {
    EXPECT_EQ(other->status, s1.status);
    EXPECT_EQ(other->iterations, s1.iterations);
    EXPECT_EQ(other->objective_history, s1.objective_history);
    EXPECT_EQ(other->primal_residual_history, s1.primal_residual_history);
    EXPECT_EQ(other->dual_residual_history, s1.dual_residual_history);
    EXPECT_EQ(other->rho_history, s1.rho_history);
    EXPECT_EQ(other->violation_history, s1.violation_history);
  }
  EXPECT_EQ(again.data(), one.data());
  EXPECT_EQ(two.data(), one.data());
  EXPECT_EQ(three.data(), one.data());
}

// Validate() names the field, the value and the rule for every option a
// user can get wrong, not only a sample.
TEST(SolveOptions, EveryRuleNamesFieldValueAndRule) {
  struct Case {
    const char* field;
    void (*set)(SolverOptions*);
    const char* expected;
  };
  const Case cases[] = {
      {"max_inner_iterations",
       [](SolverOptions* o) { o->max_inner_iterations = 0; },
       "max_inner_iterations = 0: must be >= 1"},
      {"initial_rho", [](SolverOptions* o) { o->initial_rho = -2; },
       "initial_rho = -2: must be finite and > 0"},
      {"proximal_weight", [](SolverOptions* o) { o->proximal_weight = -1; },
       "proximal_weight = -1: must be finite and >= 0"},
      {"rho_mu", [](SolverOptions* o) { o->rho_mu = 0.5; },
       "rho_mu = 0.5: must be finite and > 1"},
      {"min_rho", [](SolverOptions* o) { o->min_rho = 0; },
       "min_rho = 0: must be finite and > 0"},
      {"time_limit_seconds",
       [](SolverOptions* o) { o->time_limit_seconds = 0; },
       "time_limit_seconds = 0: must be > 0"},
      {"infeasibility_window",
       [](SolverOptions* o) { o->infeasibility_window = 1; },
       "infeasibility_window = 1: must be >= 2"},
      {"infeasibility_threshold",
       [](SolverOptions* o) { o->infeasibility_threshold = 0; },
       "infeasibility_threshold = 0: must be finite and > 0"},
      {"max_damping_retries",
       [](SolverOptions* o) { o->max_damping_retries = -1; },
       "max_damping_retries = -1: must be >= 0"},
      {"max_polish_iterations",
       [](SolverOptions* o) { o->max_polish_iterations = 0; },
       "max_polish_iterations = 0: must be >= 1"},
      {"acceptable_residual_factor",
       [](SolverOptions* o) { o->acceptable_residual_factor = 0.5; },
       "acceptable_residual_factor = 0.5: must be finite and >= 1"},
      {"rho_update_interval",
       [](SolverOptions* o) { o->rho_update_interval = 0; },
       "rho_update_interval = 0: must be >= 1"},
  };
  for (const Case& c : cases) {
    SolverOptions options;
    c.set(&options);
    EXPECT_EQ(options.Validate(), c.expected) << c.field;
  }
  // The field of an empty callback is its index.
  SolverOptions options;
  options.callbacks.push_back(
      [](const IterationSummary&) { return CallbackResult::kContinue; });
  options.callbacks.push_back(nullptr);
  EXPECT_EQ(options.Validate(), "callbacks[1] = empty: must not be empty");
}

// The defaults are the documented ones (the paper's tau; feasibility to
// 1e-6 m; the log off).
TEST(SolveOptions, DefaultsAreTheDocumentedOnes) {
  const SolverOptions options;
  EXPECT_EQ(options.rho_tau, 1.4);
  EXPECT_EQ(options.rho_mu, 2.0);
  EXPECT_EQ(options.feasibility_tolerance, 1e-6);
  EXPECT_TRUE(options.adaptive_rho);
  EXPECT_TRUE(options.per_constraint_rho);
  EXPECT_TRUE(options.polish);
  EXPECT_TRUE(options.detect_infeasibility);
  EXPECT_EQ(options.num_threads, 1);
  EXPECT_EQ(options.log, nullptr);
}

}  // namespace
}  // namespace vigil
