// Polishing (cf. OSQP): ADMM approaches the feasible set only in the limit,
// so once its residuals are small the trajectory is moved the least amount
// that makes it feasible by the verifier.
//
// Each active term g (violated now, or active at the ADMM solution: u_g != 0)
// gets an outward normal n_g and an anchor a_g a margin delta inside its set:
//   violated:  n_g = (D_g - P(D)_g) / |.|, a_g = P(D)_g - delta n_g
//   dual-active (initially): n_g = u_g / |u_g|, a_g = z_g - delta n_g
// and the scalar residual s_g = n_g . (D_g(q) - a_g), counted when positive
// (a linearised inequality).  Gauss-Newton on
//   sum_g max(0, s_g)^2 + eps |x - x_admm|^2
// runs until the verifier's worst violation is within tolerance.  Unions are
// projected onto their admissible members only (the presolve's
// Reachability), so polishing never aims at an unreachable member.
#ifndef VIGIL_SOLVER_POLISH_H_
#define VIGIL_SOLVER_POLISH_H_

#include <span>
#include <string>

#include "solver/normal_matrix.h"
#include "solver/phase_timer.h"
#include "solver/reachability.h"
#include "solver/sparse_cholesky.h"
#include "solver/stacked_jacobian.h"
#include "solver/stop_condition.h"
#include "solver/variable_layout.h"
#include "vigil/problem.h"

namespace vigil::internal {

struct PolishSettings {
  double tolerance = 1e-6;  // verifier's worst violation to reach (m)
  double margin = 1e-6;     // delta: how far inside the anchors lie
  double proximal = 1e-8;   // eps
  int max_iterations = 30;
  StopCondition* stop = nullptr;  // checked before each iteration
};

struct PolishResult {
  bool success = false;
  int iterations = 0;
  double worst_violation = 0.0;  // verifier, on the returned trajectory
  double max_displacement = 0.0;
  std::string message;
};

// Modifies *q only on success.
PolishResult Polish(const Problem& problem, const VariableLayout& layout,
                    const StackedJacobian& jacobian, NormalMatrix* normal,
                    SparseCholesky* cholesky, int num_constraints,
                    const Reachability& reachability, std::span<const double> z,
                    std::span<const double> u, const PolishSettings& settings,
                    PhaseTimes* times, Trajectory* q);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_POLISH_H_
