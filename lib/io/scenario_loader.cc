// LoadScenario: scenario file -> checked Problem, options and start.
#include <yaml-cpp/eventhandler.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "io/input_file.h"
#include "io/printable_text.h"
#include "io/solver_options_fields.h"
#include "io/yaml_field.h"
#include "objective/map_locations.h"
#include "vigil/information_objective.h"
#include "vigil/memory_estimate.h"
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

// Fails at the field that a spec's broken rule names ("radius = -1: ...")
// under `parent`, or at `parent`, so that the rule is the spec's own.
template <class Spec>
void CheckSpec(const YamlField& parent, const Spec& spec) {
  const std::string rule = spec.Validate();
  if (!rule.empty()) parent.FailAtNamedChild(rule);
}

// CheckSpec for a spec whose field `spec_field` is read from the key `key`.
template <class Spec>
void CheckSpec(const YamlField& parent, const Spec& spec,
               const std::vector<std::pair<std::string, std::string>>& keys) {
  const std::string rule = spec.Validate();
  if (rule.empty()) return;
  for (const auto& [spec_field, key] : keys) {
    if (rule.rfind(spec_field + " ", 0) == 0 && parent.Has(key.c_str())) {
      parent[key.c_str()].Fail(rule);
    }
  }
  parent.FailAtNamedChild(rule);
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
  Loader(const YAML::Node& root, const std::filesystem::path& source,
         const LoadOptions& options)
      : file_(source.string()),
        source_(source),
        root_(root, "", &file_),
        load_options_(options) {}

  Scenario Load();

 private:
  void ReadHeader();
  void CheckSizes(const SolverOptions& solver);
  void CheckMemory(const YamlField& field, std::int64_t map_locations) const;
  void CheckSeparatedEnds(const YamlField& separation, double distance) const;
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
  LoadOptions load_options_;
  double memory_limit_ = 0.0;  // bytes; 0 = unknown
  int num_agents_ = 0;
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
  if (horizon_ < 1 || horizon_ > kMaxHorizon) {
    horizon.Fail("expected an integer >= 1 and <= " +
                 std::to_string(kMaxHorizon));
  }
  max_step_ = root_.Required("max_step").PositiveNumber();
}

// Sizes before anything proportional to them is allocated: the agents
// (counted, not read), agents x steps, and the memory their solve needs.
void Loader::CheckSizes(const SolverOptions& solver) {
  const YamlField agents = root_.Required("agents");
  if (agents.size() > kMaxAgents) {
    agents.Fail(std::to_string(agents.size()) + " agents: at most " +
                std::to_string(kMaxAgents));
  }
  num_agents_ = agents.size();
  const std::int64_t positions =
      static_cast<std::int64_t>(num_agents_) * (horizon_ + 1);
  if (positions > kMaxPositions) {
    root_["horizon"].Fail(
        std::to_string(num_agents_) + " agents x " +
        std::to_string(horizon_ + 1) + " steps = " + std::to_string(positions) +
        " positions: at most " + std::to_string(kMaxPositions));
  }
  memory_limit_ = load_options_.max_memory_bytes > 0.0
                      ? load_options_.max_memory_bytes
                  : solver.max_memory_bytes > 0.0
                      ? solver.max_memory_bytes
                      : static_cast<double>(MachineMemoryBytes());
  CheckMemory(root_["horizon"], 0);
}

