// Gradient of InformationObjective against central finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "information_reference.h"
#include "vigil/information_objective.h"

namespace vigil {
namespace {

using testing::CentralDifferences;
using testing::Instance;
using testing::RandomInstance;

// Norm-wise relative error of the analytic gradient against central
// differences, plus the largest component error relative to the largest
// component.
void ExpectGradientMatches(const InformationObjective& objective,
                           const Trajectory& q) {
  std::vector<double> gradient(q.data().size(), 0.0);
  objective.Evaluate(q, gradient.data());
  Trajectory probe = q;
  auto cost = [&](const std::vector<double>& x) {
    probe.data() = x;
    return objective.Evaluate(probe, nullptr);
  };
  const std::vector<double> fd = CentralDifferences(cost, q.data(), 1e-5);
  double err2 = 0.0, norm2 = 0.0, max_err = 0.0, max_g = 0.0;
  for (size_t i = 0; i < fd.size(); ++i) {
    err2 += (gradient[i] - fd[i]) * (gradient[i] - fd[i]);
    norm2 += fd[i] * fd[i];
    max_err = std::max(max_err, std::abs(gradient[i] - fd[i]));
    max_g = std::max(max_g, std::abs(fd[i]));
  }
  ASSERT_GT(norm2, 0.0) << "degenerate instance: zero gradient";
  EXPECT_LE(std::sqrt(err2 / norm2), 1e-6);
  EXPECT_LE(max_err, 1e-6 * max_g);
}

struct Case {
  int dim;
  Fusion fusion;
  bool range;
};

class InformationGradientTest : public ::testing::TestWithParam<Case> {};

TEST_P(InformationGradientTest, MatchesCentralDifferences) {
  const Case c = GetParam();
  std::mt19937 rng(1234 + 10 * c.dim + (c.range ? 1 : 0) +
                   (c.fusion == Fusion::kJoint ? 5 : 0));
  for (int trial = 0; trial < 8; ++trial) {
    Instance inst = RandomInstance(rng, c.dim, c.fusion, c.range);
    InformationObjective objective(inst.options);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    ExpectGradientMatches(objective, inst.q);
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, InformationGradientTest,
                         ::testing::Values(Case{2, Fusion::kJoint, false},
                                           Case{2, Fusion::kJoint, true},
                                           Case{2, Fusion::kPerAgent, false},
                                           Case{2, Fusion::kPerAgent, true},
                                           Case{3, Fusion::kJoint, false},
                                           Case{3, Fusion::kJoint, true},
                                           Case{3, Fusion::kPerAgent, false},
                                           Case{3, Fusion::kPerAgent, true}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           const Case& c = info.param;
                           return std::to_string(c.dim) + "D_" +
                                  (c.fusion == Fusion::kJoint ? "joint"
                                                              : "per_agent") +
                                  (c.range ? "_range" : "_exact");
                         });

// Every measured position sits in the taper band [0.8 r, r] of the single
// location, where only the smootherstep shapes the footprint.
TEST(InformationGradient, TaperBand) {
  for (Fusion fusion : {Fusion::kJoint, Fusion::kPerAgent}) {
    InformationOptions o;
    o.locations = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(5.0, 0.0)};
    o.sensor_range = 2.0;
    o.process_noise = 0.2;
    o.fusion = fusion;
    o.measure_start = o.measure_goal = true;
    InformationObjective objective(o);
    Trajectory q(2, 4, 2);
    const double radii[] = {1.61, 1.7, 1.8, 1.9, 1.99};
    int k = 0;
    for (int a = 0; a < 2; ++a) {
      for (int t = 0; t <= 4; ++t, ++k) {
        const double angle = 0.7 * k, r = radii[k % 5];
        q.at(a, t)[0] = r * std::cos(angle);
        q.at(a, t)[1] = r * std::sin(angle);
      }
    }
    ExpectGradientMatches(objective, q);
  }
}

// Agents that share positions at the same step (joint fusion adds their
// information in one update).
TEST(InformationGradient, CoincidentAgents) {
  std::mt19937 rng(77);
  Instance inst = RandomInstance(rng, 2, Fusion::kJoint, true);
  Trajectory q(3, inst.q.horizon(), 2);
  for (int a = 0; a < 3; ++a) {
    for (int t = 0; t <= q.horizon(); ++t) {
      q.at(a, t)[0] = inst.q.at(0, t)[0] + 0.1 * a * (t % 2);
      q.at(a, t)[1] = inst.q.at(0, t)[1];
    }
  }
  InformationObjective objective(inst.options);
  ExpectGradientMatches(objective, q);
}

TEST(InformationGradient, AddsToExistingGradient) {
  std::mt19937 rng(5);
  Instance inst = RandomInstance(rng, 2, Fusion::kPerAgent, true);
  InformationObjective objective(inst.options);
  const auto size = static_cast<Eigen::Index>(inst.q.data().size());
  Eigen::VectorXd g0 = Eigen::VectorXd::Zero(size);
  Eigen::VectorXd g1 = Eigen::VectorXd::Constant(size, 1.5);
  objective.Evaluate(inst.q, g0.data());
  objective.Evaluate(inst.q, g1.data());
  for (Eigen::Index i = 0; i < size; ++i) EXPECT_DOUBLE_EQ(g1[i], g0[i] + 1.5);
}

TEST(InformationGradient, UnmeasuredStepsHaveZeroGradient) {
  std::mt19937 rng(9);
  Instance inst = RandomInstance(rng, 2, Fusion::kJoint, false);
  inst.options.measure_start = inst.options.measure_goal = false;
  InformationObjective objective(inst.options);
  std::vector<double> g(inst.q.data().size(), 0.0);
  objective.Evaluate(inst.q, g.data());
  for (int a = 0; a < inst.q.num_agents(); ++a) {
    for (int t : {0, inst.q.horizon()}) {
      for (int d = 0; d < 2; ++d) EXPECT_EQ(g[inst.q.Offset(a, t) + d], 0.0);
    }
    EXPECT_NE(g[inst.q.Offset(a, 1)], 0.0);
  }
}

}  // namespace
}  // namespace vigil
