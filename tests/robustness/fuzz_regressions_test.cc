// Every input the fuzzers ever found (fuzz/regressions/<target>/) goes
// through the normal parser and must end in a clean outcome: success, or
// the parser's own one-line error.  A crash, a hang, a sanitizer report
// (under the asan preset) or any other exception fails the test.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/solver_options_fields.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> Inputs(const std::string& target) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(VIGIL_FUZZ_REGRESSIONS_DIR) / target;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const bool hidden = entry.path().filename().string().starts_with(".");
    if (entry.is_regular_file() && !hidden) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void ExpectOneLine(const std::string& message, const fs::path& input) {
  EXPECT_FALSE(message.empty()) << input;
  EXPECT_EQ(message.find('\n'), std::string::npos) << input << ": " << message;
}

TEST(FuzzRegressions, ScenarioInputsEndCleanly) {
  for (const fs::path& input : Inputs("scenario")) {
    try {
      const Scenario scenario = ParseScenario(Read(input), input);
      EXPECT_TRUE(scenario.solver.Validate().empty()) << input;
    } catch (const ScenarioError& error) {
      ExpectOneLine(error.what(), input);
    }
  }
}

TEST(FuzzRegressions, PlanInputsEndCleanly) {
  for (const fs::path& input : Inputs("plan")) {
    try {
      const Plan plan = PlanFromJson(Read(input), input.string());
      // What the library writes, it reads back unchanged.
      const std::string once = PlanToJson(plan);
      EXPECT_EQ(PlanToJson(PlanFromJson(once, "round-trip")), once) << input;
    } catch (const PlanError& error) {
      ExpectOneLine(error.what(), input);
    }
  }
}

TEST(FuzzRegressions, SolverOptionInputsEndCleanly) {
  for (const fs::path& input : Inputs("solver_options")) {
    YAML::Node node;
    try {
      node = YAML::Load(Read(input));
    } catch (const YAML::Exception&) {
      continue;  // the loader reports these as ScenarioError
    }
    const std::string file = input.string();
    SolverOptions options;
    try {
      internal::ReadSolverOptions(internal::YamlField(node, "solver", &file),
                                  &options);
      EXPECT_TRUE(options.Validate().empty()) << input;
    } catch (const ScenarioError& error) {
      ExpectOneLine(error.what(), input);
    }
  }
}

// The regression folders exist (so an input dropped there is picked up).
TEST(FuzzRegressions, FoldersExist) {
  for (const char* target : {"scenario", "plan", "solver_options"}) {
    EXPECT_TRUE(fs::is_directory(fs::path(VIGIL_FUZZ_REGRESSIONS_DIR) / target))
        << target;
  }
}

}  // namespace
}  // namespace vigil