void Loader::CheckMemory(const YamlField& field,
                         std::int64_t map_locations) const {
  const std::int64_t need =
      MinimumSolveBytes(num_agents_, horizon_, dimension_, map_locations);
  if (memory_limit_ <= 0.0 || static_cast<double>(need) <= memory_limit_) {
    return;
  }
  try {
    field.Fail("solving needs at least " + DescribeBytes(need) + " for " +
               std::to_string(num_agents_) + " agents x " +
               std::to_string(horizon_ + 1) + " steps" +
               (map_locations > 0
                    ? " and " + std::to_string(map_locations) + " map locations"
                    : std::string()) +
               ", more than the " +
               DescribeBytes(static_cast<std::int64_t>(memory_limit_)) +
               " allowed (--max-memory, solver.max_memory_bytes or the "
               "machine's memory)");
  } catch (const ScenarioError& error) {
    throw ScenarioError(ScenarioError::Kind::kMemoryLimit, error.what());
  }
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
    if (a.Has("max_step")) {
      agent.max_step = a["max_step"].Number();
      CheckSpec(a, TravelBoundSpec{i, *agent.max_step});
    }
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
  CheckSpec(bounds, BoundsSpec{min, max});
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

// Depth of the deepest point of a halfspace zone (its Chebyshev radius,
// capped at 1; the normals are unit), within a box of 1e12 m: the largest
// t with n_k . x + t <= b_k for all faces.  A linear programme in d + 1
// unknowns, solved by trying every vertex (d + 1 active constraints among
// the faces, the box and t <= 1); zones have few faces.  <= 0 means the
// zone has no interior: it forbids nothing.
double DeepestDepth(const ConvexZone& zone) {
  const int d = zone.dimension();
  const double box = 1e12;
  std::vector<Eigen::VectorXd> rows;  // a . (x, t) <= b
  std::vector<double> bounds;
  for (int k = 0; k < zone.num_faces(); ++k) {
    Eigen::VectorXd a(d + 1);
    a << zone.normals()[k], 1.0;
    rows.push_back(a);
    bounds.push_back(zone.offsets()[k]);
  }
  for (int j = 0; j < d; ++j) {
    for (double sign : {1.0, -1.0}) {
      Eigen::VectorXd a = Eigen::VectorXd::Zero(d + 1);
      a[j] = sign;
      rows.push_back(a);
      bounds.push_back(box);
    }
  }
  rows.push_back(Eigen::VectorXd::Unit(d + 1, d));
  bounds.push_back(1.0);
  const int m = static_cast<int>(rows.size());
  double best = -std::numeric_limits<double>::infinity();
  std::vector<int> pick(d + 1);
  // Every (d + 1)-subset of the rows, in lexicographic order.
  for (int i = 0; i <= d; ++i) pick[i] = i;
  while (true) {
    Eigen::MatrixXd a(d + 1, d + 1);
    Eigen::VectorXd b(d + 1);
    for (int i = 0; i <= d; ++i)
      a.row(i) = rows[pick[i]], b[i] = bounds[pick[i]];
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    if (lu.isInvertible()) {
      const Eigen::VectorXd v = lu.solve(b);
      bool feasible = true;
      for (int r = 0; r < m && feasible; ++r) {
        feasible =
            rows[r].dot(v) <= bounds[r] + 1e-9 * (1.0 + std::abs(bounds[r]));
      }
      if (feasible) best = std::max(best, v[d]);
    }
    int i = d;
    while (i >= 0 && pick[i] == m - d - 1 + i) --i;
    if (i < 0) break;
    ++pick[i];
    for (int j = i + 1; j <= d; ++j) pick[j] = pick[j - 1] + 1;
  }
  return best;
}

// Faces beyond which the vertex search of DeepestDepth is not tried.
constexpr int kMaxFacesChecked = 24;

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
  const ConvexZone zone = AtField(
      halfspaces, [&] { return ConvexZone::Halfspaces(normals, offsets); });
  if (zone.num_faces() <= kMaxFacesChecked && !(DeepestDepth(zone) > 0.0)) {
    halfspaces.Fail(
        "the halfspaces have no common interior: the zone would forbid "
        "nothing");
  }
  return zone;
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
    if (o.Has("margin")) options.margin = o["margin"].Number();
    if (o.Has("segments")) options.segments = o["segments"].Boolean();
    CheckSpec(o, ZoneSpec{zone, options});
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
    const double radius = w.Required("radius").Number();
    const StepWindow window = w.Has("window") ? w["window"].Window(horizon_)
                                              : StepWindow{0, horizon_};
    const int agent = w.Has("agent") ? AgentIndex(*problem, w["agent"]) : -1;
    CheckSpec(w, WaypointSpec{point, radius, window, {std::max(agent, 0)}});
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
    const StepWindow window = m.Has("window") ? m["window"].Window(horizon_)
                                              : StepWindow{0, horizon_};
    const double distance = m.Required("distance").Number();
    CheckSpec(m, MeetingSpec{{a, b}, window, distance});
    const YamlField where = m.Has("name") ? m["name"] : m;
    AtField(where,
            [&] { return &problem->AddMeeting(name, a, b, window, distance); });
  }
}

