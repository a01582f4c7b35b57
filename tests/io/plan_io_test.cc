#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "io/json_text.h"
#include "io_test_util.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

using testing::TempDir;

// The base scenario with a map, so plans carry information statistics.
Scenario MapScenario() {
  return ParseScenario(
      std::string(testing::kBaseScenario) +
          "map: {grid: {min: [0, 0], max: [5, 5], spacing: 1}}\n"
          "waypoints: [{name: w, point: [2, 2], radius: 0.5}]\n",
      "m.yaml");
}

// A trajectory with awkward doubles (not short decimals).
Trajectory Wiggly(const Problem& problem) {
  Trajectory q = problem.StraightLine();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.3, 0.3);
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int j = 1; j < q.horizon(); ++j) {
      for (int k = 0; k < q.dimension(); ++k) q.at(a, j)[k] += noise(rng);
    }
  }
  return q;
}

Plan SamplePlan(const Scenario& s) {
  SolverSummary summary;
  summary.status = SolverStatus::kMaxIterations;
  summary.message = "stopped";
  summary.iterations = 12;
  summary.final_objective = -1.25;
  summary.total_seconds = 0.5;
  summary.infeasible_constraints = {"w"};
  SolverState state;
  int rows = 0;
  for (int c = 0; c < s.problem.num_constraints(); ++c) {
    const Constraint& constraint = s.problem.constraint(c);
    state.layout.push_back(
        {constraint.name(), constraint.num_rows(), constraint.num_terms(), {}});
    rows += constraint.num_rows();
  }
  state.layout.back().appended_terms = {{{0, 3}, {0, 4}}, {{1, 2}}};
  state.carry["admm/iteration"] = {12.0};
  state.carry["admm/values"] = {1.0 / 3.0, -0.0, 5e-324,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
  for (int r = 0; r < rows; ++r) {
    state.z.push_back(0.1 * r + 1.0 / 3.0);
    state.u.push_back(-0.01 * r);
  }
  state.rho = {1.0, 2.5, 1e-3};
  return MakePlan(s.name, s.dt, s.problem, Wiggly(s.problem), &summary, &state);
}

TEST(PlanIo, MakePlanFillsEverything) {
  const Scenario s = MapScenario();
  const Plan plan = SamplePlan(s);
  EXPECT_EQ(plan.scenario, "base");
  EXPECT_EQ(plan.agent_names, (std::vector<std::string>{"r1", "r2"}));
  EXPECT_EQ(plan.status, ToString(SolverStatus::kMaxIterations));
  EXPECT_EQ(plan.iterations, 12);
  ASSERT_TRUE(plan.information.has_value());
  const auto stats = s.problem.information()->Statistics(plan.trajectory);
  EXPECT_EQ(plan.information->min, stats.min);
  EXPECT_EQ(plan.violations.worst, Verify(s.problem, plan.trajectory).worst);
  EXPECT_EQ(plan.infeasible, std::vector<std::string>{"w"});
  EXPECT_EQ(plan.timing.at("total"), 0.5);
  EXPECT_EQ(plan.state.layout.size(),
            static_cast<size_t>(s.problem.num_constraints()));
}

TEST(PlanIo, JsonRoundTripIsExact) {
  const Scenario s = MapScenario();
  const Plan plan = SamplePlan(s);
  const Plan back = PlanFromJson(PlanToJson(plan), "p.json");
  EXPECT_EQ(back.scenario, plan.scenario);
  EXPECT_EQ(back.horizon, plan.horizon);
  EXPECT_EQ(back.dimension, plan.dimension);
  EXPECT_EQ(back.dt, plan.dt);
  EXPECT_EQ(back.agent_names, plan.agent_names);
  EXPECT_EQ(back.trajectory.data(), plan.trajectory.data());  // bit-exact
  EXPECT_EQ(back.status, plan.status);
  EXPECT_EQ(back.message, plan.message);
  EXPECT_EQ(back.iterations, plan.iterations);
  EXPECT_EQ(back.objective, plan.objective);
  ASSERT_TRUE(back.information.has_value());
  EXPECT_EQ(back.information->softmin, plan.information->softmin);
  EXPECT_EQ(back.violations.worst, plan.violations.worst);
  ASSERT_EQ(back.violations.constraints.size(),
            plan.violations.constraints.size());
  for (size_t i = 0; i < back.violations.constraints.size(); ++i) {
    EXPECT_EQ(back.violations.constraints[i].name,
              plan.violations.constraints[i].name);
    EXPECT_EQ(back.violations.constraints[i].violation,
              plan.violations.constraints[i].violation);
  }
  EXPECT_EQ(back.infeasible, plan.infeasible);
  EXPECT_EQ(back.timing, plan.timing);
  EXPECT_EQ(back.state.z, plan.state.z);
  EXPECT_EQ(back.state.u, plan.state.u);
  EXPECT_EQ(back.state.rho, plan.state.rho);
  EXPECT_EQ(back.state.layout, plan.state.layout);
  EXPECT_EQ(back.state.carry, plan.state.carry);
}

TEST(PlanIo, JsonHasTheDocumentedFields) {
  const Scenario s = MapScenario();
  const auto json = nlohmann::json::parse(PlanToJson(SamplePlan(s)));
  EXPECT_EQ(json["format"], "vigil-plan/1");
  EXPECT_EQ(json["scenario"], "base");
  EXPECT_EQ(json["horizon"], 10);
  EXPECT_EQ(json["agents"][1]["name"], "r2");
  EXPECT_EQ(json["agents"][1]["positions"].size(), 11u);
  EXPECT_EQ(json["agents"][1]["positions"][0],
            nlohmann::json::array({5.0, 0.0}));
  for (const char* key : {"min", "max", "mean", "softmin"}) {
    EXPECT_TRUE(json["information"].contains(key)) << key;
  }
  EXPECT_TRUE(json["violations"].contains("worst"));
  EXPECT_TRUE(json["violations"]["constraints"][0].contains("violation"));
  EXPECT_TRUE(json["timing"].contains("total"));
  EXPECT_TRUE(json.contains("infeasible"));
}

TEST(PlanIo, FileRoundTrip) {
  TempDir dir;
  const Scenario s = MapScenario();
  const Plan plan = SamplePlan(s);
  WritePlan(plan, dir.path() / "plan.json");
  const Plan back = ReadPlan(dir.path() / "plan.json");
  EXPECT_EQ(back.trajectory.data(), plan.trajectory.data());
  EXPECT_EQ(dir.CountEntries(), 1);  // no temporary file left
}

// Doubles that are hard to print: extremes, subnormals, signed zero,
// integral values and long decimals.
std::vector<double> AwkwardDoubles(size_t n) {
  const std::vector<double> special = {0.0,
                                       -0.0,
                                       1.0,
                                       -3.0,
                                       123456789.0,
                                       1e22,
                                       0.1,
                                       1.0 / 3.0,
                                       5e-324,
                                       2.2250738585072014e-308,
                                       1.7976931348623157e308,
                                       -1e-300};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) {
    out.push_back(i < special.size()
                      ? special[i]
                      : std::pow(10.0, exponent(rng)) * (i % 2 ? -1.0 : 1.0));
  }
  return out;
}

