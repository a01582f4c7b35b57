// SolverOptions, SolverSummary, SolverState and solve(): the GIL is released
// while the solver runs; the iteration callback takes it back to call
// Python and to check for Ctrl-C.
#include <pybind11/stl.h>

#include <optional>
#include <utility>

#include "bindings.h"
#include "python_objective.h"
#include "solve_bridge.h"
#include "trajectory_array.h"
#include "vigil/plan.h"
#include "vigil/solver.h"

namespace vigil::python {
namespace {

// An iteration as the Python callback sees it (the trajectory is a copy).
struct Iteration {
  IterationSummary figures;
  py::array_t<double> trajectory;
};

struct SolveResult {
  py::array_t<double> trajectory;
  SolverSummary summary;
  SolverState state;
};

void BindStatus(py::module_& m) {
  py::enum_<SolverStatus>(m, "SolverStatus", "How a solve ended.")
      .value("CONVERGED", SolverStatus::kConverged,
             "residuals small and the trajectory itself feasible")
      .value("INFEASIBLE", SolverStatus::kInfeasible,
             "duals grow linearly: the constraints at fault are listed")
      .value("MAX_ITERATIONS", SolverStatus::kMaxIterations)
      .value("TIME_LIMIT", SolverStatus::kTimeLimit)
      .value("USER_STOP", SolverStatus::kUserStop,
             "a callback (or Ctrl-C) stopped the solve")
      .value("NUMERICAL_FAILURE", SolverStatus::kNumericalFailure)
      .value("INVALID_INPUT", SolverStatus::kInvalidInput)
      .value("MEMORY_LIMIT", SolverStatus::kMemoryLimit);
  py::enum_<SolverMethod>(m, "SolverMethod", "The outer method.")
      .value("ADMM", SolverMethod::kAdmm,
             "the paper's generalised ADMM: one inexact q-step per iteration")
      .value("AUGMENTED_LAGRANGIAN", SolverMethod::kAugmentedLagrangian,
             "the safeguarded augmented Lagrangian");
}

void BindOptions(py::module_& m) {
  py::class_<SolverOptions>(
      m, "SolverOptions",
      "Solver options with the C++ defaults (vigil/solver.h documents each "
      "field). Keyword arguments set fields; invalid values raise ValueError "
      "with the library's message ('field = value: rule').")
      .def(py::init(&FromKeywords<SolverOptions>))
      .def_readwrite("method", &SolverOptions::method,
                     "SolverMethod: the outer method (default ADMM).")
      .def_readwrite("max_iterations", &SolverOptions::max_iterations,
                     "Outer iterations at most.")
      .def_readwrite("time_limit_seconds", &SolverOptions::time_limit_seconds,
                     "Stop with TIME_LIMIT after this long (inf: none).")
      .def_readwrite("max_inner_iterations",
                     &SolverOptions::max_inner_iterations,
                     "Levenberg-Marquardt iterations per q-step.")
      .def_readwrite("proximal_weight", &SolverOptions::proximal_weight,
                     "sigma of the proximal term sigma/2 |x - x_k|^2 (0: off).")
      .def_readwrite("initial_repair", &SolverOptions::initial_repair,
                     "2-D: reroute an initial guess that crosses a zone.")
      .def_property(
          "route_around_zones",
          [](const SolverOptions& o) { return o.initial_repair; },
          [](SolverOptions& o, bool on) { o.initial_repair = on; },
          "Deprecated name of initial_repair.")
      .def_readwrite(
          "initial_rho", &SolverOptions::initial_rho,
          "Initial penalty, scaled by the mean travel bound squared.")
      .def_readwrite("adaptive_rho", &SolverOptions::adaptive_rho,
                     "Adapt the penalties during the solve.")
      .def_readwrite("rho_tau", &SolverOptions::rho_tau,
                     "Factor of each penalty change.")
      .def_readwrite("residual_balancing", &SolverOptions::residual_balancing,
                     "Boyd's residual balancing instead of the default rule.")
      .def_readwrite("rho_mu", &SolverOptions::rho_mu,
                     "Residual balancing's margin.")
      .def_readwrite("min_rho", &SolverOptions::min_rho, "Smallest penalty.")
      .def_readwrite("max_rho", &SolverOptions::max_rho, "Largest penalty.")
      .def_readwrite("per_constraint_rho", &SolverOptions::per_constraint_rho,
                     "Adapt each constraint's penalty on its own.")
      .def_readwrite("rho_update_interval", &SolverOptions::rho_update_interval,
                     "Iterations between penalty updates (acts at even ones).")
      .def_readwrite("primal_tolerance_abs",
                     &SolverOptions::primal_tolerance_abs,
                     "Absolute primal residual tolerance (per sqrt(row)).")
      .def_readwrite("primal_tolerance_rel",
                     &SolverOptions::primal_tolerance_rel,
                     "Relative primal residual tolerance.")
      .def_readwrite("dual_tolerance_abs", &SolverOptions::dual_tolerance_abs,
                     "Absolute dual residual tolerance (per sqrt(variable)).")
      .def_readwrite("dual_tolerance_rel", &SolverOptions::dual_tolerance_rel,
                     "Relative dual residual tolerance.")
      .def_readwrite("feasibility_tolerance",
                     &SolverOptions::feasibility_tolerance,
                     "Verifier's worst violation for CONVERGED (m).")
      .def_readwrite("acceptable_residual_factor",
                     &SolverOptions::acceptable_residual_factor,
                     "Tolerance factor of the acceptable level.")
      .def_readwrite(
          "acceptable_iterations", &SolverOptions::acceptable_iterations,
          "Iterations at the acceptable level that end the solve (0: off).")
      .def_readwrite(
          "polish", &SolverOptions::polish,
          "Polish the trajectory onto violated and active constraints.")
      .def_readwrite("polish_margin", &SolverOptions::polish_margin,
                     "How far inside the constraints polishing ends (m).")
      .def_readwrite("max_polish_iterations",
                     &SolverOptions::max_polish_iterations,
                     "Iterations of one polishing run at most.")
      .def_readwrite("presolve", &SolverOptions::presolve,
                     "Drop union members out of reach before iterating.")
      .def_readwrite("detect_infeasibility",
                     &SolverOptions::detect_infeasibility,
                     "Stop with INFEASIBLE when duals grow linearly.")
      .def_readwrite("infeasibility_window",
                     &SolverOptions::infeasibility_window,
                     "Iterations per window of the infeasibility detector.")
      .def_readwrite(
          "infeasibility_threshold", &SolverOptions::infeasibility_threshold,
          "The detector's figure above which a constraint is at fault.")
      .def_readwrite("initial_damping", &SolverOptions::initial_damping,
                     "Initial Levenberg-Marquardt damping.")
      .def_readwrite("max_damping_retries", &SolverOptions::max_damping_retries,
                     "Damping increases per q-step at most.")
      .def_readwrite(
          "max_memory_bytes", &SolverOptions::max_memory_bytes,
          "Refuse (MEMORY_LIMIT) when the estimate is larger (0: no limit).")
      .def_readwrite("num_threads", &SolverOptions::num_threads,
                     "Threads; results are bit-identical for any value.")
      .def(
          "validate",
          [](const SolverOptions& o) { RaiseIfInvalid(o.Validate()); },
          "Raises ValueError with the library's message when invalid.")
      .def("__copy__", [](const SolverOptions& o) { return SolverOptions(o); });
}

void BindSummary(py::module_& m) {
  py::class_<ConstraintReport>(m, "ConstraintReport",
                               "One constraint at the end of a solve.")
      .def_readonly("name", &ConstraintReport::name, "Constraint name.")
      .def_readonly("type", &ConstraintReport::type, "Kind of constraint.")
      .def_readonly("violation", &ConstraintReport::violation,
                    "verifier, metres")
      .def_readonly("dual_growth", &ConstraintReport::dual_growth,
                    "The infeasibility detector's figure over its last window.")
      .def_readonly("rho", &ConstraintReport::rho, "Final penalty.")
      .def_readonly("primal_residual", &ConstraintReport::primal_residual,
                    "|D_c(q) - z_c|")
      .def_readonly("presolve_note", &ConstraintReport::presolve_note,
                    "Why the presolve excluded members, or empty.");

  auto history = [](std::vector<double> SolverSummary::*field) {
    return [field](const SolverSummary& s) { return ToArray(s.*field); };
  };
  py::class_<SolverSummary>(m, "SolverSummary",
                            "What a solve did (vigil/solver.h).")
      .def_readonly("status", &SolverSummary::status,
                    "SolverStatus: how the solve ended.")
      .def_readonly("message", &SolverSummary::message,
                    "Why it ended, in words.")
      .def_readonly("method", &SolverSummary::method, "SolverMethod that ran.")
      .def_readonly("iterations", &SolverSummary::iterations,
                    "Outer iterations done.")
      .def_readonly("initial_objective", &SolverSummary::initial_objective,
                    "Objective at the initial guess.")
      .def_readonly("final_objective", &SolverSummary::final_objective,
                    "Objective of the returned trajectory.")
      .def_readonly("worst_violation", &SolverSummary::worst_violation,
                    "verifier, metres, on the returned trajectory")
      .def_readonly("constraints", &SolverSummary::constraints,
                    "A ConstraintReport per constraint.")
      .def_readonly("infeasible_constraints",
                    &SolverSummary::infeasible_constraints,
                    "Names of the constraints at fault (INFEASIBLE).")
      .def_readonly("presolve_excluded_terms",
                    &SolverSummary::presolve_excluded_terms,
                    "Union members the presolve found out of reach.")
      .def_property_readonly("objective_history",
                             history(&SolverSummary::objective_history),
                             "Objective per iteration.")
      .def_property_readonly("primal_residual_history",
                             history(&SolverSummary::primal_residual_history),
                             "Primal residual per iteration.")
      .def_property_readonly("dual_residual_history",
                             history(&SolverSummary::dual_residual_history),
                             "Dual residual per iteration.")
      .def_property_readonly("rho_history",
                             history(&SolverSummary::rho_history),
                             "Mean penalty per iteration.")
      .def_property_readonly("violation_history",
                             history(&SolverSummary::violation_history),
                             "Worst violation per iteration (m).")
      .def_readonly("polish_ran", &SolverSummary::polish_ran,
                    "Polishing was attempted.")
      .def_readonly("polish_succeeded", &SolverSummary::polish_succeeded,
                    "The returned trajectory is polished.")
      .def_readonly("polish_iterations", &SolverSummary::polish_iterations,
                    "Iterations of the last polishing run.")
      .def_readonly("polish_objective_change",
                    &SolverSummary::polish_objective_change,
                    "Objective after minus before polishing.")
      .def_readonly("polish_max_displacement",
                    &SolverSummary::polish_max_displacement,
                    "Largest position move of polishing (m).")
      .def_readonly("inner_iterations", &SolverSummary::inner_iterations,
                    "Accepted Levenberg-Marquardt steps in total.")
      .def_readonly("acceptable_level", &SolverSummary::acceptable_level,
                    "Converged at the acceptable level.")
      .def_readonly("warm_start", &SolverSummary::warm_start,
                    "'used', 'ignored: why' or '' (cold start).")
      .def_property_readonly(
          "warm_start_status",
          [](const SolverSummary& s) {
            return std::string(ToString(s.warm_start_status));
          },
          "What became of the state: 'cold', 'resumed' (the solve continued "
          "the one that wrote it exactly), 'duals_only' or 'ignored'.")
      .def_readonly("initial_detours", &SolverSummary::initial_detours,
                    "Runs rerouted by the initial repair.")
      .def_readonly("total_seconds", &SolverSummary::total_seconds,
                    "Wall time of the solve.")
      .def_readonly("objective_seconds", &SolverSummary::objective_seconds,
                    "Time in objective evaluations.")
      .def_readonly("jacobian_seconds", &SolverSummary::jacobian_seconds,
                    "Time assembling Jacobians.")
      .def_readonly("factorization_seconds",
                    &SolverSummary::factorization_seconds,
                    "Time in Cholesky factorisations.")
      .def_readonly("projection_seconds", &SolverSummary::projection_seconds,
                    "Time in projections.")
      .def_readonly("analysis_seconds", &SolverSummary::analysis_seconds,
                    "Time in symbolic analyses.")
      .def_readonly("num_factorizations", &SolverSummary::num_factorizations,
                    "Numeric factorisations.")
      .def_readonly("num_analyses", &SolverSummary::num_analyses,
                    "Symbolic analyses.")
      .def_readonly("num_variables", &SolverSummary::num_variables,
                    "Free coordinates.")
      .def_readonly("num_constraint_rows", &SolverSummary::num_constraint_rows,
                    "Rows of D(q).")
      .def_readonly("num_constraints", &SolverSummary::num_constraints,
                    "Constraints.")
      .def_readonly("num_terms", &SolverSummary::num_terms, "Constraint terms.")
      .def_readonly("jacobian_nonzeros", &SolverSummary::jacobian_nonzeros,
                    "Non-zeros of the stacked Jacobian.")
      .def_readonly("normal_nonzeros", &SolverSummary::normal_nonzeros,
                    "Non-zeros of the normal matrix.")
      .def_readonly("final_primal_residual",
                    &SolverSummary::final_primal_residual,
                    "|D(q) - z| at the end.")
      .def_readonly("final_dual_residual", &SolverSummary::final_dual_residual,
                    "Dual residual at the end.")
      .def("is_solution_usable", &SolverSummary::IsSolutionUsable,
           "True when the trajectory is a finite iterate (feasible only when "
           "CONVERGED).")
      .def("brief_report", &SolverSummary::BriefReport, "One line.")
      .def("full_report", &SolverSummary::FullReport, "A table.")
      .def("__repr__", &SolverSummary::BriefReport);

  py::class_<SolverState>(m, "SolverState",
                          "The solver's state at the end of a solve (its "
                          "layout, z and u per row, rho per constraint, and "
                          "what else carries across iterations), to resume "
                          "it exactly.")
      .def(py::init<>())
      .def_property_readonly(
          "z", [](const SolverState& s) { return ToArray(s.z); },
          "Auxiliary variables, one per row of the layout.")
      .def_property_readonly(
          "u", [](const SolverState& s) { return ToArray(s.u); },
          "Scaled duals, one per row of the layout.")
      .def_property_readonly(
          "rho", [](const SolverState& s) { return ToArray(s.rho); },
          "Penalty per constraint.")
      .def_property_readonly(
          "layout",
          [](const SolverState& s) {
            py::list blocks;
            for (const StateBlock& b : s.layout) {
              blocks.append(py::make_tuple(b.name, b.rows, b.terms));
            }
            return blocks;
          },
          "(constraint name, rows, terms) per constraint, in problem order.")
      .def("empty", &SolverState::empty);
}

void BindIteration(py::module_& m) {
  py::class_<Iteration>(m, "Iteration",
                        "What the solve callback sees after an iteration.")
      .def_property_readonly(
          "iteration", [](const Iteration& i) { return i.figures.iteration; },
          "1, 2, ...")
      .def_property_readonly(
          "objective", [](const Iteration& i) { return i.figures.objective; },
          "Sum of the objective terms.")
      .def_property_readonly(
          "primal_residual",
          [](const Iteration& i) { return i.figures.primal_residual; },
          "|D(q) - z|")
      .def_property_readonly(
          "dual_residual",
          [](const Iteration& i) { return i.figures.dual_residual; },
          "|rho J^T (z - z_prev)|")
      .def_property_readonly(
          "rho", [](const Iteration& i) { return i.figures.rho; },
          "Geometric mean of the penalties.")
      .def_property_readonly(
          "worst_violation",
          [](const Iteration& i) { return i.figures.worst_violation; },
          "The verifier's worst violation (m).")
      .def_property_readonly(
          "seconds", [](const Iteration& i) { return i.figures.seconds; },
          "Since the solve started.")
      .def_readonly("trajectory", &Iteration::trajectory,
                    "The current iterate (a copy).");

  py::class_<SolveResult>(m, "SolveResult",
                          "trajectory (agents, T + 1, dimension), summary "
                          "and the final ADMM state.")
      .def_readonly("trajectory", &SolveResult::trajectory,
                    "The result, (agents, T + 1, dimension).")
      .def_readonly("summary", &SolveResult::summary, "SolverSummary.")
      .def_readonly("state", &SolveResult::state,
                    "SolverState, to warm-start a related solve.")
      .def("__repr__", [](const SolveResult& r) {
        return "<vigil.SolveResult " + r.summary.BriefReport() + ">";
      });
}

}  // namespace

SolveBridge::SolveBridge(py::object callback)
    : callback_(std::move(callback)) {}

CallbackResult SolveBridge::operator()(const IterationSummary& figures) {
  py::gil_scoped_acquire gil;
  try {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (callback_.is_none()) return CallbackResult::kContinue;
    Iteration iteration{figures, figures.trajectory != nullptr
                                     ? ToArray(*figures.trajectory)
                                     : py::array_t<double>()};
    const py::object answer = callback_(iteration);
    if (py::isinstance<CallbackResult>(answer)) {
      return answer.cast<CallbackResult>();
    }
    return answer.is_none() || !py::bool_(answer) ? CallbackResult::kContinue
                                                  : CallbackResult::kStop;
  } catch (py::error_already_set& error) {
    // Ctrl-C stops the solve with USER_STOP; any other error is raised
    // again once the solve has returned.
    if (!error.matches(PyExc_KeyboardInterrupt)) error_ = std::move(error);
    return CallbackResult::kStop;
  }
}

void SolveBridge::RaisePending() {
  if (error_) {
    py::error_already_set error = std::move(*error_);
    error_.reset();
    throw error;
  }
}

void SolveBridge::Install(SolverOptions* options) {
  options->callbacks.push_back(
      [this](const IterationSummary& figures) { return (*this)(figures); });
}

namespace {

Trajectory InitialGuess(Problem* problem, py::handle initial,
                        SolverState* state) {
  if (initial.is_none()) return problem->StraightLine();
  if (py::isinstance<Plan>(initial)) {
    const Plan& plan = initial.cast<const Plan&>();
    Trajectory q = PlanTrajectoryFor(plan, *problem, true, "initial plan");
    if (state->empty()) *state = plan.state;
    return q;
  }
  return FromArray(initial, *problem);
}

}  // namespace

SolveRun RunWithoutGil(Problem* problem,
                       const std::optional<SolverOptions>& options,
                       py::handle initial, py::object callback,
                       const std::optional<SolverState>& state,
                       const SolveFunction& solve) {
  SolverOptions run = options.value_or(SolverOptions());
  RaiseIfInvalid(run.Validate());
  SolveRun result{Trajectory(), state.value_or(SolverState())};
  result.trajectory = InitialGuess(problem, initial, &result.state);
  SolveBridge bridge(std::move(callback));
  bridge.Install(&run);
  {
    py::gil_scoped_release release;
    solve(run, &result.trajectory, &result.state);
  }
  bridge.RaisePending();
  RaisePythonObjectiveErrors(*problem);
  return result;
}

void BindSolver(py::module_& m) {
  BindStatus(m);
  py::enum_<CallbackResult>(m, "CallbackResult",
                            "What a solve callback may return.")
      .value("CONTINUE", CallbackResult::kContinue)
      .value("STOP", CallbackResult::kStop);
  BindOptions(m);
  BindSummary(m);
  BindIteration(m);

  m.def(
      "solve",
      [](Problem& problem, const std::optional<SolverOptions>& options,
         py::object initial, py::object callback,
         const std::optional<SolverState>& state) {
        SolveResult result;
        SolveRun run = RunWithoutGil(
            &problem, options, initial, std::move(callback), state,
            [&](const SolverOptions& o, Trajectory* q, SolverState* s) {
              Solve(o, &problem, q, &result.summary, s);
            });
        result.trajectory = ToArray(run.trajectory);
        result.state = std::move(run.state);
        return result;
      },
      py::arg("problem"), py::arg("options") = py::none(),
      py::arg("initial") = py::none(), py::arg("callback") = py::none(),
      py::arg("state") = py::none(),
      R"(Solves `problem` and returns a SolveResult.

options: SolverOptions (None: the defaults); invalid ones raise ValueError.
initial: None (straight lines), an array (agents, T + 1, dimension) or a
  Plan (positions, resampled to this horizon, and its solver state when the
  constraint layout matches).
callback: called with an Iteration after every ADMM iteration; returning
  True or CallbackResult.STOP stops the solve (USER_STOP). An exception in it
  stops the solve and is raised again. Ctrl-C stops it with USER_STOP.
state: a SolverState to resume from.
The GIL is released while the solver runs. Infeasibility is a status
(SolverStatus.INFEASIBLE), not an exception.)");
}

}  // namespace vigil::python
