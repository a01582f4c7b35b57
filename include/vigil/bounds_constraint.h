// The built-in constraint BoundsConstraint; its parameters are its spec
// (vigil/constraint_spec.h).  vigil/constraints.h includes the headers of
// the kinds of paper section VI.
#ifndef VIGIL_BOUNDS_CONSTRAINT_H_
#define VIGIL_BOUNDS_CONSTRAINT_H_

#include <Eigen/Core>
#include <string>

#include "vigil/constraint.h"

namespace vigil {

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

}  // namespace vigil

#endif  // VIGIL_BOUNDS_CONSTRAINT_H_
