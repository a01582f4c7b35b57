// The built-in constraints (paper section VI).  Most users add them through
// Problem's Add* methods; the classes are public so that tools (verifier,
// renderer) can read their parameters, which each class holds as its spec
// (vigil/constraint_spec.h).  Constructors throw std::invalid_argument when
// the spec's Validate() fails or the dimension is not 2 or 3.  Term lists,
// values and projections are documented in docs/constraints.md.
#ifndef VIGIL_CONSTRAINTS_H_
#define VIGIL_CONSTRAINTS_H_

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "vigil/constraint.h"
#include "vigil/geometry.h"

namespace vigil {

// |q_{a,j} - q_{a,j-1}| <= max_step for j = 1..T (Eq. 21-23), including the
// steps out of the fixed start and into the fixed goal.
class TravelBoundConstraint
    : public internal::BuiltinConstraint<SeparableConstraint, TravelBoundSpec> {
 public:
  TravelBoundConstraint(std::string name, int dimension, int agent, int horizon,
                        double max_step);
  std::string type() const override { return "travel"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  int agent() const { return params().agent; }
  double max_step() const { return params().max_step; }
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
class ZoneConstraint
    : public internal::BuiltinConstraint<SeparableConstraint, ZoneSpec> {
 public:
  ZoneConstraint(std::string name, ConvexZone zone, int num_agents, int horizon,
                 ZoneOptions options = {});
  std::string type() const override { return "zone"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  bool RestoreTerm(std::span<const PositionRef> stencil) override;
  std::unique_ptr<Constraint> Clone() const override;
  const ConvexZone& zone() const { return params().zone; }
  const ZoneOptions& options() const { return params().options; }
  // Whether terms come from the broad phase (see above).
  bool broad_phase() const { return broad_phase_; }

 protected:
  bool DoUpdateTerms(const Trajectory& q,
                     const TermUpdateOptions& options) override;

 private:
  // Segments (or positions) per agent: T (or T + 1).
  int units_per_agent() const {
    return horizon_ + (options().segments ? 0 : 1);
  }
  void AddUnitTerm(int agent, int unit);
  // Appends the terms of agent a's units near the zone; true when any.
  bool UpdateAgentTerms(const Trajectory& q, int agent);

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
class WaypointConstraint
    : public internal::BuiltinConstraint<UnionConstraint, WaypointSpec> {
 public:
  WaypointConstraint(std::string name, Eigen::VectorXd point, double radius,
                     StepWindow window, std::vector<int> agents,
                     long long all_terms_up_to = 20000);
  std::string type() const override { return "waypoint"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  double MemberGap(int t, const double* v) const override;
  void ProjectMember(int t, const double* v, double* z) const override;
  bool RestoreTerm(std::span<const PositionRef> stencil) override;
  std::unique_ptr<Constraint> Clone() const override;
  const Eigen::VectorXd& point() const { return params().point; }
  double radius() const { return params().radius; }
  StepWindow window() const { return params().window; }
  const std::vector<int>& agents() const { return params().agents; }
  // Whether terms come from UpdateTerms (see above).
  bool broad_phase() const { return broad_phase_; }
  // Term t (a segment) then measures the distance to its part
  // q_j + s (q_{j+1} - q_j), lo <= s <= hi only (0 <= lo <= hi <= 1; the
  // whole segment by default): the solver's presolve keeps a segment to
  // the part the travel bounds can bring within the radius.
  void RestrictSegment(int t, double lo, double hi);

 protected:
  bool DoUpdateTerms(const Trajectory& q,
                     const TermUpdateOptions& options) override;

 private:
  // Segments (or the one position) of the window per agent.
  int units_per_agent() const {
    return window().first == window().last ? 1 : window().last - window().first;
  }
  void AddUnitTerm(int agent, int unit);
  // Distance from the point to unit `unit` of `agent` in q.
  double UnitDistance(const Trajectory& q, int agent, int unit) const;

  bool broad_phase_ = false;
  // Bit (index in agents_ x units_per_agent + unit) set when it has a term.
  std::vector<unsigned long long> has_term_;
  // Per term: the measured part [lo, hi] of its segment (empty: all whole).
  std::vector<std::array<double, 2>> segment_parts_;
};

// Introspection meeting (Eq. 32): |q_{a,j} - q_{b,j}| <= distance for some
// step j in the window.  Terms: one per step, value q_{a,j} - q_{b,j};
// Z = union over j of {|d_j| <= distance}, projected exactly.
class MeetingConstraint
    : public internal::BuiltinConstraint<UnionConstraint, MeetingSpec> {
 public:
  MeetingConstraint(std::string name, int dimension, int agent_a, int agent_b,
                    StepWindow window, double distance);
  std::string type() const override { return "meeting"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  double MemberGap(int t, const double* v) const override;
  void ProjectMember(int t, const double* v, double* z) const override;
  int agent_a() const { return params().agents[0]; }
  int agent_b() const { return params().agents[1]; }
  StepWindow window() const { return params().window; }
  double distance() const { return params().distance; }
};

// Keep-in box min <= p <= max for every position of every agent (the box is
// convex, so segments are inside too).
class BoundsConstraint
    : public internal::BuiltinConstraint<SeparableConstraint, BoundsSpec> {
 public:
  BoundsConstraint(std::string name, Eigen::VectorXd min, Eigen::VectorXd max,
                   int num_agents, int horizon);
  std::string type() const override { return "bounds"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  const Eigen::VectorXd& min() const { return params().min; }
  const Eigen::VectorXd& max() const { return params().max; }
};

// Every pair of agents at least `distance` apart at every step and on every
// segment (agents moving linearly and simultaneously between steps).  Terms
// exist only for pairs that a broad phase (spatial hash) finds within reach;
// UpdateTerms() appends pairs as the trajectory moves.
class SeparationConstraint
    : public internal::BuiltinConstraint<SeparableConstraint, SeparationSpec> {
 public:
  SeparationConstraint(std::string name, int dimension, double distance,
                       int num_agents, int horizon,
                       std::vector<double> max_steps);
  std::string type() const override { return "separation"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  bool RestoreTerm(std::span<const PositionRef> stencil) override;
  std::unique_ptr<Constraint> Clone() const override;
  double distance() const { return params().distance; }
  // Pairs whose positions at a step are within this distance get terms for
  // both segments ending at that step: distance + 2 max(max_steps).
  double activation_radius() const { return activation_radius_; }

 protected:
  bool DoUpdateTerms(const Trajectory& q,
                     const TermUpdateOptions& options) override;

 private:
  // Key of the term for agents a < b on segment j -> j+1.
  unsigned long long Key(int a, int b, int segment) const;
  // Appends to new_keys_ the keys of absent terms near step `step`.
  void CollectCandidates(const Trajectory& q, int step);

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
