// Generates feasible-by-construction scenarios: every constraint is placed
// so that a reference trajectory (piecewise-linear through meeting points)
// satisfies it.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "vigil/generator.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

// SplitMix64: fully specified, so the same seed gives the same numbers on
// every platform (std:: distributions are implementation-defined).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(Next() >> 11) * 0x1.0p-53);
  }
  int Int(int lo, int hi) {  // inclusive
    return lo +
           static_cast<int>(Next() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::uint64_t state_;
};

double Round3(double v) { return std::round(v * 1000.0) / 1000.0; }

struct Point {
  double x = 0, y = 0;
};
double Distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

// An agent's reference path: positions pinned at anchor steps, linear in
// between.
struct ReferencePath {
  std::map<int, Point> anchors;
  Point At(int step) const {
    auto hi = anchors.lower_bound(step);
    if (hi->first == step) return hi->second;
    auto lo = std::prev(hi);
    const double s =
        static_cast<double>(step - lo->first) / (hi->first - lo->first);
    return {lo->second.x + s * (hi->second.x - lo->second.x),
            lo->second.y + s * (hi->second.y - lo->second.y)};
  }
  // Would pinning `p` at `step` keep both adjacent legs within `speed`?
  bool CanPin(int step, Point p, double speed, int min_gap) const {
    auto hi = anchors.lower_bound(step);
    if (hi == anchors.end() || hi == anchors.begin()) return false;
    auto lo = std::prev(hi);
    if (step - lo->first < min_gap || hi->first - step < min_gap) return false;
    return Distance(lo->second, p) <= speed * (step - lo->first) &&
           Distance(p, hi->second) <= speed * (hi->first - step);
  }
};

struct Box {
  Point min, max;
};

// Liang-Barsky: does segment ab meet the closed box?
bool SegmentMeetsBox(Point a, Point b, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double p0[2] = {a.x, a.y};
  const double lo[2] = {box.min.x, box.min.y};
  const double hi[2] = {box.max.x, box.max.y};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (p0[k] < lo[k] || p0[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - p0[k]) / d[k], tb = (hi[k] - p0[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Reference segments bucketed on a uniform grid, for clearance tests.
class SegmentIndex {
 public:
  SegmentIndex(const std::vector<ReferencePath>& paths, int horizon,
               double cell)
      : cell_(cell) {
    for (const ReferencePath& path : paths) {
      Point prev = path.At(0);
      for (int j = 1; j <= horizon; ++j) {
        const Point next = path.At(j);
        const int id = static_cast<int>(segments_.size());
        segments_.push_back({prev, next});
        ForCells({std::min(prev.x, next.x), std::min(prev.y, next.y)},
                 {std::max(prev.x, next.x), std::max(prev.y, next.y)},
                 [&](long long key) { cells_[key].push_back(id); });
        prev = next;
      }
    }
  }
  bool Clear(const Box& box) const {
    bool clear = true;
    ForCells(box.min, box.max, [&](long long key) {
      auto it = cells_.find(key);
      if (!clear || it == cells_.end()) return;
      for (int id : it->second) {
        if (SegmentMeetsBox(segments_[id].first, segments_[id].second, box)) {
          clear = false;
          return;
        }
      }
    });
    return clear;
  }

 private:
  template <class F>
  void ForCells(Point lo, Point hi, F&& f) const {
    const long long i0 = std::floor(lo.x / cell_),
                    i1 = std::floor(hi.x / cell_);
    const long long k0 = std::floor(lo.y / cell_),
                    k1 = std::floor(hi.y / cell_);
    for (long long i = i0; i <= i1; ++i) {
      for (long long k = k0; k <= k1; ++k) f(i * 1000003LL + k);
    }
  }
  double cell_;
  std::vector<std::pair<Point, Point>> segments_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

struct Meeting {
  int a, b, first, last;
};
struct Waypoint {
  int agent;  // -1: any
  Point point;
  int first, last;
};

class Generator {
 public:
  explicit Generator(const GeneratorOptions& o)
      : o_(o),
        rng_(o.seed),
        side_(std::ceil(std::sqrt(o.area_per_agent * o.agents))),
        window_(std::max(2, o.steps / 10)) {}

  GeneratedScenario Run() {
    PlaceEndpoints();
    if (o_.meetings) PlaceMeetings();
    if (o_.waypoints) PlaceWaypoints();
    if (o_.zones) PlaceZones();
    GeneratedScenario out;
    out.yaml = Emit();
    out.reference = Reference();
    out.num_zones = static_cast<int>(zones_.size());
    out.num_meetings = static_cast<int>(meetings_.size());
    out.num_waypoints = static_cast<int>(waypoints_.size());
    return out;
  }

 private:
  Point RandomPoint(double margin) {
    const double x = Round3(rng_.Uniform(margin, side_ - margin));
    return {x, Round3(rng_.Uniform(margin, side_ - margin))};
  }

  void PlaceEndpoints() {
    double longest = 0.0;
    for (int a = 0; a < o_.agents; ++a) {
      ReferencePath path;
      path.anchors[0] = RandomPoint(0.5);
      path.anchors[o_.steps] = RandomPoint(0.5);
      longest =
          std::max(longest, Distance(path.anchors[0], path.anchors[o_.steps]));
      paths_.push_back(path);
    }
    // Rounded up so that the straight lines stay within the bound.
    max_step_ =
        std::ceil(1000.0 * o_.speed_slack * std::max(longest, 1.0) / o_.steps) /
        1000.0;
  }

  // Pairs that are close at a step meet there, half-way between them; the
  // legs into and out of the meeting point must keep to the travel bound.
  void PlaceMeetings() {
    const int target = o_.agents >= 2 ? o_.agents : 0;
    const int lo = std::max(1, o_.steps / 10), hi = o_.steps - lo;
    if (hi < lo) return;
    for (int attempt = 0;
         attempt < 20 * target && static_cast<int>(meetings_.size()) < target;
         ++attempt) {
      const int step = rng_.Int(lo, hi);
      const int a = rng_.Int(0, o_.agents - 1);
      const Point pa = paths_[a].At(step);
      int b = -1;
      double best = 1e300;
      for (int k = 0; k < o_.agents; ++k) {
        const double d = Distance(pa, paths_[k].At(step));
        if (k != a && d < best && !paired_.count(PairKey(a, k))) {
          best = d, b = k;
        }
      }
      if (b < 0) continue;
      const Point pb = paths_[b].At(step);
      const Point meet{Round3(0.5 * (pa.x + pb.x)),
                       Round3(0.5 * (pa.y + pb.y))};
      const double speed = 0.95 * max_step_;
      if (!paths_[a].CanPin(step, meet, speed, 2) ||
          !paths_[b].CanPin(step, meet, speed, 2)) {
        continue;
      }
      paths_[a].anchors[step] = meet;
      paths_[b].anchors[step] = meet;
      paired_.insert(PairKey(a, b));
      meetings_.push_back({std::min(a, b), std::max(a, b),
                           std::max(0, step - window_ / 2),
                           std::min(o_.steps, step + window_ / 2)});
    }
  }

  void PlaceWaypoints() {
    const int target = o_.agents / 3 + (o_.agents < 3 ? 1 : 0);
    for (int k = 0; k < target; ++k) {
      const int a = rng_.Int(0, o_.agents - 1);
      const int step = rng_.Int(1, o_.steps - 1);
      const Point p = paths_[a].At(step);
      waypoints_.push_back({k % 2 == 0 ? a : -1,
                            {Round3(p.x), Round3(p.y)},
                            std::max(0, step - window_ / 2),
                            std::min(o_.steps, step + window_ / 2)});
    }
  }

  // Boxes of 1-3 m, kept 0.3 m clear of every reference segment.
  void PlaceZones() {
    const int target = std::max(1, o_.agents / 3);
    const double clearance = 0.3;
    SegmentIndex index(paths_, o_.steps, 4.0);
    for (int attempt = 0;
         attempt < 50 * target && static_cast<int>(zones_.size()) < target;
         ++attempt) {
      const Point c = RandomPoint(0.0);
      const double w = Round3(rng_.Uniform(1.0, 3.0));
      const double h = Round3(rng_.Uniform(1.0, 3.0));
      const Box box{{c.x - w / 2, c.y - h / 2}, {c.x + w / 2, c.y + h / 2}};
      const Box grown{{box.min.x - clearance, box.min.y - clearance},
                      {box.max.x + clearance, box.max.y + clearance}};
      if (index.Clear(grown)) zones_.push_back(box);
    }
  }

  Trajectory Reference() const {
    Trajectory q(o_.agents, o_.steps, 2);
    for (int a = 0; a < o_.agents; ++a) {
      for (int j = 0; j <= o_.steps; ++j) {
        const Point p = paths_[a].At(j);
        q.at(a, j)[0] = p.x;
        q.at(a, j)[1] = p.y;
      }
    }
    return q;
  }

  static void EmitPoint(YAML::Emitter& e, Point p) {
    e << YAML::Flow << YAML::BeginSeq << p.x << p.y << YAML::EndSeq;
  }
  // Built with append: GCC 12 warns falsely (-Wrestrict) on "r" + string.
  static std::string Label(const char* prefix, size_t number) {
    std::string label(prefix);
    label.append(std::to_string(number));
    return label;
  }
  static std::string AgentName(int a) { return Label("r", a + 1); }

  std::string Emit() const {
    YAML::Emitter e;
    e.SetDoublePrecision(10);
    e << YAML::BeginMap;
    e << YAML::Key << "format" << YAML::Value << "vigil-scenario/1";
    std::ostringstream name;
    name << "generated-n" << o_.agents << "-t" << o_.steps << "-s" << o_.seed;
    e << YAML::Key << "name" << YAML::Value << name.str();
    e << YAML::Key << "dimension" << YAML::Value << 2;
    e << YAML::Key << "horizon" << YAML::Value << o_.steps;
    e << YAML::Key << "dt" << YAML::Value << 1.0;
    e << YAML::Key << "max_step" << YAML::Value << max_step_;
    e << YAML::Key << "agents" << YAML::Value << YAML::BeginSeq;
    for (int a = 0; a < o_.agents; ++a) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
        << AgentName(a) << YAML::Key << "start" << YAML::Value;
      EmitPoint(e, paths_[a].anchors.at(0));
      e << YAML::Key << "goal" << YAML::Value;
      EmitPoint(e, paths_[a].anchors.at(o_.steps));
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
    if (o_.map) EmitMap(e);
    EmitConstraints(e);
    e << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginMap
      << YAML::Key << "min" << YAML::Value;
    EmitPoint(e, {0, 0});
    e << YAML::Key << "max" << YAML::Value;
    EmitPoint(e, {side_, side_});
    e << YAML::EndMap << YAML::EndMap;
    return std::string(e.c_str()) + "\n";
  }

  void EmitMap(YAML::Emitter& e) const {
    e << YAML::Key << "map" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "grid" << YAML::Value << YAML::Flow << YAML::BeginMap
      << YAML::Key << "min" << YAML::Value;
    EmitPoint(e, {0, 0});
    e << YAML::Key << "max" << YAML::Value;
    EmitPoint(e, {side_, side_});
    e << YAML::Key << "spacing" << YAML::Value << o_.grid_spacing
      << YAML::EndMap;
    e << YAML::Key << "sigma" << YAML::Value << o_.sigma;
    e << YAML::Key << "gain" << YAML::Value << 1.0;
    e << YAML::Key << "process_noise" << YAML::Value << 0.01;
    e << YAML::Key << "fusion" << YAML::Value << "joint";
    e << YAML::Key << "softmin_temperature" << YAML::Value << 1.0;
    e << YAML::Key << "sensor_range" << YAML::Value << o_.sensor_range;
    e << YAML::EndMap;
  }

  void EmitConstraints(YAML::Emitter& e) const {
    if (!zones_.empty()) {
      e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
      for (size_t k = 0; k < zones_.size(); ++k) {
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
          << Label("zone", k + 1) << YAML::Key << "box" << YAML::Value
          << YAML::BeginMap << YAML::Key << "min" << YAML::Value;
        EmitPoint(e, zones_[k].min);
        e << YAML::Key << "max" << YAML::Value;
        EmitPoint(e, zones_[k].max);
        e << YAML::EndMap << YAML::EndMap;
      }
      e << YAML::EndSeq;
    }
    if (!waypoints_.empty()) {
      e << YAML::Key << "waypoints" << YAML::Value << YAML::BeginSeq;
      for (size_t k = 0; k < waypoints_.size(); ++k) {
        const Waypoint& w = waypoints_[k];
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
          << Label("w", k + 1) << YAML::Key << "point" << YAML::Value;
        EmitPoint(e, w.point);
        e << YAML::Key << "radius" << YAML::Value << o_.waypoint_radius
          << YAML::Key << "window" << YAML::Value << YAML::Flow
          << YAML::BeginSeq << w.first << w.last << YAML::EndSeq;
        if (w.agent >= 0) {
          e << YAML::Key << "agent" << YAML::Value << AgentName(w.agent);
        }
        e << YAML::EndMap;
      }
      e << YAML::EndSeq;
    }
    if (!meetings_.empty()) {
      e << YAML::Key << "meetings" << YAML::Value << YAML::BeginSeq;
      for (size_t k = 0; k < meetings_.size(); ++k) {
        const Meeting& m = meetings_[k];
        e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
          << Label("m", k + 1) << YAML::Key << "agents" << YAML::Value
          << YAML::Flow << YAML::BeginSeq << AgentName(m.a) << AgentName(m.b)
          << YAML::EndSeq << YAML::Key << "window" << YAML::Value << YAML::Flow
          << YAML::BeginSeq << m.first << m.last << YAML::EndSeq << YAML::Key
          << "distance" << YAML::Value << o_.meeting_distance << YAML::EndMap;
      }
      e << YAML::EndSeq;
    }
  }

  // Each pair meets at most once, so meetings spread over the team.
  static long long PairKey(int a, int b) {
    return static_cast<long long>(std::min(a, b)) * 1000003LL + std::max(a, b);
  }

  const GeneratorOptions& o_;
  Rng rng_;
  std::unordered_set<long long> paired_;
  double side_;
  int window_;
  double max_step_ = 0.0;
  std::vector<ReferencePath> paths_;
  std::vector<Meeting> meetings_;
  std::vector<Waypoint> waypoints_;
  std::vector<Box> zones_;
};

std::string Field(const char* name, double value, const std::string& rule) {
  std::ostringstream out;
  out << name << " = " << value << ": " << rule;
  return out.str();
}

}  // namespace

std::string GeneratorOptions::Validate() const {
  // The loader's limits, checked before anything is allocated for them.
  if (agents < 1 || agents > kMaxAgents) {
    return Field("agents", agents,
                 "must be from 1 to " + std::to_string(kMaxAgents));
  }
  if (steps < 2 || steps > kMaxHorizon) {
    return Field("steps", steps,
                 "must be from 2 to " + std::to_string(kMaxHorizon));
  }
  if (static_cast<std::int64_t>(agents) * (steps + 1) > kMaxPositions) {
    return Field("agents", agents,
                 "x (steps + 1) must be at most " +
                     std::to_string(kMaxPositions) + " positions");
  }
  if (!(area_per_agent > 0 && std::isfinite(area_per_agent)))
    return Field("area_per_agent", area_per_agent, "must be > 0");
  if (!(grid_spacing > 0 && std::isfinite(grid_spacing)))
    return Field("grid_spacing", grid_spacing, "must be > 0");
  if (!(sigma > 0 && std::isfinite(sigma)))
    return Field("sigma", sigma, "must be > 0");
  if (!(sensor_range > 0 && std::isfinite(sensor_range)))
    return Field("sensor_range", sensor_range, "must be > 0");
  if (!(speed_slack >= 1 && std::isfinite(speed_slack)))
    return Field("speed_slack", speed_slack, "must be >= 1");
  if (!(meeting_distance >= 0 && std::isfinite(meeting_distance)))
    return Field("meeting_distance", meeting_distance, "must be >= 0");
  if (!(waypoint_radius > 0 && std::isfinite(waypoint_radius)))
    return Field("waypoint_radius", waypoint_radius, "must be > 0");
  return "";
}

GeneratedScenario GenerateScenario(const GeneratorOptions& options) {
  if (std::string error = options.Validate(); !error.empty()) {
    throw std::invalid_argument("GenerateScenario: " + error);
  }
  return Generator(options).Run();
}

}  // namespace vigil
