// vigil._vigil: the extension module under the `vigil` package.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "vigil/version.h"

namespace vigil::python {

void SetFromKeywords(py::handle self, const py::kwargs& kwargs) {
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    if (!py::hasattr(self, key)) {
      throw py::type_error(
          std::string(py::str(py::type::handle_of(self).attr("__name__"))) +
          ": unknown option '" + name + "'");
    }
    self.attr(key) = value;
  }
  if (py::hasattr(self, "validate")) self.attr("validate")();
}

void RaiseIfInvalid(const std::string& message) {
  if (!message.empty()) throw py::value_error(message);
}

}  // namespace vigil::python

PYBIND11_MODULE(_vigil, m) {
  namespace vp = vigil::python;
  m.doc() =
      "Vigil: multi-agent trajectory planning under observation schedules "
      "(the C++ library's bindings; import vigil).";
  m.attr("__version__") = vigil::Version();
  vp::BindGeometry(m);
  vp::BindProblem(m);
  vp::BindSolver(m);
  vp::BindAnalysis(m);
  vp::BindFiles(m);
}
