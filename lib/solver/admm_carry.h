// The quantities an Admm solve carries across iterations besides z, u, rho
// and the parts that save their own (the infeasibility detector, the
// iterate guard): what a warm start needs so that N + M iterations from a
// state equal N + M in one solve (admm_state.cc).
#ifndef VIGIL_SOLVER_ADMM_CARRY_H_
#define VIGIL_SOLVER_ADMM_CARRY_H_

#include <vector>

#include "solver/state_carry.h"

namespace vigil::internal {

struct AdmmCarry {
  int method = -1;  // SolverMethod: a state is resumed by its own method
  int iteration = 0;
  // The last q-step's end point, not the returned trajectory (which may be
  // the best feasible or a polished one): the next solve's start.
  std::vector<double> iterate;
  int acceptable_count = 0;
  int last_polish_iteration = 0;
  bool polish_failed = false;
  double starting_rho = 0.0;
  double damping = 0.0;  // Levenberg-Marquardt lambda
  double objective_gradient_norm = 0.0, penalty_gradient_norm = 0.0;
  // The penalty rule's last residuals.
  std::vector<double> previous_primal;
  double previous_total_primal = 0.0;
  // One entry per iteration.
  std::vector<double> objective_history, primal_history, dual_history,
      rho_history, violation_history;
  // The augmented Lagrangian's only: its scales, last infeasibilities and
  // objective.
  double gradient_scale = 1.0, length_scale = 1.0;
  double previous_objective = 0.0;
  std::vector<double> previous_infeasibility;

  bool safeguarded() const;
  // Restore returns false (and changes nothing) when `in` lacks a field or
  // a history has not `iteration` entries.
  void Save(CarryWriter out) const;
  bool Restore(CarryReader in);
  bool operator==(const AdmmCarry&) const = default;

  // The prefix under which an Admm solve saves it in SolverState::carry.
  static constexpr char kPrefix[] = "admm/";

 private:
  // The fields, listed once for Save and Restore (state_carry.h).
  template <class Self, class Visitor>
  static void VisitFields(Self& self, Visitor& v);
};

// The carry's iterate, or null when it has none.
const std::vector<double>* CarriedIterate(const Carry& carry);
// The carry's iteration count; -1 when it has none.
int CarriedIteration(const Carry& carry);
// The carry's starting penalty; 0 when it has none.
double CarriedStartingRho(const Carry& carry);

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_ADMM_CARRY_H_
