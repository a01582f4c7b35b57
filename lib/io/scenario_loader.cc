// LoadScenario: scenario file -> checked Problem, options and start.
#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

#include "io/solver_options_fields.h"
#include "io/yaml_field.h"
#include "vigil/information_objective.h"
#include "vigil/reach_set_constraint.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

using internal::YamlField;

std::string Describe(const Eigen::VectorXd& p) {
  std::ostringstream out;
  out << "[";
  for (int i = 0; i < p.size(); ++i) out << (i ? ", " : "") << p[i];
  out << "]";
  return out.str();
}

// Runs a Problem call; a ProblemError (or invalid_argument from a
// constructor) becomes a ScenarioError at `field`.
template <typename Call>
auto AtField(const YamlField& field, Call call) -> decltype(call()) {
  try {
    return call();
  } catch (const std::invalid_argument& error) {
    field.Fail(error.what());
  }
}

// A fixed point of an agent (start or goal) that constraints must allow.
struct FixedPoint {
  YamlField field;
  Eigen::VectorXd point;
  std::string what;  // "start of agent 'r1'"
};

// A zone as read, to check waypoints against it.
struct ReadZone {
  std::string name, path;
  ConvexZone zone;
  double margin;
};

class Loader {
 public:
  Loader(const YAML::Node& root, const std::filesystem::path& source)
      : file_(source.string()), source_(source), root_(root, "", &file_) {}

  Scenario Load();

 private:
  void ReadHeader();
  void ReadAgents(Problem* problem);
  void ReadBounds(Problem* problem);
  void ReadObstacles(Problem* problem);
  ConvexZone ReadZoneShape(const YamlField& obstacle) const;
  void ReadWaypoints(Problem* problem);
  void ReadMeetings(Problem* problem);
  void ReadSeparation(Problem* problem);
  void ReadMap(Problem* problem);
  std::optional<ObservationModel> ReadObservation() const;
  void CheckProtected(const std::optional<ObservationModel>& observation) const;
  void ReadReachSets(const ObservationModel& observation, double tolerance,
                     Problem* problem) const;
  std::vector<ProtectedZone> ReadReachZones(const YamlField& parent) const;
  void ReadReachEntry(const YamlField& entry, const ObservationModel& model,
                      double tolerance, Problem* problem) const;
  int AgentIndex(const Problem& problem, const YamlField& field) const;
  std::optional<std::filesystem::path> ReadInitial() const;
  SolverOptions ReadSolver() const;

  std::string file_;
  std::filesystem::path source_;
  YamlField root_;
  int dimension_ = 2;
  int horizon_ = 1;
  double max_step_ = 1.0;
  std::vector<FixedPoint> fixed_points_;
  std::vector<ReadZone> zones_;
  double separation_ = 0.0;  // 0 = none
  // Obstacles marked protected, with their `protected` field for messages.
  std::vector<ProtectedZone> protected_zones_;
  std::vector<YamlField> protected_fields_;
};

// `protected` belongs to obstacles only: a clearer message than "unknown
// key" for the likely mistake of marking a waypoint or an agent.
void RejectProtected(const YamlField& field, const char* what) {
  if (field.Has("protected")) {
    field["protected"].Fail(
        std::string("only obstacles can be protected, not ") + what);
  }
}

void Loader::ReadHeader() {
  root_.CheckKeys({"format", "name", "description", "dimension", "horizon",
                   "dt", "max_step", "agents", "map", "obstacles", "waypoints",
                   "meetings", "bounds", "separation", "observation", "initial",
                   "solver"});
  const YamlField format = root_.Required("format");
  if (format.String() != kScenarioFormat) {
    format.Fail("expected '" + std::string(kScenarioFormat) + "', got '" +
                format.String() + "'");
  }
  const YamlField dimension = root_.Required("dimension");
  dimension_ = dimension.Integer();
  if (dimension_ != 2 && dimension_ != 3) dimension.Fail("expected 2 or 3");
  const YamlField horizon = root_.Required("horizon");
  horizon_ = horizon.Integer();
  if (horizon_ < 1) horizon.Fail("expected an integer >= 1");
  max_step_ = root_.Required("max_step").PositiveNumber();
}

