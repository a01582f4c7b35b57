// Infeasibility detection (paper section IV-D) in a form that survives an
// adaptive penalty.  For an infeasible problem the scaled dual grows by the
// primal residual every iteration (u^{k+1} = u^k + r^k, r^k -> delta != 0),
// so u^k / k -> delta.  With changing rho the unscaled dual y = rho u is the
// quantity that accumulates: y^{k+1} - y^k = rho^k r^k.  Over a window of W
// iterations the detector measures, per constraint,
//   g_c = |y_c^k - y_c^{k-W}| / sum_{j in window} rho_c^j,
// the rho-weighted mean of the residual vectors (metres for the built-in
// constraints).  It reports infeasibility when the total primal residual
// stays above its tolerance and did not halve over the window while some
// g_c exceeds the threshold without decaying (at least half its value in
// the previous window); those constraints are the ones at fault.  The first
// window is not judged (it holds the transient from the initial guess) and
// the verdict needs two consecutive suspicious windows.
#ifndef VIGIL_SOLVER_INFEASIBILITY_DETECTOR_H_
#define VIGIL_SOLVER_INFEASIBILITY_DETECTOR_H_

#include <span>
#include <vector>

#include "solver/admm_constraints.h"

namespace vigil::internal {

class InfeasibilityDetector {
 public:
  InfeasibilityDetector(int window, double threshold)
      : window_(window), threshold_(threshold) {}

  // Starts a new window from the current duals (after a structure change
  // too: rows were appended).
  void Reset(const AdmmConstraints& admm, std::span<const double> u,
             std::span<const double> rho, double primal);

  // Records one iteration: u after its update (before any rho change) and
  // the rho it used.  Returns true when the window closes and the problem
  // looks infeasible.
  bool Record(const AdmmConstraints& admm, std::span<const double> u,
              std::span<const double> rho, double primal,
              double primal_tolerance);

  // g_c of the last closed window (0 before the first one closes).
  const std::vector<double>& growth() const { return growth_; }
  // Constraints with g_c > threshold at the last closed window.
  const std::vector<int>& at_fault() const { return at_fault_; }

 private:
  int window_;
  double threshold_;
  int count_ = 0;
  int windows_closed_ = 0;
  bool previous_suspicious_ = false;
  double primal_at_start_ = 0.0;
  std::vector<double> y_start_, rho_sum_, growth_;
  std::vector<int> at_fault_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_INFEASIBILITY_DETECTOR_H_
