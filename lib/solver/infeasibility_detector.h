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
// the previous window) while its rho climbed tenfold over the window (or
// sits at max_rho; not required without adaptive rho); those constraints
// are the ones at fault.  The first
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
  InfeasibilityDetector(int window, double threshold, bool adaptive_rho,
                        double max_rho)
      : window_(window),
        threshold_(threshold),
        adaptive_rho_(adaptive_rho),
        max_rho_(max_rho) {}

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
  // Constraints at fault at the verdict: g_c > threshold without decay,
  // plus the binding ones (multiplier |rho_c u_c| at least a tenth of the
  // largest among the former).
  const std::vector<int>& at_fault() const { return at_fault_; }

 private:
  void AddBinding(const AdmmConstraints& admm, std::span<const double> u,
                  std::span<const double> rho);

  int window_;
  double threshold_;
  bool adaptive_rho_;
  double max_rho_;
  int count_ = 0;
  int windows_closed_ = 0;
  bool previous_suspicious_ = false;
  double primal_at_start_ = 0.0;
  std::vector<double> y_start_, rho_sum_, rho_start_, growth_;
  std::vector<int> at_fault_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_INFEASIBILITY_DETECTOR_H_