void Loader::ReadAgents(Problem* problem) {
  const YamlField agents = root_.Required("agents");
  if (agents.size() == 0) agents.Fail("expected at least one agent");
  for (int i = 0; i < agents.size(); ++i) {
    const YamlField a = agents[i];
    RejectProtected(a, "agents");
    a.CheckKeys({"name", "start", "goal", "max_step"});
    Agent agent;
    const YamlField name = a.Required("name");
    agent.name = name.String();
    if (problem->FindAgent(agent.name) >= 0) {
      name.Fail("agent name '" + agent.name + "' is used twice");
    }
    agent.start = a.Required("start").Point(dimension_);
    fixed_points_.push_back(
        {a["start"], agent.start, "start of agent '" + agent.name + "'"});
    if (a.Has("goal")) {
      agent.goal = a["goal"].Point(dimension_);
      fixed_points_.push_back(
          {a["goal"], *agent.goal, "goal of agent '" + agent.name + "'"});
    }
    if (a.Has("max_step")) agent.max_step = a["max_step"].PositiveNumber();
    AtField(a, [&] { return problem->AddAgent(agent); });
  }
}

void Loader::ReadBounds(Problem* problem) {
  const YamlField bounds = root_["bounds"];
  if (!bounds.exists()) return;
  RejectProtected(bounds, "bounds");
  bounds.CheckKeys({"min", "max"});
  const Eigen::VectorXd min = bounds.Required("min").Point(dimension_);
  const Eigen::VectorXd max = bounds.Required("max").Point(dimension_);
  for (int k = 0; k < dimension_; ++k) {
    if (!(min[k] < max[k])) {
      bounds.Fail("min " + Describe(min) + " must be below max " +
                  Describe(max) + " in every coordinate");
    }
  }
  for (const FixedPoint& fixed : fixed_points_) {
    if ((fixed.point.array() < min.array()).any() ||
        (fixed.point.array() > max.array()).any()) {
      fixed.field.Fail("the " + fixed.what + " " + Describe(fixed.point) +
                       " is outside bounds " + Describe(min) + " .. " +
                       Describe(max));
    }
  }
  AtField(bounds, [&] { return &problem->AddBounds("bounds", min, max); });
}

ConvexZone Loader::ReadZoneShape(const YamlField& obstacle) const {
  const int shapes = obstacle.Has("box") + obstacle.Has("polygon") +
                     obstacle.Has("halfspaces");
  if (shapes != 1) {
    obstacle.Fail("expected exactly one of box, polygon, halfspaces");
  }
  if (obstacle.Has("box")) {
    const YamlField box = obstacle["box"];
    box.CheckKeys({"min", "max"});
    const Eigen::VectorXd min = box.Required("min").Point(dimension_);
    const Eigen::VectorXd max = box.Required("max").Point(dimension_);
    if (!(min.array() < max.array()).all()) {
      box.Fail("min " + Describe(min) + " must be below max " + Describe(max) +
               " in every coordinate");
    }
    return AtField(box, [&] { return ConvexZone::Box(min, max); });
  }
  if (obstacle.Has("polygon")) {
    const YamlField polygon = obstacle["polygon"];
    if (dimension_ != 2) {
      polygon.Fail("polygons need dimension 2; use box or halfspaces");
    }
    std::vector<Eigen::Vector2d> vertices;
    for (int v = 0; v < polygon.size(); ++v) {
      vertices.push_back(polygon[v].Point(2));
    }
    return AtField(polygon, [&] { return ConvexZone::Polygon(vertices); });
  }
  const YamlField halfspaces = obstacle["halfspaces"];
  if (halfspaces.size() == 0) halfspaces.Fail("expected at least one");
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
  for (int k = 0; k < halfspaces.size(); ++k) {
    const YamlField h = halfspaces[k];
    h.CheckKeys({"normal", "offset"});
    normals.push_back(h.Required("normal").Point(dimension_));
    if (normals.back().norm() == 0.0) h["normal"].Fail("must not be zero");
    offsets.push_back(h.Required("offset").Number());
  }
  return AtField(halfspaces,
                 [&] { return ConvexZone::Halfspaces(normals, offsets); });
}

