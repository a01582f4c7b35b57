// The adversarial harness: what an attacker would try on the scenario
// loader, kept as tests.
//  - Type confusion: every field path of a scenario that uses every field
//    (maps, lists, scalars and keys) gets each of a set of wrong values.
//    A null or empty value must be rejected naming the path (the null
//    rule); any other value loads or is rejected with one line naming the
//    file.
//  - Mutation fuzz: whole scenarios (that one and the shipped ones) are
//    damaged by random edits; every result loads or is rejected with one
//    line; nothing else is thrown, and what loads is usable.
// Bounded by counts, not time: VIGIL_HARNESS_RUNS (default 3000) mutated
// scenarios from seed VIGIL_HARNESS_SEED (default 1).  CI runs it longer.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "full_scenario.h"
#include "vigil/scenario.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

using testing::kFullScenario;

// Wrong values of every type, and hostile ones.
const std::vector<std::string>& WrongValues() {
  static const std::vector<std::string> values = {
      "null",      "~",           "\"\"",         "[]",        "{}",
      "x",         "\"1\"",       "010",          "0x10",      "-1",
      "0",         "1e400",       "true",         "[[[[1]]]]", "\"\\e[2J\"",
      "\"\\xff\"", "99999999999", "[1, 2, 3, 4]", "{a: 1}",    "1e-320"};
  return values;
}

bool IsNull(const std::string& value) {
  return value == "null" || value == "~";
}

// Visits every node below the root with its path in the loader's notation.
void ForEachField(YAML::Node node, const std::string& path,
                  const std::function<void(YAML::Node, std::string)>& f) {
  if (!path.empty()) f(node, path);
  if (node.IsMap()) {
    for (auto entry : node) {
      const std::string key = entry.first.Scalar();
      ForEachField(entry.second, path.empty() ? key : path + "." + key, f);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      ForEachField(node[i], path + "[" + std::to_string(i) + "]", f);
    }
  }
}

// The text of kFullScenario with field number `index` replaced by `value`.
std::string Replaced(size_t index, const std::string& value) {
  YAML::Node root = YAML::Load(kFullScenario);
  size_t seen = 0;
  ForEachField(root, "", [&](YAML::Node node, std::string) {
    if (seen++ == index) node = YAML::Load(value);
  });
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

// What a load must give: a scenario whose straight-line start verifies to
// a number, or one ScenarioError line naming the file.  Anything else
// (another exception, a crash under the sanitizers) fails.
void ExpectLoadsOrOneLineError(const std::string& text, const std::string& what,
                               std::string* message = nullptr) {
  // A mutation may ask for a huge map or horizon within the hard limits:
  // the memory check refuses it here instead of letting it take the
  // machine's memory.
  LoadOptions options;
  options.max_memory_bytes = 256.0 * (1 << 20);
  try {
    const Scenario s = ParseScenario(text, "h.yaml", options);
    EXPECT_FALSE(std::isnan(Verify(s.problem, s.problem.StraightLine()).worst))
        << what;
    EXPECT_EQ(s.solver.Validate(), "") << what;
  } catch (const ScenarioError& error) {
    const std::string line = error.what();
    EXPECT_EQ(line.rfind("h.yaml", 0), 0u) << what << ": " << line;
    EXPECT_EQ(line.find('\n'), std::string::npos) << what << ": " << line;
    EXPECT_LT(line.size(), 2000u) << what;
    if (message != nullptr) *message = line;
  } catch (const std::exception& error) {
    ADD_FAILURE() << what << ": not a ScenarioError: " << error.what();
  }
}

TEST(AdversarialHarness, TheFullScenarioLoads) {
  EXPECT_NO_THROW(ParseScenario(kFullScenario, "h.yaml"));
}

TEST(AdversarialHarness, TypeConfusionOnEveryFieldPath) {
  std::vector<std::string> paths;
  ForEachField(YAML::Load(kFullScenario), "",
               [&](YAML::Node, std::string path) { paths.push_back(path); });
  ASSERT_GT(paths.size(), 100u);  // the walk reached the fields
  int rejected = 0;
  for (size_t i = 0; i < paths.size(); ++i) {
    for (const std::string& value : WrongValues()) {
      const std::string what = paths[i] + " = " + value;
      std::string message;
      ExpectLoadsOrOneLineError(Replaced(i, value), what, &message);
      rejected += !message.empty();
      if (IsNull(value)) {
        // The null rule: never read as absent, and the path is named.
        EXPECT_NE(message.find(paths[i] + ": "), std::string::npos)
            << what << ": " << (message.empty() ? "accepted" : message);
      }
    }
  }
  EXPECT_GT(rejected, 0);
}

int FromEnvironment(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text != nullptr ? std::atoi(text) : fallback;
}

std::vector<std::string> SeedScenarios() {
  std::vector<std::string> seeds = {kFullScenario};
  const std::filesystem::path shipped =
      std::filesystem::path(VIGIL_SOURCE_DIR) / "scenarios";
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(shipped)) {
    const auto ext = entry.path().extension();
    if (ext != ".yaml" && ext != ".json") continue;
    std::ifstream in(entry.path());
    seeds.emplace_back(std::istreambuf_iterator<char>(in),
                       std::istreambuf_iterator<char>());
  }
  return seeds;
}

// One random edit: a byte changed, a range deleted or repeated, two lines
// swapped, or a hostile token inserted.
void Mutate(std::mt19937* rng, std::string* text) {
  static const std::vector<std::string> tokens = {
      "null",    "~",    "[",           "]",      "{",    "}",    ": ",
      "- ",      "010",  "0x1f",        "1e400",  "\"",   "'",    "\n",
      "\n---\n", "&a ",  "*a",          "!!str ", "\xff", "\x1b", "<<: *a",
      "-0",      ".nan", "99999999999", ",",      "#",    "\t",   "? "};
  if (text->empty()) {
    *text = tokens[(*rng)() % tokens.size()];
    return;
  }
  auto at = [&] { return static_cast<size_t>((*rng)() % text->size()); };
  switch ((*rng)() % 5) {
    case 0:
      (*text)[at()] = static_cast<char>((*rng)() % 256);
      break;
    case 1: {
      const size_t from = at();
      text->erase(from, 1 + (*rng)() % 16);
      break;
    }
    case 2: {
      const size_t from = at();
      text->insert(from, text->substr(from, 1 + (*rng)() % 64));
      break;
    }
    case 3: {
      const size_t a = text->rfind('\n', at()), b = text->find('\n', at());
      if (a != std::string::npos && b != std::string::npos && a < b) {
        std::swap((*text)[a + 1], (*text)[b - 1]);
      }
      break;
    }
    default:
      text->insert(at(), tokens[(*rng)() % tokens.size()]);
  }
}

TEST(AdversarialHarness, MutationFuzzOfWholeScenarios) {
  const std::vector<std::string> seeds = SeedScenarios();
  ASSERT_GT(seeds.size(), 5u);
  const int runs = FromEnvironment("VIGIL_HARNESS_RUNS", 3000);
  std::mt19937 rng(
      static_cast<unsigned>(FromEnvironment("VIGIL_HARNESS_SEED", 1)));
  for (int run = 0; run < runs; ++run) {
    std::string text = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) Mutate(&rng, &text);
    ExpectLoadsOrOneLineError(text, "run " + std::to_string(run));
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "run " << run << " input:\n" << text;
      break;
    }
  }
}

}  // namespace
}  // namespace vigil
