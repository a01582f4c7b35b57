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
      .def_readonly("name", &ConstraintViolation::name,
                    "Constraint name (start/<agent>, goal/<agent> too).")
      .def_readonly("type", &ConstraintViolation::type, "Kind of constraint.")
      .def_readonly("violation", &ConstraintViolation::violation,
                    "metres; 0 when satisfied")
      .def_readonly("agent", &ConstraintViolation::agent, "-1: n/a")
      .def_readonly("step", &ConstraintViolation::step, "-1: n/a")
      .def_readonly("detail", &ConstraintViolation::detail,
                    "Where and how, in words.");
  py::class_<VerificationReport>(m, "VerificationReport",
                                 "Violations measured by the independent "
                                 "verifier.")
      .def_readonly(
          "constraints", &VerificationReport::constraints,
          "ConstraintViolation rows: starts and goals first, then constraints.")
      .def_readonly("worst", &VerificationReport::worst,
                    "Largest violation (m).")
      .def_readonly("worst_name", &VerificationReport::worst_name,
                    "First row attaining it; empty when 0.")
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
      .def_readwrite("distance", &ObservationModel::distance,
                     "Another agent within this distance observes (m).")
      .def_readwrite("start_checkpoint", &ObservationModel::start_checkpoint,
                     "Observed at step 0.")
      .def_readwrite("goal_checkpoint", &ObservationModel::goal_checkpoint,
                     "Observed at step T.");
  py::class_<ProtectedZone>(m, "ProtectedZone",
                            "A zone a robot must not reach unseen.")
      .def(py::init([](std::string name, ConvexZone zone) {
             return ProtectedZone{std::move(name), std::move(zone)};
           }),
           py::arg("name"), py::arg("zone"))
      .def_readwrite("name", &ProtectedZone::name, "Zone name.")
      .def_readwrite("zone", &ProtectedZone::zone, "ConvexZone.");
  py::class_<AuditBreach>(m, "AuditBreach",
                          "An unobserved gap whose reach set meets a zone.")
      .def_readonly("agent", &AuditBreach::agent, "Agent index.")
      .def_readonly("step_from", &AuditBreach::step_from, "-1: open")
      .def_readonly("step_to", &AuditBreach::step_to, "-1: open")
      .def_readonly("zone", &AuditBreach::zone, "The protected zone reached.")
      .def_readonly("depth", &AuditBreach::depth, "metres of path");
  py::class_<AuditReport>(m, "AuditReport", "The security audit of a plan.")
      .def_readonly(
          "secure", &AuditReport::secure,
          "No gap reaches a protected zone and every agent is observed.")
      .def_readonly("observed_steps", &AuditReport::observed_steps,
                    "Per agent, the steps at which it is observed.")
      .def_readonly("breaches", &AuditReport::breaches,
                    "AuditBreach list, deepest first.")
      .def_readonly("never_observed", &AuditReport::never_observed,
                    "Agents never observed while protected zones exist.")
      .def_readonly(
          "closest", &AuditReport::closest,
          "The deepest (gap, zone) pair, breach or not; None without gaps.")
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
      .def_readwrite("method", &SecureSolveOptions::method, "SecureMethod.")
      .def_readwrite("budget", &SecureSolveOptions::budget,
                     "Meetings it may add in total.")
      .def_readwrite("distance_factor", &SecureSolveOptions::distance_factor,
                     "Meeting distance = s + factor (D - s).")
      .def_readwrite("window_half_width",
                     &SecureSolveOptions::window_half_width,
                     "Meeting window half width (steps).")
      .def_readwrite("reach_margin", &SecureSolveOptions::reach_margin,
                     "Margin of the reach-set constraints (m).")
      .def_readwrite("carry_duals", &SecureSolveOptions::carry_duals,
                     "Re-solves resume the ADMM state.")
      .def("validate",
           [](const SecureSolveOptions& o) { RaiseIfInvalid(o.Validate()); });
  py::class_<SecureMeeting>(m, "SecureMeeting", "A meeting secure_solve added.")
      .def_readonly("name", &SecureMeeting::name, "'secure/1', 'secure/2', ...")
      .def_readonly("agent_a", &SecureMeeting::agent_a, "The agent of the gap.")
      .def_readonly("agent_b", &SecureMeeting::agent_b, "Its observer.")
      .def_property_readonly(
          "window",
          [](const SecureMeeting& s) {
            return py::make_tuple(s.window.first, s.window.last);
          },
          "(first, last) steps.")
      .def_readonly("distance", &SecureMeeting::distance,
                    "Meeting distance (m).")
      .def_readonly("gap_from", &SecureMeeting::gap_from,
                    "Gap start step (-1: open).")
      .def_readonly("gap_to", &SecureMeeting::gap_to,
                    "Gap end step (-1: open).")
      .def_readonly("zone", &SecureMeeting::zone, "The zone the gap reached.");
  py::class_<SecureSolveSummary>(m, "SecureSolveSummary",
                                 "What secure_solve did.")
      .def_readonly("solver", &SecureSolveSummary::solver,
                    "SolverSummary of the last solve.")
      .def_readonly("audit", &SecureSolveSummary::audit,
                    "AuditReport of the result, or None.")
      .def_readonly("meetings", &SecureSolveSummary::meetings,
                    "SecureMeeting list, in order.")
      .def_readonly("reach_constraints", &SecureSolveSummary::reach_constraints,
                    "Names of the reach-set constraints added.")
      .def_readonly("solves", &SecureSolveSummary::solves, "Solves run.")
      .def_readonly("solve_iterations", &SecureSolveSummary::solve_iterations,
                    "ADMM iterations of each solve.")
      .def_readonly("message", &SecureSolveSummary::message, "Why it stopped.")
      .def("succeeded", &SecureSolveSummary::Succeeded)
      .def("brief_report", &SecureSolveSummary::BriefReport, py::arg("problem"))
      .def("meetings_report", &SecureSolveSummary::MeetingsReport,
           py::arg("problem"));
  py::class_<SecureSolveResult>(m, "SecureSolveResult",
                                "trajectory, summary and final ADMM state.")
      .def_readonly("trajectory", &SecureSolveResult::trajectory,
                    "The result, (agents, T + 1, dimension).")
      .def_readonly("summary", &SecureSolveResult::summary,
                    "SecureSolveSummary.")
      .def_readonly("state", &SecureSolveResult::state,
                    "SolverState of the last solve.");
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
      .def_readwrite("agents", &GeneratorOptions::agents, "Number of agents.")
      .def_readwrite("steps", &GeneratorOptions::steps, "Horizon T.")
      .def_readwrite("seed", &GeneratorOptions::seed,
                     "Same seed, same scenario.")
      .def_readwrite("area_per_agent", &GeneratorOptions::area_per_agent,
                     "m^2; the square map grows with agents.")
      .def_readwrite("grid_spacing", &GeneratorOptions::grid_spacing,
                     "Map location spacing (m).")
      .def_readwrite("sigma", &GeneratorOptions::sigma, "Sensor width.")
      .def_readwrite("sensor_range", &GeneratorOptions::sensor_range,
                     "Sensor range (m).")
      .def_readwrite(
          "speed_slack", &GeneratorOptions::speed_slack,
          "Travel bound over the longest start-goal distance per step.")
      .def_readwrite("zones", &GeneratorOptions::zones, "Add zones.")
      .def_readwrite("meetings", &GeneratorOptions::meetings, "Add meetings.")
      .def_readwrite("waypoints", &GeneratorOptions::waypoints,
                     "Add waypoints.")
      .def_readwrite("map", &GeneratorOptions::map,
                     "Add the information objective.")
      .def_readwrite("meeting_distance", &GeneratorOptions::meeting_distance,
                     "m")
      .def_readwrite("waypoint_radius", &GeneratorOptions::waypoint_radius, "m")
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
      .def_readonly("num_zones", &GeneratedScenario::num_zones,
                    "Zones generated.")
      .def_readonly("num_meetings", &GeneratedScenario::num_meetings,
                    "Meetings generated.")
      .def_readonly("num_waypoints", &GeneratedScenario::num_waypoints,
                    "Waypoints generated.");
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
      .def_readwrite("title", &RenderOptions::title,
                     "Shown above the plot ("
                     " = none).")
      .def_readwrite("dt", &RenderOptions::dt,
                     "Seconds per step, for meeting labels.")
      .def_readwrite("animate", &RenderOptions::animate,
                     "Animate the agents (SMIL).")
      .def_readwrite("seconds_per_step", &RenderOptions::seconds_per_step,
                     "Animation speed.")
      .def_readwrite("plot_size", &RenderOptions::plot_size,
                     "Pixels of the longer side of the plot.")
      .def_readwrite("protected_zones", &RenderOptions::protected_zones,
                     "Zone names drawn as protected.")
      .def_readwrite("audit", &RenderOptions::audit,
                     "AuditReport whose breaching gaps are drawn, or None.");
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