void Loader::ReadObstacles(Problem* problem) {
  const YamlField obstacles = root_["obstacles"];
  if (!obstacles.exists()) return;
  for (int i = 0; i < obstacles.size(); ++i) {
    const YamlField o = obstacles[i];
    o.CheckKeys({"name", "box", "polygon", "halfspaces", "margin", "segments",
                 "protected"});
    const std::string name =
        o.Has("name") ? o["name"].String() : "obstacle" + std::to_string(i + 1);
    const ConvexZone zone = ReadZoneShape(o);
    ZoneOptions options;
    if (o.Has("margin")) options.margin = o["margin"].NonNegativeNumber();
    if (o.Has("segments")) options.segments = o["segments"].Boolean();
    for (const FixedPoint& fixed : fixed_points_) {
      if (zone.Depth(fixed.point) > -options.margin) {
        fixed.field.Fail("the " + fixed.what + " " + Describe(fixed.point) +
                         " is inside obstacle '" + name + "' (" + o.path() +
                         (options.margin > 0 ? ", margin included)" : ")"));
      }
    }
    const YamlField where = o.Has("name") ? o["name"] : o;
    AtField(where, [&] { return &problem->AddZone(name, zone, options); });
    zones_.push_back({name, o.path(), zone, options.margin});
    if (o.Has("protected") && o["protected"].Boolean()) {
      protected_zones_.push_back({name, zone});
      protected_fields_.push_back(o["protected"]);
    }
  }
}

int Loader::AgentIndex(const Problem& problem, const YamlField& field) const {
  const std::string name = field.String();
  const int index = problem.FindAgent(name);
  if (index < 0) {
    std::string known;
    for (const Agent& a : problem.agents()) {
      known += (known.empty() ? "" : ", ") + a.name;
    }
    field.Fail("unknown agent '" + name + "' (agents: " + known + ")");
  }
  return index;
}

void Loader::ReadWaypoints(Problem* problem) {
  const YamlField waypoints = root_["waypoints"];
  if (!waypoints.exists()) return;
  for (int i = 0; i < waypoints.size(); ++i) {
    const YamlField w = waypoints[i];
    RejectProtected(w, "waypoints");
    w.CheckKeys({"name", "point", "radius", "window", "agent"});
    const std::string name =
        w.Has("name") ? w["name"].String() : "waypoint" + std::to_string(i + 1);
    const Eigen::VectorXd point = w.Required("point").Point(dimension_);
    const double radius = w.Required("radius").NonNegativeNumber();
    const StepWindow window = w.Has("window") ? w["window"].Window(horizon_)
                                              : StepWindow{0, horizon_};
    const int agent = w.Has("agent") ? AgentIndex(*problem, w["agent"]) : -1;
    // Unreachable when the whole ball lies in a (grown) zone.
    for (const ReadZone& z : zones_) {
      if (z.zone.Depth(point) + z.margin > radius) {
        std::ostringstream what;
        what << "the ball of radius " << radius << " around " << Describe(point)
             << " lies inside obstacle '" << z.name << "' (" << z.path
             << "): the waypoint cannot be reached";
        w["point"].Fail(what.str());
      }
    }
    const YamlField where = w.Has("name") ? w["name"] : w;
    AtField(where, [&] {
      return &problem->AddWaypoint(name, point, radius, window, agent);
    });
  }
}

void Loader::ReadMeetings(Problem* problem) {
  const YamlField meetings = root_["meetings"];
  if (!meetings.exists()) return;
  for (int i = 0; i < meetings.size(); ++i) {
    const YamlField m = meetings[i];
    RejectProtected(m, "meetings");
    m.CheckKeys({"name", "agents", "window", "distance"});
    const std::string name =
        m.Has("name") ? m["name"].String() : "meeting" + std::to_string(i + 1);
    const YamlField agents = m.Required("agents");
    if (agents.size() != 2) {
      agents.Fail("expected two agent names, got " +
                  std::to_string(agents.size()));
    }
    const int a = AgentIndex(*problem, agents[0]);
    const int b = AgentIndex(*problem, agents[1]);
    if (a == b) agents.Fail("an agent cannot meet itself");
    const StepWindow window = m.Has("window") ? m["window"].Window(horizon_)
                                              : StepWindow{0, horizon_};
    const double distance = m.Required("distance").NonNegativeNumber();
    const YamlField where = m.Has("name") ? m["name"] : m;
    AtField(where,
            [&] { return &problem->AddMeeting(name, a, b, window, distance); });
  }
}

