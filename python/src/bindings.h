// The parts of the vigil Python module, one per area of the C++ API.
#ifndef VIGIL_PYTHON_BINDINGS_H_
#define VIGIL_PYTHON_BINDINGS_H_

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace vigil::python {

namespace py = pybind11;

void BindGeometry(py::module_& m);  // ConvexZone, StepWindow helpers
void BindProblem(py::module_& m);   // Problem, Agent, information objective
void BindSolver(py::module_& m);    // SolverOptions, summary, solve()
void BindFiles(py::module_& m);     // scenarios and plans
void BindAnalysis(py::module_& m);  // verify, audit, secure, generate, render

// Sets the attributes named in `kwargs` on `self` (a bound object), then
// calls self.validate() when it has one: the keyword constructors of the option
// classes. Unknown names raise TypeError.
void SetFromKeywords(py::handle self, const py::kwargs& kwargs);

// A T with the C++ defaults, then SetFromKeywords.
template <typename T>
std::unique_ptr<T> FromKeywords(const py::kwargs& kwargs) {
  auto value = std::make_unique<T>();
  SetFromKeywords(py::cast(value.get(), py::return_value_policy::reference),
                  kwargs);
  return value;
}

// Raises ValueError(message) when `message` (a Validate() result) is not
// empty.
void RaiseIfInvalid(const std::string& message);

}  // namespace vigil::python

#endif  // VIGIL_PYTHON_BINDINGS_H_
