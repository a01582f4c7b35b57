// vigil.ScenarioError: a ValueError whose attributes say where a scenario
// is wrong (file, line, column, field path), parsed from the library's
// one-line message "<file>:<line>:<column>: <field path>: <what>".
#ifndef VIGIL_PYTHON_SCENARIO_ERROR_H_
#define VIGIL_PYTHON_SCENARIO_ERROR_H_

#include <pybind11/pybind11.h>

#include <string>

#include "vigil/scenario.h"

namespace vigil::python {

namespace py = pybind11;

// Creates the exception class in `m` and registers the translation of
// vigil::ScenarioError thrown by any binding.
void BindScenarioError(py::module_& m);

// Sets the Python error for `error`; `file` (when known) is the name the
// message starts with.
void SetScenarioError(const ScenarioError& error, const std::string& file);

}  // namespace vigil::python

#endif  // VIGIL_PYTHON_SCENARIO_ERROR_H_
