#include "solver/initial_repair.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/shortest_paths.h"
#include "constraints/builtin_kind.h"
#include "constraints/segment_zone_clip.h"
#include "solver/stop_condition.h"
#include "vigil/constraints.h"

namespace vigil::internal {
namespace {

constexpr int kMaxPasses = 3;
// Detour vertices sit this fraction of the travel bound outside the zone
// (an absolute 1e-3 without a bound), so that the rerouted segments do not
// graze it.
constexpr double kClearanceFraction = 0.05;
constexpr double kUnboundedClearance = 1e-3;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Point = Eigen::Vector2d;
using Polyline = std::vector<Point>;

struct Box {
  Point lo, hi;
};

bool InsideAll(const std::vector<Box>& boxes, const Point& p) {
  for (const Box& box : boxes) {
    if ((p.array() < box.lo.array()).any() ||
        (p.array() > box.hi.array()).any()) {
      return false;
    }
  }
  return true;
}

// The shortest path from a to b that misses the open zone, through the
// corners (vertices of the zone grown by the clearance, inside the keep-in
// boxes): Dijkstra on the visibility graph of {a, b, corners}.  Empty when
// there is none.
Polyline Detour(const ConvexZone& zone, const std::vector<Point>& corners,
                const Point& a, const Point& b) {
  std::vector<Point> nodes = {a, b};
  nodes.insert(nodes.end(), corners.begin(), corners.end());
  const ShortestPathTree tree =
      ShortestPaths(static_cast<int>(nodes.size()), 0, 1, [&](int i, int k) {
        return SegmentMeetsOpenZone(zone, nodes[i], nodes[k])
                   ? kInfinity
                   : (nodes[k] - nodes[i]).norm();
      });
  Polyline path;
  for (const int i : PathTo(tree, 1)) path.push_back(nodes[i]);
  return path;
}

// Steps per leg of the path (each at least 1, `steps` in all) that
// minimise the longest step: each further step goes to the leg whose steps
// are longest.  Empty when the path has more legs than steps.
std::vector<int> StepsPerLeg(const Polyline& path, int steps) {
  const int legs = static_cast<int>(path.size()) - 1;
  if (legs < 1 || steps < legs) return {};
  std::vector<double> length(legs);
  for (int i = 0; i < legs; ++i) length[i] = (path[i + 1] - path[i]).norm();
  std::vector<int> count(legs, 1);
  for (int extra = steps - legs; extra > 0; --extra) {
    int longest = 0;
    for (int i = 1; i < legs; ++i) {
      if (length[i] / count[i] > length[longest] / count[longest]) longest = i;
    }
    ++count[longest];
  }
  return count;
}

double LongestStep(const Polyline& path, const std::vector<int>& count) {
  double longest = 0.0;
  for (size_t i = 0; i < count.size(); ++i) {
    longest = std::max(longest, (path[i + 1] - path[i]).norm() / count[i]);
  }
  return longest;
}

Point Position(const Trajectory& q, int agent, int step) {
  return Point(q.at(agent, step)[0], q.at(agent, step)[1]);
}

class ZoneRouter {
 public:
  ZoneRouter(const Problem& problem, const ConvexZone& zone,
             const std::vector<Box>& bounds)
      : problem_(problem), zone_(zone), bounds_(bounds) {}

  // Reroutes agent's runs through the zone; returns how many.
  int RouteAgent(int agent, Trajectory* q) const {
    const double bound = problem_.max_step(agent);
    const bool bounded = std::isfinite(bound) && bound > 0.0;
    const std::vector<Point> corners =
        Corners(bounded ? kClearanceFraction * bound : kUnboundedClearance);
    const int horizon = q->horizon();
    int rerouted = 0;
    for (int j = 0; j < horizon; ++j) {
      if (!SegmentMeetsOpenZone(zone_, Position(*q, agent, j),
                                Position(*q, agent, j + 1))) {
        continue;
      }
      int b = j + 1;
      while (b < horizon && SegmentMeetsOpenZone(zone_, Position(*q, agent, b),
                                                 Position(*q, agent, b + 1))) {
        ++b;
      }
      rerouted += Reroute(agent, j, b, bounded ? bound : kInfinity, corners, q);
      j = b - 1;
    }
    return rerouted;
  }