void Loader::ReadSeparation(Problem* problem) {
  const YamlField separation = root_["separation"];
  if (!separation.exists()) return;
  const double distance = separation.PositiveNumber();
  separation_ = distance;
  AtField(separation,
          [&] { return &problem->AddSeparation("separation", distance); });
}

void Loader::ReadMap(Problem* problem) {
  const YamlField map = root_["map"];
  if (!map.exists()) return;
  map.CheckKeys({"grid", "locations", "sigma", "gain", "process_noise",
                 "fusion", "softmin_temperature", "sensor_range",
                 "measure_start", "measure_goal", "weight"});
  InformationOptions options;
  if (map.Has("grid") == map.Has("locations")) {
    map.Fail("expected exactly one of grid, locations");
  }
  if (map.Has("grid")) {
    const YamlField grid = map["grid"];
    grid.CheckKeys({"min", "max", "spacing"});
    MapGrid g;
    g.min = grid.Required("min").Point(dimension_);
    g.max = grid.Required("max").Point(dimension_);
    if (!(g.min.array() <= g.max.array()).all()) {
      grid.Fail("min " + Describe(g.min) + " must not exceed max " +
                Describe(g.max));
    }
    g.spacing = grid.Required("spacing").PositiveNumber();
    options.grid = g;
  } else {
    const YamlField locations = map["locations"];
    if (locations.size() == 0) locations.Fail("expected at least one");
    for (int l = 0; l < locations.size(); ++l) {
      options.locations.push_back(locations[l].Point(dimension_));
    }
  }
  if (map.Has("sigma")) options.sigma = map["sigma"].PositiveNumber();
  if (map.Has("gain")) options.gain = map["gain"].PositiveNumber();
  if (map.Has("process_noise")) {
    options.process_noise = map["process_noise"].NonNegativeNumber();
  }
  if (map.Has("fusion")) {
    const std::string fusion = map["fusion"].String();
    if (fusion == "joint") {
      options.fusion = Fusion::kJoint;
    } else if (fusion == "per_agent") {
      options.fusion = Fusion::kPerAgent;
    } else {
      map["fusion"].Fail("expected joint or per_agent, got '" + fusion + "'");
    }
  }
  if (map.Has("softmin_temperature")) {
    options.softmin_temperature = map["softmin_temperature"].PositiveNumber();
  }
  if (map.Has("sensor_range")) {
    options.sensor_range = map["sensor_range"].PositiveNumber();
  }
  if (map.Has("measure_start")) {
    options.measure_start = map["measure_start"].Boolean();
  }
  if (map.Has("measure_goal")) {
    options.measure_goal = map["measure_goal"].Boolean();
  }
  if (map.Has("weight")) options.weight = map["weight"].NonNegativeNumber();
  const std::string invalid = options.Validate();
  if (!invalid.empty()) map.FailAtNamedChild(invalid);
  AtField(map, [&] {
    return &problem->AddObjectiveTerm(
        std::make_unique<InformationObjective>(options));
  });
}

std::optional<ObservationModel> Loader::ReadObservation() const {
  const YamlField observation = root_["observation"];
  if (!observation.exists()) return std::nullopt;
  observation.CheckKeys({"distance", "checkpoints", "enforce", "reach"});
  ObservationModel model;
  const YamlField distance = observation.Required("distance");
  model.distance = distance.PositiveNumber();
  if (separation_ > 0.0 && model.distance <= separation_) {
    std::ostringstream what;
    what << model.distance << " must exceed the separation (" << separation_
         << "): agents kept that far apart never observe each other";
    distance.Fail(what.str());
  }
  if (!observation.Has("checkpoints")) return model;
  const YamlField checkpoints = observation["checkpoints"];
  for (int i = 0; i < checkpoints.size(); ++i) {
    const std::string which = checkpoints[i].String();
    bool* flag = which == "start"  ? &model.start_checkpoint
                 : which == "goal" ? &model.goal_checkpoint
                                   : nullptr;
    if (flag == nullptr) {
      checkpoints[i].Fail("expected start or goal, got '" + which + "'");
    }
    if (*flag) checkpoints[i].Fail("'" + which + "' is given twice");
    *flag = true;
  }
  return model;
}

