#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io_test_util.h"
#include "vigil/constraints.h"
#include "vigil/information_objective.h"
#include "vigil/scenario.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

// Every field of the format, with values unlike the defaults.
constexpr char kFullYaml[] = R"(format: vigil-scenario/1
name: full
description: every field
dimension: 2
horizon: 20
dt: 0.5
max_step: 1.5
agents:
  - {name: r1, start: [0, 0], goal: [9, 9]}
  - {name: r2, start: [9, 0], max_step: 0.75}
map:
  grid: {min: [0, 0], max: [9, 9], spacing: 3.0}
  sigma: 1.5
  gain: 2.0
  process_noise: 0.02
  fusion: per_agent
  softmin_temperature: 3.0
  sensor_range: 4.0
  measure_start: true
  measure_goal: true
  weight: 0.5
obstacles:
  - {name: zone1, box: {min: [4, 4], max: [5, 5]}, margin: 0.1, segments: false}
  - {name: zone2, polygon: [[1, 6], [2, 6], [2, 7], [1, 7]]}
  - {name: zone3, halfspaces: [{normal: [1, 0], offset: 8}, {normal: [-1, 0], offset: -7}, {normal: [0, 1], offset: 3}, {normal: [0, -1], offset: -2}]}
waypoints:
  - {name: w1, point: [7, 7], radius: 0.3, window: [2, 18], agent: r2}
  - {name: w2, point: [3, 3], radius: 0.5}
meetings:
  - {name: m12, agents: [r1, r2], window: [8, 12], distance: 0.2}
bounds: {min: [-1, -1], max: [10, 10]}
separation: 0.3
initial: {plan: plans/previous.json}
solver: {max_iterations: 77, initial_rho: 0.05, adaptive_rho: false, num_threads: 2, feasibility_tolerance: 1.0e-5}
)";

// The same scenario as JSON (tabs, no comments, keys in another order).
constexpr char kFullJson[] = R"({
	"name": "full", "format": "vigil-scenario/1", "description": "every field",
	"dimension": 2, "horizon": 20, "dt": 0.5, "max_step": 1.5,
	"agents": [
		{"name": "r1", "start": [0, 0], "goal": [9, 9]},
		{"name": "r2", "start": [9, 0], "max_step": 0.75}
	],
	"map": {"grid": {"min": [0, 0], "max": [9, 9], "spacing": 3.0},
		"sigma": 1.5, "gain": 2.0, "process_noise": 0.02, "fusion": "per_agent",
		"softmin_temperature": 3.0, "sensor_range": 4.0, "measure_start": true,
		"measure_goal": true, "weight": 0.5},
	"obstacles": [
		{"name": "zone1", "box": {"min": [4, 4], "max": [5, 5]}, "margin": 0.1, "segments": false},
		{"name": "zone2", "polygon": [[1, 6], [2, 6], [2, 7], [1, 7]]},
		{"name": "zone3", "halfspaces": [{"normal": [1, 0], "offset": 8}, {"normal": [-1, 0], "offset": -7},
			{"normal": [0, 1], "offset": 3}, {"normal": [0, -1], "offset": -2}]}
	],
	"waypoints": [
		{"name": "w1", "point": [7, 7], "radius": 0.3, "window": [2, 18], "agent": "r2"},
		{"name": "w2", "point": [3, 3], "radius": 0.5}
	],
	"meetings": [{"name": "m12", "agents": ["r1", "r2"], "window": [8, 12], "distance": 0.2}],
	"bounds": {"min": [-1, -1], "max": [10, 10]},
	"separation": 0.3,
	"initial": {"plan": "plans/previous.json"},
	"solver": {"max_iterations": 77, "initial_rho": 0.05, "adaptive_rho": false, "num_threads": 2,
		"feasibility_tolerance": 1.0e-5}
}
)";

template <typename T>
const T& Get(const Problem& problem, const std::string& name) {
  const Constraint* c = problem.FindConstraint(name);
  EXPECT_NE(c, nullptr) << name;
  const T* typed = dynamic_cast<const T*>(c);
  EXPECT_NE(typed, nullptr) << name;
  return *typed;
}

