#include "python_objective.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "bindings.h"
#include "trajectory_array.h"
#include "vigil/trajectory.h"

namespace vigil::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Adds the function's gradient into `gradient`; ValueError on a wrong shape.
void AddGradient(const Trajectory& q, py::handle value, double* gradient) {
  const Array g = Array::ensure(value);
  if (!g || static_cast<size_t>(g.size()) != q.data().size() || g.ndim() != 3) {
    throw py::value_error(
        "objective gradient: expected an array of the trajectory's shape "
        "(agents, T + 1, dimension)");
  }
  const double* data = g.data();
  for (size_t i = 0; i < q.data().size(); ++i) gradient[i] += data[i];
}

}  // namespace

PythonObjective::PythonObjective(std::string name, py::object function)
    : name_(std::move(name)), function_(std::move(function)) {}

PythonObjective::~PythonObjective() {
  py::gil_scoped_acquire gil;
  function_ = py::object();
  error_.reset();
}

double PythonObjective::Evaluate(const Trajectory& q, double* gradient,
                                 const EvaluateOptions& /*options*/) const {
  py::gil_scoped_acquire gil;
  try {
    const py::tuple answer = function_(ToArray(q));
    if (answer.size() != 2) {
      throw py::value_error("objective: expected (value, gradient)");
    }
    const double value = answer[0].cast<double>();
    if (gradient != nullptr) AddGradient(q, answer[1], gradient);
    return value;
  } catch (py::error_already_set& error) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::move(error);
  } catch (const std::exception& error) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) {
      PyErr_SetString(PyExc_ValueError, error.what());
      error_.emplace();  // fetches the error just set
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void PythonObjective::RaisePending() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (error_) {
    py::error_already_set error = std::move(*error_);
    error_.reset();
    throw error;
  }
}

void RaisePythonObjectiveErrors(const Problem& problem) {
  for (int i = 0; i < problem.num_objective_terms(); ++i) {
    const auto* term =
        dynamic_cast<const PythonObjective*>(&problem.objective_term(i));
    if (term != nullptr) term->RaisePending();
  }
}

void BindPythonObjective(py::class_<Problem>* problem_class) {
  problem_class->def(
      "add_objective",
      [](Problem& problem, const std::string& name, py::object function) {
        problem.AddObjectiveTerm(
            std::make_unique<PythonObjective>(name, std::move(function)));
      },
      py::arg("name"), py::arg("function"),
      "Adds a cost written in Python: function(q) -> (value, gradient), "
      "both of the trajectory's shape (agents, T + 1, dimension). The "
      "solver has no curvature for it (its damping rules), and each "
      "evaluation takes the GIL and copies q: see docs/python.md for its "
      "cost.");
}

}  // namespace vigil::python
