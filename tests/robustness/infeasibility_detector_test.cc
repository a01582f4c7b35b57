// The infeasibility detector on synthetic dual sequences: duals that grow
// in a direction the variables cannot answer (two constraints pulling one
// position apart) are a certificate; the same growth held by nothing else
// (it would pull against the objective) is not.  The verdict must not
// depend on the length unit, on translation or on rho's magnitude.
#include "solver/infeasibility_detector.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/reachability.h"
#include "solver/stacked_jacobian.h"
#include "solver/state_carry.h"
#include "solver/variable_layout.h"
#include "vigil/vigil.h"

namespace vigil::internal {
namespace {

constexpr int kWindow = 10;

// One agent, one free position q_1 between a fixed start and goal, kept in
// "left" (x <= 1) and in "right" (x >= 2): the two bounds pull q_1 apart.
struct TwoBounds {
  Problem problem;
  Trajectory q;
  std::unique_ptr<VariableLayout> layout;
  std::unique_ptr<StackedJacobian> jacobian;
  Reachability reachability;
  std::unique_ptr<AdmmConstraints> rows;
  StackedValues values;

  TwoBounds(double scale, double offset) : problem(2, 2, 10.0 * scale) {
    const Eigen::Vector2d o(offset, offset);
    Agent agent;
    agent.name = "a";
    agent.start = o;
    agent.goal = Eigen::VectorXd(o + Eigen::Vector2d(3 * scale, 0));
    problem.AddAgent(agent);
    problem.AddBounds("left", o + scale * Eigen::Vector2d(-9, -9),
                      o + scale * Eigen::Vector2d(1, 9));
    problem.AddBounds("right", o + scale * Eigen::Vector2d(2, -9),
                      o + scale * Eigen::Vector2d(9, 9));
    q = problem.StraightLine();
    layout = std::make_unique<VariableLayout>(problem);
    std::vector<const StencilFunction*> functions = {
        &problem.constraint(0), &problem.constraint(1), &problem.constraint(2)};
    jacobian = std::make_unique<StackedJacobian>(functions, *layout, 1);
    rows = std::make_unique<AdmmConstraints>(problem, *jacobian, reachability);
    jacobian->Evaluate(q, true, &values);
    std::vector<double> w;
    rows->Transform(&values, true, &w);
  }
  int Index(const std::string& name) const {
    for (int c = 0; c < problem.num_constraints(); ++c) {
      if (problem.constraint(c).name() == name) return c;
    }
    return -1;
  }
};

// Feeds `iterations` iterations in which the unscaled dual of constraint c
// grows by rho * growth[c] (metres, every row alike) per iteration at a
// fixed rho; returns the iterations that ended in a verdict (only the
// first when stop_at_verdict).
std::vector<int> Feed(TwoBounds& s, const std::vector<double>& growth,
                      double rho_value, int iterations,
                      InfeasibilityDetector* detector, bool stop_at_verdict) {
  const AdmmConstraints& rows = *s.rows;
  std::vector<double> u(rows.num_rows(), 0.0);
  const std::vector<double> rho(rows.num_constraints(), rho_value);
  detector->Reset(rows, u, rho);
  std::vector<int> verdicts;
  for (int k = 1; k <= iterations; ++k) {
    for (int c = 0; c < rows.num_constraints(); ++c) {
      for (int r = rows.row_begin(c); r < rows.row_end(c); ++r) {
        u[r] += growth[c];
      }
    }
    if (detector->Record(rows, s.values, s.layout->num_variables(), u, rho)) {
      verdicts.push_back(k);
      if (stop_at_verdict) break;
    }
  }
  return verdicts;
}

// `windows` windows of Feed; the iteration of the verdict (0: none).
int FeedGrowth(TwoBounds& s, const std::vector<double>& growth,
               double rho_value, int windows, InfeasibilityDetector* detector) {
  const std::vector<int> verdicts =
      Feed(s, growth, rho_value, windows * kWindow, detector, true);
  return verdicts.empty() ? 0 : verdicts.front();
}

std::vector<double> Growth(const TwoBounds& s, double left, double right) {
  std::vector<double> g(s.problem.num_constraints(), 0.0);
  g[s.Index("left")] = left;
  g[s.Index("right")] = right;
  return g;
}

InfeasibilityDetector MakeDetector(double threshold) {
  return InfeasibilityDetector(kWindow, threshold, /*adaptive_rho=*/false, 1e8);
}

TEST(InfeasibilityDetector, OpposedGrowthIsACertificate) {
  TwoBounds s(1.0, 0.0);
  InfeasibilityDetector detector = MakeDetector(1e-2);
  // Equal and opposite: left pushes q_1 to x <= 1, right to x >= 2.
  const int at = FeedGrowth(s, Growth(s, 0.5, -0.5), 10.0, 5, &detector);
  // Window 1 is not judged; in window 2 the growth is persistent and the
  // same in both halves (settled): the verdict.
  EXPECT_EQ(at, 2 * kWindow);
  EXPECT_LT(detector.stationarity(), 1e-9);
  const std::vector<int>& fault = detector.at_fault();
  EXPECT_EQ(fault, (std::vector<int>{s.Index("left"), s.Index("right")}));
}

TEST(InfeasibilityDetector, GrowthThatNothingCancelsIsNoCertificate) {
  TwoBounds s(1.0, 0.0);
  InfeasibilityDetector detector = MakeDetector(1e-2);
  EXPECT_EQ(FeedGrowth(s, Growth(s, 0.5, 0.0), 10.0, 8, &detector), 0);
  EXPECT_GT(detector.stationarity(), 0.3);
}

TEST(InfeasibilityDetector, ResidualBelowTheThresholdIsNotJudged) {
  TwoBounds s(1.0, 0.0);
  InfeasibilityDetector detector = MakeDetector(100.0);
  EXPECT_EQ(FeedGrowth(s, Growth(s, 0.5, -0.5), 10.0, 8, &detector), 0);
}

// The same sequences in micrometres, kilometres and 1e6 m from the origin,
// with rho in the matching unit (1 / length^2): the same verdicts.
TEST(InfeasibilityDetector, VerdictDoesNotDependOnUnitOrTranslation) {
  for (const auto& [scale, offset] :
       {std::pair{1e-6, 0.0}, std::pair{1e3, 0.0}, std::pair{1.0, 1e6}}) {
    TwoBounds s(scale, offset);
    const double rho = 10.0 / (scale * scale);
    InfeasibilityDetector opposed = MakeDetector(1e-2 * scale);
    EXPECT_EQ(
        FeedGrowth(s, Growth(s, 0.5 * scale, -0.5 * scale), rho, 5, &opposed),
        2 * kWindow)
        << scale << " " << offset;
    InfeasibilityDetector alone = MakeDetector(1e-2 * scale);
    EXPECT_EQ(FeedGrowth(s, Growth(s, 0.5 * scale, 0.0), rho, 8, &alone), 0)
        << scale << " " << offset;
  }
}

// A residual that decays (a converging feasible problem) or jumps is not
// persistent, whatever the pulls.
TEST(InfeasibilityDetector, DecayingGrowthIsNotPersistent) {
  TwoBounds s(1.0, 0.0);
  InfeasibilityDetector detector = MakeDetector(1e-3);
  const AdmmConstraints& rows = *s.rows;
  std::vector<double> u(rows.num_rows(), 0.0);
  std::vector<double> rho(rows.num_constraints(), 1.0);
  detector.Reset(rows, u, rho);
  double step = 0.5;
  bool verdict = false;
  for (int k = 1; k <= 8 * kWindow; ++k) {
    if (k % kWindow == 1) step *= 0.3;  // the residual shrinks per window
    for (int c = 0; c < rows.num_constraints(); ++c) {
      const double sign = c == s.Index("left") ? 1.0 : -1.0;
      if (c != s.Index("left") && c != s.Index("right")) continue;
      for (int r = rows.row_begin(c); r < rows.row_end(c); ++r) {
        u[r] += sign * step;
      }
    }
    verdict |=
        detector.Record(rows, s.values, s.layout->num_variables(), u, rho);
  }
  EXPECT_FALSE(verdict);
}

// Without the evaluation (the old call) a verdict needs a fixed point: with
// adaptive rho, every persistent constraint at max_rho and unchanged.
TEST(InfeasibilityDetector, WithoutTheEvaluationOnlyAFixedPointAtMaxRho) {
  TwoBounds s(1.0, 0.0);
  const AdmmConstraints& rows = *s.rows;
  for (const double rho_value : {1e8, 1e3}) {
    InfeasibilityDetector detector(kWindow, 1e-2, /*adaptive_rho=*/true, 1e8);
    std::vector<double> u(rows.num_rows(), 0.0);
    std::vector<double> rho(rows.num_constraints(), rho_value);
    detector.Reset(rows, u, rho);
    int at = 0;
    for (int k = 1; k <= 6 * kWindow && at == 0; ++k) {
      for (int r = rows.row_begin(s.Index("left"));
           r < rows.row_end(s.Index("left")); ++r) {
        u[r] += 0.5;
      }
      if (detector.Record(rows, u, rho, 0.0, 0.0)) at = k;
    }
    // At 1e3 the rho rule could still raise the penalty: no verdict.
    EXPECT_EQ(at, rho_value >= 1e8 ? 3 * kWindow : 0) << rho_value;
  }
}

// Save and Restore visit one list of fields: a detector restored from a
// state saved mid-window (after a verdict, so that every carried quantity
// differs from a new detector's) equals the one saved, settings aside.
TEST(InfeasibilityDetector, RestoredEqualsSaved) {
  TwoBounds s(1.0, 0.0);
  InfeasibilityDetector saved = MakeDetector(1e-2);
  const std::vector<int> verdicts =
      Feed(s, Growth(s, 0.5, -0.5), 10.0, 2 * kWindow + kWindow / 2 + 1, &saved,
           /*stop_at_verdict=*/false);
  ASSERT_EQ(verdicts.size(), 1u);
  ASSERT_FALSE(saved.at_fault().empty());

  Carry carry;
  saved.Save(CarryWriter(&carry, "detector/"));
  // max_rho is carried: the restored one takes the saved detector's.
  InfeasibilityDetector restored(kWindow, 1e-2, false, /*max_rho=*/1.0);
  ASSERT_FALSE(restored == saved);
  ASSERT_TRUE(restored.Restore(CarryReader(carry, "detector/")));
  EXPECT_TRUE(restored == saved);
  Carry again;
  restored.Save(CarryWriter(&again, "detector/"));
  EXPECT_EQ(again, carry);

  // A missing field: nothing restored.
  for (const auto& [name, values] : carry) {
    Carry lacking = carry;
    lacking.erase(name);
    InfeasibilityDetector fresh = MakeDetector(1e-2);
    EXPECT_FALSE(fresh.Restore(CarryReader(lacking, "detector/"))) << name;
    EXPECT_TRUE(fresh == MakeDetector(1e-2)) << name;
  }
}

}  // namespace
}  // namespace vigil::internal
