// The information objective reuses its buffers: after the first evaluations
// of a problem, Evaluate / AddCurvature / Statistics allocate nothing, a
// reused workspace gives the same bits as a fresh objective, and concurrent
// callers (each borrowing a workspace) agree with serial ones.  Heap
// allocations are counted by tests/support/heap_counter.cc.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>
#include <thread>

#include "support/heap_counter.h"
#include "vigil/information_objective.h"
#include "vigil/trajectory.h"

using vigil::test_support::allocations;
using vigil::test_support::counting;

namespace vigil {
namespace {

struct Case {
  Fusion fusion;
  bool range;
  int dim;
};

InformationOptions Options(const Case& c) {
  InformationOptions o;
  o.fusion = c.fusion;
  if (c.range) o.sensor_range = 1.5;
  o.grid = MapGrid{Eigen::VectorXd::Zero(c.dim),
                   Eigen::VectorXd::Constant(c.dim, 6.0), 0.5};
  return o;
}

Trajectory RandomTrajectory(int dim, unsigned seed) {
  Trajectory q(4, 30, dim);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 6.0);
  for (double& v : q.data()) v = u(rng);
  return q;
}

struct Outputs {
  double cost = 0.0;
  std::vector<double> gradient, blocks;
  InformationStatistics statistics;
};

// Evaluates into the caller's buffers, so that only the objective can
// allocate.
void EvaluateAll(const InformationObjective& objective, const Trajectory& q,
                 int threads, Outputs* out) {
  EvaluateOptions eo;
  eo.num_threads = threads;
  std::fill(out->gradient.begin(), out->gradient.end(), 0.0);
  std::fill(out->blocks.begin(), out->blocks.end(), 0.0);
  out->cost = objective.Evaluate(q, out->gradient.data(), eo);
  objective.AddCurvature(q, out->blocks.data(), eo);
  out->statistics = objective.Statistics(q, eo);
}

Outputs Sized(const Trajectory& q) {
  Outputs out;
  out.gradient.assign(q.data().size(), 0.0);
  out.blocks.assign(q.data().size() * q.dimension(), 0.0);
  return out;
}

bool SameBits(const Outputs& a, const Outputs& b) {
  auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() &&
           std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
  };
  return std::memcmp(&a.cost, &b.cost, sizeof(double)) == 0 &&
         same(a.gradient, b.gradient) && same(a.blocks, b.blocks) &&
         std::memcmp(&a.statistics.softmin, &b.statistics.softmin,
                     sizeof(double)) == 0;
}

class InformationWorkspaceTest : public ::testing::TestWithParam<Case> {};

TEST_P(InformationWorkspaceTest, RepeatedEvaluationsDoNotAllocate) {
  const Case c = GetParam();
  const InformationObjective objective(Options(c));
  const Trajectory q1 = RandomTrajectory(c.dim, 1);
  const Trajectory q2 = RandomTrajectory(c.dim, 2);
  Outputs out = Sized(q1);
  EvaluateAll(objective, q1, 1, &out);  // first evaluations size the buffers
  EvaluateAll(objective, q2, 1, &out);
  allocations = 0;
  counting = true;
  for (int repeat = 0; repeat < 3; ++repeat) {
    EvaluateAll(objective, q1, 1, &out);
    EvaluateAll(objective, q2, 1, &out);
  }
  counting = false;
  EXPECT_EQ(allocations, 0);
}

// A workspace that served other trajectories and thread counts holds stale
// values; the results must not depend on them.
TEST_P(InformationWorkspaceTest, ReusedWorkspaceGivesFreshBits) {
  const Case c = GetParam();
  const Trajectory q = RandomTrajectory(c.dim, 3);
  Outputs fresh = Sized(q);
  EvaluateAll(InformationObjective(Options(c)), q, 1, &fresh);
  const InformationObjective reused(Options(c));
  Outputs other = Sized(q), again = Sized(q);
  EvaluateAll(reused, RandomTrajectory(c.dim, 4), 3, &other);
  EvaluateAll(reused, q, 2, &again);
  EXPECT_TRUE(SameBits(fresh, again));
  EXPECT_FALSE(SameBits(fresh, other));  // the check can fail
}

// The workspace remembers the positions it last collected events for; a
// trajectory changed in place (same object, one coordinate moved) must not
// be served the old events or forward values, and the curvature right
// after the gradient at the same positions (the reuse) gives the bits of a
// fresh objective's.
TEST_P(InformationWorkspaceTest, ReuseFollowsThePositionsNotTheObject) {
  const Case c = GetParam();
  Trajectory q = RandomTrajectory(c.dim, 7);
  const InformationObjective reused(Options(c));
  Outputs before = Sized(q);
  EvaluateAll(reused, q, 1, &before);
  q.at(2, 15)[0] += 0.25;
  Outputs moved = Sized(q), fresh = Sized(q);
  EvaluateAll(reused, q, 1, &moved);
  EvaluateAll(InformationObjective(Options(c)), q, 1, &fresh);
  EXPECT_TRUE(SameBits(fresh, moved));
  EXPECT_FALSE(SameBits(before, moved));  // the move changes the results

  std::vector<double> alone(q.data().size() * q.dimension(), 0.0);
  InformationObjective(Options(c)).AddCurvature(q, alone.data());
  std::vector<double> gradient(q.data().size(), 0.0);
  std::vector<double> after(alone.size(), 0.0);
  reused.Evaluate(q, gradient.data());
  reused.AddCurvature(q, after.data());
  EXPECT_EQ(0, std::memcmp(alone.data(), after.data(),
                           alone.size() * sizeof(double)));
}

TEST_P(InformationWorkspaceTest, ConcurrentCallersMatchSerial) {
  const Case c = GetParam();
  const InformationObjective objective(Options(c));
  const Trajectory q1 = RandomTrajectory(c.dim, 5);
  const Trajectory q2 = RandomTrajectory(c.dim, 6);
  Outputs serial1 = Sized(q1), serial2 = Sized(q2);
  EvaluateAll(objective, q1, 1, &serial1);
  EvaluateAll(objective, q2, 1, &serial2);
  for (int round = 0; round < 5; ++round) {
    Outputs par1 = Sized(q1), par2 = Sized(q2);
    std::thread t1([&] { EvaluateAll(objective, q1, 1, &par1); });
    std::thread t2([&] { EvaluateAll(objective, q2, 2, &par2); });
    t1.join();
    t2.join();
    EXPECT_TRUE(SameBits(serial1, par1));
    EXPECT_TRUE(SameBits(serial2, par2));
  }
}

INSTANTIATE_TEST_SUITE_P(Models, InformationWorkspaceTest,
                         ::testing::Values(Case{Fusion::kJoint, false, 2},
                                           Case{Fusion::kJoint, true, 2},
                                           Case{Fusion::kPerAgent, false, 2},
                                           Case{Fusion::kPerAgent, true, 3},
                                           Case{Fusion::kJoint, true, 3}),
                         [](const auto& info) {
                           return std::string(info.param.fusion ==
                                                      Fusion::kJoint
                                                  ? "joint"
                                                  : "per_agent") +
                                  (info.param.range ? "_range_" : "_dense_") +
                                  std::to_string(info.param.dim) + "d";
                         });

}  // namespace
}  // namespace vigil