void Loader::ReadSeparation(Problem* problem) {
  const YamlField separation = root_["separation"];
  if (!separation.exists()) return;
  const double distance = separation.Number();
  CheckSpec(separation, SeparationSpec{distance});
  separation_ = distance;
  CheckSeparatedEnds(separation, distance);
  AtField(separation,
          [&] { return &problem->AddSeparation("separation", distance); });
}

// Starts (and goals, both fixed) closer than the separation make the
// problem infeasible from the outset.  Points are hashed into cells of the
// separation's size, so only neighbouring cells are compared.
void Loader::CheckSeparatedEnds(const YamlField& separation,
                                double distance) const {
  constexpr double kMaxCell = 1e15;  // well inside long long's range
  for (const char* end : {"start", "goal"}) {
    std::unordered_map<std::string, std::vector<const FixedPoint*>> cells;
    auto key = [&](const Eigen::VectorXd& p, const Eigen::Vector3i& shift) {
      std::string k;
      for (int d = 0; d < p.size(); ++d) {
        // Clamped so that the cast and the shift cannot overflow (a point
        // 1e300 m out, or a subnormal separation); clamped cells merge,
        // which only adds comparisons.
        const double cell =
            std::clamp(std::floor(p[d] / distance), -kMaxCell, kMaxCell);
        k += std::to_string(static_cast<long long>(cell) + shift[d]) + ",";
      }
      return k;
    };
    const int reach_z = dimension_ == 3 ? 1 : 0;
    for (const FixedPoint& fixed : fixed_points_) {
      if (fixed.what.rfind(end, 0) != 0) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -reach_z; dz <= reach_z; ++dz) {
            const auto it =
                cells.find(key(fixed.point, Eigen::Vector3i(dx, dy, dz)));
            if (it == cells.end()) continue;
            for (const FixedPoint* other : it->second) {
              const double gap = (other->point - fixed.point).norm();
              if (gap >= distance) continue;
              std::ostringstream what;
              what << "the " << other->what << " and the " << fixed.what
                   << " are " << gap << " m apart, closer than the separation ("
                   << distance << " m)";
              separation.Fail(what.str());
            }
          }
        }
      }
      cells[key(fixed.point, Eigen::Vector3i::Zero())].push_back(&fixed);
    }
  }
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
    double count = 1.0;
    for (int d = 0; d < dimension_; ++d) {
      count *= internal::GridPointCount(g.min[d], g.max[d], g.spacing);
    }
    if (count > static_cast<double>(kMaxPositions)) {
      // The count may be 1e36 or inf: say it is over, not how far.
      grid.Fail("more than " + std::to_string(kMaxPositions) +
                " grid points (min, max and spacing)");
    }
    CheckMemory(grid, static_cast<std::int64_t>(count));
    options.grid = g;
  } else {
    const YamlField locations = map["locations"];
    if (locations.size() == 0) locations.Fail("expected at least one");
    CheckMemory(locations, locations.size());
    for (int l = 0; l < locations.size(); ++l) {
      options.locations.push_back(locations[l].Point(dimension_));
    }
  }
  if (map.Has("sigma")) {
    options.sigma = map["sigma"].PositiveNumber();
    // 1 / (2 sigma^2) must stay finite and sigma^2 normal.
    if (!(options.sigma * options.sigma >= 1e-300)) {
      map["sigma"].Fail("expected a number >= 1e-150 (its square underflows)");
    }
  }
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

