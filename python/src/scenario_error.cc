#include "scenario_error.h"

#include <optional>
#include <regex>

namespace vigil::python {
namespace {

struct Where {
  std::string file;
  std::optional<int> line, column;
  std::optional<std::string> field_path;
  std::string what;
};

Where Locate(const std::string& message, const std::string& file) {
  static const std::regex kAnyFile(R"(^(.*?):(\d+):(\d+): (.*)$)");
  static const std::regex kLine(R"(^(\d+):(\d+): (.*)$)");
  static const std::regex kField(
      R"(^([A-Za-z_]\w*(?:\[\d+\])*(?:\.[A-Za-z_]\w*(?:\[\d+\])*)*): (.*)$)");
  Where where;
  std::string rest = message;
  std::smatch match;
  if (!file.empty() && rest.rfind(file + ":", 0) == 0) {
    where.file = file;
    rest = rest.substr(file.size() + 1);
    if (std::regex_match(rest, match, kLine)) {
      where.line = std::stoi(match[1]);
      where.column = std::stoi(match[2]);
      rest = match[3];
    } else if (!rest.empty() && rest[0] == ' ') {
      rest = rest.substr(1);
    }
  } else if (std::regex_match(rest, match, kAnyFile)) {
    where.file = match[1];
    where.line = std::stoi(match[2]);
    where.column = std::stoi(match[3]);
    rest = match[4];
  }
  if (std::regex_match(rest, match, kField)) {
    where.field_path = match[1];
    rest = match[2];
  }
  where.what = rest;
  return where;
}

py::object& ErrorClass() {
  static py::object* error_class = nullptr;  // lives as long as the module
  if (error_class == nullptr) error_class = new py::object();
  return *error_class;
}

}  // namespace

void BindScenarioError(py::module_& m) {
  py::dict namespace_;
  namespace_["__doc__"] =
      "A scenario that cannot be used. Attributes: file, line, column "
      "(None when unknown), field_path (e.g. 'agents[2].start', None when "
      "the error is not about one field), message (what was expected) and "
      "kind ('bad_data' or 'missing_file'). str() is the library's one-line "
      "message.";
  ErrorClass() = py::reinterpret_steal<py::object>(PyErr_NewException(
      "vigil._vigil.ScenarioError", PyExc_ValueError, namespace_.ptr()));
  m.attr("ScenarioError") = ErrorClass();
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const ScenarioError& error) {
      SetScenarioError(error, "");
    }
  });
}

void SetScenarioError(const ScenarioError& error, const std::string& file) {
  const Where where = Locate(error.what(), file);
  py::object instance = ErrorClass()(error.what());
  instance.attr("file") = where.file;
  instance.attr("line") =
      where.line ? py::object(py::int_(*where.line)) : py::object(py::none());
  instance.attr("column") = where.column ? py::object(py::int_(*where.column))
                                         : py::object(py::none());
  instance.attr("field_path") = where.field_path
                                    ? py::object(py::str(*where.field_path))
                                    : py::object(py::none());
  instance.attr("message") = where.what;
  instance.attr("kind") = error.kind() == ScenarioError::Kind::kMissingFile
                              ? "missing_file"
                              : "bad_data";
  PyErr_SetObject(ErrorClass().ptr(), instance.ptr());
}

}  // namespace vigil::python