void Loader::CheckProtected(
    const std::optional<ObservationModel>& observation) const {
  if (protected_fields_.empty() || observation) return;
  protected_fields_.front().Fail(
      "protected zones need an observation model (top-level observation: "
      "{distance: D})");
}

// Margin of a reach-set constraint: > 0, so that the solver's tolerance
// cannot leave the audit a breach of 1e-6 m.
constexpr double kDefaultReachMargin = 0.05;

double ReachMargin(const YamlField& parent) {
  return parent.Has("margin") ? parent["margin"].PositiveNumber()
                              : kDefaultReachMargin;
}

// `zones: [names]` of protected zones; all of them when absent.
std::vector<ProtectedZone> Loader::ReadReachZones(
    const YamlField& parent) const {
  if (!parent.Has("zones")) return protected_zones_;
  const YamlField zones = parent["zones"];
  if (zones.size() == 0) zones.Fail("expected at least one protected zone");
  std::vector<ProtectedZone> chosen;
  for (int i = 0; i < zones.size(); ++i) {
    const std::string name = zones[i].String();
    const auto it =
        std::find_if(protected_zones_.begin(), protected_zones_.end(),
                     [&](const ProtectedZone& z) { return z.name == name; });
    if (it == protected_zones_.end()) {
      std::string known;
      for (const ProtectedZone& z : protected_zones_) {
        known += (known.empty() ? "" : ", ") + z.name;
      }
      zones[i].Fail("'" + name +
                    "' is not a protected zone (protected: " + known + ")");
    }
    for (const ProtectedZone& z : chosen) {
      if (z.name == name) zones[i].Fail("'" + name + "' is given twice");
    }
    chosen.push_back(*it);
  }
  return chosen;
}

std::string StepList(const std::vector<int>& steps) {
  std::string list;
  for (int t : steps) list += (list.empty() ? "" : ", ") + std::to_string(t);
  return list.empty() ? "none" : list;
}

// observation.reach[i]: {name, agent, from, to, margin, zones}, from and to
// scheduled observations of the agent.
void Loader::ReadReachEntry(const YamlField& entry,
                            const ObservationModel& model, double tolerance,
                            Problem* problem) const {
  entry.CheckKeys({"name", "agent", "from", "to", "margin", "zones"});
  const int agent = AgentIndex(*problem, entry.Required("agent"));
  const std::vector<int> scheduled =
      ScheduledObservations(*problem, model, tolerance)[agent];
  int steps[2];
  const char* keys[2] = {"from", "to"};
  for (int k = 0; k < 2; ++k) {
    const YamlField field = entry.Required(keys[k]);
    steps[k] = field.Integer();
    if (steps[k] < 0 || steps[k] > horizon_) {
      field.Fail("expected a step in 0.." + std::to_string(horizon_));
    }
    if (!std::binary_search(scheduled.begin(), scheduled.end(), steps[k])) {
      field.Fail("step " + std::to_string(steps[k]) +
                 " is not a scheduled observation of '" +
                 problem->agent(agent).name +
                 "' (scheduled: " + StepList(scheduled) +
                 "; checkpoints and one-step meetings within the observation "
                 "distance)");
    }
  }
  if (steps[0] >= steps[1]) {
    entry["to"].Fail("expected a step after from (" + std::to_string(steps[0]) +
                     ")");
  }
  const std::string name = entry.Has("name")
                               ? entry["name"].String()
                               : "reach/" + problem->agent(agent).name + "/" +
                                     std::to_string(steps[0]) + "-" +
                                     std::to_string(steps[1]);
  const double margin = ReachMargin(entry);
  const std::vector<ProtectedZone> zones = ReadReachZones(entry);
  const YamlField where = entry.Has("name") ? entry["name"] : entry;
  AtField(where, [&] {
    return &AddReachSetConstraint(problem, name, agent, steps[0], steps[1],
                                  zones, margin);
  });
}