// Margin of a reach-set constraint: > 0 in a scenario (the spec allows 0),
// so that the solver's tolerance cannot leave the audit a breach of 1e-6 m.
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
  const ReachSetSpec spec{agent,
                          steps[0],
                          steps[1],
                          problem->max_step(agent),
                          ReadReachZones(entry),
                          ReachMargin(entry)};
  CheckSpec(entry, spec, {{"step_from", "from"}, {"step_to", "to"}});
  const std::string name = entry.Has("name")
                               ? entry["name"].String()
                               : "reach/" + problem->agent(agent).name + "/" +
                                     std::to_string(steps[0]) + "-" +
                                     std::to_string(steps[1]);
  const YamlField where = entry.Has("name") ? entry["name"] : entry;
  AtField(where, [&] {
    return &AddReachSetConstraint(problem, name, agent, spec.step_from,
                                  spec.step_to, spec.zones, spec.margin);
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
  SolverOptions solver = ReadSolver();
  CheckSizes(solver);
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
      root_.Has("description") ? root_["description"].Text() : "";
  const double dt = root_.Has("dt") ? root_["dt"].PositiveNumber() : 1.0;
  if (!std::isfinite(dt * horizon_)) {
    root_["dt"].Fail("dt x horizon must be finite (the times of the plan)");
  }
  std::optional<std::filesystem::path> initial = ReadInitial();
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

// Far more than any scenario needs (about 6 levels), far less than the
// parser's stack allows.
constexpr int kMaxNesting = 64;

// The line's last word is a block scalar header: | or > with optional
// chomping and indentation indicators (|-, >+, |2).
bool EndsWithBlockIndicator(std::string_view line) {
  const size_t last = line.find_last_not_of(" \t");
  if (last == std::string_view::npos) return false;
  const size_t word = line.find_last_of(" \t", last);
  const std::string_view header =
      line.substr(word == std::string_view::npos ? 0 : word + 1,
                  last - (word == std::string_view::npos ? 0 : word + 1) + 1);
  return (header[0] == '|' || header[0] == '>') &&
         header.find_first_not_of("-+0123456789", 1) == std::string_view::npos;
}

// What the YAML parser cannot be given, found by a scan before parsing:
// flow collections ([ and {) nested deeper than kMaxNesting (the parser
// recurses once per level), and a ',' outside any flow collection where a
// node should start (a document's first token, after a tag or anchor) or
// right after a quoted scalar or a collection closed at the top level.
// That is never valid YAML, and it sends yaml-cpp into an endless loop
// that allocates until the memory is gone.  Block scalars (| and >) are
// skipped: their lines are text.  With `json` (a .json file), a trailing
// comma before ] or } is refused too: JSON has none, though YAML's flow
// collections allow it.  Returns the problem, or "" for none.
std::string UnparsableYaml(const std::string& text, bool json) {
  int depth = 0, block_indent = -1;
  char quote = 0, previous = 0;  // previous: last character outside quotes
  bool expect_node = true;       // nothing yet in this document
  bool after_closed = false;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    const size_t indent = line.find_first_not_of(' ');
    if (quote == 0 && block_indent >= 0) {
      if (indent == std::string_view::npos ||
          static_cast<int>(indent) > block_indent) {
        continue;  // a line of a block scalar
      }
      block_indent = -1;
    }
    if (quote == 0 && line.substr(0, 3) == "---") expect_node = true;
    size_t content_end = line.size();  // before a comment
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quote != 0) {
        if (c == '\\' && quote == '"') {
          ++i;
        } else if (c == quote) {
          quote = 0;
          previous = c;
          after_closed = depth == 0;
        }
        continue;
      }
      if (c == ' ' || c == '\t') continue;
      if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
        content_end = i;
        break;
      }
      if (c == ',' && depth == 0 && (expect_node || after_closed)) {
        return "a ',' outside a list or mapping";
      }
      if (json && (c == ']' || c == '}') && previous == ',') {
        return "a trailing comma before '" + std::string(1, c) +
               "' (JSON has none)";
      }
      previous = c;
      if (c == '&' || c == '!') {  // node properties: a node follows
        // A tag or anchor never holds a flow indicator (YAML 1.2,
        // ns-tag-char and ns-anchor-char): "{a: !1}" closes its mapping.
        while (i + 1 < line.size() &&
               std::string_view(" \t,[]{}").find(line[i + 1]) ==
                   std::string_view::npos) {
          ++i;
        }
        continue;
      }
      if (depth == 0 && c == '-' && line.substr(i, 3) == "---") {
        i += 2;
        continue;
      }
      expect_node = after_closed = false;
      if ((c == '"' || c == '\'') &&
          (i == 0 || std::string_view(" \t[]{},:-?").find(line[i - 1]) !=
                         std::string_view::npos)) {
        quote = c;
      } else if (c == '[' || c == '{') {
        if (++depth > kMaxNesting) {
          return "lists or mappings nested more than " +
                 std::to_string(kMaxNesting) + " levels deep";
        }
      } else if ((c == ']' || c == '}') && depth > 0) {
        after_closed = --depth == 0;
      }
    }
    if (quote == 0 && depth == 0 &&
        EndsWithBlockIndicator(line.substr(0, content_end))) {
      block_indent = static_cast<int>(indent);
    }
  }
  return "";
}

}  // namespace

