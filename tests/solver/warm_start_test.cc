// Exact warm starts: N + N iterations from a saved state equal 2 N
// iterations in one solve (positions, objective, status, iteration count),
// for both methods, through the Solver API on the same problem and through
// a plan file read into a new copy of the scenario.  The problems cover a
// presolve that trims union members (generated), zones, separation (terms
// appended while solving) and 3-D.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "vigil/generator.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"

namespace vigil {
namespace {

constexpr double kTolerance = 1e-9;

struct Case {
  const char* name;
  const char* suite_file;  // under bench/suite/problems, or null: generated
  bool trimmed = false;    // the presolve excludes union members
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

const Case kCases[] = {
    {"generated", nullptr},
    {"trimmed_waypoint", "kinds/waypoint-any-2d.yaml", true},
    {"trimmed_meeting_and_waypoint", "cases/zero-radius-distance.yaml", true},
    {"zone_rotated_2d", "kinds/zone-rotated-2d.yaml"},
    {"separation_crossing_2d", "special/crossing-2d.yaml"},
    {"mixed_3d", "kinds/mixed-3d.yaml"},
    {"separation_3d", "kinds/separation-3d.yaml"},
};

// A new copy of the case's scenario: every solve below starts from its own.
Scenario Load(const Case& c) {
  if (c.suite_file == nullptr) {
    GeneratorOptions generator;  // 3 agents x 40 steps, seed 1
    return ParseScenario(GenerateScenario(generator).yaml, "generated.yaml");
  }
  return LoadScenario(std::string(VIGIL_SOURCE_DIR) + "/bench/suite/problems/" +
                      c.suite_file);
}

// Iterations of the first half: short of convergence for both methods.
int HalfIterations(SolverMethod method) {
  return method == SolverMethod::kAdmm ? 12 : 3;
}

SolverOptions Options(const Scenario& s, SolverMethod method, int iterations) {
  SolverOptions options = s.solver;
  options.method = method;
  options.max_iterations = iterations;
  return options;
}

struct Result {
  Trajectory q;
  SolverSummary summary;
};

Result WholeSolve(const Case& c, SolverMethod method) {
  Scenario s = Load(c);
  Result r{s.problem.StraightLine(), {}};
  Solve(Options(s, method, 2 * HalfIterations(method)), &s.problem, &r.q,
        &r.summary);
  return r;
}

void ExpectSame(const Result& resumed, const Result& whole) {
  EXPECT_EQ(resumed.summary.warm_start_status, WarmStartStatus::kResumed)
      << resumed.summary.warm_start;
  EXPECT_EQ(resumed.summary.status, whole.summary.status);
  EXPECT_EQ(resumed.summary.iterations, whole.summary.iterations);
  EXPECT_NEAR(resumed.summary.final_objective, whole.summary.final_objective,
              kTolerance);
  ASSERT_EQ(resumed.q.data().size(), whole.q.data().size());
  for (size_t i = 0; i < whole.q.data().size(); ++i) {
    ASSERT_NEAR(resumed.q.data()[i], whole.q.data()[i], kTolerance) << i;
  }
  EXPECT_EQ(resumed.summary.objective_history.size(),
            whole.summary.objective_history.size());
}

class WarmStartTest
    : public testing::TestWithParam<std::tuple<Case, SolverMethod>> {};

TEST_P(WarmStartTest, ThroughTheSolverApi) {
  const auto& [c, method] = GetParam();
  Scenario s = Load(c);
  const int half = HalfIterations(method);
  Solver solver;
  ASSERT_EQ(solver.Setup(Options(s, method, half), &s.problem), "");
  Result resumed{s.problem.StraightLine(), {}};
  solver.Solve(&resumed.q, &resumed.summary);
  ASSERT_EQ(resumed.summary.status, SolverStatus::kMaxIterations)
      << "the first half must end at its limit to be continued";
  if (c.trimmed) {
    ASSERT_GT(resumed.summary.presolve_excluded_terms, 0);
  }
  solver.WarmStart(resumed.q, solver.state());
  solver.Solve(&resumed.q, &resumed.summary);
  ExpectSame(resumed, WholeSolve(c, method));
}

TEST_P(WarmStartTest, ThroughAPlanFile) {
  const auto& [c, method] = GetParam();
  const int half = HalfIterations(method);
  std::string text;
  {
    Scenario s = Load(c);
    Trajectory q = s.problem.StraightLine();
    SolverSummary summary;
    SolverState state;
    Solve(Options(s, method, half), &s.problem, &q, &summary, &state);
    ASSERT_EQ(summary.status, SolverStatus::kMaxIterations);
    text = PlanToJson(MakePlan(s.name, s.dt, s.problem, q, &summary, &state));
  }
  Scenario fresh = Load(c);
  const Plan plan = PlanFromJson(text, "first.plan");
  Result resumed{PlanTrajectoryFor(plan, fresh.problem, false, "first.plan"),
                 {}};
  SolverState state = plan.state;
  Solve(Options(fresh, method, half), &fresh.problem, &resumed.q,
        &resumed.summary, &state);
  ExpectSame(resumed, WholeSolve(c, method));
}

std::string CaseName(
    const testing::TestParamInfo<std::tuple<Case, SolverMethod>>& info) {
  return std::string(std::get<0>(info.param).name) + "_" +
         ToString(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(
    Problems, WarmStartTest,
    testing::Combine(testing::ValuesIn(kCases),
                     testing::Values(SolverMethod::kAdmm,
                                     SolverMethod::kAugmentedLagrangian)),
    CaseName);

// A state whose layout does not describe the problem is ignored, with the
// reason, and the solve starts cold from the trajectory given.
TEST(WarmStart, AStateOfAnotherProblemIsIgnored) {
  Scenario zones = Load(kCases[3]);
  Trajectory q = zones.problem.StraightLine();
  SolverSummary summary;
  SolverState state;
  SolverOptions options = zones.solver;
  options.max_iterations = 5;
  Solve(options, &zones.problem, &q, &summary, &state);
  ASSERT_FALSE(state.empty());

  Scenario other = Load(kCases[4]);
  Trajectory start = other.problem.StraightLine();
  Trajectory cold = start;
  SolverSummary warm, fresh;
  SolverState given = state;
  Solve(options, &other.problem, &start, &warm, &given);
  EXPECT_EQ(warm.warm_start_status, WarmStartStatus::kIgnored);
  EXPECT_FALSE(warm.warm_start.empty());
  Scenario again = Load(kCases[4]);
  Solve(options, &again.problem, &cold, &fresh);
  EXPECT_EQ(fresh.warm_start_status, WarmStartStatus::kCold);
  EXPECT_EQ(start.data(), cold.data());
}

// The layout counts the solver's rows: a union (meeting) owns one row, and
// the rows add up to the state's z.
TEST(WarmStart, TheLayoutHasTheSolversRows) {
  Problem problem(2, 10, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 2), Eigen::Vector2d(5, 2), {}});
  problem.AddMeeting("m", 0, 1, {4, 6}, 0.5);
  Trajectory q = problem.StraightLine();
  SolverSummary summary;
  SolverState state;
  Solve(SolverOptions{}, &problem, &q, &summary, &state);
  ASSERT_EQ(state.layout.size(),
            static_cast<size_t>(problem.num_constraints()));
  int rows = 0;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const StateBlock& block = state.layout[c];
    EXPECT_EQ(block.name, problem.constraint(c).name());
    EXPECT_EQ(block.terms, problem.constraint(c).num_terms());
    EXPECT_EQ(block.rows, problem.constraint(c).type() == "meeting"
                              ? 1
                              : problem.constraint(c).num_rows());
    rows += block.rows;
  }
  EXPECT_EQ(static_cast<size_t>(rows), state.z.size());
  EXPECT_EQ(state.num_rows(), rows);
}

}  // namespace
}  // namespace vigil
