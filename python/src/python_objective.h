// A user objective term written in Python: value and gradient from numpy.
#ifndef VIGIL_PYTHON_PYTHON_OBJECTIVE_H_
#define VIGIL_PYTHON_PYTHON_OBJECTIVE_H_

#include <pybind11/pybind11.h>

#include <mutex>
#include <optional>
#include <string>

#include "vigil/objective.h"
#include "vigil/problem.h"

namespace vigil::python {

namespace py = pybind11;

// cost = function(q) -> (value, gradient), q and gradient of shape (agents,
// T + 1, dimension).  Each evaluation takes the GIL.  An exception in the
// function makes the cost NaN (the solve ends NUMERICAL_FAILURE) and is
// raised again when the solve returns (RaisePythonObjectiveErrors).
class PythonObjective : public ObjectiveTerm {
 public:
  PythonObjective(std::string name, py::object function);
  ~PythonObjective() override;
  std::string name() const override { return name_; }
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& options = {}) const override;
  // Raises (and forgets) the first exception the function raised.
  void RaisePending() const;

 private:
  std::string name_;
  py::object function_;
  mutable std::mutex mutex_;  // guards error_
  mutable std::optional<py::error_already_set> error_;
};

// Problem.add_objective(name, function).
void BindPythonObjective(py::class_<Problem>* problem_class);

// RaisePending on every PythonObjective of the problem (GIL held).
void RaisePythonObjectiveErrors(const Problem& problem);

}  // namespace vigil::python

#endif  // VIGIL_PYTHON_PYTHON_OBJECTIVE_H_