 private:
  std::vector<Point> Corners(double clearance) const {
    std::vector<Point> corners;
    for (const Eigen::Vector2d& v :
         zone_.Inflated(clearance).PolygonVertices()) {
      if (InsideAll(bounds_, v)) corners.push_back(v);
    }
    return corners;
  }

  // Run of segments a..b-1 meeting the zone: widen it, then spread the
  // free positions a+1..b-1 along the detour from q_a to q_b.
  int Reroute(int agent, int a, int b, double bound,
              const std::vector<Point>& corners, Trajectory* q) const {
    if (zone_.Depth(q->position(agent, a)) > 0.0 ||
        zone_.Depth(q->position(agent, b)) > 0.0) {
      return 0;  // a fixed end inside the zone: nothing to route round
    }
    const int widen = b - a;
    const int lo = std::max(0, a - widen),
              hi = std::min(q->horizon(), b + widen);
    Polyline path;
    std::vector<int> count;
    while (true) {
      path = Detour(zone_, corners, Position(*q, agent, a),
                    Position(*q, agent, b));
      if (path.empty()) return 0;
      count = StepsPerLeg(path, b - a);
      const bool fits =
          b - a >= 2 && !count.empty() && LongestStep(path, count) <= bound;
      // Widening never takes in a position inside the zone (another run).
      const bool left = a > lo && !problem_.IsFixed(agent, a) &&
                        zone_.Depth(q->position(agent, a - 1)) <= 0.0;
      const bool right = b < hi && !problem_.IsFixed(agent, b) &&
                         zone_.Depth(q->position(agent, b + 1)) <= 0.0;
      if (fits || (!left && !right)) break;
      if (left) --a;
      if (right) ++b;
    }
    if (b - a < 2 || count.empty()) return 0;
    // Each leg's end is a position, so every segment lies on a leg (and
    // misses the zone); the steps along a leg are equal.
    int j = a;
    for (size_t leg = 0; leg < count.size(); ++leg) {
      for (int k = 1; k <= count[leg] && j + 1 < b; ++k, ++j) {
        const Point p = path[leg] + (static_cast<double>(k) / count[leg]) *
                                        (path[leg + 1] - path[leg]);
        q->at(agent, j + 1)[0] = p.x();
        q->at(agent, j + 1)[1] = p.y();
      }
    }
    return 1;
  }

  const Problem& problem_;
  const ConvexZone& zone_;
  const std::vector<Box>& bounds_;
};

std::vector<Box> KeepInBoxes(const Problem& problem) {
  std::vector<Box> boxes;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const auto* bounds = KindIf<BoundsSpec>(problem.constraint(c));
    if (bounds != nullptr) {
      boxes.push_back({bounds->min().head<2>(), bounds->max().head<2>()});
    }
  }
  return boxes;
}

bool Stopped(StopCondition* stop) {
  return stop != nullptr && stop->Check() != StopReason::kNone;
}

}  // namespace

int RepairInitialGuess(const Problem& problem, Trajectory* q,
                       StopCondition* stop) {
  if (problem.dimension() != 2) return 0;
  const std::vector<Box> bounds = KeepInBoxes(problem);
  std::vector<ConvexZone> zones;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const auto* zone = KindIf<ZoneSpec>(problem.constraint(c));
    if (zone != nullptr) {
      zones.push_back(zone->zone().Inflated(zone->options().margin));
    }
  }
  int total = 0;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    int rerouted = 0;
    for (const ConvexZone& zone : zones) {
      const ZoneRouter router(problem, zone, bounds);
      for (int agent = 0; agent < problem.num_agents(); ++agent) {
        if (Stopped(stop)) return total + rerouted;
        rerouted += router.RouteAgent(agent, q);
      }
    }
    total += rerouted;
    if (rerouted == 0) break;
  }
  return total;
}

bool InitialRepairOn(const SolverOptions& options) {
  return options.route_around_zones.value_or(options.initial_repair);
}

}  // namespace vigil::internal
