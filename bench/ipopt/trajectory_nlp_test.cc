// The smooth formulation handed to IPOPT: derivatives against central
// differences, bounds, the reference trajectory's feasibility, and a small
// solve whose result the verifier accepts.
#include "trajectory_nlp.h"

#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "peer_setup.h"
#include "vigil/constraints.h"
#include "vigil/generator.h"
#include "vigil/scenario.h"
#include "vigil/verifier.h"

namespace vigil::bench {
namespace {

class TrajectoryNlpTest : public ::testing::Test {
 protected:
  TrajectoryNlpTest()
      : generated_(GenerateScenario(PeerGeneratorOptions(3, 40))),
        scenario_(ParseScenario(generated_.yaml, "generated.yaml")),
        nlp_(new TrajectoryNlp(scenario_.problem, generated_.reference, 0.0,
                               kPeerFeasibility)),
        owner_(nlp_) {
    Ipopt::TNLP::IndexStyleEnum style;
    nlp_->get_nlp_info(n_, m_, nnz_, nnz_h_, style);
    x_.resize(n_);
    nlp_->get_starting_point(n_, true, x_.data(), false, nullptr, nullptr, m_,
                             false, nullptr);
  }

  // The start moved by up to `size` per coordinate (fixed seed).
  std::vector<double> Perturbed(double size) const {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-size, size);
    std::vector<double> x = x_;
    for (double& v : x) v += u(rng);
    return x;
  }

  double F(const std::vector<double>& x) {
    double f = 0.0;
    nlp_->eval_f(n_, x.data(), true, f);
    return f;
  }
  std::vector<double> G(const std::vector<double>& x) {
    std::vector<double> g(m_);
    nlp_->eval_g(n_, x.data(), true, m_, g.data());
    return g;
  }