TEST(ScenarioLoader, ReadsEveryField) {
  const Scenario s = ParseScenario(kFullYaml, "/data/full.yaml");
  const Problem& p = s.problem;
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.description, "every field");
  EXPECT_EQ(s.source, "/data/full.yaml");
  EXPECT_DOUBLE_EQ(s.dt, 0.5);
  EXPECT_EQ(p.dimension(), 2);
  EXPECT_EQ(p.horizon(), 20);
  EXPECT_DOUBLE_EQ(p.default_max_step(), 1.5);

  ASSERT_EQ(p.num_agents(), 2);
  EXPECT_EQ(p.agent(0).name, "r1");
  EXPECT_EQ(p.agent(0).start, Eigen::Vector2d(0, 0));
  ASSERT_TRUE(p.agent(0).goal.has_value());
  EXPECT_EQ(*p.agent(0).goal, Eigen::Vector2d(9, 9));
  EXPECT_FALSE(p.agent(1).goal.has_value());
  EXPECT_DOUBLE_EQ(p.max_step(0), 1.5);
  EXPECT_DOUBLE_EQ(p.max_step(1), 0.75);

  const auto& zone1 = Get<ZoneConstraint>(p, "zone1");
  EXPECT_TRUE(zone1.zone().Contains(Eigen::Vector2d(4.5, 4.5)));
  EXPECT_FALSE(zone1.zone().Contains(Eigen::Vector2d(5.5, 4.5)));
  EXPECT_DOUBLE_EQ(zone1.options().margin, 0.1);
  EXPECT_FALSE(zone1.options().segments);
  const auto& zone2 = Get<ZoneConstraint>(p, "zone2");
  EXPECT_TRUE(zone2.zone().Contains(Eigen::Vector2d(1.5, 6.5)));
  EXPECT_FALSE(zone2.zone().Contains(Eigen::Vector2d(2.5, 6.5)));
  EXPECT_TRUE(zone2.options().segments);
  const auto& zone3 = Get<ZoneConstraint>(p, "zone3");
  EXPECT_TRUE(zone3.zone().Contains(Eigen::Vector2d(7.5, 2.5)));
  EXPECT_FALSE(zone3.zone().Contains(Eigen::Vector2d(7.5, 3.5)));

  const auto& w1 = Get<WaypointConstraint>(p, "w1");
  EXPECT_EQ(w1.point(), Eigen::Vector2d(7, 7));
  EXPECT_DOUBLE_EQ(w1.radius(), 0.3);
  EXPECT_EQ(w1.window(), (StepWindow{2, 18}));
  EXPECT_EQ(w1.agents(), std::vector<int>{1});
  const auto& w2 = Get<WaypointConstraint>(p, "w2");
  EXPECT_EQ(w2.window(), (StepWindow{0, 20}));       // default: whole mission
  EXPECT_EQ(w2.agents(), (std::vector<int>{0, 1}));  // default: any agent

  const auto& m = Get<MeetingConstraint>(p, "m12");
  EXPECT_EQ(m.agent_a(), 0);
  EXPECT_EQ(m.agent_b(), 1);
  EXPECT_EQ(m.window(), (StepWindow{8, 12}));
  EXPECT_DOUBLE_EQ(m.distance(), 0.2);

  const auto& bounds = Get<BoundsConstraint>(p, "bounds");
  EXPECT_EQ(bounds.min(), Eigen::Vector2d(-1, -1));
  EXPECT_EQ(bounds.max(), Eigen::Vector2d(10, 10));
  EXPECT_DOUBLE_EQ(Get<SeparationConstraint>(p, "separation").distance(), 0.3);
  EXPECT_NE(p.FindConstraint("travel/r1"), nullptr);

  ASSERT_NE(p.information(), nullptr);
  const InformationOptions& info = p.information()->options();
  ASSERT_TRUE(info.grid.has_value());
  EXPECT_EQ(info.grid->min, Eigen::Vector2d(0, 0));
  EXPECT_EQ(info.grid->max, Eigen::Vector2d(9, 9));
  EXPECT_DOUBLE_EQ(info.grid->spacing, 3.0);
  EXPECT_DOUBLE_EQ(info.sigma, 1.5);
  EXPECT_DOUBLE_EQ(info.gain, 2.0);
  EXPECT_DOUBLE_EQ(info.process_noise, 0.02);
  EXPECT_EQ(info.fusion, Fusion::kPerAgent);
  EXPECT_DOUBLE_EQ(info.softmin_temperature, 3.0);
  ASSERT_TRUE(info.sensor_range.has_value());
  EXPECT_DOUBLE_EQ(*info.sensor_range, 4.0);
  EXPECT_TRUE(info.measure_start);
  EXPECT_TRUE(info.measure_goal);
  EXPECT_DOUBLE_EQ(info.weight, 0.5);

  ASSERT_TRUE(s.initial_plan.has_value());
  EXPECT_EQ(*s.initial_plan,
            std::filesystem::path("/data/plans/previous.json"));
  EXPECT_EQ(s.solver.max_iterations, 77);
  EXPECT_DOUBLE_EQ(s.solver.initial_rho, 0.05);
  EXPECT_FALSE(s.solver.adaptive_rho);
  EXPECT_EQ(s.solver.num_threads, 2);
  EXPECT_DOUBLE_EQ(s.solver.feasibility_tolerance, 1e-5);
  EXPECT_EQ(s.solver.max_inner_iterations,
            SolverOptions{}.max_inner_iterations);
}

