#include "solver/reachability.h"

#include <algorithm>
#include <cmath>

#include "constraints/builtin_kind.h"

namespace vigil::internal {
namespace {

// Far from every member set of a built-in union, so never its nearest.
constexpr double kFar = 1e100;

double Distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm();
}

// |a - b| <= reach + slack.
bool Within(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double reach,
            double slack) {
  return Distance(a, b) <= reach + slack;
}

std::vector<unsigned char> ReachableMeetingSteps(const Problem& problem,
                                                 const MeetingConstraint& m,
                                                 double slack) {
  const Agent& a = problem.agent(m.agent_a());
  const Agent& b = problem.agent(m.agent_b());
  const double closing =
      problem.max_step(m.agent_a()) + problem.max_step(m.agent_b());
  const int horizon = problem.horizon();
  std::vector<unsigned char> out;
  for (int j = m.window().first; j <= m.window().last; ++j) {
    bool ok = Within(a.start, b.start, j * closing + m.distance(), slack);
    if (a.goal && b.goal) {
      ok = ok && Within(*a.goal, *b.goal,
                        (horizon - j) * closing + m.distance(), slack);
    }
    out.push_back(ok ? 1 : 0);
  }
  return out;
}

// Can agent a, at steps first..last (one segment or one position), come
// within the radius of the point?
bool WaypointTermReachable(const Problem& problem, const WaypointConstraint& w,
                           int agent, int first, int last, double slack) {
  const Agent& a = problem.agent(agent);
  const double v = problem.max_step(agent);
  bool ok = Within(w.point(), a.start, last * v + w.radius(), slack);
  if (a.goal) {
    ok = ok && Within(w.point(), *a.goal,
                      (problem.horizon() - first) * v + w.radius(), slack);
  }
  return ok;
}

// The reachable part of segment j..j+1 of agent a: the point
// q_j + s (q_{j+1} - q_j) is within (j + s) v of the start and (T - j - s) v
// of the goal (convexity of the norm), so it can be within r of p only for
// s in [lo, hi]; lo > hi: nowhere.  No finite positive bound: all of it.
SegmentPart ReachableSegmentPart(const Problem& problem,
                                 const WaypointConstraint& w, int agent, int j,
                                 double slack) {
  const Agent& a = problem.agent(agent);
  const double v = problem.max_step(agent);
  SegmentPart part;
  if (!(std::isfinite(v) && v > 0.0)) return part;
  const double reach = w.radius() + slack;
  part.lo = (Distance(w.point(), a.start) - reach) / v - j;
  if (a.goal) {
    part.hi =
        problem.horizon() - j - (Distance(w.point(), *a.goal) - reach) / v;
  }
  part.lo = std::max(part.lo, 0.0);
  part.hi = std::min(part.hi, 1.0);
  return part;
}

// Terms in the order WaypointConstraint adds them: per agent, one position
// (first == last) or the segments j..j+1, first <= j < last.
std::vector<unsigned char> ReachableWaypointTerms(const Problem& problem,
                                                  const WaypointConstraint& w,
                                                  double slack) {
  const StepWindow window = w.window();
  std::vector<unsigned char> out;
  for (const int agent : w.agents()) {
    if (window.first == window.last) {
      out.push_back(WaypointTermReachable(problem, w, agent, window.first,
                                          window.first, slack));
      continue;
    }
    for (int j = window.first; j < window.last; ++j) {
      out.push_back(
          WaypointTermReachable(problem, w, agent, j, j + 1, slack) &&
                  ReachableSegmentPart(problem, w, agent, j, slack).reachable()
              ? 1
              : 0);
    }
  }
  return out;
}

std::string WindowText(StepWindow window) {
  return std::to_string(window.first) + ".." + std::to_string(window.last);
}

std::string UnreachableMessage(const Constraint& constraint) {
  const char* kCause =
      " is reachable from the fixed starts/goals under the travel bounds";
  if (const auto* m = KindIf<MeetingSpec>(constraint)) {
    return constraint.name() + ": no step of window " +
           WindowText(m->window()) + kCause;
  }
  const auto* w = KindIf<WaypointSpec>(constraint);
  return constraint.name() + ": no " +
         (w->window().first == w->window().last ? "position" : "segment") +
         " of window " + WindowText(w->window()) + " within " +
         std::to_string(w->radius()) + " m of the point" + kCause;
}

// "meet13 keeps steps 33..35 of window 33..37" or "... keeps 12 of 80
// terms".
std::string RestrictedNote(const Constraint& constraint,
                           const std::vector<unsigned char>& admissible) {
  const int kept =
      static_cast<int>(std::count(admissible.begin(), admissible.end(), 1));
  const auto* m = KindIf<MeetingSpec>(constraint);
  if (m == nullptr) {
    return constraint.name() + " keeps " + std::to_string(kept) + " of " +
           std::to_string(admissible.size()) + " terms reachable";
  }
  const auto first = std::find(admissible.begin(), admissible.end(), 1);
  const auto last = std::find(admissible.rbegin(), admissible.rend(), 1);
  const int lo =
      m->window().first + static_cast<int>(first - admissible.begin());
  const int hi =
      m->window().last - static_cast<int>(last - admissible.rbegin());
  return constraint.name() + " keeps steps " + WindowText({lo, hi}) +
         " of window " + WindowText(m->window()) + " (" + std::to_string(kept) +
         " reachable)";
}

}  // namespace

