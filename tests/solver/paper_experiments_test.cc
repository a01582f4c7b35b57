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
  if (std::getenv("VIGIL_SOLVER_LOG")) options.log = &std::cout;
  Outcome out;
  Solve(options, problem, &q, &out.summary);
  out.q = q;
  const auto stats = problem->information()->Statistics(q);
  std::cout << out.summary.BriefReport() << "\n  information min " << stats.min
            << " max " << stats.max << " mean " << stats.mean << ", polish "
            << (out.summary.polish_succeeded ? "yes" : "no")
            << " (max displacement " << out.summary.polish_max_displacement
            << " m)\n";
  return out;
}

void ExpectFeasible(const Problem& problem, const Outcome& out) {
  EXPECT_EQ(out.summary.status, SolverStatus::kConverged)
      << out.summary.FullReport();
  const VerificationReport report = Verify(problem, out.q);
  EXPECT_LE(report.worst, 1e-6) << report.Table(1e-6);
  EXPECT_DOUBLE_EQ(report.worst, out.summary.worst_violation);
}

TEST(PaperExperiments, ChainOfThreeTests) {
  Problem problem = testing::PaperBaseline();
  const Outcome test1 = SolvePaper(&problem, problem.StraightLine());
  std::cout << "  authors' test 1: min 1.85 max 5.51\n";
  ExpectFeasible(problem, test1);

  testing::AddPaperTest2(&problem);
  const Outcome test2 = SolvePaper(&problem, test1.q);
  std::cout << "  authors' test 2: min 1.46 max 7.26\n";
  ExpectFeasible(problem, test2);

  testing::AddPaperTest3(&problem);
  const Outcome test3 = SolvePaper(&problem, test2.q);
  std::cout << "  authors' test 3: min 1.3 max 10.0 (different horizon)\n";
  ExpectFeasible(problem, test3);
}

}  // namespace
}  // namespace vigil
