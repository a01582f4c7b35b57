// The adaptive penalty of the augmented Lagrangian (method of multipliers):
// raise rho where the violation persists, lower it where it is gone.  A
// policy object in the manner of OSQP's adapt_rho: options, the state it
// keeps between checks, and one Update.
#ifndef VIGIL_SOLVER_PENALTY_H_
#define VIGIL_SOLVER_PENALTY_H_

#include <span>
#include <utility>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/residuals.h"
#include "vigil/solver.h"

namespace vigil::internal {

// At every check (iterations that are multiples of check_interval), for
// each constraint c with primal residual r_c = |w_c - z_c|, its tolerance
// eps_c and r_c' the value at the previous check (0 before the first):
//   r_c > eps_c and r_c > halving_ratio r_c'  ->  rho_c *= growth;
//   r_c > eps_c otherwise (halving)           ->  unchanged;
//   r_c <= eps_c, verifier sees c feasible    ->  rho_c /= growth;
//   r_c <= eps_c, verifier sees c violated    ->  rho_c *= growth.
// With residual_balancing the factor is instead growth when r_c / eps_pri >
// balance_ratio s_c / eps_dual, 1 / growth when s_c / eps_dual >
// balance_ratio r_c / eps_pri, else 1 (a constraint within eps_c that the
// verifier sees violated is still raised).  With per_constraint false every
// constraint takes the factor decided on the totals.  Then
//   rho_c <- clamp(max(rho_c factor, floor), min_rho, max_rho),
// floor = max(min_rho, rho_0) on a decrease (min_rho otherwise), and the
// scaled duals are rescaled, u_c *= rho_old / rho_new, so that rho u is
// unchanged.
class PenaltyRule {
 public:
  // The rule's own constants have their defaults here; the others come
  // from SolverOptions (FromSolverOptions), where their defaults are.
  struct Options {
    // Penalties are judged every this many iterations: an inexact q-step
    // or two must pass before a residual can be expected to halve.
    // Measured: every iteration, paper test 2 ends at max_iterations;
    // every 5, the 30 x 200 scaling test does; every 2, both converge.
    int check_interval = 2;
    // A violation that did not shrink below this share of the previous
    // check's counts as persisting.
    double halving_ratio = 0.5;
    bool adaptive = false;       // adaptive_rho
    double growth = 1.0;         // tau, rho_tau
    double balance_ratio = 1.0;  // mu, rho_mu
    bool residual_balancing = false;
    bool per_constraint = false;  // per_constraint_rho
    double min_rho = 0.0;
    double max_rho = 0.0;
    // The verifier's threshold for "feasible" (violation <= this).
    double feasibility_tolerance = 0.0;
  };
  // The rule's options as SolverOptions sets them.
  static Options FromSolverOptions(const SolverOptions& options = {});

  explicit PenaltyRule(const Options& options);

  // What a check reads: the residuals of each constraint and their totals,
  // and the verifier's violation of each constraint (empty: all feasible),
  // passed after a failed polish, when the ADMM tolerance is far looser
  // than the verifier's and ADMM must close the gap itself.
  struct Measurement {
    ConstraintResidual total;
    std::span<const ConstraintResidual> constraints;
    std::span<const double> violation;
    // A view of the meter's figures (valid while the meter is unchanged).
    static Measurement Of(const ResidualMeter& meter,
                          std::span<const double> violation);
  };

  // One call per iteration; acts at the checks.  rho_0 is the starting
  // penalty, the floor of a decrease: below it a constraint that is
  // satisfied now and then loses its stiffness and is broken again.
  // Changes rho (per constraint) and u (per row of `rows`) as above and
  // returns true when some rho changed.
  bool Update(int iteration, const Measurement& measured,
              const AdmmConstraints& rows, double rho_0,
              std::vector<double>* rho, std::vector<double>* u);

  // The state: r_c at the last check, per constraint, and of the totals.
  const std::vector<double>& previous_primal() const {
    return previous_primal_;
  }
  double previous_total_primal() const { return previous_total_primal_; }
  // Resumes from a state read back from previous_primal() and
  // previous_total_primal() (a warm start).
  void Restore(std::vector<double> previous_primal,
               double previous_total_primal) {
    previous_primal_ = std::move(previous_primal);
    previous_total_primal_ = previous_total_primal;
  }

 private:
  double Factor(const ConstraintResidual& r, double previous,
                bool feasible) const;
  double HalvingFactor(const ConstraintResidual& r, double previous,
                       bool feasible) const;
  double BalanceFactor(const ConstraintResidual& r, bool feasible) const;
  double NewRho(double old_rho, double factor, double rho_0) const;

  Options options_;
  std::vector<double> previous_primal_;
  double previous_total_primal_ = 0.0;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_PENALTY_H_
