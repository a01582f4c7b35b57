// The separation constraint's broad phase finds every (pair, segment) that a
// brute-force scan finds within the activation radius, never twice.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

#include "constraint_test_util.h"
#include "support/broad_phase_test_util.h"
#include "vigil/constraints.h"
#include "vigil/trajectory.h"

namespace vigil {
namespace {

using testing::RandomWalks;
using Key = std::tuple<int, int, int>;  // agent a < agent b, segment

std::set<Key> BruteForce(const Trajectory& q, double radius) {
  std::set<Key> keys;
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int b = a + 1; b < q.num_agents(); ++b) {
      for (int j = 0; j < q.horizon(); ++j) {
        const double d0 = (q.position(a, j) - q.position(b, j)).norm();
        const double d1 = (q.position(a, j + 1) - q.position(b, j + 1)).norm();
        if (std::min(d0, d1) <= radius) keys.insert({a, b, j});
      }
    }
  }
  return keys;
}

// Terms as keys; fails on a malformed stencil or a duplicate.
std::set<Key> TermKeys(const SeparationConstraint& c) {
  std::set<Key> keys;
  for (int t = 0; t < c.num_terms(); ++t) {
    const auto s = c.term_stencil(t);
    EXPECT_EQ(s.size(), 4u);
    EXPECT_LT(s[0].agent, s[2].agent);
    EXPECT_EQ(s[0].agent, s[1].agent);
    EXPECT_EQ(s[2].agent, s[3].agent);
    EXPECT_EQ(s[1].step, s[0].step + 1);
    EXPECT_EQ(s[2].step, s[0].step);
    EXPECT_EQ(s[3].step, s[0].step + 1);
    EXPECT_EQ(c.term_rows(t), 1);
    EXPECT_TRUE(keys.insert({s[0].agent, s[2].agent, s[0].step}).second)
        << "duplicate term " << t;
  }
  return keys;
}

class BroadPhaseTest : public ::testing::TestWithParam<int> {};

TEST_P(BroadPhaseTest, FindsExactlyTheBruteForcePairs) {
  const int dim = GetParam();
  const int agents = 60, horizon = 12;
  const std::vector<double> steps(agents, 0.3);
  SeparationConstraint c("sep", dim, 0.5, agents, horizon, steps);
  EXPECT_EQ(c.num_terms(), 0);  // the constructor adds none
  EXPECT_DOUBLE_EQ(c.activation_radius(), 0.5 + 2 * 0.3);
  const Trajectory q = RandomWalks(agents, horizon, dim, 4.0, 0.3, 21);
  const std::set<Key> expected = BruteForce(q, c.activation_radius());
  ASSERT_GT(expected.size(), 10u);  // the scene has close pairs
  EXPECT_TRUE(c.UpdateTerms(q));
  EXPECT_EQ(TermKeys(c), expected);
  // Same trajectory: nothing new.
  EXPECT_FALSE(c.UpdateTerms(q));
  EXPECT_EQ(c.num_terms(), static_cast<int>(expected.size()));
}

TEST_P(BroadPhaseTest, AppendsAsAgentsMoveWithoutDuplicates) {
  const int dim = GetParam();
  const int agents = 40, horizon = 8;
  const std::vector<double> steps(agents, 0.25);
  SeparationConstraint c("sep", dim, 0.4, agents, horizon, steps);
  const Trajectory q1 = RandomWalks(agents, horizon, dim, 3.0, 0.25, 1);
  const Trajectory q2 = RandomWalks(agents, horizon, dim, 3.0, 0.25, 2);
  c.UpdateTerms(q1);
  std::vector<PositionRef> before;
  for (int t = 0; t < c.num_terms(); ++t) {
    for (const auto& p : c.term_stencil(t)) before.push_back(p);
  }
  EXPECT_TRUE(c.UpdateTerms(q2));
  // Old terms keep their place (append only).
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(c.term_stencil(static_cast<int>(i / 4))[i % 4], before[i]);
  }
  std::set<Key> expected = BruteForce(q1, c.activation_radius());
  const std::set<Key> more = BruteForce(q2, c.activation_radius());
  expected.insert(more.begin(), more.end());
  EXPECT_EQ(TermKeys(c), expected);
}

TEST_P(BroadPhaseTest, OrderIsDeterministic) {
  const int dim = GetParam();
  const std::vector<double> steps(30, 0.3);
  SeparationConstraint c1("a", dim, 0.5, 30, 6, steps);
  SeparationConstraint c2("b", dim, 0.5, 30, 6, steps);
  const Trajectory q = RandomWalks(30, 6, dim, 2.0, 0.3, 8);
  c1.UpdateTerms(q);
  c2.UpdateTerms(q);
  ASSERT_EQ(c1.num_terms(), c2.num_terms());
  for (int t = 0; t < c1.num_terms(); ++t) {
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(c1.term_stencil(t)[k], c2.term_stencil(t)[k]);
    }
  }
}

TEST_P(BroadPhaseTest, SpreadAgentsGetNoTerms) {
  const int dim = GetParam();
  const int agents = 50, horizon = 5;
  Trajectory q(agents, horizon, dim);
  for (int a = 0; a < agents; ++a) {
    for (int j = 0; j <= horizon; ++j) q.at(a, j)[0] = 10.0 * a + 0.1 * j;
  }
  SeparationConstraint c("sep", dim, 1.0, agents, horizon,
                         std::vector<double>(agents, 0.5));
  EXPECT_FALSE(c.UpdateTerms(q));
  EXPECT_EQ(c.num_terms(), 0);
}

// The term value: the least distance while both agents move linearly.
TEST_P(BroadPhaseTest, ValueIsMinimumDistanceOverTheStep) {
  const int dim = GetParam();
  SeparationConstraint c("sep", dim, 0.5, 2, 1, {1.0, 1.0});
  ASSERT_TRUE(c.UpdateTerms(Trajectory(2, 1, dim)));
  std::mt19937 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<double> x = testing::RandomVector(rng, 4 * dim, -2, 2);
    double d = 0.0;
    c.EvaluateTerm(0, x.data(), &d, nullptr);
    double sampled = INFINITY;
    for (int i = 0; i <= 10000; ++i) {
      const double s = i / 10000.0;
      double r2 = 0.0;
      for (int k = 0; k < dim; ++k) {
        const double pa = (1 - s) * x[k] + s * x[dim + k];
        const double pb = (1 - s) * x[2 * dim + k] + s * x[3 * dim + k];
        r2 += (pa - pb) * (pa - pb);
      }
      sampled = std::min(sampled, std::sqrt(r2));
    }
    EXPECT_LE(d, sampled + 1e-12);
    EXPECT_GE(d, sampled - 1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, BroadPhaseTest, ::testing::Values(2, 3),
                         [](const auto& info) {
                           return std::to_string(info.param) + "d";
                         });

}  // namespace
}  // namespace vigil
