// The built-in constraint ZoneConstraint; its parameters are its spec
// (vigil/constraint_spec.h).  vigil/constraints.h includes the headers of
// the kinds of paper section VI.
#ifndef VIGIL_ZONE_CONSTRAINT_H_
#define VIGIL_ZONE_CONSTRAINT_H_

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vigil/constraint.h"
#include "vigil/geometry.h"

namespace vigil {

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

}  // namespace vigil

#endif  // VIGIL_ZONE_CONSTRAINT_H_