  GeneratedScenario generated_;
  Scenario scenario_;
  TrajectoryNlp* nlp_;
  Ipopt::SmartPtr<Ipopt::TNLP> owner_;
  Ipopt::Index n_ = 0, m_ = 0, nnz_ = 0, nnz_h_ = 0;
  std::vector<double> x_;
};

TEST_F(TrajectoryNlpTest, SizesFollowTheProblem) {
  const Problem& p = scenario_.problem;
  EXPECT_EQ(n_, p.num_variables());
  int meetings = 0;
  for (int i = 0; i < p.num_constraints(); ++i) {
    meetings +=
        dynamic_cast<const MeetingConstraint*>(&p.constraint(i)) != nullptr;
  }
  ASSERT_GT(meetings, 0);
  // Travel rows: T per agent; meeting rows: one each (middle step, free).
  EXPECT_EQ(m_, p.num_agents() * p.horizon() + meetings);
  EXPECT_EQ(nnz_h_, 0);
}

TEST_F(TrajectoryNlpTest, GradientMatchesCentralDifferences) {
  std::vector<double> x = Perturbed(0.2);
  std::vector<double> grad(n_);
  nlp_->eval_grad_f(n_, x.data(), true, grad.data());
  const double h = 1e-6;
  for (Ipopt::Index k = 0; k < n_; ++k) {
    std::vector<double> plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const double fd = (F(plus) - F(minus)) / (2 * h);
    EXPECT_NEAR(grad[k], fd, 1e-6 * (1.0 + std::abs(fd))) << "variable " << k;
  }
}

TEST_F(TrajectoryNlpTest, JacobianMatchesCentralDifferences) {
  std::vector<Ipopt::Index> rows(nnz_), cols(nnz_);
  nlp_->eval_jac_g(n_, nullptr, false, m_, nnz_, rows.data(), cols.data(),
                   nullptr);
  const std::vector<double> x = Perturbed(0.2);
  std::vector<double> values(nnz_);
  nlp_->eval_jac_g(n_, x.data(), true, m_, nnz_, nullptr, nullptr,
                   values.data());
  std::vector<double> dense(static_cast<size_t>(n_) * m_, 0.0);
  for (Ipopt::Index e = 0; e < nnz_; ++e) {
    dense[static_cast<size_t>(rows[e]) * n_ + cols[e]] += values[e];
  }
  const double h = 1e-6;
  for (Ipopt::Index k = 0; k < n_; ++k) {
    std::vector<double> plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const std::vector<double> gp = G(plus), gm = G(minus);
    for (Ipopt::Index i = 0; i < m_; ++i) {
      EXPECT_NEAR(dense[static_cast<size_t>(i) * n_ + k],
                  (gp[i] - gm[i]) / (2 * h), 1e-6)
          << "row " << i << " variable " << k;
    }
  }
}

TEST_F(TrajectoryNlpTest, BoundsAreTheKeepInBoxAndSquaredRadii) {
  std::vector<double> xl(n_), xu(n_), gl(m_), gu(m_);
  nlp_->get_bounds_info(n_, xl.data(), xu.data(), m_, gl.data(), gu.data());
  const BoundsConstraint* box = nullptr;
  for (int i = 0; i < scenario_.problem.num_constraints(); ++i) {
    box = box ? box
              : dynamic_cast<const BoundsConstraint*>(
                    &scenario_.problem.constraint(i));
  }
  ASSERT_NE(box, nullptr);
  for (Ipopt::Index k = 0; k < n_; ++k) {
    EXPECT_EQ(xl[k], box->min()[k % 2]);
    EXPECT_EQ(xu[k], box->max()[k % 2]);
  }
  const double v = scenario_.problem.default_max_step();
  for (Ipopt::Index i = 0; i < m_; ++i) {
    EXPECT_LE(gl[i], -1e19);
    EXPECT_TRUE(gu[i] == v * v || gu[i] == 0.5 * 0.5) << "row " << i;
  }
}

TEST_F(TrajectoryNlpTest, ReferenceSatisfiesThePinnedFormulation) {
  // The generator's reference meets at each window's middle step.
  EXPECT_LE(nlp_->Violation(generated_.reference), 1e-9);
  Trajectory moved = generated_.reference;
  const int step = scenario_.problem.horizon() / 2;
  moved.at(0, step)[0] += 10.0;  // breaks both travel rows around it
  EXPECT_GT(nlp_->Violation(moved), 1.0);
}

TEST_F(TrajectoryNlpTest, GuidePinsEachMeetingWhereItsAgentsAreClosest) {
  const Problem& problem = scenario_.problem;
  const MeetingConstraint* meeting = nullptr;
  int row = problem.num_agents() * problem.horizon();  // travel rows first
  for (int i = 0; i < problem.num_constraints() && meeting == nullptr; ++i) {
    meeting = dynamic_cast<const MeetingConstraint*>(&problem.constraint(i));
  }
  ASSERT_NE(meeting, nullptr);
  const int a = meeting->agent_a(), b = meeting->agent_b();
  const StepWindow w = meeting->window();
  const int target = w.first;  // not the middle
  ASSERT_NE(target, (w.first + w.last) / 2);
  // Guide: b is |j - target| + 1 from a at step j; probe: b is j from a.
  Trajectory guide = generated_.reference, probe = generated_.reference;
  for (int j = w.first; j <= w.last; ++j) {
    guide.at(b, j)[0] = guide.at(a, j)[0] + std::abs(j - target) + 1.0;
    guide.at(b, j)[1] = guide.at(a, j)[1];
    probe.at(b, j)[0] = probe.at(a, j)[0] + j;
    probe.at(b, j)[1] = probe.at(a, j)[1];
  }
  for (const Trajectory* g : {static_cast<const Trajectory*>(nullptr),
                              static_cast<const Trajectory*>(&guide)}) {
    auto* nlp = new TrajectoryNlp(problem, probe, 0.0, kPeerFeasibility, g);
    Ipopt::SmartPtr<Ipopt::TNLP> owner = nlp;
    std::vector<double> x(n_), values(m_);
    nlp->get_starting_point(n_, true, x.data(), false, nullptr, nullptr, m_,
                            false, nullptr);
    nlp->eval_g(n_, x.data(), true, m_, values.data());
    const int step = g == nullptr ? (w.first + w.last) / 2 : target;
    EXPECT_NEAR(values[row], step * step, 1e-9) << (g ? "guided" : "middle");
  }
}

TEST_F(TrajectoryNlpTest, IpoptSolveIsFeasibleAndMatchesTheFirstGoodIterate) {
  const Problem& problem = scenario_.problem;
  const Trajectory start = problem.StraightLine();
  // Target: the straight line's cost (feasible, so IPOPT must beat it).
  const double target = Cost(problem, start);
  auto* nlp = new TrajectoryNlp(problem, start, target, kPeerFeasibility);
  Ipopt::SmartPtr<Ipopt::TNLP> owner = nlp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  SetPeerIpoptOptions(nlp->smallest_radius(), 60.0, GetRawPtr(app->Options()));
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  nlp->StartClock();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(owner);
  EXPECT_TRUE(status == Ipopt::Solve_Succeeded ||
              status == Ipopt::Solved_To_Acceptable_Level)
      << status;
  EXPECT_LE(Verify(problem, nlp->solution()).worst, kPeerFeasibility);
  EXPECT_LT(nlp->final_objective(), target);
  EXPECT_NEAR(nlp->final_objective(), Cost(problem, nlp->solution()), 1e-9);

  ASSERT_TRUE(nlp->first_match().has_value());
  const IpoptIterate& match = *nlp->first_match();
  EXPECT_LE(match.objective, target);
  EXPECT_LE(match.violation, kPeerFeasibility);
  for (const IpoptIterate& it : nlp->history()) {
    if (it.iteration == match.iteration) break;
    EXPECT_FALSE(it.objective <= target && it.violation <= kPeerFeasibility)
        << "iteration " << it.iteration << " matched earlier";
  }
  EXPECT_LE(match.time.wall, nlp->history().back().time.wall);
}

}  // namespace
}  // namespace vigil::bench
