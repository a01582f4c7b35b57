// Infeasibility detection (paper section IV-D) in a form that survives an
// adaptive penalty and does not depend on the problem's length unit.
//
// Growth.  For an infeasible problem the scaled dual grows by the primal
// residual every iteration (u^{k+1} = u^k + r^k, r^k -> delta != 0), so
// u^k / k -> delta.  With changing rho the unscaled dual y = rho u is the
// quantity that accumulates: y^{k+1} - y^k = rho^k r^k.  Over a window of W
// iterations the detector measures, per constraint,
//   g_c = |y_c^k - y_c^{k-W}| / sum_{j in window} rho_c^j,
// the rho-weighted mean residual (metres for the built-in constraints).
// A constraint is *persistent* in a window when g_c exceeds the threshold,
// stayed within a factor 2 of its value in the previous window (neither
// decaying, as a converging residual does, nor jumping, as after a switch
// of the iterate) and its rho climbed tenfold over the window or sits at
// max_rho (the penalty rule raised it because the residual would not
// halve; not required without adaptive rho).
//
// Certificate.  A persistent residual is also what a slowly converging
// feasible problem shows while its penalties are small, or when max_rho is
// too weak for the problem's length scale.  What an infeasible problem
// shows in addition is a dual that grows in a direction the variables
// cannot answer: at a stationary q-step grad f + J~^T y = 0, so
// J~^T (y^k - y^{k-W}) = -(change of grad f), which vanishes when q settles
// although the duals keep growing.  That is the (linearised) Farkas
// certificate: the constraints' pulls cancel each other, or act on rows no
// free variable moves.  For a feasible problem the growing duals pull
// against the objective, and do not cancel.  With dy the window's dual
// growth the detector measures the unit-free ratio
//   kappa = |J~^T dy| / (|dy| |J~|_F / sqrt(m)),
// the net pull against what dy would exert on rows of typical Jacobian
// norm (|J~|_F estimated with random signs): independent of the length
// unit, of translation and of rho's magnitude; ~1 when nothing cancels.
//
// Verdict: two consecutive judged windows (the first window holds the
// transient from the initial guess and is never judged) with persistent
// constraints and kappa <= kStationarity, or kappa <= kPartialStationarity
// at a fixed point of ADMM (an inexact q-step at a huge rho leaves part of
// the pull uncancelled while nothing moves any more); or a single judged
// window with kappa <= kStationarity in whose two halves every persistent
// g_c agrees within kUnchanged (the iterate had settled already).  The
// constraints at fault are those whose dual growth |dy_c| is at least
// kSignificantGrowth of the largest persistent one's (the conflict, not every
// constraint the conflict touches).
#ifndef VIGIL_SOLVER_INFEASIBILITY_DETECTOR_H_
#define VIGIL_SOLVER_INFEASIBILITY_DETECTOR_H_

#include <span>
#include <vector>

#include "solver/admm_constraints.h"
#include "solver/stacked_jacobian.h"
#include "solver/state_carry.h"

namespace vigil::internal {

class InfeasibilityDetector {
 public:
  // Below this kappa the pulls cancel: a certificate on its own.
  static constexpr double kStationarity = 0.1;
  // Below this kappa, a certificate at a fixed point of ADMM: every
  // persistent g_c within kUnchanged of the previous window's, rho at
  // max_rho all window long.
  static constexpr double kPartialStationarity = 0.3;
  static constexpr double kUnchanged = 0.01;
  // Culprits: dual growth at least this fraction of the largest.
  static constexpr double kSignificantGrowth = 0.1;

  InfeasibilityDetector(int window, double threshold, bool adaptive_rho,
                        double max_rho)
      : window_(window),
        threshold_(threshold),
        adaptive_rho_(adaptive_rho),
        max_rho_(max_rho) {}

  // Starts a new window from the current duals (after a structure change
  // too: rows were appended).
  void Reset(const AdmmConstraints& admm, std::span<const double> u,
             std::span<const double> rho);

  // Records one iteration: u after its update (before any rho change), the
  // rho it used, and the evaluation at the new q (`values` transformed, w
  // its ADMM values, as for ResidualMeter).  Returns true when a window
  // closes with the verdict "infeasible".
  bool Record(const AdmmConstraints& admm, const StackedValues& values,
              int num_variables, std::span<const double> u,
              std::span<const double> rho);

  // Without the evaluation no certificate can be computed: the verdict
  // then needs two windows at a fixed point (see AtFixedPoint).
  bool Record(const AdmmConstraints& admm, std::span<const double> u,
              std::span<const double> rho, double primal,
              double primal_tolerance);

  // g_c of the last closed window (0 before the first one closes).
  const std::vector<double>& growth() const { return growth_; }
  // kappa at the last judged window (1 when none was computed).
  double stationarity() const { return kappa_; }
  // Constraints at fault at the verdict.
  const std::vector<int>& at_fault() const { return at_fault_; }

  // The window in progress and what the next windows compare with, for a
  // warm start; Restore returns false (and changes nothing) when `in`
  // lacks them.
  void Save(CarryWriter out) const;
  bool Restore(CarryReader in);

  // Equal settings and carried quantities (the scratch vectors aside): a
  // restored detector equals the one saved.
  bool operator==(const InfeasibilityDetector&) const = default;

 private:
  // Work vectors, rewritten before every use: never part of the state.
  struct Scratch {
    std::vector<double> row_growth, pull, signs;  // dy per row, J~^T dy
    bool operator==(const Scratch&) const { return true; }
  };

  // The carried fields, listed once for Save and Restore (state_carry.h).
  template <class Self, class Visitor>
  static void VisitFields(Self& self, Visitor& v);

  // Closes the window: g_c, the persistent constraints; returns them.
  std::vector<int> CloseWindow(const AdmmConstraints& admm,
                               std::span<const double> u,
                               std::span<const double> rho);
  double Stationarity(const AdmmConstraints& admm, const StackedValues& values,
                      int num_variables, std::span<const double> u,
                      std::span<const double> rho);
  void Accumulate(const AdmmConstraints& admm, std::span<const double> u,
                  std::span<const double> rho);
  bool AtFixedPoint(const std::vector<int>& persistent) const;
  bool SettledInWindow(const AdmmConstraints& admm, std::span<const double> u,
                       std::span<const double> rho,
                       const std::vector<int>& persistent) const;
  // The constraints whose dual growth is significant.
  std::vector<int> Conflict(const std::vector<int>& persistent) const;
  bool Verdict(bool suspicious, bool settled, const AdmmConstraints& admm,
               std::span<const double> u, std::span<const double> rho,
               std::vector<int> persistent);

  int window_;
  double threshold_;
  bool adaptive_rho_;
  double max_rho_;
  int count_ = 0;
  int windows_closed_ = 0;
  bool previous_suspicious_ = false;
  double kappa_ = 1.0;
  std::vector<double> y_start_, y_half_, rho_sum_, rho_half_sum_, rho_start_,
      growth_, dual_growth_;
  std::vector<unsigned char> at_max_;     // rho_c at max_rho all window long
  std::vector<unsigned char> unchanged_;  // g_c within kUnchanged
  std::vector<int> at_fault_;
  Scratch scratch_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_INFEASIBILITY_DETECTOR_H_