void ExpectSameBits(const std::vector<double>& back,
                    const std::vector<double>& written) {
  ASSERT_EQ(back.size(), written.size());
  for (size_t i = 0; i < back.size(); ++i) {
    if (std::isnan(written[i])) {
      EXPECT_TRUE(std::isnan(back[i])) << i;
    } else {
      EXPECT_EQ(std::memcmp(&back[i], &written[i], sizeof(double)), 0)
          << i << ": " << back[i] << " != " << written[i];
    }
  }
}

// Big enough (a few MB) that the streamed writer hands its text over in
// many pieces; the file is exactly PlanToJson's text.
TEST(PlanIo, EveryDoubleOfAStreamedFileReadsBackBitForBit) {
  TempDir dir;
  const Scenario s = MapScenario();
  Plan plan = SamplePlan(s);
  const std::vector<double> awkward =
      AwkwardDoubles(plan.trajectory.data().size());
  plan.trajectory.data() = awkward;
  plan.state.z = AwkwardDoubles(150000);
  plan.state.u.assign(plan.state.z.rbegin(), plan.state.z.rend());
  plan.state.layout = {{"all", 150000, -1, {}}};
  plan.state.carry["admm/iterate"] = AwkwardDoubles(50000);
  plan.state.carry["admm/iterate"].push_back(
      std::numeric_limits<double>::quiet_NaN());
  const std::filesystem::path path = dir.path() / "plan.json";
  WritePlan(plan, path);
  std::ifstream file(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(file)),
                         std::istreambuf_iterator<char>());
  EXPECT_EQ(text, PlanToJson(plan));
  const Plan back = ReadPlan(path);
  ExpectSameBits(back.trajectory.data(), plan.trajectory.data());
  ExpectSameBits(back.state.z, plan.state.z);
  ExpectSameBits(back.state.u, plan.state.u);
  ExpectSameBits(back.state.rho, plan.state.rho);
  ASSERT_EQ(back.state.carry.size(), plan.state.carry.size());
  for (const auto& [name, values] : plan.state.carry) {
    SCOPED_TRACE(name);
    ExpectSameBits(back.state.carry.at(name), values);
  }
  EXPECT_EQ(back.state.layout, plan.state.layout);
}