// observation.enforce and observation.reach: reach-set constraints that
// keep the gaps between scheduled observations clear of protected zones.
void Loader::ReadReachSets(const ObservationModel& model, double tolerance,
                           Problem* problem) const {
  const YamlField observation = root_["observation"];
  // "enforce:" without a value must not read as absent: that would plan
  // without the reach sets the file asks for.
  if (observation["enforce"].present_but_null()) {
    observation["enforce"].Fail(
        "expected a mapping, got no value (enforce: {} for the defaults)");
  }
  if (observation["reach"].present_but_null()) {
    observation["reach"].Fail("expected a list of gaps, got no value");
  }
  for (const char* key : {"enforce", "reach"}) {
    if (observation.Has(key) && protected_zones_.empty()) {
      observation[key].Fail(
          "no obstacle is protected: there is nothing to keep clear");
    }
  }
  if (observation.Has("enforce")) {
    const YamlField enforce = observation["enforce"];
    enforce.CheckKeys({"margin", "zones"});
    if (!model.start_checkpoint || !model.goal_checkpoint) {
      enforce.Fail(
          "needs checkpoints [start, goal]: without them the gaps before the "
          "first and after the last observation are open and cannot be kept "
          "clear (constrain chosen gaps with observation.reach)");
    }
    const double margin = ReachMargin(enforce);
    const std::vector<ProtectedZone> zones = ReadReachZones(enforce);
    AtField(enforce, [&] {
      return AddScheduledReachSets(problem, model, zones, margin, tolerance,
                                   "enforce");
    });
  }
  if (!observation.Has("reach")) return;
  const YamlField reach = observation["reach"];
  for (int i = 0; i < reach.size(); ++i) {
    ReadReachEntry(reach[i], model, tolerance, problem);
  }
}

std::optional<std::filesystem::path> Loader::ReadInitial() const {
  const YamlField initial = root_["initial"];
  if (!initial.exists()) return std::nullopt;
  initial.CheckKeys({"plan"});
  const std::filesystem::path plan = initial.Required("plan").String();
  if (plan.is_absolute()) return plan;
  return source_.parent_path() / plan;
}

SolverOptions Loader::ReadSolver() const {
  SolverOptions options;
  const YamlField solver = root_["solver"];
  if (!solver.exists()) return options;
  internal::ReadSolverOptions(solver, &options);
  return options;
}

Scenario Loader::Load() {
  ReadHeader();
  Problem problem =
      AtField(root_, [&] { return Problem(dimension_, horizon_, max_step_); });
  ReadAgents(&problem);
  ReadBounds(&problem);
  ReadSeparation(&problem);
  ReadObstacles(&problem);
  ReadWaypoints(&problem);
  ReadMeetings(&problem);
  ReadMap(&problem);
  std::string name =
      root_.Has("name") ? root_["name"].String() : source_.stem().string();
  std::string description =
      root_.Has("description") ? root_["description"].String() : "";
  const double dt = root_.Has("dt") ? root_["dt"].PositiveNumber() : 1.0;
  std::optional<std::filesystem::path> initial = ReadInitial();
  SolverOptions solver = ReadSolver();
  std::optional<ObservationModel> observation = ReadObservation();
  CheckProtected(observation);
  if (observation) {
    ReadReachSets(*observation, solver.feasibility_tolerance, &problem);
  }
  return Scenario{std::move(name),
                  std::move(description),
                  source_,
                  dt,
                  std::move(problem),
                  std::move(solver),
                  std::move(initial),
                  observation,
                  std::move(protected_zones_)};
}

}  // namespace

Scenario ParseScenario(const std::string& text,
                       const std::filesystem::path& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    // Through YamlField so that the quoted input is escaped to one line.
    const std::string file = source.string();
    internal::YamlField(YAML::Node(), "", &file, error.mark)
        .Fail("YAML syntax error: " + error.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    throw ScenarioError(ScenarioError::Kind::kBadData,
                        source.string() + ": empty scenario file");
  }
  return Loader(root, source).Load();
}

Scenario LoadScenario(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw ScenarioError(ScenarioError::Kind::kMissingFile,
                        path.string() + ": no such scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) {
    throw ScenarioError(ScenarioError::Kind::kMissingFile,
                        path.string() + ": cannot read the scenario file");
  }
  return ParseScenario(text.str(), path);
}

}  // namespace vigil