TEST(ScenarioLoader, DefaultsForOptionalFields) {
  const Scenario s = ParseScenario(testing::kBaseScenario, "dir/base.yaml");
  EXPECT_EQ(s.name, "base");
  EXPECT_DOUBLE_EQ(s.dt, 1.0);
  EXPECT_FALSE(s.initial_plan.has_value());
  EXPECT_EQ(s.problem.information(), nullptr);
  EXPECT_EQ(s.solver.max_iterations, SolverOptions{}.max_iterations);
  // Only the travel bounds.
  EXPECT_EQ(s.problem.num_constraints(), 2);
}

TEST(ScenarioLoader, NameDefaultsToFileStem) {
  std::string text = testing::kBaseScenario;
  text.replace(text.find("name: base\n"), 11, "");
  EXPECT_EQ(ParseScenario(text, "dir/my-mission.yaml").name, "my-mission");
}

TEST(ScenarioLoader, WaypointReachingOutOfAZoneIsAccepted) {
  // Depth 1 + margin 0.2 < radius 1.3: part of the ball is outside.
  EXPECT_NO_THROW(ParseScenario(
      std::string(testing::kBaseScenario) +
          "obstacles: [{box: {min: [1, 1], max: [3, 3]}, margin: 0.2}]\n"
          "waypoints: [{point: [2, 2], radius: 1.3}]\n",
      "w.yaml"));
}

TEST(ScenarioLoader, AbsoluteInitialPlanStaysAbsolute) {
  const Scenario s = ParseScenario(
      std::string(testing::kBaseScenario) + "initial: {plan: /plans/p.json}\n",
      "dir/s.yaml");
  ASSERT_TRUE(s.initial_plan.has_value());
  EXPECT_EQ(*s.initial_plan, std::filesystem::path("/plans/p.json"));
}

TEST(ScenarioLoader, MapLocationsAndJointFusion) {
  const std::string text =
      std::string(testing::kBaseScenario) +
      "map: {locations: [[1, 1], [2, 3]], fusion: joint}\n";
  const Scenario s = ParseScenario(text, "m.yaml");
  ASSERT_NE(s.problem.information(), nullptr);
  const InformationOptions& info = s.problem.information()->options();
  ASSERT_EQ(info.locations.size(), 2u);
  EXPECT_EQ(info.locations[1], Eigen::Vector2d(2, 3));
  EXPECT_EQ(info.fusion, Fusion::kJoint);
  EXPECT_FALSE(info.sensor_range.has_value());
}

