// AutoDiffObjectiveTerm: a user term (sum of squared step lengths) against
// its closed form and central differences.
#include "vigil/autodiff_objective.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "information_reference.h"

namespace vigil {
namespace {

// r = x1 - x0 for two consecutive positions of one agent.
struct StepResidual {
  template <typename T>
  void operator()(const T* x, T* r) const {
    for (int d = 0; d < 3; ++d) r[d] = x[3 + d] - x[d];
  }
};

using StepTerm = AutoDiffObjectiveTerm<StepResidual, 3, 2, 3>;

std::unique_ptr<StepTerm> MakeTerm(const Trajectory& q, double weight) {
  auto term = std::make_unique<StepTerm>("step_length", StepResidual{}, weight);
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int t = 0; t < q.horizon(); ++t) {
      term->AddStencil({PositionRef{a, t}, PositionRef{a, t + 1}});
    }
  }
  return term;
}

Trajectory RandomTrajectory(std::mt19937& rng) {
  Trajectory q(3, 7, 3);
  std::normal_distribution<double> n(0.0, 2.0);
  for (double& v : q.data()) v = n(rng);
  return q;
}

TEST(AutoDiffObjective, ValueAndGradientMatchClosedForm) {
  std::mt19937 rng(8);
  const Trajectory q = RandomTrajectory(rng);
  const double w = 0.7;
  const auto term = MakeTerm(q, w);
  double cost = 0.0;
  std::vector<double> expected(q.data().size(), 0.0);
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int t = 0; t < q.horizon(); ++t) {
      for (int d = 0; d < 3; ++d) {
        const double step = q.at(a, t + 1)[d] - q.at(a, t)[d];
        cost += 0.5 * w * step * step;
        expected[q.Offset(a, t) + d] -= w * step;
        expected[q.Offset(a, t + 1) + d] += w * step;
      }
    }
  }
  std::vector<double> gradient(q.data().size(), 0.0);
  EXPECT_NEAR(term->Evaluate(q, gradient.data()), cost, 1e-12 * cost);
  EXPECT_NEAR(term->Evaluate(q, nullptr), cost, 1e-12 * cost);
  for (size_t i = 0; i < gradient.size(); ++i) {
    EXPECT_NEAR(gradient[i], expected[i], 1e-12 * (1 + std::abs(expected[i])));
  }
}

TEST(AutoDiffObjective, GradientMatchesCentralDifferences) {
  std::mt19937 rng(9);
  const Trajectory q = RandomTrajectory(rng);
  const auto term = MakeTerm(q, 1.3);
  std::vector<double> gradient(q.data().size(), 0.0);
  term->Evaluate(q, gradient.data());
  Trajectory probe = q;
  const auto fd = testing::CentralDifferences(
      [&](const std::vector<double>& x) {
        probe.data() = x;
        return term->Evaluate(probe, nullptr);
      },
      q.data(), 1e-5);
  for (size_t i = 0; i < fd.size(); ++i) {
    EXPECT_NEAR(gradient[i], fd[i], 1e-6 * (1 + std::abs(fd[i])));
  }
}

// The least-squares structure the solver uses: residuals scaled by
// sqrt(weight), so 1/2 |r|^2 is the cost, with the Jacobian of r.
TEST(AutoDiffObjective, ExposesScaledResiduals) {
  std::mt19937 rng(10);
  const Trajectory q = RandomTrajectory(rng);
  const double w = 2.5;
  const auto term = MakeTerm(q, w);
  const StencilFunction* r = term->residuals();
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->num_terms(), q.num_agents() * q.horizon());
  EXPECT_EQ(r->num_rows(), 3 * r->num_terms());
  double half_sum = 0.0;
  for (int t = 0; t < r->num_terms(); ++t) {
    const auto stencil = r->term_stencil(t);
    double x[6], d[3], jac[18];
    for (int s = 0; s < 2; ++s) {
      for (int c = 0; c < 3; ++c)
        x[3 * s + c] = q.at(stencil[s].agent, stencil[s].step)[c];
    }
    r->EvaluateTerm(t, x, d, jac);
    for (int i = 0; i < 3; ++i) {
      half_sum += 0.5 * d[i] * d[i];
      for (int k = 0; k < 6; ++k) {
        const double expected = std::sqrt(w) * ((k == 3 + i) - (k == i));
        EXPECT_DOUBLE_EQ(jac[i * 6 + k], expected);
      }
    }
  }
  EXPECT_NEAR(half_sum, term->Evaluate(q, nullptr), 1e-12 * half_sum);
}

}  // namespace
}  // namespace vigil