// Integral doubles keep a ".0": every reader sees them as floating point.
TEST(PlanIo, IntegralDoublesStayFloatingPoint) {
  const Scenario s = MapScenario();
  const auto json = nlohmann::json::parse(PlanToJson(SamplePlan(s)));
  EXPECT_TRUE(json["agents"][0]["positions"][0][0].is_number_float());
  EXPECT_TRUE(json["solver_state"]["rho"][0].is_number_float());
  EXPECT_TRUE(json["iterations"].is_number_integer());
}

// A plan that cannot be written whole (an agent name that is not UTF-8
// fails half-way) leaves the previous file as it was and no temporary file.
TEST(PlanIo, FailedStreamedWriteLeavesTheOldFile) {
  TempDir dir;
  const Scenario s = MapScenario();
  Plan plan = SamplePlan(s);
  const std::filesystem::path path = dir.Write("plan.json", "old");
  plan.agent_names.back() = "\xff\xfe";
  EXPECT_ANY_THROW(WritePlan(plan, path));
  std::ifstream file(path);
  std::string text;
  std::getline(file, text);
  EXPECT_EQ(text, "old");
  EXPECT_EQ(dir.CountEntries(), 1);
}

// The streamed layout is nlohmann's dump(1): a tree written whole, and the
// same tree written member by member, give dump(1)'s text.
TEST(JsonText, StreamedMembersAndTreesHaveTheDumpLayout) {
  const nlohmann::ordered_json tree = {
      {"a", 1},
      {"b",
       {{"c", nlohmann::ordered_json::array({0.5, -2.25, 1.0})},
        {"d", nlohmann::ordered_json::array()},
        {"e", nlohmann::ordered_json::object()},
        {"f", "text \"quoted\"\n"}}}};
  std::string whole, streamed;
  {
    internal::JsonText out([&whole](std::string_view p) { whole.append(p); });
    out.BeginArray();
    out.Value(tree);
    out.EndArray();
    out.Flush();
  }
  {
    internal::JsonText out(
        [&streamed](std::string_view p) { streamed.append(p); });
    out.BeginArray();
    out.BeginObject();
    out.Key("a");
    out.Integer(1);
    out.Key("b");
    out.BeginObject();
    out.Key("c");
    out.Numbers({0.5, -2.25, 1.0});
    out.Key("d");
    out.BeginArray();
    out.EndArray();
    out.Key("e");
    out.BeginObject();
    out.EndObject();
    out.Key("f");
    out.String("text \"quoted\"\n");
    out.EndObject();
    out.EndObject();
    out.EndArray();
    out.Flush();
  }
  const std::string expected = nlohmann::ordered_json::array({tree}).dump(1);
  EXPECT_EQ(whole, expected);
  EXPECT_EQ(streamed, expected);
}

void ExpectPlanError(const std::string& text, const std::string& expected) {
  try {
    PlanFromJson(text, "p.json");
    FAIL() << "accepted: " << text;
  } catch (const PlanError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.kind(), PlanError::Kind::kBadData);
    EXPECT_EQ(message.rfind("p.json: ", 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
}

constexpr char kTinyPlan[] = R"({"format": "vigil-plan/1", "horizon": 2,
  "agents": [{"name": "a", "positions": [[0, 0], [1, 0], [2, 0]]}]})";