TEST(ScenarioLoader, ThreeDimensions) {
  const Scenario s = ParseScenario(R"(format: vigil-scenario/1
dimension: 3
horizon: 4
max_step: 2
agents: [{name: d1, start: [0, 0, 0], goal: [3, 3, 3]}]
obstacles: [{box: {min: [1, 5, 1], max: [2, 6, 2]}}]
)",
                                   "d.yaml");
  EXPECT_EQ(s.problem.dimension(), 3);
  const auto& zone = Get<ZoneConstraint>(s.problem, "obstacle1");
  EXPECT_TRUE(zone.zone().Contains(Eigen::Vector3d(1.5, 5.5, 1.5)));
}

// A fingerprint of everything the solver sees: shape, constraints and their
// measured violations and the objective on a fixed trajectory.
std::string Fingerprint(const Scenario& s) {
  const Problem& p = s.problem;
  std::ostringstream out;
  out.precision(17);
  out << s.name << " " << s.dt << " " << p.dimension() << " " << p.horizon()
      << "\n";
  for (const Agent& a : p.agents()) {
    out << a.name << " " << a.start.transpose() << " | "
        << (a.goal ? *a.goal : a.start).transpose() << " "
        << a.max_step.value_or(-1) << "\n";
  }
  Trajectory q = p.StraightLine();
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int j = 1; j < q.horizon(); ++j) q.at(a, j)[1] += 0.37 * (j % 3);
  }
  for (int c = 0; c < p.num_constraints(); ++c) {
    out << p.constraint(c).name() << " " << p.constraint(c).type() << " "
        << p.constraint(c).num_rows() << "\n";
  }
  for (const ConstraintViolation& v : Verify(p, q).constraints) {
    out << v.name << " " << v.violation << "\n";
  }
  for (int t = 0; t < p.num_objective_terms(); ++t) {
    out << p.objective_term(t).name() << " "
        << p.objective_term(t).Evaluate(q, nullptr) << "\n";
  }
  out << s.solver.max_iterations << " " << s.solver.initial_rho << " "
      << s.solver.adaptive_rho << " " << s.solver.num_threads << " "
      << s.solver.feasibility_tolerance << " "
      << (s.initial_plan ? s.initial_plan->string() : "-") << "\n";
  return out.str();
}

TEST(ScenarioLoader, JsonAndYamlGiveTheSameProblem) {
  testing::TempDir dir;
  const auto yaml = dir.Write("full.yaml", kFullYaml);
  const auto json = dir.Write("full.json", kFullJson);
  const std::string a = Fingerprint(LoadScenario(yaml));
  const std::string b = Fingerprint(LoadScenario(json));
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("zone3"), std::string::npos);
}

TEST(ScenarioLoader, MissingFile) {
  try {
    LoadScenario("/nonexistent/folder/s.yaml");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.kind(), ScenarioError::Kind::kMissingFile);
    EXPECT_NE(std::string(error.what()).find("/nonexistent/folder/s.yaml"),
              std::string::npos);
  }
}

TEST(ScenarioLoader, ShippedScenariosLoad) {
  const std::filesystem::path root = VIGIL_SOURCE_DIR "/scenarios";
  int count = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(root)) {
    const auto ext = entry.path().extension();
    if (ext != ".yaml" && ext != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(LoadScenario(entry.path()));
    ++count;
  }
  EXPECT_GE(count, 5);
}

