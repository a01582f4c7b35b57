// The waypoint constraint's broad phase (large any-agent waypoints): units
// near the point and the nearest unit get terms, the projection moves the
// same member as with every term, a far-away team still has a (nearest)
// term, and a solve with lazily added terms ends feasible per the verifier.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "support/broad_phase_test_util.h"
#include "vigil/vigil.h"

namespace vigil {
namespace {

using testing::RandomWalks;
using Unit = std::pair<int, int>;  // agent, first step

std::vector<int> AllAgents(int n) {
  std::vector<int> agents(n);
  for (int a = 0; a < n; ++a) agents[a] = a;
  return agents;
}

// Values of every term of c at q, and the unit of each term.
std::vector<double> Values(const Constraint& c, const Trajectory& q,
                           std::vector<Unit>* units) {
  std::vector<double> d(c.num_rows());
  std::vector<double> x;
  for (int t = 0; t < c.num_terms(); ++t) {
    x.clear();
    for (const PositionRef& p : c.term_stencil(t)) {
      x.insert(x.end(), q.at(p.agent, p.step), q.at(p.agent, p.step) + 2);
    }
    c.EvaluateTerm(t, x.data(), &d[c.row_offset(t)], nullptr);
    units->push_back({c.term_stencil(t)[0].agent, c.term_stencil(t)[0].step});
  }
  return d;
}

// Longest segment of agent a among those touching the window.
double LongestNear(const Trajectory& q, int a, StepWindow w) {
  double longest = 0.0;
  for (int j = std::max(0, w.first - 1); j <= std::min(q.horizon() - 1, w.last);
       ++j) {
    longest =
        std::max(longest, (q.position(a, j + 1) - q.position(a, j)).norm());
  }
  return longest;
}

class WaypointBroadPhaseTest : public ::testing::TestWithParam<StepWindow> {};

TEST_P(WaypointBroadPhaseTest, NearUnitsAndTheNearestGetTerms) {
  const StepWindow window = GetParam();
  const int agents = 40, horizon = 15;
  const double radius = 0.3;
  const Eigen::Vector2d point(0.5, -0.5);
  WaypointConstraint all("w", point, radius, window, AllAgents(agents),
                         ZoneOptions::kAllTerms);
  WaypointConstraint lazy("w", point, radius, window, AllAgents(agents),
                          ZoneOptions::kBroadPhase);
  EXPECT_FALSE(all.broad_phase());
  ASSERT_TRUE(lazy.broad_phase());
  EXPECT_EQ(lazy.num_terms(), 0);
  int near = 0;  // over all seeds: the scenes have near units
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const Trajectory q = RandomWalks(agents, horizon, 2, 3.0, 0.4, seed);
    lazy.UpdateTerms(q);
    std::vector<Unit> all_units, lazy_units;
    const std::vector<double> d = Values(all, q, &all_units);
    Values(lazy, q, &lazy_units);
    const std::set<Unit> have(lazy_units.begin(), lazy_units.end());
    EXPECT_EQ(have.size(), lazy_units.size()) << "duplicate term";
    const size_t nearest = std::min_element(d.begin(), d.end()) - d.begin();
    EXPECT_TRUE(have.contains(all_units[nearest])) << "nearest unit missing";
    for (size_t t = 0; t < d.size(); ++t) {
      const double reach =
          radius + 2.0 * LongestNear(q, all_units[t].first, window);
      if (d[t] <= reach) {
        ++near;
        EXPECT_TRUE(have.contains(all_units[t])) << "near unit without a term";
      }
    }
  }
  EXPECT_GT(near, 0);
  // Terms accumulate over the trajectories but stay a minority.
  EXPECT_LT(lazy.num_terms(), all.num_terms() / 2);
}

// With v = D(q) the projection lowers the nearest member to the radius; the
// lazy constraint holds that member and moves it identically.
TEST_P(WaypointBroadPhaseTest, ProjectionMovesTheSameMemberAsWithEveryTerm) {
  const StepWindow window = GetParam();
  const int agents = 30, horizon = 15;
  const Eigen::Vector2d point(3.0, 2.0);
  for (unsigned seed : {4u, 5u, 6u, 7u}) {
    WaypointConstraint all("w", point, 0.2, window, AllAgents(agents),
                           ZoneOptions::kAllTerms);
    WaypointConstraint lazy("w", point, 0.2, window, AllAgents(agents),
                            ZoneOptions::kBroadPhase);
    const Trajectory q = RandomWalks(agents, horizon, 2, 5.0, 0.3, seed);
    lazy.UpdateTerms(q);
    std::vector<Unit> all_units, lazy_units;
    std::vector<double> v_all = Values(all, q, &all_units);
    std::vector<double> v_lazy = Values(lazy, q, &lazy_units);
    std::vector<double> z_all(v_all.size()), z_lazy(v_lazy.size());
    all.Project(v_all.data(), z_all.data());
    lazy.Project(v_lazy.data(), z_lazy.data());
    for (size_t t = 0; t < lazy_units.size(); ++t) {
      const size_t k =
          std::find(all_units.begin(), all_units.end(), lazy_units[t]) -
          all_units.begin();
      ASSERT_LT(k, all_units.size());
      EXPECT_EQ(z_lazy[t], z_all[k]) << "seed " << seed << " term " << t;
    }
    EXPECT_LE(*std::min_element(z_lazy.begin(), z_lazy.end()), 0.2);
  }
}

INSTANTIATE_TEST_SUITE_P(Windows, WaypointBroadPhaseTest,
                         ::testing::Values(StepWindow{3, 12}, StepWindow{7, 7}),
                         [](const auto& info) {
                           return info.param.first == info.param.last
                                      ? std::string("position")
                                      : std::string("segments");
                         });

TEST(WaypointBroadPhase, FarTeamStillHasTheNearestTerm) {
  WaypointConstraint c("w", Eigen::Vector2d(100, 100), 0.5, {2, 6}, {0, 1, 2},
                       ZoneOptions::kBroadPhase);
  const Trajectory q = RandomWalks(3, 8, 2, 2.0, 0.3, 9);
  ASSERT_TRUE(c.UpdateTerms(q));
  EXPECT_EQ(c.num_terms(), 1);
  EXPECT_FALSE(c.UpdateTerms(q));
  std::vector<Unit> units;
  std::vector<double> v = Values(c, q, &units), z(v.size());
  c.Project(v.data(), z.data());
  EXPECT_EQ(z[0], 0.5);  // satisfiable: the one member moves to the radius
  EXPECT_THROW(c.UpdateTerms(Trajectory(3, 5, 2)), std::invalid_argument);
  EXPECT_THROW(c.UpdateTerms(Trajectory(2, 8, 2)), std::invalid_argument);
}

// Three agents, an any-agent waypoint off their straight lines; its terms
// come only from UpdateTerms during the solve.
TEST(WaypointBroadPhase, SolveWithLazyTermsIsFeasible) {
  const int horizon = 30;
  Problem problem(2, horizon, 0.6);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 3), Eigen::Vector2d(10, 3), {}});
  problem.AddAgent({"c", Eigen::Vector2d(0, 8), Eigen::Vector2d(10, 8), {}});
  auto waypoint = std::make_unique<WaypointConstraint>(
      "visit", Eigen::Vector2d(5, 4.5), 0.2, StepWindow{10, 20},
      std::vector<int>{0, 1, 2}, ZoneOptions::kBroadPhase);
  const WaypointConstraint& w = *waypoint;
  problem.AddConstraint(std::move(waypoint));
  const StateBlock solved = testing::ExpectLazySolveFeasible(&problem, "visit");
  EXPECT_GT(solved.terms, 0);
  EXPECT_LT(solved.terms, 3 * 10);
  EXPECT_EQ(w.num_terms(), 0);  // the problem keeps its own
}

}  // namespace
}  // namespace vigil
