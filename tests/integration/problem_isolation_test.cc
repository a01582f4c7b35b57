// Solving leaves the problem as it is: the terms a solve appends (broad
// phases, separation pairs) go to the solver's own copies of the
// constraints, so that a problem solved again, or by another solver, gives
// the same plan.  And the broad phases stop when the solve must stop.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "support/small_problems.h"

namespace vigil {
namespace {

using testing::AddPathEnergy;
using testing::MakeAgent;

// Two agents around a box zone and past a waypoint, meeting on the way, kept
// apart: the zone and the waypoint take their terms from the broad phase,
// and separation's come as the agents close in, so every solve appends.
Problem CrossingProblem() {
  Problem problem(2, 30, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, {8, 0}));
  problem.AddAgent(MakeAgent("b", {0, 2}, {8, 3}));
  ZoneOptions zone;
  zone.all_terms_up_to = ZoneOptions::kBroadPhase;
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(3, -1), Eigen::Vector2d(5, 1)),
      zone);
  problem.AddMeeting("meet", 0, 1, StepWindow{12, 18}, 0.4);
  problem.AddSeparation("apart", 0.1);
  AddPathEnergy(&problem);
  return problem;
}

// What a solve could change in a problem: per constraint, its terms'
// stencils and values at q.
struct Fingerprint {
  std::vector<int> terms;
  std::vector<PositionRef> stencils;
  std::vector<double> values;
  bool operator==(const Fingerprint&) const = default;
};

Fingerprint FingerprintOf(const Problem& problem, const Trajectory& q) {
  Fingerprint f;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    f.terms.push_back(constraint.num_terms());
    for (int t = 0; t < constraint.num_terms(); ++t) {
      std::vector<double> x;
      for (const PositionRef& p : constraint.term_stencil(t)) {
        f.stencils.push_back(p);
        const double* at = q.at(p.agent, p.step);
        x.insert(x.end(), at, at + q.dimension());
      }
      std::vector<double> d(constraint.term_rows(t));
      constraint.EvaluateTerm(t, x.data(), d.data(), nullptr);
      f.values.insert(f.values.end(), d.begin(), d.end());
    }
  }
  return f;
}

SolverOptions OneThread() {
  SolverOptions options;
  options.num_threads = 1;
  return options;
}

// The terms of constraint `name` in a solver's copy (its state layout).
int SolverTerms(const Solver& solver, const std::string& name) {
  for (const StateBlock& block : solver.layout()) {
    if (block.name == name) return block.terms;
  }
  return -1;
}

TEST(ProblemIsolation, SolvingTwiceGivesTheSamePlanAndLeavesTheProblem) {
  const Problem problem = CrossingProblem();
  const Trajectory probe = problem.StraightLine();
  const Fingerprint before = FingerprintOf(problem, probe);

  Trajectory first = problem.StraightLine(), second = first;
  SolverSummary s1, s2;
  Solve(OneThread(), &problem, &first, &s1);
  ASSERT_EQ(s1.status, SolverStatus::kConverged) << s1.FullReport();
  EXPECT_LE(Verify(problem, first).worst, 1e-6);
  EXPECT_EQ(FingerprintOf(problem, probe), before);
  Solve(OneThread(), &problem, &second, &s2);
  EXPECT_EQ(s2.iterations, s1.iterations);
  EXPECT_EQ(second.data(), first.data());
  EXPECT_EQ(FingerprintOf(problem, probe), before);
}

TEST(ProblemIsolation, TwoSolversOnOneProblemAgree) {
  const Problem problem = CrossingProblem();
  const Fingerprint before = FingerprintOf(problem, problem.StraightLine());
  Solver one, two;
  ASSERT_EQ(one.Setup(OneThread(), &problem), "");
  ASSERT_EQ(two.Setup(OneThread(), &problem), "");
  Trajectory q1 = problem.StraightLine(), q2 = q1;
  SolverSummary s1, s2;
  one.Solve(&q1, &s1);
  two.Solve(&q2, &s2);
  ASSERT_EQ(s1.status, SolverStatus::kConverged) << s1.FullReport();
  EXPECT_EQ(q2.data(), q1.data());
  // The solves appended terms, to their own copies only.
  for (const char* name : {"box", "apart"}) {
    EXPECT_GT(SolverTerms(one, name), problem.FindConstraint(name)->num_terms())
        << name;
  }
  EXPECT_EQ(FingerprintOf(problem, problem.StraightLine()), before);
}

// A cold solve after another starts from the problem's own terms, not from
// those the first appended: it repeats the first exactly.
TEST(ProblemIsolation, AColdSolveRepeatsTheFirst) {
  const Problem problem = CrossingProblem();
  Solver solver;
  ASSERT_EQ(solver.Setup(OneThread(), &problem), "");
  Trajectory q1 = problem.StraightLine(), q2 = q1;
  SolverSummary s1, s2;
  solver.Solve(&q1, &s1);
  solver.Solve(&q2, &s2);
  EXPECT_EQ(s2.iterations, s1.iterations);
  EXPECT_EQ(q2.data(), q1.data());
}

