// AuditPlan: hand-computed plans, open gaps, input errors, and random plans
// checked against brute-force sampling of every gap's reach set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "audit/random_zones.h"
#include "vigil/audit.h"

namespace vigil {
namespace {

using testing::RandomBoundedZone;
using testing::RandomDirection;
using testing::RandomPoint;

Eigen::VectorXd V(double x, double y) { return Eigen::Vector2d(x, y); }

Problem TwoDimensional(int agents, int horizon, double max_step) {
  Problem problem(2, horizon, max_step);
  for (int a = 0; a < agents; ++a) {
    Agent agent;
    agent.name = std::string(1, static_cast<char>('a' + a));
    agent.start = V(0, a);
    problem.AddAgent(agent);
  }
  return problem;
}

ProtectedZone Vault(const Eigen::VectorXd& min, const Eigen::VectorXd& max) {
  return {"vault", ConvexZone::Box(min, max)};
}

// a walks (j, 0); b walks (j, 0.5) but is far away at steps 3..7, so both
// are observed at 0, 1, 2, 8, 9, 10 only.
Trajectory PartedWalk(const Problem& problem) {
  Trajectory q = problem.NewTrajectory();
  for (int j = 0; j <= 10; ++j) {
    q.position(0, j) = V(j, 0);
    q.position(1, j) = V(j, j >= 3 && j <= 7 ? 50.0 : 0.5);
  }
  return q;
}

TEST(AuditPlanTest, HandComputedGapBreaches) {
  const Problem problem = TwoDimensional(2, 10, 1.5);
  const Trajectory q = PartedWalk(problem);
  const AuditReport report =
      AuditPlan(problem, q, {1.0, false, false}, {Vault(V(4, -3), V(6, -2))});
  const std::vector<int> expected_steps = {0, 1, 2, 8, 9, 10};
  EXPECT_EQ(report.observed_steps[0], expected_steps);
  EXPECT_EQ(report.observed_steps[1], expected_steps);
  ASSERT_EQ(report.breaches.size(), 2u);
  EXPECT_FALSE(report.secure);
  ASSERT_TRUE(report.closest.has_value());
  EXPECT_EQ(report.closest->depth, report.breaches[0].depth);
  // Budget 1.5 x 6 = 9; the shortest detour touches the top edge y = -2 at
  // x = 5 by symmetry.
  const AuditBreach& first = report.breaches[0];
  EXPECT_EQ(first.agent, 0);
  EXPECT_EQ(first.step_from, 2);
  EXPECT_EQ(first.step_to, 8);
  EXPECT_EQ(first.zone, "vault");
  EXPECT_NEAR(first.depth, 9.0 - 2.0 * std::sqrt(9.0 + 4.0), 1e-12);
  const AuditBreach& second = report.breaches[1];
  EXPECT_EQ(second.agent, 1);
  EXPECT_NEAR(second.depth, 9.0 - 2.0 * std::sqrt(9.0 + 2.5 * 2.5), 1e-12);
  const std::string brief = report.BriefReport(problem);
  EXPECT_EQ(brief.rfind("insecure: 2 gaps reach protected zones; worst agent "
                        "a steps 2-8 reaches zone vault by depth ",
                        0),
            0u)
      << brief;
  const std::string full = report.FullReport(problem);
  EXPECT_NE(full.find("a: 0 1 2 8 9 10"), std::string::npos) << full;
  EXPECT_NE(full.find("steps 2-8"), std::string::npos) << full;
}

TEST(AuditPlanTest, ZoneOutOfReachIsSecure) {
  const Problem problem = TwoDimensional(2, 10, 1.5);
  const AuditReport report =
      AuditPlan(problem, PartedWalk(problem), {1.0, false, false},
                {Vault(V(4, -30), V(6, -20))});
  EXPECT_TRUE(report.secure);
  EXPECT_TRUE(report.breaches.empty());
  EXPECT_EQ(report.BriefReport(problem), "secure");
  // The tightest pair: a's gap 2-8 (budget 9), its detour touching the
  // vault's top edge y = -20 at x = 5.
  ASSERT_TRUE(report.closest.has_value());
  EXPECT_EQ(report.closest->agent, 0);
  EXPECT_EQ(report.closest->step_from, 2);
  EXPECT_EQ(report.closest->step_to, 8);
  EXPECT_NEAR(report.closest->depth, 9.0 - 2.0 * std::sqrt(9.0 + 400.0), 1e-12);
  EXPECT_NE(report.FullReport(problem).find("closest: agent a steps 2-8"),
            std::string::npos);
}

TEST(AuditPlanTest, TouchingTheBoundaryIsNoBreach) {
  // Observed at 0 and 2 only (b is there then): budget 3 from (0,0) to
  // (2,0) reaches x = 2.5 exactly; the zone x > 2.5 is open.
  const Problem problem = TwoDimensional(2, 2, 1.5);
  Trajectory q = problem.NewTrajectory();
  q.position(0, 0) = V(0, 0), q.position(0, 1) = V(1, 0);
  q.position(0, 2) = V(2, 0);
  q.position(1, 0) = V(0, 0.5), q.position(1, 1) = V(1, 40);
  q.position(1, 2) = V(2, 0.5);
  const auto zone = [](double x) {
    return ProtectedZone{
        "half", ConvexZone::Halfspaces({V(-1, 0)}, std::vector<double>{-x})};
  };
  ASSERT_EQ(AuditPlan(problem, q, {1.0}, {zone(2.5)}).observed_steps[0],
            (std::vector<int>{0, 2}));
  // Only agent b's gap 0-2 (from (0,0.5) to (2,0.5)) matters as well; both
  // reach exactly x = 2.5 with budget 3.
  EXPECT_TRUE(AuditPlan(problem, q, {1.0}, {zone(2.5)}).secure);
  const AuditReport inside = AuditPlan(problem, q, {1.0}, {zone(2.4)});
  ASSERT_EQ(inside.breaches.size(), 2u);
  EXPECT_NEAR(inside.breaches[0].depth, 3.0 - (2.4 + 0.4), 1e-12);
}

TEST(AuditPlanTest, OpenGapsAreBalls) {
  const Problem problem = TwoDimensional(2, 10, 1.0);
  Trajectory q = problem.NewTrajectory();
  for (int j = 0; j <= 10; ++j) {
    q.position(0, j) = V(0, 0);
    q.position(1, j) = V(j >= 4 && j <= 6 ? 0.5 : 100.0, 0);
  }
  const ProtectedZone vault = Vault(V(3, -1), V(4, 1));  // 3 m from a
  const AuditReport report = AuditPlan(problem, q, {1.0}, {vault});
  EXPECT_EQ(report.observed_steps[0], (std::vector<int>{4, 5, 6}));
  // Open before step 4 and after step 6: balls of radius 4 around a's
  // (0, 0), 3 m from the zone, and b's (0.5, 0), 2.5 m from it.
  ASSERT_EQ(report.breaches.size(), 4u);
  std::set<std::tuple<int, int, int>> gaps;
  for (const AuditBreach& b : report.breaches) {
    EXPECT_NEAR(b.depth, b.agent == 0 ? 1.0 : 1.5, 1e-12);
    gaps.insert({b.agent, b.step_from, b.step_to});
  }
  EXPECT_EQ(gaps, (std::set<std::tuple<int, int, int>>{
                      {0, -1, 4}, {0, 6, -1}, {1, -1, 4}, {1, 6, -1}}));
  EXPECT_EQ(report.breaches[0].agent, 1);  // deepest first
  EXPECT_NE(report.BriefReport(problem).find("before step 4"),
            std::string::npos);
  // With checkpoints the open gaps become closed gaps 0-4 and 6-10: for a
  // the ellipse from (0,0) to (0,0) with budget 4 is a ball of radius 2;
  // b's gaps start or end at (100, 0), out of reach of each other.
  const AuditReport checked = AuditPlan(problem, q, {1.0, true, true}, {vault});
  EXPECT_EQ(checked.observed_steps[0], (std::vector<int>{0, 4, 5, 6, 10}));
  EXPECT_TRUE(checked.secure) << checked.BriefReport(problem);
}

TEST(AuditPlanTest, NeverObservedAgents) {
  const Problem problem = TwoDimensional(2, 5, 1.0);
  Trajectory q = problem.NewTrajectory();
  for (int j = 0; j <= 5; ++j) q.position(1, j) = V(50, 50);
  const ProtectedZone vault = Vault(V(300, 300), V(301, 301));
  AuditReport report = AuditPlan(problem, q, {1.0}, {vault});
  EXPECT_FALSE(report.secure);
  EXPECT_EQ(report.never_observed, (std::vector<int>{0, 1}));
  EXPECT_TRUE(report.breaches.empty());
  EXPECT_EQ(report.BriefReport(problem),
            "insecure: 2 agents never observed (a, b)");
  // Without protected zones nothing is at stake.
  report = AuditPlan(problem, q, {1.0}, {});
  EXPECT_TRUE(report.secure);
  EXPECT_TRUE(report.never_observed.empty());
}

TEST(AuditPlanTest, RejectsBadInput) {
  const Problem problem = TwoDimensional(2, 5, 1.0);
  const Trajectory q = problem.NewTrajectory();
  const ProtectedZone vault = Vault(V(3, 3), V(4, 4));
  for (double d : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    EXPECT_THROW(AuditPlan(problem, q, {d}, {vault}), ProblemError) << d;
  }
  const ProtectedZone cube{"cube", ConvexZone::Box(Eigen::Vector3d::Zero(),
                                                   Eigen::Vector3d::Ones())};
  EXPECT_THROW(AuditPlan(problem, q, {1.0}, {cube}), ProblemError);
  EXPECT_THROW(AuditPlan(problem, Trajectory(2, 4, 2), {1.0}, {vault}),
               ProblemError);
  Trajectory bad = q;
  bad.position(1, 3)[0] = NAN;
  EXPECT_THROW(AuditPlan(problem, bad, {1.0}, {vault}), ProblemError);
}

// ---- Random plans against brute-force sampling ----

// Observed steps the slow way: every pair of agents at every step.
std::vector<std::vector<int>> NaiveObservedSteps(const Trajectory& q,
                                                 const ObservationModel& obs) {
  std::vector<std::vector<int>> steps(q.num_agents());
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int j = 0; j <= q.horizon(); ++j) {
      bool seen = (j == 0 && obs.start_checkpoint) ||
                  (j == q.horizon() && obs.goal_checkpoint);
      for (int b = 0; b < q.num_agents() && !seen; ++b) {
        seen = b != a &&
               (q.position(a, j) - q.position(b, j)).norm() <= obs.distance;
      }
      if (seen) steps[a].push_back(j);
    }
  }
  return steps;
}

