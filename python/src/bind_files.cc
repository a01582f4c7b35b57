// Scenario files in, plan files out.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>

#include "bindings.h"
#include "scenario_error.h"
#include "trajectory_array.h"
#include "vigil/plan.h"
#include "vigil/scenario.h"

namespace vigil::python {
namespace {

void BindScenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "A loaded scenario: the problem, its solver options "
                       "and how to start (docs/scenario-format.md).")
      .def_readonly("name", &Scenario::name, "`name`, or the file's stem.")
      .def_readonly("description", &Scenario::description, "Free text.")
      .def_readonly("source", &Scenario::source, "The file it was read from.")
      .def_readonly("dt", &Scenario::dt, "Seconds per step.")
      .def_property_readonly(
          "problem", [](Scenario& s) -> Problem& { return s.problem; },
          py::return_value_policy::reference_internal,
          "The Problem (it keeps the scenario alive).")
      .def_readwrite("solver", &Scenario::solver,
                     "SolverOptions: the defaults with the file's `solver:` "
                     "overrides.")
      .def_readonly("initial_plan", &Scenario::initial_plan,
                    "`initial.plan` resolved against the scenario's folder, "
                    "or None.")
      .def_readonly("observation", &Scenario::observation,
                    "ObservationModel, or None without a security model.")
      .def_readonly("protected_zones", &Scenario::protected_zones,
                    "ProtectedZone list (with an observation model).")
      .def("__repr__",
           [](const Scenario& s) { return "<vigil.Scenario " + s.name + ">"; });

  m.def(
      "load_scenario",
      [](const std::filesystem::path& path) {
        try {
          return LoadScenario(path);
        } catch (const ScenarioError& error) {
          SetScenarioError(error, path.string());
          throw py::error_already_set();
        }
      },
      py::arg("path"), "Reads and checks a scenario file (ScenarioError).");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::filesystem::path& source) {
        try {
          return ParseScenario(text, source);
        } catch (const ScenarioError& error) {
          SetScenarioError(error, source.string());
          throw py::error_already_set();
        }
      },
      py::arg("text"), py::arg("source") = "<string>",
      "Parses scenario text (YAML or JSON); `source` names it in errors and "
      "anchors relative paths.");
}

void BindPlan(py::module_& m) {
  py::class_<Plan>(m, "Plan",
                   "A plan file's content (vigil-plan/1, "
                   "docs/scenario-format.md).")
      .def(py::init<>())
      .def_readwrite("scenario", &Plan::scenario, "The scenario's name.")
      .def_readwrite("horizon", &Plan::horizon, "T")
      .def_readwrite("dimension", &Plan::dimension, "2 or 3")
      .def_readwrite("dt", &Plan::dt, "Seconds per step.")
      .def_readwrite("agent_names", &Plan::agent_names, "In trajectory order.")
      .def_property(
          "trajectory", [](const Plan& p) { return ToArray(p.trajectory); },
          [](Plan& p, py::handle q) {
            p.trajectory = FromArray(q);
            p.horizon = p.trajectory.horizon();
            p.dimension = p.trajectory.dimension();
          },
          "Positions (agents, T + 1, dimension); setting it sets horizon and "
          "dimension too.")
      .def_readwrite("status", &Plan::status,
                     "The solve's status name ('' when not solved).")
      .def_readwrite("message", &Plan::message, "The solve's message.")
      .def_readwrite("iterations", &Plan::iterations, "ADMM iterations.")
      .def_readwrite("objective", &Plan::objective, "Objective value.")
      .def_readwrite("information", &Plan::information,
                     "InformationStatistics, or None without a map.")
      .def_readwrite("violations", &Plan::violations,
                     "VerificationReport of the trajectory.")
      .def_readwrite("infeasible", &Plan::infeasible, "Constraints at fault.")
      .def_readwrite("timing", &Plan::timing, "Seconds per phase, and total.")
      .def_readwrite("audit", &Plan::audit, "AuditReport, or None.")
      .def_readwrite("secure_meetings", &Plan::secure_meetings,
                     "Meetings secure_solve added.")
      .def_readwrite("state", &Plan::state,
                     "SolverState for a full warm start (may be empty).")
      .def("to_json", &PlanToJson, "The plan file's text.")
      .def("to_csv", &PlanToCsv, "'agent,step,t,x,y[,z]' rows.")
      .def_static("from_json", &PlanFromJson, py::arg("text"),
                  py::arg("source") = "<string>", "Parses plan text.")
      .def(
          "trajectory_for",
          [](const Plan& plan, const Problem& problem, bool allow_resample) {
            return ToArray(
                PlanTrajectoryFor(plan, problem, allow_resample, "plan"));
          },
          py::arg("problem"), py::arg("allow_resample") = false,
          "The positions as a trajectory of `problem` (agents matched by "
          "name; another horizon is resampled when allowed).")
      .def("__repr__", [](const Plan& p) {
        return "<vigil.Plan " + p.scenario + " " + p.status + ">";
      });

  m.def("read_plan", &ReadPlan, py::arg("path"), "Reads a plan file.");
  m.def("write_plan", &WritePlan, py::arg("plan"), py::arg("path"),
        "Writes a plan file atomically.");
  m.def(
      "make_plan",
      [](const Problem& problem, py::handle q,
         std::optional<SolverSummary> summary, std::optional<SolverState> state,
         const std::string& name, double dt) {
        return MakePlan(name, dt, problem, FromArray(q, problem),
                        summary ? &*summary : nullptr,
                        state ? &*state : nullptr);
      },
      py::arg("problem"), py::arg("q"), py::arg("summary") = py::none(),
      py::arg("state") = py::none(), py::arg("name") = "", py::arg("dt") = 1.0,
      "A plan of q: verified, with the solve's figures when `summary` is "
      "given and information statistics when the problem has a map.");
}

}  // namespace

void BindFiles(py::module_& m) {
  BindScenarioError(m);
  py::register_exception<PlanError>(m, "PlanError", PyExc_ValueError).doc() =
      "A plan file that cannot be read or does not fit a problem.";
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError).doc() =
      "An output file that cannot be written (nothing is left).";
  BindScenario(m);
  BindPlan(m);
}

}  // namespace vigil::python
