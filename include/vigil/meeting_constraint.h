// The built-in constraint MeetingConstraint; its parameters are its spec
// (vigil/constraint_spec.h).  vigil/constraints.h includes the headers of
// the kinds of paper section VI.
#ifndef VIGIL_MEETING_CONSTRAINT_H_
#define VIGIL_MEETING_CONSTRAINT_H_

#include <string>

#include "vigil/constraint.h"

namespace vigil {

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

}  // namespace vigil

#endif  // VIGIL_MEETING_CONSTRAINT_H_