namespace {

// Sees only where documents start: the parse that finds a second document
// needs no nodes.
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (count_++ == 1) second_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  const YAML::Mark& second() const { return second_; }

 private:
  int count_ = 0;
  YAML::Mark second_ = YAML::Mark::null_mark();
};

// The first document of `text`, and an error when a second one follows.
// Not YAML::LoadAll: where a node should start but a token cannot (a stray
// ','), yaml-cpp's parser reports an empty document without consuming the
// token, and LoadAll's loop then collects empty documents until the memory
// is gone.  Two document reads at most are always bounded.
YAML::Node FirstDocument(const std::string& text, const std::string& file) {
  YAML::Node first = YAML::Load(text);
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  if (parser.HandleNextDocument(starts) && parser.HandleNextDocument(starts)) {
    internal::YamlField(YAML::Node(), "", &file, starts.second())
        .Fail(
            "text after the first YAML document (a second document or a stray "
            "','): a scenario file holds one");
  }
  return first;
}

}  // namespace

Scenario ParseScenario(const std::string& text,
                       const std::filesystem::path& source,
                       const LoadOptions& options) {
  const std::string file = source.string();
  if (text.size() > kMaxScenarioFileBytes) {
    throw ScenarioError(
        ScenarioError::Kind::kBadData,
        file + ": " + std::to_string(text.size()) + " bytes, more than the " +
            std::to_string(kMaxScenarioFileBytes) + " a scenario may have");
  }
  if (const std::string problem =
          UnparsableYaml(text, source.extension() == ".json");
      !problem.empty()) {
    throw ScenarioError(
        ScenarioError::Kind::kBadData,
        internal::PrintableText(file) + ": YAML syntax error: " + problem);
  }
  YAML::Node document;
  try {
    document = FirstDocument(text, file);
  } catch (const YAML::Exception& error) {
    // Through YamlField so that the quoted input is escaped to one line.
    internal::YamlField(YAML::Node(), "", &file, error.mark)
        .Fail("YAML syntax error: " + internal::Excerpt(error.msg, 200));
  }
  if (!document.IsDefined() || document.IsNull()) {
    throw ScenarioError(ScenarioError::Kind::kBadData,
                        file + ": empty scenario file");
  }
  return Loader(document, source, options).Load();
}

Scenario LoadScenario(const std::filesystem::path& path,
                      const LoadOptions& options) {
  using Status = internal::InputFile::Status;
  const internal::InputFile file =
      internal::ReadInputFile(path, kMaxScenarioFileBytes);
  if (file.status != Status::kOk) {
    throw ScenarioError(
        file.status == Status::kTooLarge ? ScenarioError::Kind::kBadData
                                         : ScenarioError::Kind::kMissingFile,
        internal::PrintableText(path.string()) + ": " +
            (file.status == Status::kMissing
                 ? "no such scenario file"
                 : "cannot read the scenario (" + file.reason + ")"));
  }
  return ParseScenario(file.text, path, options);
}

}  // namespace vigil
