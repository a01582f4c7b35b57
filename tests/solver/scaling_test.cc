// 30 agents x 200 steps with zones and meetings, built with a fixed-seed
// generator, must converge feasibly (measured by the verifier).
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "solver_test_problems.h"

namespace vigil {
namespace {

constexpr int kAgents = 30;
constexpr int kHorizon = 200;
constexpr double kSide = 40.0;

struct Endpoints {
  std::vector<Eigen::Vector2d> starts, goals;
};

Endpoints RandomEndpoints(std::mt19937* rng) {
  std::uniform_real_distribution<double> coordinate(1.0, kSide - 1.0);
  Endpoints out;
  for (int a = 0; a < kAgents; ++a) {
    out.starts.emplace_back(coordinate(*rng), coordinate(*rng));
    out.goals.emplace_back(coordinate(*rng), coordinate(*rng));
  }
  return out;
}

// Boxes at least `clearance` away from every start and goal that the
// straight-line paths (the initial guess) enter by at most `max_cut`: a
// local method cannot choose a side for a path through a box's middle
// (docs/algorithm.md, limitations), so paths may only cut corners.
std::vector<ConvexZone> RandomBoxes(const Endpoints& ends, int count,
                                    std::mt19937* rng) {
  std::uniform_real_distribution<double> corner(2.0, kSide - 6.0);
  std::uniform_real_distribution<double> size(1.5, 4.0);
  std::vector<ConvexZone> boxes;
  const double clearance = 2.0, max_cut = 0.3;
  while (static_cast<int>(boxes.size()) < count) {
    const Eigen::Vector2d lo(corner(*rng), corner(*rng));
    const Eigen::Vector2d hi = lo + Eigen::Vector2d(size(*rng), size(*rng));
    const ConvexZone box = ConvexZone::Box(lo, hi);
    bool clear = true;
    for (int a = 0; a < kAgents && clear; ++a) {
      for (const Eigen::Vector2d& p : {ends.starts[a], ends.goals[a]}) {
        const Eigen::Vector2d nearest = p.cwiseMax(lo).cwiseMin(hi);
        if ((p - nearest).norm() < clearance) clear = false;
      }
      for (int i = 0; i <= 400 && clear; ++i) {
        const double s = i / 400.0;
        const Eigen::VectorXd p = (1 - s) * ends.starts[a] + s * ends.goals[a];
        if (box.Depth(p) > max_cut) clear = false;
      }
    }
    if (clear) boxes.push_back(box);
  }
  return boxes;
}

TEST(Scaling, ThirtyAgentsTwoHundredStepsConvergeFeasibly) {
#if defined(__SANITIZE_ADDRESS__)
  // About 380 iterations on 12 k variables: minutes at -O1 with ASan; the
  // solver's code paths are covered by the smaller solve tests there.
  GTEST_SKIP() << "too slow under ASan";
#endif
  std::mt19937 rng(20260612);
  const Endpoints ends = RandomEndpoints(&rng);
  double longest = 0.0;
  for (int a = 0; a < kAgents; ++a) {
    longest = std::max(longest, (ends.goals[a] - ends.starts[a]).norm());
  }
  const double max_step = 1.6 * longest / kHorizon;  // slack for detours
  Problem problem(2, kHorizon, max_step);
  for (int a = 0; a < kAgents; ++a) {
    problem.AddAgent(testing::MakeAgent("agent" + std::to_string(a),
                                        ends.starts[a], ends.goals[a]));
  }
  problem.AddBounds("map", Eigen::Vector2d(0, 0),
                    Eigen::Vector2d(kSide, kSide));
  const std::vector<ConvexZone> boxes = RandomBoxes(ends, 8, &rng);
  for (size_t b = 0; b < boxes.size(); ++b) {
    problem.AddZone("box" + std::to_string(b), boxes[b]);
  }
  // Meetings of pairs whose straight lines pass close at the same step: a
  // window of +-6 steps around that step is reachable with the slack.
  const Trajectory line = problem.StraightLine();
  int meetings = 0;
  for (int a = 0; a < kAgents && meetings < 10; ++a) {
    for (int b = a + 1; b < kAgents && meetings < 10; ++b) {
      int best_step = -1;
      double best = 3.0;
      for (int j = 20; j <= kHorizon - 20; ++j) {
        const double d = (line.position(a, j) - line.position(b, j)).norm();
        if (d < best) {
          best = d;
          best_step = j;
        }
      }
      if (best_step < 0) continue;
      problem.AddMeeting("meet" + std::to_string(a) + "_" + std::to_string(b),
                         a, b, StepWindow{best_step - 6, best_step + 6}, 0.2);
      ++meetings;
    }
  }
  testing::AddPathEnergy(&problem);
  std::cout << "scaling problem: " << kAgents << " agents, " << kHorizon
            << " steps, " << boxes.size() << " boxes, " << meetings
            << " meetings, max_step " << max_step << "\n";
  ASSERT_GE(meetings, 3);

  Trajectory q = problem.StraightLine();
  SolverOptions options;
  options.num_threads = 2;
  SolverSummary summary;
  Solve(options, &problem, &q, &summary);
  std::cout << summary.BriefReport() << "\n";
  ASSERT_EQ(summary.status, SolverStatus::kConverged) << summary.FullReport();
  const VerificationReport report = Verify(problem, q);
  EXPECT_LE(report.worst, 1e-6) << report.Table(1e-6);
}

}  // namespace
}  // namespace vigil
