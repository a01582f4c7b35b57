// The iteration callback that a Python solve installs: it takes the GIL,
// checks for Ctrl-C (PyErr_CheckSignals) and calls the user's callback.
#ifndef VIGIL_PYTHON_SOLVE_BRIDGE_H_
#define VIGIL_PYTHON_SOLVE_BRIDGE_H_

#include <pybind11/pybind11.h>

#include <functional>
#include <optional>

#include "vigil/problem.h"
#include "vigil/solver.h"

namespace vigil::python {

namespace py = pybind11;

class SolveBridge {
 public:
  explicit SolveBridge(py::object callback);  // None: Ctrl-C check only
  // Appends the bridge to options->callbacks; the bridge must outlive the
  // solve (the options refer to it).
  void Install(SolverOptions* options);
  CallbackResult operator()(const IterationSummary& figures);
  // Raises the exception the callback raised, if any (GIL held).
  void RaisePending();

 private:
  py::object callback_;
  std::optional<py::error_already_set> error_;
};

// The frame that solve() and secure_solve() share: validates the options
// (ValueError), starts from `initial` (None: straight lines; a Plan:
// resampled, with its state when `state` is None (the solver checks it);
// else an array), installs the bridge, calls `solve` with the GIL
// released, then raises what the callback or a Python objective raised.
struct SolveRun {
  Trajectory trajectory;
  SolverState state;
};
using SolveFunction = std::function<void(const SolverOptions& options,
                                         Trajectory* q, SolverState* state)>;
SolveRun RunWithoutGil(Problem* problem,
                       const std::optional<SolverOptions>& options,
                       py::handle initial, py::object callback,
                       const std::optional<SolverState>& state,
                       const SolveFunction& solve);

}  // namespace vigil::python

#endif  // VIGIL_PYTHON_SOLVE_BRIDGE_H_
