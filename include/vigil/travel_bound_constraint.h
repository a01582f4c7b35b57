// The built-in constraint TravelBoundConstraint; its parameters are its spec
// (vigil/constraint_spec.h).  vigil/constraints.h includes the headers of
// the kinds of paper section VI.
#ifndef VIGIL_TRAVEL_BOUND_CONSTRAINT_H_
#define VIGIL_TRAVEL_BOUND_CONSTRAINT_H_

#include <string>

#include "vigil/constraint.h"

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

}  // namespace vigil

#endif  // VIGIL_TRAVEL_BOUND_CONSTRAINT_H_
