// The built-in constraint WaypointConstraint; its parameters are its spec
// (vigil/constraint_spec.h).  vigil/constraints.h includes the headers of
// the kinds of paper section VI.
#ifndef VIGIL_WAYPOINT_CONSTRAINT_H_
#define VIGIL_WAYPOINT_CONSTRAINT_H_

#include <Eigen/Core>
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vigil/constraint.h"

namespace vigil {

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

}  // namespace vigil

#endif  // VIGIL_WAYPOINT_CONSTRAINT_H_
