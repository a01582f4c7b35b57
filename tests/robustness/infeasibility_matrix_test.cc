// The infeasibility confusion matrix: generated feasible problems
// (feasible by construction: the generator's reference trajectory) and
// problems made infeasible in different ways, solved with the default
// options.  The bar: no false alarm (a feasible problem reported
// infeasible), no miss (an infeasible one reported anything else), and
// every infeasible report names a culprit constraint.  A scenario the
// loader rejects with a message naming the culprit also counts as
// detected ("loader").  Feasible cases are the generated scenarios and
// look-alikes of the infeasible kinds that stay feasible (a gap between
// the zones, a door in the walls, enough travel, ...): the tight problems
// where a false alarm is likeliest.  The table it prints is the one in
// docs/robustness.md; set VIGIL_MATRIX_MARKDOWN=FILE to write it there.
// Diagnostics: VIGIL_MATRIX_CASE=i runs case i only, VIGIL_MATRIX_LOG=1
// prints the solver log and summary, VIGIL_MATRIX_YAML=FILE solves a file.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "vigil/generator.h"
#include "vigil/scenario.h"
#include "vigil/solver.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // fewer cases: ASan is ~10x slower
#else
constexpr bool kSanitized = false;
#endif

struct Case {
  Case(std::string kind_, std::string yaml_, bool infeasible_,
       std::set<std::string> culprits_,
       std::optional<Trajectory> proof_ = std::nullopt)
      : kind(std::move(kind_)),
        yaml(std::move(yaml_)),
        infeasible(infeasible_),
        culprits(std::move(culprits_)),
        proof(std::move(proof_)) {}
  std::string kind;
  std::string yaml;
  bool infeasible = false;
  // The constraints in conflict: a report must name at least one, and the
  // culprit precision counts the named ones among them.
  std::set<std::string> culprits;
  // Feasible look-alikes: a trajectory that satisfies the problem.
  std::optional<Trajectory> proof;
};

GeneratorOptions Base(int seed) {
  GeneratorOptions g;
  g.seed = static_cast<std::uint64_t>(seed);
  g.agents = 3 + seed % 4;        // 3..6
  g.steps = 30 + 5 * (seed % 5);  // 30..50
  return g;
}

