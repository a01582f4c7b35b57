// The smooth formulation handed to IPOPT: derivatives against central
// differences, bounds, the reference trajectory's feasibility, and a small
// solve whose result the verifier accepts.
#include "trajectory_nlp.h"

#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "peer_setup.h"
#include "vigil/constraints.h"
#include "vigil/generator.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil::bench {
namespace {

// The sparse Jacobian at x against central differences of g, entry by
// entry (structural entries summed, absent ones zero).
void ExpectJacobianMatchesCentralDifferences(TrajectoryNlp* nlp,
                                             const std::vector<double>& x,
                                             double tolerance) {
  Ipopt::Index n, m, nnz, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp->get_nlp_info(n, m, nnz, nnz_h, style);
  std::vector<Ipopt::Index> rows(nnz), cols(nnz);
  nlp->eval_jac_g(n, nullptr, false, m, nnz, rows.data(), cols.data(), nullptr);
  std::vector<double> values(nnz);
  nlp->eval_jac_g(n, x.data(), true, m, nnz, nullptr, nullptr, values.data());
  std::vector<double> dense(static_cast<size_t>(n) * m, 0.0);
  for (Ipopt::Index e = 0; e < nnz; ++e) {
    dense[static_cast<size_t>(rows[e]) * n + cols[e]] += values[e];
  }
  auto g = [&](const std::vector<double>& at) {
    std::vector<double> out(m);
    nlp->eval_g(n, at.data(), true, m, out.data());
    return out;
  };
  const double h = 1e-6;
  for (Ipopt::Index k = 0; k < n; ++k) {
    std::vector<double> plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const std::vector<double> gp = g(plus), gm = g(minus);
    for (Ipopt::Index i = 0; i < m; ++i) {
      ASSERT_NEAR(dense[static_cast<size_t>(i) * n + k],
                  (gp[i] - gm[i]) / (2 * h), tolerance)
          << "row " << i << " variable " << k;
    }
  }
}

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
  ExpectJacobianMatchesCentralDifferences(nlp_, Perturbed(0.2), 1e-6);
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

// Every constraint kind at once, in 2-D and 3-D: two zones (one with a
// margin, one rotated), an agent's waypoint and a waypoint for any agent, a
// a waypoint of radius 0 (linear equalities), a meeting, a keep-in box and
// separation.
std::string AllKinds(int dimension) {
  const std::string z = dimension == 3 ? ", 1.5" : "";
  const std::string lo = dimension == 3 ? ", -1" : "",
                    hi = dimension == 3 ? ", 4" : "";
  return "format: vigil-scenario/1\ndimension: " + std::to_string(dimension) +
         "\nhorizon: 20\nmax_step: 1.2\nagents:\n"
         "  - {name: r1, start: [0.5, 0.5" +
         z + "], goal: [7.5, 7.5" + z +
         "]}\n"
         "  - {name: r2, start: [7.5, 0.5" +
         z + "], goal: [0.5, 7.5" + z +
         "]}\n"
         "  - {name: r3, start: [4, 0.5" +
         z +
         "]}\n"
         "map:\n  grid: {min: [0, 0" +
         (dimension == 3 ? ", 0" : "") + "], max: [8, 8" +
         (dimension == 3 ? ", 3" : "") +
         "], spacing: 2}\n"
         "  sigma: 1\n  sensor_range: 3\n"
         "obstacles:\n"
         "  - {name: block, box: {min: [3, 3" +
         lo + "], max: [5, 5" + hi +
         "]}, margin: 0.2}\n"
         "  - {name: tilted, halfspaces: [{normal: [1, 1" +
         (dimension == 3 ? ", 0" : "") + "], offset: 3}, {normal: [-1, 0" +
         (dimension == 3 ? ", 0" : "") + "], offset: -0.8}, {normal: [0, -1" +
         (dimension == 3 ? ", 0" : "") +
         "], offset: -1.2}]}\n"
         "waypoints:\n"
         "  - {name: w1, point: [1, 6" +
         z +
         "], radius: 0, window: [6, 12], agent: r1}\n"
         "  - {name: wany, point: [7, 4" +
         z +
         "], radius: 0.4}\n"
         "meetings:\n"
         "  - {name: m23, agents: [r2, r3], window: [8, 12], distance: 0.5}\n"
         "bounds: {min: [0, 0" +
         (dimension == 3 ? ", 0" : "") + "], max: [8, 8" +
         (dimension == 3 ? ", 3" : "") +
         "]}\n"
         "separation: 0.3\n";
}

class AllKindsTest : public ::testing::TestWithParam<int> {
 protected:
  AllKindsTest()
      : scenario_(ParseScenario(AllKinds(GetParam()), "all-kinds.yaml")),
        start_(scenario_.problem.StraightLine()) {}
  Scenario scenario_;
  Trajectory start_;
};

TEST_P(AllKindsTest, JacobianMatchesCentralDifferences) {
  auto* nlp = new TrajectoryNlp(scenario_.problem, start_, 0.0, 1e-6, &start_);
  Ipopt::SmartPtr<Ipopt::TNLP> owner = nlp;
  std::vector<double> x(scenario_.problem.num_variables());
  Ipopt::Index n, m, nnz, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp->get_nlp_info(n, m, nnz, nnz_h, style);
  nlp->get_starting_point(n, true, x.data(), false, nullptr, nullptr, m, false,
                          nullptr);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (double& v : x) v += u(rng);
  ExpectJacobianMatchesCentralDifferences(nlp, x, 1e-5);
}

TEST_P(AllKindsTest, ZeroRadiusWaypointIsLinearEqualities) {
  auto* nlp = new TrajectoryNlp(scenario_.problem, start_, 0.0, 1e-6, &start_);
  Ipopt::SmartPtr<Ipopt::TNLP> owner = nlp;
  Ipopt::Index n, m, nnz, nnz_h;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp->get_nlp_info(n, m, nnz, nnz_h, style);
  std::vector<double> xl(n), xu(n), gl(m), gu(m);
  nlp->get_bounds_info(n, xl.data(), xu.data(), m, gl.data(), gu.data());
  int equalities = 0;
  for (Ipopt::Index i = 0; i < m; ++i) equalities += gl[i] == gu[i];
  EXPECT_EQ(equalities, GetParam());  // one per coordinate of the waypoint
}

// Moving any free position deep inside a zone breaks the formulation: the
// zone rows cover every position, whichever form they take.
TEST_P(AllKindsTest, EveryPositionInsideAZoneViolatesTheFormulation) {
  const Problem& problem = scenario_.problem;
  TrajectoryNlp nlp(problem, start_, 0.0, 1e-6, &start_);
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 0; j <= problem.horizon(); ++j) {
      if (problem.IsFixed(a, j)) continue;
      Trajectory q = start_;
      q.at(a, j)[0] = 4.0;
      q.at(a, j)[1] = 4.0;  // the centre of `block`
      EXPECT_GT(nlp.Violation(q), 0.5) << "agent " << a << " step " << j;
    }
  }
}