TEST(ScenarioLoader, PaperScenariosMatchThePaperSetup) {
  const std::filesystem::path dir = VIGIL_SOURCE_DIR "/scenarios/paper";
  const Scenario t2 = LoadScenario(dir / "test2.yaml");
  const Problem& p = t2.problem;
  ASSERT_EQ(p.num_agents(), 3);
  EXPECT_EQ(p.horizon(), 40);
  EXPECT_EQ(*p.agent(1).goal, Eigen::Vector2d(4, 5));
  const auto& meeting = Get<MeetingConstraint>(p, "m12");
  EXPECT_EQ(meeting.window(), (StepWindow{22, 28}));
  EXPECT_DOUBLE_EQ(meeting.distance(), 0.1);
  ASSERT_TRUE(t2.initial_plan.has_value());
  EXPECT_EQ(t2.initial_plan->filename(), "test1.plan.json");
  EXPECT_EQ(p.information()->options().fusion, Fusion::kPerAgent);
  const auto& zone1 = Get<ZoneConstraint>(p, "zone1").zone();
  EXPECT_TRUE(zone1.Contains(Eigen::Vector2d(7, 0)));
  EXPECT_FALSE(zone1.Contains(Eigen::Vector2d(8.5, 0)));
  EXPECT_FALSE(zone1.Contains(Eigen::Vector2d(7, 4.5)));
  const auto& zone2 = Get<ZoneConstraint>(p, "zone2").zone();
  EXPECT_TRUE(zone2.Contains(Eigen::Vector2d(1, 7)));
  EXPECT_FALSE(zone2.Contains(Eigen::Vector2d(0.4, 7)));
  const Scenario t1 = LoadScenario(dir / "test1.yaml");
  EXPECT_FALSE(t1.initial_plan.has_value());  // straight-line start
  EXPECT_EQ(t1.problem.FindConstraint("zone1"), nullptr);
  EXPECT_NE(t1.problem.FindConstraint("bounds"), nullptr);
  EXPECT_DOUBLE_EQ(t1.problem.default_max_step(), 0.5);
  const Scenario t3 = LoadScenario(dir / "test3.yaml");
  EXPECT_EQ(Get<MeetingConstraint>(t3.problem, "m13").window(),
            (StepWindow{33, 37}));
  EXPECT_EQ(Get<WaypointConstraint>(t3.problem, "w1").agents().size(), 3u);
}

}  // namespace
}  // namespace vigil

namespace vigil {
namespace {

TEST(SolverOptionsFields, ReadsThePresolvePolishAndAcceptableLevelFields) {
  const Scenario s = ParseScenario(R"(format: vigil-scenario/1
dimension: 2
horizon: 4
max_step: 1
agents: [{name: a, start: [0, 0], goal: [1, 0]}]
solver: {presolve: false, polish_margin: 2.0e-5, max_polish_iterations: 7,
         acceptable_iterations: 0, acceptable_residual_factor: 50,
         rho_update_interval: 3}
)",
                                   "fields.yaml");
  EXPECT_FALSE(s.solver.presolve);
  EXPECT_DOUBLE_EQ(s.solver.polish_margin, 2e-5);
  EXPECT_EQ(s.solver.max_polish_iterations, 7);
  EXPECT_EQ(s.solver.acceptable_iterations, 0);
  EXPECT_DOUBLE_EQ(s.solver.acceptable_residual_factor, 50.0);
  EXPECT_EQ(s.solver.rho_update_interval, 3);
}

constexpr char kSmallScenario[] = R"(format: vigil-scenario/1
dimension: 2
horizon: 4
max_step: 1
agents: [{name: a, start: [0, 0], goal: [1, 0]}]
)";

TEST(SolverOptionsFields, ReadsInitialRepair) {
  const std::string text = kSmallScenario;
  EXPECT_TRUE(ParseScenario(text, "default.yaml").solver.initial_repair);
  EXPECT_FALSE(
      ParseScenario(text + "solver: {initial_repair: false}\n", "off.yaml")
          .solver.initial_repair);
  EXPECT_THROW(
      ParseScenario(text + "solver: {initial_repair: 2}\n", "bad.yaml"),
      ScenarioError);
}

// The former key still loads, as initial_repair; both at once are refused.
TEST(SolverOptionsFields, ReadsTheDeprecatedRouteAroundZones) {
  const std::string text = kSmallScenario;
  for (const bool on : {false, true}) {
    const std::string value = on ? "true" : "false";
    const Scenario s = ParseScenario(
        text + "solver: {route_around_zones: " + value + "}\n", "old.yaml");
    EXPECT_EQ(s.solver.initial_repair, on);
    EXPECT_FALSE(s.solver.route_around_zones.has_value());
  }
  EXPECT_THROW(
      ParseScenario(text + "solver: {route_around_zones: 2}\n", "bad.yaml"),
      ScenarioError);
  EXPECT_THROW(ParseScenario(text + "solver: {route_around_zones: false, "
                                    "initial_repair: true}\n",
                             "both.yaml"),
               ScenarioError);
}

}  // namespace
}  // namespace vigil
