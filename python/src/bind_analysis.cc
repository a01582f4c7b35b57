// Verification, security audit, secure solve, scenario generation and
// figures.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <utility>

#include "bindings.h"
#include "solve_bridge.h"
#include "trajectory_array.h"
#include "vigil/audit.h"
#include "vigil/generator.h"
#include "vigil/plan.h"
#include "vigil/render.h"
#include "vigil/secure_solve.h"
#include "vigil/verifier.h"

namespace vigil::python {
namespace {

struct SecureSolveResult {
  py::array_t<double> trajectory;
  SecureSolveSummary summary;
  SolverState state;
};

void BindVerify(py::module_& m) {
  py::class_<ConstraintViolation>(m, "ConstraintViolation",
                                  "One row of a verification report.")
      .def_readonly("name", &ConstraintViolation::name)
      .def_readonly("type", &ConstraintViolation::type)
      .def_readonly("violation", &ConstraintViolation::violation,
                    "metres; 0 when satisfied")
      .def_readonly("agent", &ConstraintViolation::agent, "-1: n/a")
      .def_readonly("step", &ConstraintViolation::step, "-1: n/a")
      .def_readonly("detail", &ConstraintViolation::detail);
  py::class_<VerificationReport>(m, "VerificationReport",
                                 "Violations measured by the independent "
                                 "verifier.")
      .def_readonly("constraints", &VerificationReport::constraints)
      .def_readonly("worst", &VerificationReport::worst)
      .def_readonly("worst_name", &VerificationReport::worst_name)
      .def("feasible", &VerificationReport::Feasible,
           py::arg("tolerance") = 1e-6)
      .def("table", &VerificationReport::Table, py::arg("tolerance") = 1e-6,
           "Aligned text table and a 'worst:' line.");
  m.def(
      "verify",
      [](const Problem& problem, py::handle q) {
        return Verify(problem, FromArray(q, problem));
      },
      py::arg("problem"), py::arg("q"),
      "Measures every constraint of `problem` on q (exact, segments "
      "included).");
}

void BindAudit(py::module_& m) {
  py::class_<ObservationModel>(m, "ObservationModel",
                               "When an agent counts as observed.")
      .def(py::init([](double distance, bool start, bool goal) {
             return ObservationModel{distance, start, goal};
           }),
           py::arg("distance"), py::arg("start_checkpoint") = false,
           py::arg("goal_checkpoint") = false)
      .def_readwrite("distance", &ObservationModel::distance)
      .def_readwrite("start_checkpoint", &ObservationModel::start_checkpoint)
      .def_readwrite("goal_checkpoint", &ObservationModel::goal_checkpoint);
  py::class_<ProtectedZone>(m, "ProtectedZone",
                            "A zone a robot must not reach unseen.")
      .def(py::init([](std::string name, ConvexZone zone) {
             return ProtectedZone{std::move(name), std::move(zone)};
           }),
           py::arg("name"), py::arg("zone"))
      .def_readwrite("name", &ProtectedZone::name)
      .def_readwrite("zone", &ProtectedZone::zone);
  py::class_<AuditBreach>(m, "AuditBreach",
                          "An unobserved gap whose reach set meets a zone.")
      .def_readonly("agent", &AuditBreach::agent)
      .def_readonly("step_from", &AuditBreach::step_from, "-1: open")
      .def_readonly("step_to", &AuditBreach::step_to, "-1: open")
      .def_readonly("zone", &AuditBreach::zone)
      .def_readonly("depth", &AuditBreach::depth, "metres of path");
  py::class_<AuditReport>(m, "AuditReport", "The security audit of a plan.")
      .def_readonly("secure", &AuditReport::secure)
      .def_readonly("observed_steps", &AuditReport::observed_steps)
      .def_readonly("breaches", &AuditReport::breaches)
      .def_readonly("never_observed", &AuditReport::never_observed)
      .def_readonly("closest", &AuditReport::closest)
      .def("brief_report", &AuditReport::BriefReport, py::arg("problem"))
      .def("full_report", &AuditReport::FullReport, py::arg("problem"));
  m.def(
      "audit",
      [](const Problem& problem, py::handle q,
         const ObservationModel& observation,
         const std::vector<ProtectedZone>& zones) {
        return AuditPlan(problem, FromArray(q, problem), observation, zones);
      },
      py::arg("problem"), py::arg("q"), py::arg("observation"),
      py::arg("zones"),
      "Can a hijacked robot reach a protected zone between observations?");
  m.def(
      "audit_scenario",
      [](const Scenario& scenario, py::handle q) {
        return AuditScenario(scenario, FromArray(q, scenario.problem));
      },
      py::arg("scenario"), py::arg("q"),
      "The audit under the scenario's observation model; None without one.");
  m.def(
      "shortest_detour_through",
      [](const ConvexZone& zone, const Eigen::VectorXd& p1,
         const Eigen::VectorXd& p2) {
        const ZoneDetour detour = ShortestDetourThrough(zone, p1, p2);
        return py::make_tuple(detour.length, detour.point);
      },
      py::arg("zone"), py::arg("p1"), py::arg("p2"),
      "(length, point): the shortest path p1 -> zone -> p2.");
}

void BindSecureTypes(py::module_& m) {
  py::enum_<SecureMethod>(m, "SecureMethod", "How secure_solve closes gaps.")
      .value("MEETINGS", SecureMethod::kMeetings)
      .value("REACH", SecureMethod::kReach)
      .value("BOTH", SecureMethod::kBoth);
  py::class_<SecureSolveOptions>(m, "SecureSolveOptions",
                                 "Options of secure_solve (keyword "
                                 "arguments set fields; ValueError when "
                                 "invalid).")
      .def(py::init(&FromKeywords<SecureSolveOptions>))
      .def_readwrite("method", &SecureSolveOptions::method)
      .def_readwrite("budget", &SecureSolveOptions::budget)
      .def_readwrite("distance_factor", &SecureSolveOptions::distance_factor)
      .def_readwrite("window_half_width",
                     &SecureSolveOptions::window_half_width)
      .def_readwrite("reach_margin", &SecureSolveOptions::reach_margin)
      .def_readwrite("carry_duals", &SecureSolveOptions::carry_duals)
      .def("validate",
           [](const SecureSolveOptions& o) { RaiseIfInvalid(o.Validate()); });
  py::class_<SecureMeeting>(m, "SecureMeeting", "A meeting secure_solve added.")
      .def_readonly("name", &SecureMeeting::name)
      .def_readonly("agent_a", &SecureMeeting::agent_a)
      .def_readonly("agent_b", &SecureMeeting::agent_b)
      .def_property_readonly("window",
                             [](const SecureMeeting& s) {
                               return py::make_tuple(s.window.first,
                                                     s.window.last);
                             })
      .def_readonly("distance", &SecureMeeting::distance)
      .def_readonly("gap_from", &SecureMeeting::gap_from)
      .def_readonly("gap_to", &SecureMeeting::gap_to)
      .def_readonly("zone", &SecureMeeting::zone);
  py::class_<SecureSolveSummary>(m, "SecureSolveSummary",
                                 "What secure_solve did.")
      .def_readonly("solver", &SecureSolveSummary::solver,
                    "SolverSummary of the last solve.")
      .def_readonly("audit", &SecureSolveSummary::audit)
      .def_readonly("meetings", &SecureSolveSummary::meetings)
      .def_readonly("reach_constraints", &SecureSolveSummary::reach_constraints)
      .def_readonly("solves", &SecureSolveSummary::solves)
      .def_readonly("solve_iterations", &SecureSolveSummary::solve_iterations)
      .def_readonly("message", &SecureSolveSummary::message)
      .def("succeeded", &SecureSolveSummary::Succeeded)
      .def("brief_report", &SecureSolveSummary::BriefReport, py::arg("problem"))
      .def("meetings_report", &SecureSolveSummary::MeetingsReport,
           py::arg("problem"));
  py::class_<SecureSolveResult>(m, "SecureSolveResult",
                                "trajectory, summary and final ADMM state.")
      .def_readonly("trajectory", &SecureSolveResult::trajectory)
      .def_readonly("summary", &SecureSolveResult::summary)
      .def_readonly("state", &SecureSolveResult::state);
}

void BindSecureSolve(py::module_& m) {
  BindSecureTypes(m);
  m.def(
      "secure_solve",
      [](Problem& problem, const ObservationModel& observation,
         const std::vector<ProtectedZone>& zones,
         const std::optional<SolverOptions>& options,
         std::optional<SecureSolveOptions> secure, py::object initial,
         py::object callback, const std::optional<SolverState>& state) {
        const SecureSolveOptions method = secure.value_or(SecureSolveOptions());
        RaiseIfInvalid(method.Validate());
        SecureSolveResult result;
        SolveRun run = RunWithoutGil(
            &problem, options, initial, std::move(callback), state,
            [&](const SolverOptions& o, Trajectory* q, SolverState* s) {
              SecureSolve(o, observation, zones, method, &problem, q,
                          &result.summary, s);
            });
        result.trajectory = ToArray(run.trajectory);
        result.state = std::move(run.state);
        return result;
      },
      py::arg("problem"), py::arg("observation"), py::arg("zones"),
      py::arg("options") = py::none(), py::arg("secure") = py::none(),
      py::arg("initial") = py::none(), py::arg("callback") = py::none(),
      py::arg("state") = py::none(),
      "Solve, audit, add meetings (and reach-set constraints) to `problem` "
      "until the plan is secure or the budget is spent (docs/security.md). "
      "Arguments as for solve(); the GIL is released.");
}

void BindGenerate(py::module_& m) {
  py::class_<GeneratorOptions>(m, "GeneratorOptions",
                               "Options of generate_scenario (keyword "
                               "arguments set fields).")
      .def(py::init(&FromKeywords<GeneratorOptions>))
      .def_readwrite("agents", &GeneratorOptions::agents)
      .def_readwrite("steps", &GeneratorOptions::steps)
      .def_readwrite("seed", &GeneratorOptions::seed)
      .def_readwrite("area_per_agent", &GeneratorOptions::area_per_agent)
      .def_readwrite("grid_spacing", &GeneratorOptions::grid_spacing)
      .def_readwrite("sigma", &GeneratorOptions::sigma)
      .def_readwrite("sensor_range", &GeneratorOptions::sensor_range)
      .def_readwrite("speed_slack", &GeneratorOptions::speed_slack)
      .def_readwrite("zones", &GeneratorOptions::zones)
      .def_readwrite("meetings", &GeneratorOptions::meetings)
      .def_readwrite("waypoints", &GeneratorOptions::waypoints)
      .def_readwrite("map", &GeneratorOptions::map)
      .def_readwrite("meeting_distance", &GeneratorOptions::meeting_distance)
      .def_readwrite("waypoint_radius", &GeneratorOptions::waypoint_radius)
      .def("validate",
           [](const GeneratorOptions& o) { RaiseIfInvalid(o.Validate()); });
  py::class_<GeneratedScenario>(m, "GeneratedScenario",
                                "A generated scenario and its proof.")
      .def_readonly("yaml", &GeneratedScenario::yaml,
                    "A vigil-scenario/1 document (parse_scenario reads it).")
      .def_property_readonly(
          "reference",
          [](const GeneratedScenario& g) { return ToArray(g.reference); },
          "A trajectory that satisfies every constraint.")
      .def_readonly("num_zones", &GeneratedScenario::num_zones)
      .def_readonly("num_meetings", &GeneratedScenario::num_meetings)
      .def_readonly("num_waypoints", &GeneratedScenario::num_waypoints);
  m.def(
      "generate_scenario",
      [](std::optional<GeneratorOptions> options) {
        const GeneratorOptions o = options.value_or(GeneratorOptions());
        RaiseIfInvalid(o.Validate());
        return GenerateScenario(o);
      },
      py::arg("options") = py::none(),
      "A feasible-by-construction scenario (same options, same text).");
}

void BindRender(py::module_& m) {
  py::class_<RenderOptions>(m, "RenderOptions",
                            "Options of render_svg (keyword arguments set "
                            "fields).")
      .def(py::init(&FromKeywords<RenderOptions>))
      .def_readwrite("title", &RenderOptions::title)
      .def_readwrite("dt", &RenderOptions::dt)
      .def_readwrite("animate", &RenderOptions::animate)
      .def_readwrite("seconds_per_step", &RenderOptions::seconds_per_step)
      .def_readwrite("plot_size", &RenderOptions::plot_size)
      .def_readwrite("protected_zones", &RenderOptions::protected_zones)
      .def_readwrite("audit", &RenderOptions::audit);
  m.def(
      "render_svg",
      [](const Problem& problem, py::handle q,
         std::optional<RenderOptions> options) {
        return RenderSvg(problem, FromArray(q, problem),
                         options.value_or(RenderOptions()));
      },
      py::arg("problem"), py::arg("q"), py::arg("options") = py::none(),
      "The figure as an SVG document (str).");
  m.def(
      "write_svg",
      [](const Problem& problem, py::handle q,
         const std::filesystem::path& path,
         std::optional<RenderOptions> options) {
        WriteFileAtomically(path, RenderSvg(problem, FromArray(q, problem),
                                            options.value_or(RenderOptions())));
      },
      py::arg("problem"), py::arg("q"), py::arg("path"),
      py::arg("options") = py::none(), "Writes the figure atomically.");
}

}  // namespace

void BindAnalysis(py::module_& m) {
  BindVerify(m);
  BindAudit(m);
  BindSecureSolve(m);
  BindGenerate(m);
  BindRender(m);
}

}  // namespace vigil::python