// IPOPT's best feasible iterate from Vigil's plan is feasible for Vigil:
// the forms imply the constraints.
TEST_P(AllKindsTest, FeasiblePointsOfTheFormulationAreVerified) {
  Problem& problem = scenario_.problem;
  Trajectory q = start_;
  SolverOptions options = scenario_.solver;
  options.num_threads = 1;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  auto* nlp = new TrajectoryNlp(problem, q, 0.0, 0.5e-6, &q);
  Ipopt::SmartPtr<Ipopt::TNLP> owner = nlp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  SetPeerIpoptOptions(nlp->smallest_radius(), 5.0, GetRawPtr(app->Options()));
  app->Options()->SetIntegerValue("max_iter", 150);  // a feasible point, fast
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  nlp->StartClock();
  app->OptimizeTNLP(owner);
  ASSERT_TRUE(nlp->best_feasible().has_value());
  EXPECT_LE(nlp->Violation(nlp->best_feasible_point()), 0.5e-6);
  EXPECT_LE(Verify(problem, nlp->best_feasible_point()).worst, 1e-6);
  EXPECT_NEAR(nlp->best_feasible()->objective,
              Cost(problem, nlp->best_feasible_point()), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, AllKindsTest, ::testing::Values(2, 3));

}  // namespace
}  // namespace vigil::bench