std::vector<unsigned char> ReachableTerms(const Problem& problem,
                                          const Constraint& constraint,
                                          double slack) {
  std::vector<unsigned char> out;
  if (const auto* m = KindIf<MeetingSpec>(constraint)) {
    out = ReachableMeetingSteps(problem, *m, slack);
  } else if (const auto* w = KindIf<WaypointSpec>(constraint)) {
    out = ReachableWaypointTerms(problem, *w, slack);
  }
  // A term list that does not follow the documented order is not judged.
  if (static_cast<int>(out.size()) != constraint.num_terms()) out.clear();
  return out;
}

std::vector<SegmentPart> ReachableSegmentParts(const Problem& problem,
                                               const Constraint& constraint,
                                               double slack) {
  const auto* w = KindIf<WaypointSpec>(constraint);
  if (w == nullptr || w->broad_phase() ||
      w->window().first == w->window().last) {
    return {};
  }
  std::vector<SegmentPart> out;
  for (const int agent : w->agents()) {
    for (int j = w->window().first; j < w->window().last; ++j) {
      out.push_back(ReachableSegmentPart(problem, *w, agent, j, slack));
    }
  }
  if (static_cast<int>(out.size()) != constraint.num_terms()) out.clear();
  return out;
}

Reachability::Reachability(const Problem& problem, double slack) {
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    const std::vector<SegmentPart> parts =
        ReachableSegmentParts(problem, constraint, slack);
    for (int t = 0; t < static_cast<int>(parts.size()); ++t) {
      if (parts[t].reachable() && parts[t].partial()) {
        partial_segments_.push_back({c, t, parts[t]});
      }
    }
    std::vector<unsigned char> flags =
        ReachableTerms(problem, constraint, slack);
    const int kept =
        static_cast<int>(std::count(flags.begin(), flags.end(), 1));
    const int excluded = static_cast<int>(flags.size()) - kept;
    notes_.emplace_back();
    if (!flags.empty() && kept == 0) {
      unreachable_.push_back({c, UnreachableMessage(constraint)});
      notes_.back() = unreachable_.back().message;
    } else if (excluded > 0) {
      notes_.back() = RestrictedNote(constraint, flags);
    }
    num_excluded_ += kept > 0 ? excluded : 0;
    restricted_.push_back(kept > 0 && excluded > 0 ? 1 : 0);
    admissible_.push_back(std::move(flags));
  }
}

void Reachability::RestrictSegments(Problem* problem) const {
  for (const PartialSegment& s : partial_segments_) {
    KindIf<WaypointSpec>(problem->mutable_constraint(s.constraint))
        ->RestrictSegment(s.term, s.part.lo, s.part.hi);
  }
}

void Reachability::RestoreSegments(Problem* problem) const {
  for (const PartialSegment& s : partial_segments_) {
    KindIf<WaypointSpec>(problem->mutable_constraint(s.constraint))
        ->RestrictSegment(s.term, 0.0, 1.0);
  }
}

bool Reachability::admissible(int c, int t) const {
  if (c >= static_cast<int>(admissible_.size())) return true;
  const std::vector<unsigned char>& flags = admissible_[c];
  return t >= static_cast<int>(flags.size()) || flags[t] != 0;
}

const std::string& Reachability::note(int c) const {
  static const std::string kNone;
  return c < static_cast<int>(notes_.size()) ? notes_[c] : kNone;
}

bool Reachability::restricted(int c) const {
  return c < static_cast<int>(restricted_.size()) && restricted_[c] != 0;
}

void Reachability::Project(const Constraint& constraint, int c, const double* v,
                           double* z, double* scratch) const {
  if (!restricted(c)) {
    constraint.Project(v, z);
    return;
  }
  const int rows = constraint.num_rows();
  std::copy_n(v, rows, scratch);
  for (int t = 0; t < constraint.num_terms(); ++t) {
    if (admissible(c, t)) continue;
    const int begin = constraint.row_offset(t);
    std::fill_n(scratch + begin, constraint.term_rows(t), kFar);
  }
  constraint.Project(scratch, scratch);
  for (int t = 0; t < constraint.num_terms(); ++t) {
    const int begin = constraint.row_offset(t);
    const int count = constraint.term_rows(t);
    if (admissible(c, t)) {
      std::copy_n(scratch + begin, count, z + begin);
    } else if (z != v) {
      std::copy_n(v + begin, count, z + begin);
    }
  }
}

}  // namespace vigil::internal