TEST(PlanIo, MinimalPlanReads) {
  const Plan plan = PlanFromJson(kTinyPlan, "p.json");
  EXPECT_EQ(plan.trajectory.num_agents(), 1);
  EXPECT_EQ(plan.trajectory.at(0, 2)[0], 2.0);
  EXPECT_TRUE(plan.state.empty());
  EXPECT_TRUE(plan.status.empty());
}

TEST(PlanIo, ReaderRejections) {
  std::string text = kTinyPlan;
  ExpectPlanError("{\"format\": ", "JSON syntax error");
  ExpectPlanError("[1, 2]", "expected a JSON object");
  ExpectPlanError(R"({"horizon": 2})", "format: missing");
  ExpectPlanError(R"({"format": "vigil-plan/9", "horizon": 2})",
                  "format: expected 'vigil-plan/1'");
  ExpectPlanError(R"({"format": "vigil-plan/1", "horizon": 2.5})",
                  "horizon: expected an integer");
  ExpectPlanError(R"({"format": "vigil-plan/1", "horizon": 2, "agents": []})",
                  "agents: expected at least one agent");
  ExpectPlanError(R"({"format": "vigil-plan/1", "horizon": 3,
    "agents": [{"name": "a", "positions": [[0, 0], [1, 0], [2, 0]]}]})",
                  "agents[0].positions: expected horizon + 1 = 4 positions");
  ExpectPlanError(R"({"format": "vigil-plan/1", "horizon": 2,
    "agents": [{"name": "a", "positions": [[0, 0], [1], [2, 0]]}]})",
                  "agents[0].positions[1]: expected 2 coordinates, got 1");
  ExpectPlanError(R"({"format": "vigil-plan/1", "horizon": 2,
    "agents": [{"name": "a", "positions": [[0, 0], [null, 0], [2, 0]]}]})",
                  "agents[0].positions[1][0]: expected a finite number");
  ExpectPlanError(R"({"format": "vigil-plan/1", "horizon": 2,
    "agents": [{"positions": [[0, 0], [1, 0], [2, 0]]}]})",
                  "agents[0].name: missing");
}

TEST(PlanIo, MissingPlanFile) {
  try {
    ReadPlan("/nonexistent/p.json");
    FAIL();
  } catch (const PlanError& error) {
    EXPECT_EQ(error.kind(), PlanError::Kind::kMissingFile);
  }
}

TEST(PlanIo, TrajectoryMatchesAgentsByName) {
  const Scenario s = MapScenario();
  Plan plan = SamplePlan(s);
  // Reverse the plan's agent order: the mapping must follow names.
  Plan reversed = plan;
  reversed.agent_names = {"r2", "r1"};
  for (int j = 0; j <= plan.horizon; ++j) {
    reversed.trajectory.position(0, j) = plan.trajectory.position(1, j);
    reversed.trajectory.position(1, j) = plan.trajectory.position(0, j);
  }
  const Trajectory q = PlanTrajectoryFor(reversed, s.problem, false, "p");
  EXPECT_EQ(q.data(), plan.trajectory.data());

  reversed.agent_names = {"r2", "r3"};
  EXPECT_THROW(PlanTrajectoryFor(reversed, s.problem, false, "p"), PlanError);
}

TEST(PlanIo, TrajectoryRejectsOtherShapes) {
  const Scenario s = MapScenario();
  const Plan tiny = PlanFromJson(kTinyPlan, "p.json");
  EXPECT_THROW(PlanTrajectoryFor(tiny, s.problem, true, "p"), PlanError);
  Plan plan = SamplePlan(s);
  plan.dimension = 3;
  EXPECT_THROW(PlanTrajectoryFor(plan, s.problem, true, "p"), PlanError);
}

