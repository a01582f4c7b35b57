// The built-in constraints (paper section VI).  Most users add them through
// Problem's Add* methods; the classes are public so that tools (verifier,
// renderer) can read their parameters.  Constructors throw
// std::invalid_argument on bad parameters (dimension other than 2 or 3,
// negative radius, ...).  Term lists, values and projections are documented
// in docs/constraints.md.
#ifndef VIGIL_CONSTRAINTS_H_
#define VIGIL_CONSTRAINTS_H_

#include <Eigen/Core>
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
  double margin = 0.0;   // keep this far outside the zone (m)
  bool segments = true;  // also keep each segment q_j -> q_{j+1} outside
};

// No agent inside a convex zone (Eq. 24-28, extended to segments).  With
// options.segments (the default) one term per agent and segment
// q_j -> q_{j+1}, j = 0..T-1, which covers its end positions too; otherwise
// one term per agent and position j = 0..T.  A term's value is the deepest
// penetration of its segment (or position), max over the segment of
// min_k (b_k - n_k . p), found exactly; Z = {d <= -margin}.  The Jacobian
// uses the linear-programming duals of that max-min (exact where the
// maximum is unique); a segment running through the zone is pushed out
// sideways.  Formulas: docs/constraints.md.
class ZoneConstraint : public SeparableConstraint {
 public:
  ZoneConstraint(std::string name, ConvexZone zone, int num_agents, int horizon,
                 ZoneOptions options = {});
  std::string type() const override { return "zone"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  const ConvexZone& zone() const { return zone_; }
  const ZoneOptions& options() const { return options_; }

 private:
  ConvexZone zone_;
  ZoneOptions options_;
  std::vector<double> normals_flat_;  // num_faces x dimension, row-major
};

// Waypoint with a flexible deadline (Eq. 29-31): one of `agents` passes
// within `radius` of `point` on some segment q_j -> q_{j+1} with
// window.first <= j < window.last (a single position when first == last).
// Terms: one per (agent, segment), value = distance from point to segment;
// Z = {d : min_t d_t <= radius}, projected exactly (the closest term moves).
class WaypointConstraint : public Constraint {
 public:
  WaypointConstraint(std::string name, Eigen::VectorXd point, double radius,
                     StepWindow window, std::vector<int> agents);
  std::string type() const override { return "waypoint"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void Project(const double* v, double* z) const override;
  const Eigen::VectorXd& point() const { return point_; }
  double radius() const { return radius_; }
  StepWindow window() const { return window_; }
  const std::vector<int>& agents() const { return agents_; }

 private:
  Eigen::VectorXd point_;
  double radius_;
  StepWindow window_;
  std::vector<int> agents_;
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
