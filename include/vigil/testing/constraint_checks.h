// Checks for a constraint's derivatives and projection, for the tests of
// user constraints (and of the built-in ones): the analytic Jacobian of
// every term against central differences, and the projection idempotent
// and nearest among sampled points of its set.
//
//   const vigil::testing::CheckResult r = vigil::testing::CheckJacobian(c, q);
//   EXPECT_TRUE(r.passed) << r;
//
// Results name the first failure (term, row, input, both values), so that
// a gtest failure says what broke.  No test framework is needed to use them.
#ifndef VIGIL_TESTING_CONSTRAINT_CHECKS_H_
#define VIGIL_TESTING_CONSTRAINT_CHECKS_H_

#include <ostream>
#include <string>

#include "vigil/constraint.h"
#include "vigil/trajectory.h"

namespace vigil::testing {

struct CheckOptions {
  // Central-difference step.  A comparison where the differences with h
  // and 2h disagree by more than `tolerance` is near a kink of D and is
  // skipped (counted in CheckResult::skipped).
  double step = 1e-6;
  // Allowed error, relative to max(1, |reference|).
  double tolerance = 1e-5;
  // Random points per check: stencils around q for the Jacobian, values
  // around D(q) for the projection.
  int samples = 16;
  // Standard deviation of the random perturbations (m).
  double spread = 0.5;
  unsigned seed = 1;
};

struct CheckResult {
  bool passed = true;
  int checked = 0;      // comparisons made
  int skipped = 0;      // comparisons skipped near a kink
  std::string failure;  // the first failure, empty when passed
};

std::ostream& operator<<(std::ostream& out, const CheckResult& result);

// Every term's Jacobian (EvaluateTerm with a jacobian) against central
// differences of its values, at q's positions and at `samples` random
// stencils around them; also checks that the values do not depend on
// whether the Jacobian is asked for.  Throws std::invalid_argument when q's
// dimension differs from f's or a stencil reads outside q.
CheckResult CheckJacobian(const StencilFunction& f, const Trajectory& q,
                          const CheckOptions& options = {});

// Projection at v = D(q) and at `samples` random v around it: idempotent
// (P(P(v)) = P(v)) and nearest, |v - P(v)| <= |v - w| for every sampled
// point w = P(u) of Z (u random around D(q)).  Shape errors as above.
CheckResult CheckProjection(const Constraint& c, const Trajectory& q,
                            const CheckOptions& options = {});

}  // namespace vigil::testing

#endif  // VIGIL_TESTING_CONSTRAINT_CHECKS_H_