// A warm solve gets the terms of its state back in the solver's copy.
TEST(ProblemIsolation, AWarmSolveResumesOnTheStatesTerms) {
  const Problem problem = CrossingProblem();
  Solver solver;
  SolverOptions options = OneThread();
  options.max_iterations = 4;
  ASSERT_EQ(solver.Setup(options, &problem), "");
  Trajectory q = problem.StraightLine();
  SolverSummary part, rest;
  solver.Solve(&q, &part);
  const int appended = SolverTerms(solver, "apart");
  solver.WarmStart(q, solver.state());
  solver.Solve(&q, &rest);
  EXPECT_EQ(rest.warm_start_status, WarmStartStatus::kResumed)
      << rest.warm_start;
  EXPECT_GE(SolverTerms(solver, "apart"), appended);
  EXPECT_EQ(problem.FindConstraint("apart")->num_terms(), 0);
}

// A user's constraint that appends terms: its copy (Clone) gets them.  It
// also raises the stop flag in its update, which is the first of the
// solve's, so that the broad phases after it see the stop.
class Tripwire : public SeparableConstraint {
 public:
  Tripwire(int agents, std::atomic<bool>* flag)
      : SeparableConstraint("tripwire", 2), agents_(agents), flag_(flag) {}
  std::string type() const override { return "tripwire"; }
  void EvaluateTerm(int /*t*/, const double* /*x*/, double* d,
                    double* jacobian) const override {
    d[0] = 0.0;
    if (jacobian != nullptr) jacobian[0] = jacobian[1] = 0.0;
  }
  void ProjectTerm(int /*t*/, const double* v, double* z) const override {
    z[0] = v[0];
  }
  std::unique_ptr<Constraint> Clone() const override {
    return std::make_unique<Tripwire>(*this);
  }

 protected:
  bool DoUpdateTerms(const Trajectory& /*q*/,
                     const TermUpdateOptions& /*options*/) override {
    if (flag_ != nullptr) flag_->store(true);
    if (num_terms() > 0) return false;
    const PositionRef stencil[1] = {{agents_ - 1, 1}};
    AddTerm(stencil, 1);
    return true;
  }

 private:
  int agents_;
  std::atomic<bool>* flag_;
};

// The stop, raised before the broad phases of the first term update, ends
// them at their first poll: the zone and separation get no term, and the
// solve returns the start as a complete, finite plan.  With a memory limit
// the first update is the estimate's, before the run.
class StopInBroadPhase : public ::testing::TestWithParam<double> {};

TEST_P(StopInBroadPhase, EndsTheSolveWithAFinitePlan) {
  std::atomic<bool> stop{false};
  Problem problem(2, 30, 0.5);
  problem.AddAgent(MakeAgent("a", {0, 0}, {8, 0}));
  problem.AddAgent(MakeAgent("b", {0, 0.5}, {8, 0.5}));
  problem.AddConstraint(std::make_unique<Tripwire>(2, &stop));
  ZoneOptions zone;
  zone.all_terms_up_to = ZoneOptions::kBroadPhase;
  problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(3, -1), Eigen::Vector2d(5, 1)),
      zone);
  problem.AddSeparation("apart", 0.1);
  AddPathEnergy(&problem);

  SolverOptions options = OneThread();
  options.initial_repair = false;
  options.max_memory_bytes = GetParam();
  options.stop_flag = &stop;
  Solver solver;
  ASSERT_EQ(solver.Setup(options, &problem), "");
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  solver.Solve(&q, &summary);
  EXPECT_EQ(summary.status, SolverStatus::kUserStop) << summary.FullReport();
  EXPECT_TRUE(summary.IsSolutionUsable());
  ASSERT_TRUE(q.SameShape(problem.NewTrajectory()));
  for (const double x : q.data()) ASSERT_TRUE(std::isfinite(x));
  EXPECT_EQ(SolverTerms(solver, "tripwire"), 1);
  EXPECT_EQ(SolverTerms(solver, "box"), 0);
  EXPECT_EQ(SolverTerms(solver, "apart"), 0);
  EXPECT_EQ(problem.FindConstraint("tripwire")->num_terms(), 0);

  // Without the stop, the same update gives both their terms.
  options.stop_flag = nullptr;
  options.max_iterations = 1;
  ASSERT_EQ(solver.Setup(options, &problem), "");
  q = problem.StraightLine();
  solver.Solve(&q, &summary);
  EXPECT_GT(SolverTerms(solver, "box"), 0);
  EXPECT_GT(SolverTerms(solver, "apart"), 0);
}

INSTANTIATE_TEST_SUITE_P(MemoryLimit, StopInBroadPhase,
                         ::testing::Values(0.0, 1e15));

}  // namespace
}  // namespace vigil
