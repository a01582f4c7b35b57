// The iteration callback that a Python solve installs: it takes the GIL,
// checks for Ctrl-C (PyErr_CheckSignals) and calls the user's callback.
#ifndef VIGIL_PYTHON_SOLVE_BRIDGE_H_
#define VIGIL_PYTHON_SOLVE_BRIDGE_H_

#include <pybind11/pybind11.h>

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

// The initial guess of a solve: straight lines (None), a Plan (resampled;
// its state too when *state is empty and the layout matches) or an array.
Trajectory InitialGuess(Problem* problem, py::handle initial,
                        SolverState* state);

}  // namespace vigil::python

#endif  // VIGIL_PYTHON_SOLVE_BRIDGE_H_
