// EvaluateOptions::cancel: a cancelled evaluation leaves nothing that a
// later one could reuse, and a stop flag raised while the solver's
// objective is being evaluated ends the solve USER_STOP with a complete,
// finite plan whose final objective is a full evaluation's.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "vigil/information_objective.h"
#include "vigil/problem.h"
#include "vigil/solver.h"
#include "vigil/trajectory.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

InformationOptions Options(Fusion fusion) {
  InformationOptions o;
  o.fusion = fusion;
  o.grid = MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 6), 0.5};
  return o;
}

Trajectory RandomTrajectory(unsigned seed) {
  Trajectory q(4, 30, 2);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 6.0);
  for (double& v : q.data()) v = u(rng);
  return q;
}

bool SameBits(const std::vector<double>& x, const std::vector<double>& y) {
  return x.size() == y.size() &&
         std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
}

class CancelTest : public ::testing::TestWithParam<Fusion> {};

// The cancelled call runs on the workspace the next call borrows; that
// call must not take the cut-short forward pass for a complete one.
TEST_P(CancelTest, ACancelledEvaluationIsNotReused) {
  const Trajectory q = RandomTrajectory(1);
  const InformationObjective fresh(Options(GetParam()));
  std::vector<double> expected(q.data().size(), 0.0);
  const double expected_cost = fresh.Evaluate(q, expected.data());

  const InformationObjective objective(Options(GetParam()));
  const std::atomic<bool> cancel{true};
  EvaluateOptions cancelled;
  cancelled.cancel = &cancel;
  std::vector<double> scratch(q.data().size(), 0.0);
  objective.Evaluate(q, scratch.data(), cancelled);
  std::vector<double> gradient(q.data().size(), 0.0);
  const double cost = objective.Evaluate(q, gradient.data());
  EXPECT_EQ(0, std::memcmp(&cost, &expected_cost, sizeof(double)));
  EXPECT_TRUE(SameBits(gradient, expected));
}

// An objective that raises the stop flag in its `trigger`-th evaluation,
// just before delegating it: the delegate sees the flag set at its start.
class RaisesFlag : public ObjectiveTerm {
 public:
  RaisesFlag(const InformationObjective* inner, std::atomic<bool>* flag,
             int trigger)
      : inner_(inner), flag_(flag), trigger_(trigger) {}
  std::string name() const override { return "raises_flag"; }
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& options) const override {
    if (++calls_ == trigger_) flag_->store(true);
    cancel_seen_ = cancel_seen_ || options.cancel == flag_;
    return inner_->Evaluate(q, gradient, options);
  }
  void AddCurvature(const Trajectory& q, double* blocks,
                    const EvaluateOptions& options) const override {
    inner_->AddCurvature(q, blocks, options);
  }
  bool cancel_seen() const { return cancel_seen_; }

 private:
  const InformationObjective* inner_;
  std::atomic<bool>* flag_;
  int trigger_;
  mutable int calls_ = 0;
  mutable bool cancel_seen_ = false;
};

TEST_P(CancelTest, AFlagRaisedDuringAnEvaluationEndsTheSolveWithAFullPlan) {
  const InformationObjective information(Options(GetParam()));
  std::atomic<bool> flag{false};
  Problem problem(2, 30, 0.5);
  problem.AddAgent(
      {"a", Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(5, 5), std::nullopt});
  problem.AddAgent(
      {"b", Eigen::Vector2d(5.5, 0.5), Eigen::Vector2d(1, 5), std::nullopt});
  auto term = std::make_unique<RaisesFlag>(&information, &flag, 6);
  const RaisesFlag* raises = term.get();
  problem.AddObjectiveTerm(std::move(term));
  SolverOptions options;
  options.stop_flag = &flag;
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  EXPECT_TRUE(flag.load());
  EXPECT_TRUE(raises->cancel_seen());
  EXPECT_EQ(summary.status, SolverStatus::kUserStop);
  for (const double v : q.data()) ASSERT_TRUE(std::isfinite(v));
  EXPECT_TRUE(std::isfinite(Verify(problem, q).worst));
  // The summary's final objective is a complete evaluation at the plan.
  const double at_plan = information.Evaluate(q, nullptr);
  EXPECT_EQ(0, std::memcmp(&summary.final_objective, &at_plan, sizeof(double)));
}

INSTANTIATE_TEST_SUITE_P(Fusions, CancelTest,
                         ::testing::Values(Fusion::kPerAgent, Fusion::kJoint),
                         [](const auto& info) {
                           return std::string(info.param == Fusion::kJoint
                                                  ? "joint"
                                                  : "per_agent");
                         });

}  // namespace
}  // namespace vigil
