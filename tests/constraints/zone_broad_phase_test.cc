// The zone constraint's broad phase: every unit (segment or position) near
// the zone gets a term and far ones do not, terms are only appended, and a
// solve with lazily added terms ends feasible per the verifier.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "support/broad_phase_test_util.h"
#include "vigil/vigil.h"

namespace vigil {
namespace {

using testing::RandomWalks;
using Unit = std::pair<int, int>;  // agent, first step

// Terms as units; fails on a malformed stencil or a duplicate.
std::set<Unit> TermUnits(const ZoneConstraint& c) {
  std::set<Unit> units;
  const size_t size = c.options().segments ? 2 : 1;
  for (int t = 0; t < c.num_terms(); ++t) {
    const auto s = c.term_stencil(t);
    EXPECT_EQ(s.size(), size);
    if (size == 2) {
      EXPECT_EQ(s[1].agent, s[0].agent);
      EXPECT_EQ(s[1].step, s[0].step + 1);
    }
    EXPECT_TRUE(units.insert({s[0].agent, s[0].step}).second)
        << "duplicate term " << t;
  }
  return units;
}

// Longest segment of agent a.
double Longest(const Trajectory& q, int a) {
  double longest = 0.0;
  for (int j = 0; j < q.horizon(); ++j) {
    longest =
        std::max(longest, (q.position(a, j + 1) - q.position(a, j)).norm());
  }
  return longest;
}

// Upper bound of the Euclidean distance from the segment [a, b] to the
// zone grown by `margin` (a box here): the least over samples of the
// distance from a sample to the grown box.
double SampledBoxDistance(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                          double margin, const Eigen::VectorXd& a,
                          const Eigen::VectorXd& b) {
  double best = INFINITY;
  for (int i = 0; i <= 200; ++i) {
    const double s = i / 200.0;
    const Eigen::VectorXd p = (1 - s) * a + s * b;
    const Eigen::VectorXd nearest =
        p.cwiseMax((lo.array() - margin).matrix())
            .cwiseMin((hi.array() + margin).matrix());
    best = std::min(best, (p - nearest).norm());
  }
  return best;
}

struct Case {
  int dim;
  bool segments;
};

class ZoneBroadPhaseTest : public ::testing::TestWithParam<Case> {};

// Brute force over every unit against the rules of docs/constraints.md:
// violating or within 2 L_a of the grown zone -> term; depth below
// -(margin + 2 L_a) -> no term.
TEST_P(ZoneBroadPhaseTest, NearUnitsGetTermsFarUnitsDoNot) {
  const auto [dim, segments] = GetParam();
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(dim, -1.0);
  const Eigen::VectorXd hi = Eigen::VectorXd::Constant(dim, 1.5);
  const ConvexZone zone = ConvexZone::Box(lo, hi);
  const double margin = 0.2;
  const int agents = 40, horizon = 15;
  ZoneConstraint lazy("z", zone, agents, horizon,
                      {margin, segments, ZoneOptions::kBroadPhase});
  ZoneConstraint all("z", zone, agents, horizon,
                     {margin, segments, ZoneOptions::kAllTerms});
  const Trajectory q = RandomWalks(agents, horizon, dim, 6.0, 0.4, 5);
  EXPECT_TRUE(lazy.UpdateTerms(q));
  const std::set<Unit> units = TermUnits(lazy);
  int violating = 0, near = 0, far = 0;
  const int dof = dim * (segments ? 2 : 1);
  std::vector<double> x(dof);
  for (int t = 0; t < all.num_terms(); ++t) {
    const auto s = all.term_stencil(t);
    for (size_t k = 0; k < s.size(); ++k) {
      for (int i = 0; i < dim; ++i)
        x[k * dim + i] = q.at(s[k].agent, s[k].step)[i];
    }
    double depth = 0.0;
    all.EvaluateTerm(t, x.data(), &depth, nullptr);
    const double reach = 2.0 * Longest(q, s[0].agent);
    const Eigen::VectorXd a = q.position(s[0].agent, s[0].step);
    const Eigen::VectorXd b = q.position(s.back().agent, s.back().step);
    const bool has = units.contains({s[0].agent, s[0].step});
    if (depth > -margin) {
      ++violating;
      EXPECT_TRUE(has) << "violating unit without a term, term " << t;
    } else if (SampledBoxDistance(lo, hi, margin, a, b) < reach) {
      ++near;
      EXPECT_TRUE(has) << "near unit without a term, term " << t;
    } else if (depth < -(margin + reach)) {
      ++far;
      EXPECT_FALSE(has) << "far unit with a term, term " << t;
    }
  }
  // The scene exercises every case.
  EXPECT_GT(violating, 0);
  EXPECT_GT(near, 0);
  EXPECT_GT(far, all.num_terms() / 2);
  EXPECT_LT(lazy.num_terms(), all.num_terms() / 2);
  EXPECT_FALSE(lazy.UpdateTerms(q));  // nothing new for the same trajectory
}

INSTANTIATE_TEST_SUITE_P(Kinds, ZoneBroadPhaseTest,
                         ::testing::Values(Case{2, true}, Case{2, false},
                                           Case{3, true}, Case{3, false}),
                         [](const auto& info) {
                           return std::to_string(info.param.dim) + "d_" +
                                  (info.param.segments ? "segments"
                                                       : "positions");
                         });

// One agent on a straight line, parallel to the x axis at height y.
Trajectory Line(double y, int horizon, double x0, double step) {
  Trajectory q(1, horizon, 2);
  for (int j = 0; j <= horizon; ++j) {
    q.at(0, j)[0] = x0 + step * j;
    q.at(0, j)[1] = y;
  }
  return q;
}

TEST(ZoneBroadPhase, TermsAreAppendedAsTheTrajectoryApproaches) {
  // Unit square at x in [4, 5]; the agent walks along x in steps of 0.5.
  const ConvexZone zone =
      ConvexZone::Box(Eigen::Vector2d(4, 0), Eigen::Vector2d(5, 1));
  ZoneConstraint c("z", zone, 1, 20, {0.1, true, ZoneOptions::kBroadPhase});
  EXPECT_FALSE(c.UpdateTerms(Line(5.0, 20, 0.0, 0.5)));  // 4 m above
  EXPECT_EQ(c.num_terms(), 0);
  // 1.5 m above: beyond 2 x 0.5 + 0.1, still no term.
  EXPECT_FALSE(c.UpdateTerms(Line(2.5, 20, 0.0, 0.5)));
  // 0.9 m above the grown box x in [3.9, 5.1]: segments j = 5..12 (x from
  // 0.5 j to 0.5 j + 0.5) come within the reach of 1 m.
  ASSERT_TRUE(c.UpdateTerms(Line(2.0, 20, 0.0, 0.5)));
  std::set<Unit> expected;
  for (int j = 5; j <= 12; ++j) expected.insert({0, j});
  EXPECT_EQ(TermUnits(c), expected);
  std::vector<int> steps;
  for (int t = 0; t < c.num_terms(); ++t)
    steps.push_back(c.term_stencil(t)[0].step);
  // Shifted right by 3 m: the old terms stay in place, new ones follow.
  ASSERT_TRUE(c.UpdateTerms(Line(2.0, 20, 3.0, 0.5)));
  ASSERT_GT(c.num_terms(), static_cast<int>(steps.size()));
  for (size_t t = 0; t < steps.size(); ++t) {
    EXPECT_EQ(c.term_stencil(static_cast<int>(t))[0].step, steps[t]);
  }
  // Now segment j spans x in [3 + 0.5 j, 3.5 + 0.5 j]: j = 0..6 are near.
  for (int j = 0; j <= 4; ++j) expected.insert({0, j});
  EXPECT_EQ(TermUnits(c), expected);
  EXPECT_FALSE(c.UpdateTerms(Line(2.0, 20, 3.0, 0.5)));
}

// Unbounded zones and sharp corners: the bounding box must cover the zone
// grown by the margin, whose corner sticks out further than the margin.
TEST(ZoneBroadPhase, CoversHalfspacesAndSharpCorners) {
  const ConvexZone half =
      ConvexZone::Halfspaces({Eigen::Vector2d(1, 0)}, {0.0});
  ZoneConstraint c("half", half, 1, 4, {0.0, true, ZoneOptions::kBroadPhase});
  ASSERT_TRUE(c.UpdateTerms(Line(-1e8, 4, -0.5, 0.1)));  // far along y
  EXPECT_EQ(c.num_terms(), 4);
  // A needle along x with its tip at (10, 0): grown by 0.5 its tip moves
  // to about x = 10 + 0.5 / sin(atan(0.05)) = 20.
  const ConvexZone needle =
      ConvexZone::Polygon({Eigen::Vector2d(0, -0.5), Eigen::Vector2d(10, 0),
                           Eigen::Vector2d(0, 0.5)});
  ZoneConstraint n("needle", needle, 1, 2,
                   {0.5, true, ZoneOptions::kBroadPhase});
  Trajectory q(1, 2, 2);
  for (int j = 0; j <= 2; ++j) {
    q.at(0, j)[0] = 19.0;  // a stationary agent: reach 0
    q.at(0, j)[1] = 0.0;
  }
  ZoneConstraint all("needle", needle, 1, 2,
                     {0.5, true, ZoneOptions::kAllTerms});
  const std::vector<double> x = {19.0, 0.0, 19.0, 0.0};
  double depth = 0.0;
  all.EvaluateTerm(0, x.data(), &depth, nullptr);
  ASSERT_GT(depth, -0.5);  // inside the grown needle
  ASSERT_TRUE(n.UpdateTerms(q));
  EXPECT_EQ(n.num_terms(), 2);
}

// A wedge |y| < 0.4 x is unbounded along x and, further out, along y too;
// its bounding box must not stop at the y it reaches where the box that
// finds its vertices clips it (1e6 m here).  Stationary agents deep inside
// far from the origin, and one beside the wedge: only the inside ones are
// violating, and they must get terms.
TEST(ZoneBroadPhase, CoversZonesWhoseSidesAllRunToInfinity) {
  const ConvexZone wedge = ConvexZone::Halfspaces(
      {Eigen::Vector2d(-0.4, 1), Eigen::Vector2d(-0.4, -1)}, {0.0, 0.0});
  const std::vector<Eigen::Vector2d> places = {
      {2e6, 7e5}, {2e7, -7e6}, {1e3, 100}, {-10, 1e7}};
  ZoneConstraint c("wedge", wedge, static_cast<int>(places.size()), 2,
                   {0.0, true, ZoneOptions::kBroadPhase});
  Trajectory q(static_cast<int>(places.size()), 2, 2);
  for (size_t a = 0; a < places.size(); ++a) {
    for (int j = 0; j <= 2; ++j) {
      q.position(static_cast<int>(a), j) = places[a];
    }
  }
  ASSERT_TRUE(c.UpdateTerms(q));
  std::set<Unit> expected;
  for (int a = 0; a < 3; ++a) {
    ASSERT_GT(wedge.Depth(places[a]), 0.0);
    expected.insert({a, 0});
    expected.insert({a, 1});
  }
  ASSERT_LT(wedge.Depth(places[3]), -1e6);
  EXPECT_EQ(TermUnits(c), expected);
}

// Agent a's straight line cuts a corner of a box (a local method cannot
// choose a side for a path through a box's middle); the zone's terms come only
// from UpdateTerms during the solve, and the verifier (which measures every
// segment) finds the result feasible.
TEST(ZoneBroadPhase, SolveWithLazyTermsIsFeasible) {
  const int horizon = 40;
  Problem problem(2, horizon, 0.5);
  problem.AddAgent(
      {"a", Eigen::Vector2d(0, 0.3), Eigen::Vector2d(10, 0.4), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 6), Eigen::Vector2d(10, 6), {}});
  ZoneConstraint& zone = problem.AddZone(
      "box", ConvexZone::Box(Eigen::Vector2d(4, 0.1), Eigen::Vector2d(6, 3)),
      {0.05, true, ZoneOptions::kBroadPhase});
  EXPECT_EQ(zone.num_terms(), 0);
  const StateBlock solved = testing::ExpectLazySolveFeasible(&problem, "box");
  // Agent a's segments near the box have terms; agent b (3 m away) has none.
  ASSERT_EQ(solved.appended_terms.size(), static_cast<size_t>(solved.terms));
  std::set<Unit> units;
  for (const std::vector<PositionRef>& stencil : solved.appended_terms) {
    units.insert({stencil[0].agent, stencil[0].step});
  }
  EXPECT_FALSE(units.empty());
  for (const Unit& u : units) EXPECT_EQ(u.first, 0);
  EXPECT_LT(solved.terms, horizon);
  EXPECT_EQ(zone.num_terms(), 0);  // the problem keeps its own
}

}  // namespace
}  // namespace vigil
