// Primal and dual residuals of generalised ADMM and their tolerances.
//   r_c = w_c(q) - z_c,   s_c = rho_c J_c^T (z_c - z_c_prev)
//   eps_pri  = eps_abs sqrt(m) + eps_rel max(|w|, |z|)
// (w: the ADMM values of AdmmConstraints, D_c itself for separable ones)
//   eps_dual = eps_abs sqrt(n) + eps_rel |sum_c rho_c J_c^T u_c|
// J is the Jacobian at the current q: with nonlinear D the dual residual is
// the change of the penalty gradient, not of z itself.
#ifndef VIGIL_SOLVER_RESIDUALS_H_
#define VIGIL_SOLVER_RESIDUALS_H_

#include <span>
#include <vector>

#include "solver/admm_constraints.h"
#include "vigil/solver.h"

namespace vigil::internal {

struct ConstraintResidual {
  double primal = 0.0, dual = 0.0;
  double primal_tolerance = 0.0, dual_tolerance = 0.0;
};

class ResidualMeter {
 public:
  // w: the ADMM values at q; `values` the (transformed) evaluation there.
  void Compute(const AdmmConstraints& admm, const StackedValues& values,
               std::span<const double> w, int n, std::span<const double> z,
               std::span<const double> z_prev, std::span<const double> u,
               std::span<const double> rho, const SolverOptions& options);

  double primal() const { return primal_; }
  double dual() const { return dual_; }
  double primal_tolerance() const { return primal_tolerance_; }
  double dual_tolerance() const { return dual_tolerance_; }
  // Every constraint's primal residual within its own tolerance (so that a
  // constraint with large values, such as keep-in bounds on positions, does
  // not loosen the others') and the total dual residual within tolerance.
  // With `scale`, every tolerance is multiplied by it.
  bool Converged(double scale = 1.0) const;
  // Every constraint's primal residual within its tolerance (times scale).
  bool PrimalConverged(double scale = 1.0) const;
  const std::vector<ConstraintResidual>& constraints() const {
    return constraints_;
  }

 private:
  double Drain(const AdmmConstraints& admm, int c, std::vector<double>* sum);

  double primal_ = 0.0, dual_ = 0.0;
  double primal_tolerance_ = 0.0, dual_tolerance_ = 0.0;
  std::vector<ConstraintResidual> constraints_;
  std::vector<double> dz_, one_, dual_sum_, scale_sum_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_RESIDUALS_H_
