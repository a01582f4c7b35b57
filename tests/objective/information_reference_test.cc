// The event-based filter against the plain dense recursion.
#include "information_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "vigil/information_objective.h"

namespace vigil {
namespace {

using testing::Instance;
using testing::RandomInstance;
using testing::ReferenceCost;
using testing::ReferenceMap;

void ExpectMatchesReference(const Instance& inst) {
  InformationObjective objective(inst.options);
  const auto reference =
      ReferenceMap(inst.options, objective.locations(), inst.q);
  const auto fast = objective.FinalInformation(inst.q);
  ASSERT_EQ(fast.size(), reference.size());
  for (size_t l = 0; l < fast.size(); ++l) {
    EXPECT_NEAR(fast[l], reference[l], 1e-12 * std::max(1.0, reference[l]))
        << "location " << l;
  }
  const double cost = ReferenceCost(inst.options, reference);
  EXPECT_NEAR(objective.Evaluate(inst.q, nullptr), cost,
              1e-12 * std::max(1.0, std::abs(cost)));
  const InformationStatistics s = objective.Statistics(inst.q);
  EXPECT_EQ(s.min, *std::min_element(fast.begin(), fast.end()));
  EXPECT_EQ(s.max, *std::max_element(fast.begin(), fast.end()));
  EXPECT_NEAR(s.mean,
              std::accumulate(reference.begin(), reference.end(), 0.0) /
                  reference.size(),
              1e-12 * std::max(1.0, s.mean));
  EXPECT_NEAR(s.softmin, -cost / inst.options.weight,
              1e-12 * std::max(1.0, std::abs(cost)));
}

class InformationReferenceTest
    : public ::testing::TestWithParam<std::tuple<int, Fusion, bool>> {};

TEST_P(InformationReferenceTest, FastRecursionEqualsDenseRecursion) {
  const auto [dim, fusion, range] = GetParam();
  std::mt19937 rng(99 + dim + (range ? 7 : 0) +
                   (fusion == Fusion::kJoint ? 31 : 0));
  for (int trial = 0; trial < 20; ++trial) {
    Instance inst = RandomInstance(rng, dim, fusion, range);
    // Longer horizons make the closed-form decay cover long gaps.
    Trajectory q(inst.q.num_agents(), 30, dim);
    std::uniform_real_distribution<double> u(-1.0, 5.0);
    for (double& v : q.data()) v = u(rng);
    inst.q = q;
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    ExpectMatchesReference(inst);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllModes, InformationReferenceTest,
    ::testing::Combine(::testing::Values(2, 3),
                       ::testing::Values(Fusion::kJoint, Fusion::kPerAgent),
                       ::testing::Bool()),
    [](const auto& info) {
      const int dim = std::get<0>(info.param);
      const bool joint = std::get<1>(info.param) == Fusion::kJoint;
      const bool range = std::get<2>(info.param);
      return std::to_string(dim) + "D_" + (joint ? "joint" : "per_agent") +
             (range ? "_range" : "_exact");
    });

// A location visited at two steps far apart: the closed-form decay over the
// gap and the final decay to the last measured step.
TEST(InformationReference, GapsBetweenVisits) {
  for (Fusion fusion : {Fusion::kJoint, Fusion::kPerAgent}) {
    Instance inst;
    inst.options.locations = {Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 0)};
    inst.options.sensor_range = 1.0;
    inst.options.process_noise = 0.5;
    inst.options.fusion = fusion;
    inst.q = Trajectory(2, 12, 2);
    for (int a = 0; a < 2; ++a) {
      for (int t = 0; t <= 12; ++t) inst.q.at(a, t)[0] = 1.5;  // out of range
    }
    inst.q.at(0, 2)[0] = 0.2;
    inst.q.at(0, 9)[0] = 0.1;
    inst.q.at(1, 9)[0] = 0.3;  // same step as agent 0
    inst.q.at(1, 4)[0] = 2.5;
    ExpectMatchesReference(inst);
  }
}

// No measured step at all (T = 1 without start and goal): Y_T = 0.
TEST(InformationReference, NothingMeasured) {
  Instance inst;
  inst.options.grid = MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2), 1};
  inst.q = Trajectory(2, 1, 2);
  InformationObjective objective(inst.options);
  for (double y : objective.FinalInformation(inst.q)) EXPECT_EQ(y, 0.0);
  std::vector<double> g(inst.q.data().size(), 0.0);
  EXPECT_NEAR(objective.Evaluate(inst.q, g.data()), std::log(9.0), 1e-15);
  for (double v : g) EXPECT_EQ(v, 0.0);
}

TEST(InformationReference, RejectsWrongDimension) {
  InformationOptions o;
  o.grid = MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2), 1};
  InformationObjective objective(o);
  EXPECT_THROW(objective.Evaluate(Trajectory(1, 3, 3), nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace vigil
