// The built-in constraints (paper section VI).  Most users add them through
// Problem's Add* methods; the classes are public so that tools (verifier,
// renderer) can read their parameters.  Constructors throw
// std::invalid_argument on bad parameters (dimension other than 2 or 3,
// negative radius, ...).  Term lists, values and projections are documented
// in docs/constraints.md.
#ifndef VIGIL_CONSTRAINTS_H_
#define VIGIL_CONSTRAINTS_H_

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <unordered_set>
#include <vector>

#include "vigil/constraint.h"
#include "vigil/geometry.h"

namespace vigil {

// Inclusive range of steps [first, last].
struct StepWindow {
  int first = 0;
  int last = 0;
  int size() const { return last - first + 1; }
  bool operator==(const StepWindow&) const = default;
};

// |q_{a,j} - q_{a,j-1}| <= max_step for j = 1..T (Eq. 21-23), including the
// steps out of the fixed start and into the fixed goal.
class TravelBoundConstraint : public SeparableConstraint {
 public:
  TravelBoundConstraint(std::string name, int dimension, int agent, int horizon,
                        double max_step);
  std::string type() const override { return "travel"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  int agent() const { return agent_; }
  double max_step() const { return max_step_; }

 private:
  int agent_;
  double max_step_;
};

struct ZoneOptions {
  // Values of all_terms_up_to: every term always / the broad phase always.
  static constexpr long long kAllTerms = std::numeric_limits<long long>::max();
  static constexpr long long kBroadPhase = -1;

