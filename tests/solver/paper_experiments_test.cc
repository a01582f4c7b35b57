// The paper's three experiments (section VII), chained as the authors did:
// test 2 starts from test 1's result, test 3 from test 2's.  Feasibility is
// measured by vigil::Verify on the returned trajectory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "paper_scenarios.h"

namespace vigil {
namespace {

struct Outcome {
  SolverSummary summary;
  Trajectory q;
};

Outcome SolvePaper(Problem* problem, Trajectory q) {
  SolverOptions options;
  // The paper's experiments with the paper's method (the chain under the
  // default method is measured in docs/algorithm.md).
  options.method = SolverMethod::kAdmm;
  if (std::getenv("VIGIL_SOLVER_LOG")) options.log = &std::cout;
  Outcome out;
  Solve(options, problem, &q, &out.summary);
  out.q = q;
  const auto stats = problem->information()->Statistics(q);
  std::cout << out.summary.BriefReport() << "\n  information min " << stats.min
            << " max " << stats.max << " mean " << stats.mean << ", polish "
            << (out.summary.polish_succeeded ? "yes" : "no")
            << " (max displacement " << out.summary.polish_max_displacement
            << " m, objective change " << out.summary.polish_objective_change
            << ")" << (out.summary.acceptable_level ? ", acceptable level" : "")
            << "\n";
  return out;
}

void ExpectFeasible(const Problem& problem, const Outcome& out) {
  EXPECT_EQ(out.summary.status, SolverStatus::kConverged)
      << out.summary.FullReport();
  const VerificationReport report = Verify(problem, out.q);
  EXPECT_LE(report.worst, 1e-6) << report.Table(1e-6);
  EXPECT_DOUBLE_EQ(report.worst, out.summary.worst_violation);
}

// Each stage re-runs the ones before it (the chain is deterministic), so
// that the three experiments pass or fail on their own.
Outcome Test1(Problem* problem) {
  return SolvePaper(problem, problem->StraightLine());
}

Outcome Test2(Problem* problem) {
  const Outcome test1 = Test1(problem);
  testing::AddPaperTest2(problem);
  return SolvePaper(problem, test1.q);
}

TEST(PaperExperiments, Test1TravelAndBoundsFromStraightLine) {
  Problem problem = testing::PaperBaseline();
  const Outcome out = Test1(&problem);
  std::cout << "  authors' test 1: min 1.85 max 5.51 (objective 1.5606)\n";
  ExpectFeasible(problem, out);
  // Quality, not only feasibility: at most the authors' saved objective
  // (whose plan is 0.012 m over the travel bound; Vigil reaches 1.5373).
  EXPECT_LE(out.summary.final_objective, 1.5606);
}

TEST(PaperExperiments, Test2BoxesAndMeetingFromTest1) {
  Problem problem = testing::PaperBaseline();
  const Outcome out = Test2(&problem);
  // The authors' run with this window (seed_10x10_2Zone_1Observation).
  std::cout << "  authors' test 2: min 1.46 max 7.26 (objective 1.7963)\n";
  ExpectFeasible(problem, out);
  // At most the authors' saved objective (their plan is 0.019 m over the
  // travel bound, and zones were checked at positions only).  Vigil
  // reaches 1.6813 since the initial repair routes test 1's plan round
  // box1 (1.7163 without it, 1.7809 with the 0.1.x penalty rule); the
  // bound fails if the solve falls back to those.
  EXPECT_LE(out.summary.final_objective, 1.7963);
  EXPECT_LE(out.summary.final_objective, 1.70);
}

TEST(PaperExperiments, Test3WaypointAndSecondMeetingFromTest2) {
  Problem problem = testing::PaperBaseline();
  const Outcome test2 = Test2(&problem);
  testing::AddPaperTest3(&problem);
  const Outcome out = SolvePaper(&problem, test2.q);
  std::cout << "  authors' test 3: min 1.3 max 10.0 (78-step horizon)\n";
  ExpectFeasible(problem, out);
  // Vigil reaches 2.1373 (2.1415 before the initial repair; the CLI chain
  // 2.3971 before, 2.1336 after).  No published objective to compare.
  EXPECT_LE(out.summary.final_objective, 2.20);
}

}  // namespace
}  // namespace vigil