TEST(PlanIo, OtherHorizonIsResampledOnlyWhenAllowed) {
  // Plan on 5 steps, problem on 10: every new step lies on the old path at
  // the same fraction of the mission.
  const Scenario s = MapScenario();
  Scenario coarse = ParseScenario(
      std::string(testing::kBaseScenario)
          .replace(std::string(testing::kBaseScenario).find("horizon: 10"), 11,
                   "horizon: 5"),
      "c.yaml");
  const Plan plan = MakePlan("c", 1.0, coarse.problem, Wiggly(coarse.problem),
                             nullptr, nullptr);
  EXPECT_THROW(PlanTrajectoryFor(plan, s.problem, false, "p"), PlanError);
  const Trajectory q = PlanTrajectoryFor(plan, s.problem, true, "p");
  for (int a = 0; a < 2; ++a) {
    for (int j = 0; j <= 10; ++j) {
      const int low = j / 2;
      const Eigen::VectorXd expected =
          j % 2 == 0
              ? Eigen::VectorXd(plan.trajectory.position(a, low))
              : Eigen::VectorXd(0.5 * (plan.trajectory.position(a, low) +
                                       plan.trajectory.position(a, low + 1)));
      EXPECT_LT((q.position(a, j) - expected).norm(), 1e-12) << a << " " << j;
    }
  }
}

TEST(PlanIo, CarriedNanReadsBackNan) {
  const Scenario s = MapScenario();
  Plan plan = SamplePlan(s);
  plan.state.carry["admm/nan"] = {std::nan("")};
  const Plan back = PlanFromJson(PlanToJson(plan), "p.json");
  ASSERT_EQ(back.state.carry.at("admm/nan").size(), 1u);
  EXPECT_TRUE(std::isnan(back.state.carry.at("admm/nan")[0]));
}

// A layout without term counts (plans written before they were recorded)
// reads, and the solver ignores that state, saying so.
TEST(PlanIo, AStateWithoutTermCountsIsReadAndIgnored) {
  Scenario s = MapScenario();
  auto json = nlohmann::json::parse(PlanToJson(SamplePlan(s)));
  for (auto& block : json["solver_state"]["layout"]) {
    block.erase("terms");
    block.erase("appended_terms");
  }
  json["solver_state"].erase("carry");
  const Plan plan = PlanFromJson(json.dump(), "old.json");
  ASSERT_FALSE(plan.state.empty());
  EXPECT_EQ(plan.state.layout.front().terms, -1);
  Trajectory q = PlanTrajectoryFor(plan, s.problem, false, "old.json");
  SolverState state = plan.state;
  SolverOptions options;
  options.max_iterations = 2;
  SolverSummary summary;
  Solve(options, &s.problem, &q, &summary, &state);
  EXPECT_EQ(summary.warm_start_status, WarmStartStatus::kIgnored);
}

TEST(PlanIo, NonFiniteStateIsNotWritten) {
  const Scenario s = MapScenario();
  Plan plan = SamplePlan(s);
  plan.state.u[0] = std::nan("");
  EXPECT_TRUE(PlanFromJson(PlanToJson(plan), "p").state.empty());
}

// Every number reads back as the same double (the shortest round-trip
// form; 12 significant digits would not).
TEST(PlanCsv, OneRowPerAgentAndStepAndNumbersRoundTrip) {
  const Scenario s = MapScenario();
  Plan plan = SamplePlan(s);
  plan.dt = 0.1;
  const std::string csv = PlanToCsv(plan);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "agent,step,t,x,y");
  int rows = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string name, step, t, x, y;
    std::getline(row, name, ',');
    std::getline(row, step, ',');
    std::getline(row, t, ',');
    std::getline(row, x, ',');
    std::getline(row, y, ',');
    const int a = rows / 11, j = rows % 11;
    EXPECT_EQ(name, plan.agent_names[a]);
    EXPECT_EQ(std::stoi(step), j);
    EXPECT_EQ(std::strtod(t.c_str(), nullptr), j * plan.dt) << line;
    EXPECT_EQ(std::strtod(x.c_str(), nullptr), plan.trajectory.at(a, j)[0])
        << line;
    EXPECT_EQ(std::strtod(y.c_str(), nullptr), plan.trajectory.at(a, j)[1])
        << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2 * 11);
}

TEST(PlanCsv, ThreeDimensionsAndQuotedNames) {
  Plan plan;
  plan.horizon = 1;
  plan.dimension = 3;
  plan.agent_names = {"a,\"b\""};
  plan.trajectory = Trajectory(1, 1, 3);
  plan.trajectory.at(0, 1)[2] = 4.5;
  EXPECT_EQ(PlanToCsv(plan),
            "agent,step,t,x,y,z\n\"a,\"\"b\"\"\",0,0,0,0,0\n"
            "\"a,\"\"b\"\"\",1,1,0,0,4.5\n");
}

}  // namespace
}  // namespace vigil