  double margin = 0.0;   // keep this far outside the zone (m)
  bool segments = true;  // also keep each segment q_j -> q_{j+1} outside
  // With at most this many units (agents x segments, or x positions) every
  // unit has a term from the constructor; with more, only the units that
  // come near the zone get terms (broad phase), appended by UpdateTerms().
  long long all_terms_up_to = 20000;
};

// No agent inside a convex zone (Eq. 24-28, extended to segments).  A unit
// is one agent and segment q_j -> q_{j+1}, j = 0..T-1, with
// options.segments (the default; it covers its end positions too), else
// one agent and position j = 0..T.  A term's value is the deepest
// penetration of its unit, max over the segment of min_k (b_k - n_k . p),
// found exactly; Z = {d <= -margin}.  The Jacobian uses the
// linear-programming duals of that max-min (exact where the maximum is
// unique); a segment running through the zone is pushed out sideways.
// Formulas: docs/constraints.md.
//
// Small problems (agents x units <= options.all_terms_up_to) get one term
// per unit, agent-major, from the constructor.  Larger ones get none there:
// UpdateTerms(q) appends, in agent-major order, the term of every unit that
// lies within the activation distance 2 L_a of the zone grown by the margin
// (L_a: agent a's longest segment in q), so that the number of terms follows
// the trajectory's contact with the zone, not zones x agents x steps.  A
// term once added stays.  Every unit that violates the zone in q has a term
// after UpdateTerms(q).
class ZoneConstraint : public SeparableConstraint {
 public:
  ZoneConstraint(std::string name, ConvexZone zone, int num_agents, int horizon,
                 ZoneOptions options = {});
  std::string type() const override { return "zone"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  bool UpdateTerms(const Trajectory& q) override;
  bool RestoreTerm(std::span<const PositionRef> stencil) override;
  const ConvexZone& zone() const { return zone_; }
  const ZoneOptions& options() const { return options_; }
  // Whether terms come from the broad phase (see above).
  bool broad_phase() const { return broad_phase_; }

 private:
  // Segments (or positions) per agent: T (or T + 1).
  int units_per_agent() const { return horizon_ + (options_.segments ? 0 : 1); }
  void AddUnitTerm(int agent, int unit);
  // Appends the terms of agent a's units near the zone; true when any.
  bool UpdateAgentTerms(const Trajectory& q, int agent);

  ConvexZone zone_;
  ZoneOptions options_;
  int num_agents_, horizon_;
  bool broad_phase_ = false;
  std::vector<double> normals_flat_;  // num_faces x dimension, row-major
  // Bounding box of the zone grown by the margin (broad phase).
  std::array<double, 3> box_lo_{}, box_hi_{};
  // Bit (agent x units_per_agent + unit) set when that unit has a term.
  std::vector<unsigned long long> has_term_;
};

// Waypoint with a flexible deadline (Eq. 29-31): one of `agents` passes
// within `radius` of `point` on some segment q_j -> q_{j+1} with
// window.first <= j < window.last (a single position when first == last).
// A unit is one (agent, segment) (or (agent, position)); a term's value is
// the distance from the point to its unit; Z = {d : min_t d_t <= radius},
// projected exactly (the closest term moves).
//
// With at most `all_terms_up_to` units (agents x window segments) every
// unit has a term from the constructor, in agents order then step.  With
// more (any-agent waypoints of large teams) the constructor adds none and
// UpdateTerms(q) appends the units within radius + 2 L_a of the point (L_a:
// agent a's longest segment touching the window) and, always, the unit
// nearest the point, so that the union's nearest member is a term and the
// set is never empty after the first update.
class WaypointConstraint : public Constraint {
 public:
  WaypointConstraint(std::string name, Eigen::VectorXd point, double radius,
                     StepWindow window, std::vector<int> agents,
                     long long all_terms_up_to = 20000);
  std::string type() const override { return "waypoint"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void Project(const double* v, double* z) const override;
  bool UpdateTerms(const Trajectory& q) override;
  bool RestoreTerm(std::span<const PositionRef> stencil) override;
  const Eigen::VectorXd& point() const { return point_; }
  double radius() const { return radius_; }
  StepWindow window() const { return window_; }
  const std::vector<int>& agents() const { return agents_; }
  // Whether terms come from UpdateTerms (see above).
  bool broad_phase() const { return broad_phase_; }
  // Term t (a segment) then measures the distance to its part
  // q_j + s (q_{j+1} - q_j), lo <= s <= hi only (0 <= lo <= hi <= 1; the
  // whole segment by default): the solver's presolve keeps a segment to
  // the part the travel bounds can bring within the radius.
  void RestrictSegment(int t, double lo, double hi);

 private:
  // Segments (or the one position) of the window per agent.
  int units_per_agent() const {
    return window_.first == window_.last ? 1 : window_.last - window_.first;
  }
  void AddUnitTerm(int agent, int unit);
  // Distance from the point to unit `unit` of `agent` in q.
  double UnitDistance(const Trajectory& q, int agent, int unit) const;

  Eigen::VectorXd point_;
  double radius_;
  StepWindow window_;
  std::vector<int> agents_;
  bool broad_phase_ = false;
  // Bit (index in agents_ x units_per_agent + unit) set when it has a term.
  std::vector<unsigned long long> has_term_;
  // Per term: the measured part [lo, hi] of its segment (empty: all whole).
  std::vector<std::array<double, 2>> segment_parts_;
};

// Introspection meeting (Eq. 32): |q_{a,j} - q_{b,j}| <= distance for some
// step j in the window.  Terms: one per step, value q_{a,j} - q_{b,j};
// Z = union over j of {|d_j| <= distance}, projected exactly.
class MeetingConstraint : public Constraint {
 public:
  MeetingConstraint(std::string name, int dimension, int agent_a, int agent_b,
                    StepWindow window, double distance);
  std::string type() const override { return "meeting"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void Project(const double* v, double* z) const override;
  int agent_a() const { return agent_a_; }
  int agent_b() const { return agent_b_; }
  StepWindow window() const { return window_; }
  double distance() const { return distance_; }

 private:
  int agent_a_, agent_b_;
  StepWindow window_;
  double distance_;
};

// Keep-in box min <= p <= max for every position of every agent (the box is
// convex, so segments are inside too).
class BoundsConstraint : public SeparableConstraint {
 public:
  BoundsConstraint(std::string name, Eigen::VectorXd min, Eigen::VectorXd max,
                   int num_agents, int horizon);
  std::string type() const override { return "bounds"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  const Eigen::VectorXd& min() const { return min_; }
  const Eigen::VectorXd& max() const { return max_; }

 private:
  Eigen::VectorXd min_, max_;
};

// Every pair of agents at least `distance` apart at every step and on every
// segment (agents moving linearly and simultaneously between steps).  Terms
// exist only for pairs that a broad phase (spatial hash) finds within reach;
// UpdateTerms() appends pairs as the trajectory moves.
class SeparationConstraint : public SeparableConstraint {
 public:
  SeparationConstraint(std::string name, int dimension, double distance,
                       int num_agents, int horizon,
                       std::vector<double> max_steps);
  std::string type() const override { return "separation"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  bool UpdateTerms(const Trajectory& q) override;
  bool RestoreTerm(std::span<const PositionRef> stencil) override;
  double distance() const { return distance_; }
  // Pairs whose positions at a step are within this distance get terms for
  // both segments ending at that step: distance + 2 max(max_steps).
  double activation_radius() const { return activation_radius_; }

 private:
  // Key of the term for agents a < b on segment j -> j+1.
  unsigned long long Key(int a, int b, int segment) const;
  // Appends to new_keys_ the keys of absent terms near step `step`.
  void CollectCandidates(const Trajectory& q, int step);

  double distance_;
  int num_agents_, horizon_;
  std::vector<double> max_steps_;
  double activation_radius_ = 0.0;
  std::unordered_set<unsigned long long> term_keys_;  // terms present
  // Scratch buffers of UpdateTerms, kept to avoid reallocation: the spatial
  // hash of one step (bucket heads, chains, cell coordinates per agent) and
  // the keys found.
  std::vector<int> bucket_head_, next_in_bucket_;
  std::vector<long long> cell_coords_;
  std::vector<unsigned long long> new_keys_;
};

}  // namespace vigil

#endif  // VIGIL_CONSTRAINTS_H_
