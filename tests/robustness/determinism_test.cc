// Determinism: the same scenario and options give a
// byte-identical plan JSON, the "timing" object aside, from run to run and
// for num_threads 1 and 2; through the library (MakePlan + PlanToJson) and
// through `vigil solve`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "vigil/generator.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

namespace fs = std::filesystem;

// The plan text without its "timing" object (wall-clock seconds).  The
// rest is compared byte for byte: ordered_json keeps the key order and
// writes doubles with round-trip precision, so two texts that differ
// anywhere else still differ here.
std::string WithoutTiming(const std::string& plan_json) {
  nlohmann::ordered_json plan = nlohmann::ordered_json::parse(plan_json);
  EXPECT_TRUE(plan.contains("timing"));
  plan.erase("timing");
  return plan.dump(1);
}

// A scenario with a map, zones, meetings and waypoints (many threads'
// worth of objective work), small enough to solve in well under a second.
std::string GeneratedScenarioText() {
  GeneratorOptions options;
  options.agents = 4;
  options.steps = 30;
  options.seed = 7;
  return GenerateScenario(options).yaml;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string SolveToPlanJson(const std::string& text, int threads) {
  Scenario s = ParseScenario(text, "determinism.yaml");
  s.solver.num_threads = threads;
  s.solver.max_iterations = 150;
  Trajectory q = s.problem.StraightLine();
  SolverSummary summary;
  SolverState state;
  Solve(s.solver, &s.problem, &q, &summary, &state);
  EXPECT_NE(summary.status, SolverStatus::kInvalidInput) << summary.message;
  return PlanToJson(MakePlan(s.name, s.dt, s.problem, q, &summary, &state));
}

class Determinism : public ::testing::TestWithParam<const char*> {
 protected:
  std::string Text() const {
    const std::string which = GetParam();
    if (which == "generated") return GeneratedScenarioText();
    return ReadFile(fs::path(VIGIL_SOURCE_DIR) / "scenarios" / which);
  }
};

TEST_P(Determinism, LibraryPlanIsIdenticalAcrossRunsAndThreads) {
  const std::string text = Text();
  const std::string first = WithoutTiming(SolveToPlanJson(text, 1));
  EXPECT_EQ(WithoutTiming(SolveToPlanJson(text, 1)), first);
  EXPECT_EQ(WithoutTiming(SolveToPlanJson(text, 2)), first);
}

#ifdef VIGIL_CLI
class CliDeterminism : public Determinism {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "vigil-det-XXXXXX");
    dir_ = ::mkdtemp(pattern.data());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `vigil solve` with `threads`; returns the plan without its timing.
  std::string SolveWithCli(const fs::path& scenario, int threads) {
    const fs::path plan = dir_ / ("plan" + std::to_string(runs_++) + ".json");
    const std::string command = std::string("'") + VIGIL_CLI + "' solve '" +
                                scenario.string() + "' -o '" + plan.string() +
                                "' --threads " + std::to_string(threads) +
                                " --max-iterations 150 >/dev/null 2>&1";
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status)) << command;
    // 0 converged, 1 solved but not converged: both write the plan.
    EXPECT_LE(WEXITSTATUS(status), 1) << command;
    return WithoutTiming(ReadFile(plan));
  }

  fs::path dir_;
  int runs_ = 0;
};

TEST_P(CliDeterminism, CliPlanIsIdenticalAcrossRunsAndThreads) {
  const fs::path scenario = dir_ / "scenario.yaml";
  std::ofstream(scenario) << Text();
  const std::string first = SolveWithCli(scenario, 1);
  EXPECT_EQ(SolveWithCli(scenario, 1), first);
  EXPECT_EQ(SolveWithCli(scenario, 2), first);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CliDeterminism,
                         ::testing::Values("generated", "examples/small.json"));
#endif

INSTANTIATE_TEST_SUITE_P(Scenarios, Determinism,
                         ::testing::Values("generated", "examples/small.json",
                                           "paper/test1.yaml",
                                           "examples/drones-3d.yaml"));

}  // namespace
}  // namespace vigil