std::string Emit(const YAML::Node& root) {
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

YAML::Node Point(double x, double y) {
  YAML::Node p(YAML::NodeType::Sequence);
  p.SetStyle(YAML::EmitterStyle::Flow);
  p.push_back(x);
  p.push_back(y);
  return p;
}

YAML::Node Box(const std::string& name, double x0, double y0, double x1,
               double y1) {
  YAML::Node zone;
  zone["name"] = name;
  zone["box"]["min"] = Point(x0, y0);
  zone["box"]["max"] = Point(x1, y1);
  return zone;
}

Eigen::Vector2d At(const YAML::Node& p) {
  return {p[0].as<double>(), p[1].as<double>()};
}

// A generated scenario as a YAML tree, with helpers for the edits.
struct Editable {
  YAML::Node root;
  Trajectory reference;  // satisfies the generated scenario
  int steps = 0;
  double max_step = 0.0;
  double side = 0.0;  // bounds max x (the map is [0, side]^2)

  explicit Editable(int seed) {
    const GeneratorOptions g = Base(seed);
    GeneratedScenario generated = GenerateScenario(g);
    root = YAML::Load(generated.yaml);
    reference = std::move(generated.reference);
    steps = g.steps;
    max_step = root["max_step"].as<double>();
    side = root["bounds"]["max"][0].as<double>();
  }
  YAML::Node agent(int i) { return root["agents"][i]; }
  std::string name(int i) { return agent(i)["name"].as<std::string>(); }
  Eigen::Vector2d start(int i) { return At(agent(i)["start"]); }
  Eigen::Vector2d goal(int i) { return At(agent(i)["goal"]); }
  int num_agents() { return static_cast<int>(root["agents"].size()); }
  // The agent whose start and goal are farthest apart.
  int LongestTrip() {
    int best = 0;
    for (int i = 1; i < num_agents(); ++i) {
      if ((goal(i) - start(i)).norm() > (goal(best) - start(best)).norm()) {
        best = i;
      }
    }
    return best;
  }
  // Room east of the map, [side, side + 8] x [0, side], free of the
  // generator's zones, starts and goals.
  void WidenBounds() { root["bounds"]["max"][0] = side + 8.0; }
  // Lets agent i travel `distance` (and back) within the horizon.
  void AllowTrip(int i, double distance) {
    agent(i)["max_step"] = std::max(max_step, 3.0 * distance / steps);
  }
  void Add(const char* list, const YAML::Node& item) {
    root[list].push_back(item);
  }
  // The generated meetings and waypoints that agent i takes part in (any-
  // agent waypoints included): changing the agent's trip may make them
  // unreachable too, and then they are culprits as well.
  std::set<std::string> Involving(int i) {
    std::set<std::string> names;
    for (const auto& m : root["meetings"]) {
      for (const auto& a : m["agents"]) {
        if (a.as<std::string>() == name(i)) {
          names.insert(m["name"].as<std::string>());
        }
      }
    }
    for (const auto& w : root["waypoints"]) {
      if (!w["agent"] || w["agent"].as<std::string>() == name(i)) {
        names.insert(w["name"].as<std::string>());
      }
    }
    return names;
  }
  YAML::Node Waypoint(const std::string& n, Eigen::Vector2d p, double radius,
                      int agent_index, int first, int last) {
    YAML::Node w;
    w["name"] = n;
    w["point"] = Point(p.x(), p.y());
    w["radius"] = radius;
    w["agent"] = name(agent_index);
    w["window"] = Point(first, last);
    return w;
  }
  YAML::Node Meeting(const std::string& n, const std::string& a,
                     const std::string& b, int first, int last,
                     double distance) {
    YAML::Node m;
    m["name"] = n;
    m["agents"].push_back(a);
    m["agents"].push_back(b);
    m["agents"].SetStyle(YAML::EmitterStyle::Flow);
    m["window"] = Point(first, last);
    m["distance"] = distance;
    return m;
  }
};

// Each maker turns the generated scenario of `seed` into an infeasible one.
using Maker = std::function<Case(int seed)>;

Case UnreachableWaypoint(int seed) {
  Editable e(seed);
  const double reach = e.max_step * e.steps;
  const Eigen::Vector2d p = e.start(0) + Eigen::Vector2d(reach + 5.0, 0.0);
  e.WidenBounds();
  e.root["bounds"]["max"][0] = p.x() + 1.0;
  e.Add("waypoints", e.Waypoint("w_far", p, 0.3, 0, 0, e.steps));
  return {"waypoint beyond reach", Emit(e.root), true, {"w_far"}};
}

Case WaypointWindowTooEarly(int seed) {
  Editable e(seed);
  // 3 steps of travel at most from the start; the point is 5 steps away.
  const Eigen::Vector2d dir =
      (Eigen::Vector2d(e.side / 2, e.side / 2) - e.start(0)).normalized();
  const Eigen::Vector2d p = e.start(0) + 5.0 * e.max_step * dir;
  e.Add("waypoints", e.Waypoint("w_early", p, 0.1, 0, 1, 3));
  return {"waypoint window too early", Emit(e.root), true, {"w_early"}};
}

Case MeetingTooEarly(int seed) {
  Editable e(seed);
  // The pair whose starts are farthest apart must meet at step 1.
  int a = 0, b = 1;
  for (int i = 0; i < e.num_agents(); ++i) {
    for (int j = i + 1; j < e.num_agents(); ++j) {
      if ((e.start(i) - e.start(j)).norm() > (e.start(a) - e.start(b)).norm()) {
        a = i, b = j;
      }
    }
  }
  e.Add("meetings", e.Meeting("m_early", e.name(a), e.name(b), 1, 1, 0.1));
  Case c{"meeting too early", Emit(e.root), true, {"m_early"}};
  // Far enough apart for the meeting to be impossible.
  if ((e.start(a) - e.start(b)).norm() <= 2 * e.max_step + 0.1) c.yaml.clear();
  return c;
}

Case WaypointCoveredByTwoZones(int seed) {
  Editable e(seed);
  const Eigen::Vector2d c(e.side + 4.0, e.side / 2);
  e.WidenBounds();
  // Neither box holds the whole ball (the loader accepts), their union does.
  e.Add("obstacles",
        Box("zone_l", c.x() - 1.5, c.y() - 1.5, c.x() + 0.2, c.y() + 1.5));
  e.Add("obstacles",
        Box("zone_r", c.x() - 0.2, c.y() - 1.5, c.x() + 1.5, c.y() + 1.5));
  const int a = 0;
  e.AllowTrip(a, (c - e.start(a)).norm() + (c - e.goal(a)).norm());
  e.Add("waypoints", e.Waypoint("w_covered", c, 0.3, a, 0, e.steps));
  return {"waypoint covered by two zones",
          Emit(e.root),
          true,
          {"w_covered", "zone_l", "zone_r"}};
}

Case GoalWalledIn(int seed) {
  Editable e(seed);
  const Eigen::Vector2d g(e.side + 4.0, e.side / 2);
  e.WidenBounds();
  const int a = e.LongestTrip();
  e.agent(a)["goal"] = Point(g.x(), g.y());
  e.AllowTrip(a, (g - e.start(a)).norm());
  const double x = g.x(), y = g.y();
  e.Add("obstacles", Box("wall_w", x - 1.5, y - 1.5, x - 0.5, y + 1.5));
  e.Add("obstacles", Box("wall_e", x + 0.5, y - 1.5, x + 1.5, y + 1.5));
  e.Add("obstacles", Box("wall_s", x - 1.5, y - 1.5, x + 1.5, y - 0.5));
  e.Add("obstacles", Box("wall_n", x - 1.5, y + 0.5, x + 1.5, y + 1.5));
  std::set<std::string> culprits = e.Involving(a);
  culprits.insert(
      {"wall_w", "wall_e", "wall_s", "wall_n", "travel/" + e.name(a)});
  return {"goal walled in", Emit(e.root), true, culprits};
}

Case TravelBoundTooSmall(int seed) {
  Editable e(seed);
  const int a = e.LongestTrip();
  const double trip = (e.goal(a) - e.start(a)).norm();
  e.agent(a)["max_step"] = 0.5 * trip / e.steps;
  std::set<std::string> culprits = e.Involving(a);
  culprits.insert("travel/" + e.name(a));
  return {"travel bound below start-goal distance / T", Emit(e.root), true,
          culprits};
}

Case ConflictingMeetings(int seed) {
  Editable e(seed);
  e.WidenBounds();
  // Three extra agents east of the map: x0 can meet x1 or x2 at step 2,
  // not both (x1 and x2 stay at least 1 m apart then).
  const double x = e.side + 4.0, y = 1.0;
  const double offsets[] = {0.0, 1.5, -1.5};
  for (int k = 0; k < 3; ++k) {
    YAML::Node a;
    a["name"] = "x" + std::to_string(k);
    a["start"] = Point(x + offsets[k], y);
    a["goal"] = Point(x + offsets[k], y + 3.0);
    a["max_step"] = 0.5;
    a.SetStyle(YAML::EmitterStyle::Flow);
    e.Add("agents", a);
  }
  e.Add("meetings", e.Meeting("m_x01", "x0", "x1", 2, 2, 0.1));
  e.Add("meetings", e.Meeting("m_x02", "x0", "x2", 2, 2, 0.1));
  // x1 and x2 start 3 m apart and cover 1 m each by step 2: their travel
  // bounds are part of the conflict.
  return {"two meetings that conflict",
          Emit(e.root),
          true,
          {"m_x01", "m_x02", "travel/x1", "travel/x2"}};
}

Case WaypointOutsideBounds(int seed) {
  Editable e(seed);
  const Eigen::Vector2d p(e.side + 3.0, e.side / 2);
  e.AllowTrip(0, (p - e.start(0)).norm() + (p - e.goal(0)).norm());
  e.Add("waypoints", e.Waypoint("w_out", p, 0.3, 0, 0, e.steps));
  return {
      "waypoint outside the bounds", Emit(e.root), true, {"w_out", "bounds"}};
}

Case MeetingCloserThanSeparation(int seed) {
  Editable e(seed);
  e.root["separation"] = 0.5;
  e.Add("meetings", e.Meeting("m_close", e.name(0), e.name(1), e.steps / 3,
                              2 * e.steps / 3, 0.1));
  return {"meeting closer than the separation",
          Emit(e.root),
          true,
          {"m_close", "separation"}};
}

// Feasible look-alikes: the generated scenario tightened around its own
// reference trajectory, so that the reference still proves it feasible
// (Cases() checks that with the verifier).  They are as tight as the
// infeasible kinds' constraints, just on the feasible side.
Case FeasibleCase(const std::string& kind, const Editable& e) {
  return {kind, Emit(e.root), false, {}, e.reference};
}

double Distance(const Trajectory& q, int a, int b, int j) {
  return (q.position(a, j) - q.position(b, j)).norm();
}

Case TightTravelBounds(int seed) {
  Editable e(seed);
  for (int i = 0; i < e.num_agents(); ++i) {
    double longest = 0.0;
    for (int j = 1; j <= e.steps; ++j) {
      longest = std::max(
          longest,
          (e.reference.position(i, j) - e.reference.position(i, j - 1)).norm());
    }
    e.agent(i)["max_step"] = 1.02 * longest + 1e-3;
  }
  return FeasibleCase("travel bounds 2% above the reference's steps", e);
}

Case TightKeepInBounds(int seed) {
  Editable e(seed);
  Eigen::Vector2d lo = e.reference.position(0, 0);
  Eigen::Vector2d hi = lo;
  for (int i = 0; i < e.num_agents(); ++i) {
    for (int j = 0; j <= e.steps; ++j) {
      lo = lo.cwiseMin(Eigen::Vector2d(e.reference.position(i, j)));
      hi = hi.cwiseMax(Eigen::Vector2d(e.reference.position(i, j)));
    }
  }
  e.root["bounds"]["min"] = Point(lo.x() - 0.05, lo.y() - 0.05);
  e.root["bounds"]["max"] = Point(hi.x() + 0.05, hi.y() + 0.05);
  return FeasibleCase("bounds 5 cm around the reference", e);
}

Case WaypointOnTheReference(int seed) {
  Editable e(seed);
  const int a = e.LongestTrip(), j = e.steps / 2;
  const Eigen::Vector2d p = e.reference.position(a, j);
  e.Add("waypoints", e.Waypoint("w_ref", p, 0.05, a, j - 1, j + 1));
  return FeasibleCase("waypoint of radius 5 cm on the reference", e);
}

Case MeetingOnTheReference(int seed) {
  Editable e(seed);
  // The pair closest at mid-horizon meets there, at 5% above its distance.
  const int j = e.steps / 2;
  int a = 0, b = 1;
  for (int i = 0; i < e.num_agents(); ++i) {
    for (int k = i + 1; k < e.num_agents(); ++k) {
      if (Distance(e.reference, i, k, j) < Distance(e.reference, a, b, j)) {
        a = i, b = k;
      }
    }
  }
  e.Add("meetings", e.Meeting("m_ref", e.name(a), e.name(b), j, j,
                              1.05 * Distance(e.reference, a, b, j) + 1e-3));
  return FeasibleCase("meeting at the reference's distance (+5%)", e);
}

struct Result {
  std::string kind;
  bool infeasible = false;
  std::string outcome;  // status, or "loader"
  bool detected = false;
  bool culprit_named = false;
  int num_named = 0, num_named_culprits = 0;  // for the culprit precision
  int iterations = 0;
  double seconds = 0.0;
  std::string named;
};

// VIGIL_MATRIX_MAX_ITERATIONS overrides the default limit (to explore how
// long detection takes); unset, the defaults are used.
void ApplyLimit(SolverOptions* options) {
  if (const char* limit = std::getenv("VIGIL_MATRIX_MAX_ITERATIONS")) {
    options->max_iterations = std::atoi(limit);
  }
}

Result SolveCase(const Case& c) {
  Result r;
  r.kind = c.kind;
  r.infeasible = c.infeasible;
  std::vector<std::string> named;
  try {
    Scenario s = ParseScenario(c.yaml, c.kind + ".yaml");
    ApplyLimit(&s.solver);
    if (std::getenv("VIGIL_MATRIX_LOG")) s.solver.log = &std::cout;
    Trajectory q = s.problem.StraightLine();
    SolverSummary summary;
    Solve(s.solver, &s.problem, &q, &summary);
    r.outcome = ToString(summary.status);
    if (std::getenv("VIGIL_MATRIX_LOG")) std::cout << summary.FullReport();
    r.iterations = summary.iterations;
    r.seconds = summary.total_seconds;
    r.detected = summary.status == SolverStatus::kInfeasible;
    named = summary.infeasible_constraints;
  } catch (const ScenarioError& error) {
    r.outcome = "loader";
    r.detected = true;
    for (const std::string& culprit : c.culprits) {
      if (std::string(error.what()).find(culprit) != std::string::npos) {
        named.push_back(culprit);
      }
    }
    r.named = error.what();
  }
  for (const std::string& n : named) {
    if (r.named.empty() || r.outcome != "loader") {
      r.named += (r.named.empty() ? "" : ", ") + n;
    }
    if (c.culprits.count(n)) r.culprit_named = true;
    ++r.num_named;
    r.num_named_culprits += static_cast<int>(c.culprits.count(n));
  }
  return r;
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  const int feasible = kSanitized ? 4 : 20;
  for (int seed = 1; seed <= feasible; ++seed) {
    cases.push_back(
        {"feasible (generated)", GenerateScenario(Base(seed)).yaml, false, {}});
  }
  const std::vector<Maker> makers = {UnreachableWaypoint,
                                     WaypointWindowTooEarly,
                                     MeetingTooEarly,
                                     WaypointCoveredByTwoZones,
                                     GoalWalledIn,
                                     TravelBoundTooSmall,
                                     ConflictingMeetings,
                                     WaypointOutsideBounds,
                                     MeetingCloserThanSeparation};
  const std::vector<Maker> look_alikes = {TightTravelBounds, TightKeepInBounds,
                                          WaypointOnTheReference,
                                          MeetingOnTheReference};
  auto add = [&](const std::vector<Maker>& kinds, int first_seed, int seeds) {
    for (const Maker& make : kinds) {
      int made = 0;
      for (int seed = first_seed; made < seeds && seed < first_seed + 40;
           ++seed) {
        Case c = make(seed);
        if (c.yaml.empty()) continue;  // this seed does not fit the recipe
        cases.push_back(std::move(c));
        ++made;
      }
    }
  };
  add(look_alikes, 200, kSanitized ? 0 : 3);
  add(makers, 100, kSanitized ? 1 : 3);
  return cases;
}

std::string Range(std::vector<int> v) {
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  return std::to_string(v.front()) + " / " + std::to_string(v[v.size() / 2]) +
         " / " + std::to_string(v.back());
}

std::string MarkdownTable(const std::vector<Result>& results) {
  std::ostringstream t;
  t << "| problem | kind | cases | reported infeasible | outcomes | "
       "iterations to detection (min / median / max) | culprit named | "
       "culprit precision |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> kinds;
  for (const Result& r : results) {
    if (std::find(kinds.begin(), kinds.end(), r.kind) == kinds.end()) {
      kinds.push_back(r.kind);
    }
  }
  for (const std::string& kind : kinds) {
    int cases = 0, detected = 0, named = 0, listed = 0, right = 0;
    bool infeasible = false;
    std::vector<int> iterations;
    std::map<std::string, int> outcomes;
    for (const Result& r : results) {
      if (r.kind != kind) continue;
      infeasible = r.infeasible;
      ++cases;
      ++outcomes[r.outcome];
      if (r.detected) {
        ++detected;
        iterations.push_back(r.iterations);
      }
      named += r.culprit_named;
      listed += r.num_named;
      right += r.num_named_culprits;
    }
    std::string outcome;
    for (const auto& [o, n] : outcomes) {
      outcome += (outcome.empty() ? "" : ", ") + o + " " + std::to_string(n);
    }
    char precision[32] = "-";
    if (infeasible && listed > 0) {
      std::snprintf(precision, sizeof(precision), "%d / %d", right, listed);
    }
    t << "| " << (infeasible ? "infeasible" : "feasible") << " | " << kind
      << " | " << cases << " | " << detected << " | " << outcome << " | "
      << Range(iterations) << " | "
      << (infeasible ? std::to_string(named) + " / " + std::to_string(cases)
                     : std::string("-"))
      << " | " << precision << " |\n";
  }
  return t.str();
}

// The generated scenarios carry their proof; the look-alikes keep it.
TEST(InfeasibilityMatrix, FeasibleLookAlikesAreFeasibleByTheirReference) {
  int checked = 0;
  for (const Case& c : Cases()) {
    if (!c.proof) continue;
    Scenario s = ParseScenario(c.yaml, c.kind + ".yaml");
    const VerificationReport report = Verify(s.problem, *c.proof);
    EXPECT_LE(report.worst, 1e-9) << c.kind << "\n" << report.Table(1e-9);
    ++checked;
  }
  EXPECT_GE(checked, kSanitized ? 0 : 10);
}

TEST(InfeasibilityMatrix, NoFalseAlarmNoMissCulpritsNamed) {
  std::vector<Case> cases = Cases();
  if (const char* file = std::getenv("VIGIL_MATRIX_YAML")) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    cases = {{"file", text.str(), false, {}, std::nullopt}};
  }
  int feasible = 0, infeasible = 0;
  for (const Case& c : cases) (c.infeasible ? infeasible : feasible)++;
  if (!kSanitized && cases.size() > 1) {
    ASSERT_GE(feasible, 25);
    ASSERT_GE(infeasible, 25);
  }
  std::vector<Result> results;
  int false_alarms = 0, misses = 0, listed = 0, right = 0;
  const char* only = std::getenv("VIGIL_MATRIX_CASE");
  for (size_t i = 0; i < cases.size(); ++i) {
    if (only && std::atoi(only) != static_cast<int>(i)) continue;
    const Result r = SolveCase(cases[i]);
    results.push_back(r);
    std::printf("case %2zu  %-44s %-15s %4d it %6.2f s  named: %s\n", i,
                r.kind.c_str(), r.outcome.c_str(), r.iterations, r.seconds,
                r.named.c_str());
    if (!r.infeasible && r.detected) {
      ++false_alarms;
      ADD_FAILURE() << "false alarm: case " << i << " (" << r.kind
                    << "): " << r.outcome << ", named " << r.named;
    }
    if (r.infeasible && !r.detected) {
      ++misses;
      ADD_FAILURE() << "miss: case " << i << " (" << r.kind
                    << "): " << r.outcome << " after " << r.iterations
                    << " iterations";
    }
    if (r.infeasible && r.detected) {
      EXPECT_TRUE(r.culprit_named)
          << "case " << i << " (" << r.kind << ") named: " << r.named;
      listed += r.num_named;
      right += r.num_named_culprits;
    }
  }
  const std::string table = MarkdownTable(results);
  std::printf(
      "%d feasible, %d infeasible: %d false alarms, %d misses; culprit "
      "precision %d / %d\n%s",
      feasible, infeasible, false_alarms, misses, right, listed, table.c_str());
  if (const char* out = std::getenv("VIGIL_MATRIX_MARKDOWN")) {
    std::ofstream(out) << table;
  }
}

}  // namespace
}  // namespace vigil