// A plan whose agents random-walk within the travel bound in [0, 10]^dim.
Problem RandomProblem(std::mt19937& rng, int dim, Trajectory* q) {
  Problem problem(dim, 15, 1.0);
  for (int a = 0; a < 4; ++a) {
    Agent agent;
    agent.name = "r" + std::to_string(a);
    agent.start = RandomPoint(rng, dim, 0.0, 10.0);
    problem.AddAgent(agent);
  }
  *q = problem.NewTrajectory();
  std::uniform_real_distribution<double> length(0.0, 1.0);
  for (int a = 0; a < 4; ++a) {
    q->position(a, 0) = problem.agent(a).start;
    for (int j = 1; j <= 15; ++j) {
      Eigen::VectorXd next =
          q->position(a, j - 1) + length(rng) * RandomDirection(rng, dim);
      q->position(a, j) = next.cwiseMax(0.0).cwiseMin(10.0);
    }
  }
  return problem;
}

struct Gap {
  int agent, step_from, step_to;
  auto operator<=>(const Gap&) const = default;
};

// The gaps of the brute-force schedule whose reach set, sampled, has a
// point inside the open zone: {gap: largest budget - path found}.
std::map<Gap, double> SampledBreaches(const Problem& problem,
                                      const Trajectory& q,
                                      const std::vector<std::vector<int>>& obs,
                                      const ConvexZone& zone,
                                      const Eigen::VectorXd& zone_min,
                                      const Eigen::VectorXd& zone_max,
                                      std::mt19937& rng) {
  std::map<Gap, double> found;
  const int dim = q.dimension(), horizon = q.horizon();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto sample = [&](const Gap& gap, const Eigen::VectorXd& p1,
                    const Eigen::VectorXd& p2, double budget) {
    // Box of the reach set (within budget / 2 of the foci's midpoint)
    // intersected with the zone's box.
    const Eigen::VectorXd mid = 0.5 * (p1 + p2);
    const Eigen::VectorXd lo =
        (mid.array() - 0.5 * budget).max(zone_min.array());
    const Eigen::VectorXd hi =
        (mid.array() + 0.5 * budget).min(zone_max.array());
    if ((lo.array() > hi.array()).any()) return;
    Eigen::VectorXd x(dim);
    for (int s = 0; s < 20000; ++s) {
      for (int i = 0; i < dim; ++i) x[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
      const double spare = budget - (x - p1).norm() - (x - p2).norm();
      if (spare >= 0.0 && zone.Contains(x)) {
        found[gap] = std::max(found.count(gap) ? found[gap] : 0.0, spare);
      }
    }
  };
  for (int a = 0; a < q.num_agents(); ++a) {
    const std::vector<int>& s = obs[a];
    const double v = problem.max_step(a);
    if (s.empty()) continue;
    if (s.front() > 0) {
      const Eigen::VectorXd p = q.position(a, s.front());
      sample({a, -1, s.front()}, p, p, 2.0 * v * s.front());  // the ball
    }
    for (size_t i = 1; i < s.size(); ++i) {
      sample({a, s[i - 1], s[i]}, q.position(a, s[i - 1]), q.position(a, s[i]),
             v * (s[i] - s[i - 1]));
    }
    if (s.back() < horizon) {
      const Eigen::VectorXd p = q.position(a, s.back());
      sample({a, s.back(), -1}, p, p, 2.0 * v * (horizon - s.back()));
    }
  }
  return found;
}

// The zone's bounding box, from rays cast from an interior point.
void ZoneBox(const ConvexZone& zone, const Eigen::VectorXd& inside,
             std::mt19937& rng, Eigen::VectorXd* min, Eigen::VectorXd* max) {
  *min = *max = inside;
  for (int r = 0; r < 20000; ++r) {
    const Eigen::VectorXd dir = RandomDirection(rng, zone.dimension());
    const Eigen::VectorXd x =
        inside + testing::RayExit(zone, inside, dir) * dir;
    *min = min->cwiseMin(x);
    *max = max->cwiseMax(x);
  }
  *min = min->array() - 0.2;  // rays miss the corners by a little
  *max = max->array() + 0.2;
}

void CheckRandomPlans(int dim, int plans, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> distance(1.0, 3.0);
  int compared = 0, sampled_breaches = 0;
  for (int p = 0; p < plans; ++p) {
    Trajectory q;
    const Problem problem = RandomProblem(rng, dim, &q);
    const ObservationModel obs{distance(rng), p % 2 == 0, p % 3 == 0};
    const Eigen::VectorXd centre = RandomPoint(rng, dim, 2.0, 8.0);
    const ConvexZone zone = RandomBoundedZone(rng, dim, centre);
    Eigen::VectorXd zone_min, zone_max;
    ZoneBox(zone, centre, rng, &zone_min, &zone_max);
    const AuditReport report = AuditPlan(problem, q, obs, {{"z", zone}});
    SCOPED_TRACE(::testing::Message() << "plan " << p);
    const auto naive = NaiveObservedSteps(q, obs);
    ASSERT_EQ(report.observed_steps, naive);
    std::map<Gap, double> audited;
    for (const AuditBreach& b : report.breaches) {
      audited[{b.agent, b.step_from, b.step_to}] = b.depth;
    }
    const std::map<Gap, double> sampled =
        SampledBreaches(problem, q, naive, zone, zone_min, zone_max, rng);
    // A sampled point of the reach set inside the zone is a breach the
    // audit must report, at least as deep (an open gap's ball has twice the
    // budget in `spare`, hence the halving).
    for (const auto& [gap, spare] : sampled) {
      const bool open = gap.step_from < 0 || gap.step_to < 0;
      ASSERT_TRUE(audited.count(gap))
          << "missed gap of agent " << gap.agent << " " << gap.step_from << "-"
          << gap.step_to;
      EXPECT_GE(audited[gap], (open ? 0.5 : 1.0) * spare - 1e-9);
    }
    // A breach deeper than the band must show up in the samples.
    for (const auto& [gap, depth] : audited) {
      if (depth > 0.2) {
        EXPECT_TRUE(sampled.count(gap))
            << "unconfirmed gap of agent " << gap.agent << " depth " << depth;
      }
    }
    if (!sampled.empty()) {
      EXPECT_FALSE(report.secure);
    }
    compared += static_cast<int>(audited.size());
    sampled_breaches += static_cast<int>(sampled.size());
  }
  // The random family must exercise breaches, or the test proves nothing.
  EXPECT_GT(sampled_breaches, plans / 2);
  std::printf("%d audited and %d sampled breaches over %d plans\n", compared,
              sampled_breaches, plans);
}

TEST(AuditPlanTest, RandomPlansMatchSampling2d) { CheckRandomPlans(2, 40, 21); }
TEST(AuditPlanTest, RandomPlansMatchSampling3d) { CheckRandomPlans(3, 40, 22); }

}  // namespace
}  // namespace vigil
