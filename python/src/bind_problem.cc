// Problem, Agent, constraints (read-only views) and the information
// objective.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <utility>
#include <variant>

#include "bindings.h"
#include "python_objective.h"
#include "trajectory_array.h"
#include "vigil/information_objective.h"
#include "vigil/problem.h"

namespace vigil::python {
namespace {

using AgentRef = std::variant<int, std::string>;  // index or name

int AgentIndex(const Problem& problem, const AgentRef& agent) {
  if (const int* index = std::get_if<int>(&agent)) return *index;
  const std::string& name = std::get<std::string>(agent);
  const int index = problem.FindAgent(name);
  if (index < 0) throw py::value_error("unknown agent '" + name + "'");
  return index;
}

StepWindow Window(const std::pair<int, int>& steps) {
  return StepWindow{steps.first, steps.second};
}

const InformationObjective& Information(const Problem& problem) {
  const InformationObjective* information = problem.information();
  if (information == nullptr) {
    throw py::value_error("the problem has no information objective");
  }
  return *information;
}

void BindInformationOptions(py::module_& m) {
  py::enum_<Fusion>(m, "Fusion", "How the agents' measurements are fused.")
      .value("JOINT", Fusion::kJoint, "one filter; all agents at each step")
      .value("PER_AGENT", Fusion::kPerAgent,
             "one filter per agent; final maps summed");

  py::class_<MapGrid>(m, "MapGrid",
                      "Regular grid of map locations min + k * spacing.")
      .def(py::init(
               [](Eigen::VectorXd min, Eigen::VectorXd max, double spacing) {
                 return MapGrid{std::move(min), std::move(max), spacing};
               }),
           py::arg("min"), py::arg("max"), py::arg("spacing") = 1.0)
      .def_readwrite("min", &MapGrid::min, "Lower corner (inclusive).")
      .def_readwrite("max", &MapGrid::max, "Upper corner (inclusive).")
      .def_readwrite("spacing", &MapGrid::spacing, "Grid spacing (m).");

  py::class_<InformationOptions>(
      m, "InformationOptions",
      "Options of the minimum-uncertainty mapping objective (docs/"
      "objective.md). Set exactly one of `locations` and `grid`.")
      .def(py::init(&FromKeywords<InformationOptions>),
           "Keyword arguments set the fields of the same names, then the "
           "options are validated (ValueError).")
      .def_readwrite("locations", &InformationOptions::locations,
                     "Explicit map locations, (k, dimension).")
      .def_readwrite("grid", &InformationOptions::grid, "A MapGrid, or None.")
      .def_readwrite("sigma", &InformationOptions::sigma, "RBF width.")
      .def_readwrite("gain", &InformationOptions::gain, "Sensor gain K.")
      .def_readwrite("process_noise", &InformationOptions::process_noise,
                     "Random-walk variance q per step.")
      .def_readwrite("fusion", &InformationOptions::fusion,
                     "Fusion.JOINT or Fusion.PER_AGENT.")
      .def_readwrite("softmin_temperature",
                     &InformationOptions::softmin_temperature, "beta.")
      .def_readwrite("sensor_range", &InformationOptions::sensor_range,
                     "Range-limited sensor (m), or None for the exact model.")
      .def_readwrite("measure_start", &InformationOptions::measure_start,
                     "Step 0 measures.")
      .def_readwrite("measure_goal", &InformationOptions::measure_goal,
                     "Step T measures.")
      .def_readwrite("weight", &InformationOptions::weight,
                     "cost = -weight * softmin(Y_T)")
      .def(
          "validate",
          [](const InformationOptions& options) {
            RaiseIfInvalid(options.Validate());
          },
          "Raises ValueError naming the invalid field.");

  py::class_<InformationStatistics>(m, "InformationStatistics",
                                    "Final information over the map.")
      .def_readonly("min", &InformationStatistics::min,
                    "Smallest final information.")
      .def_readonly("max", &InformationStatistics::max,
                    "Largest final information.")
      .def_readonly("mean", &InformationStatistics::mean,
                    "Mean final information.")
      .def_readonly("softmin", &InformationStatistics::softmin,
                    "-(1/beta) log sum exp(-beta Y_T)");
}

void BindConstraintView(py::module_& m) {
  py::class_<Constraint>(m, "Constraint",
                         "A constraint of a problem (read-only view).")
      .def_property_readonly("name", &Constraint::name, "Unique name.")
      .def_property_readonly("type", &Constraint::type,
                             "'travel', 'zone', 'waypoint', 'meeting', "
                             "'bounds', 'separation', ...")
      .def_property_readonly("num_terms", &Constraint::num_terms,
                             "Terms (stencil instances).")
      .def_property_readonly("num_rows", &Constraint::num_rows, "Rows of D.")
      .def("__repr__", [](const Constraint& c) {
        return "<vigil.Constraint " + c.name() + " (" + c.type() + ")>";
      });
}

void BindAgent(py::module_& m) {
  py::class_<Agent>(m, "Agent", "An agent: fixed start, optional goal.")
      .def(py::init([](std::string name, Eigen::VectorXd start,
                       std::optional<Eigen::VectorXd> goal,
                       std::optional<double> max_step) {
             return Agent{std::move(name), std::move(start), std::move(goal),
                          max_step};
           }),
           py::arg("name"), py::arg("start"), py::arg("goal") = py::none(),
           py::arg("max_step") = py::none())
      .def_readwrite("name", &Agent::name, "Unique name.")
      .def_readwrite("start", &Agent::start, "Fixed position at step 0.")
      .def_readwrite("goal", &Agent::goal, "None: free end position.")
      .def_readwrite("max_step", &Agent::max_step,
                     "None: the problem's travel bound.")
      .def("__repr__",
           [](const Agent& a) { return "<vigil.Agent " + a.name + ">"; });
}

}  // namespace

void BindProblem(py::module_& m) {
  BindInformationOptions(m);
  BindConstraintView(m);
  BindAgent(m);

  py::class_<Problem> problem_class(
      m, "Problem",
      "n agents in dimension 2 or 3 at steps 0..T, constraints and "
      "objective terms. Add every agent before the constraints that span "
      "agents (zones, bounds, separation, any-agent waypoints). Invalid data "
      "raises ValueError. Do not change a problem while it is being solved.");
  problem_class
      .def(py::init<int, int, double>(), py::arg("dimension"),
           py::arg("horizon"), py::arg("max_step"))
      .def_property_readonly("dimension", &Problem::dimension, "2 or 3")
      .def_property_readonly("horizon", &Problem::horizon, "T")
      .def_property_readonly("default_max_step", &Problem::default_max_step,
                             "Travel bound per step (m).")
      .def_property_readonly("num_agents", &Problem::num_agents, "Agents.")
      .def_property_readonly("agents", &Problem::agents, "Copies.")
      .def_property_readonly("num_variables", &Problem::num_variables,
                             "Free coordinates.")
      .def("find_agent", &Problem::FindAgent, py::arg("name"),
           "Index of the agent, -1 when absent.")
      .def("max_step", &Problem::max_step, py::arg("agent"))
      .def(
          "add_agent",
          [](Problem& p, const std::string& name, Eigen::VectorXd start,
             std::optional<Eigen::VectorXd> goal,
             std::optional<double> max_step) {
            return p.AddAgent(
                Agent{name, std::move(start), std::move(goal), max_step});
          },
          py::arg("name"), py::arg("start"), py::arg("goal") = py::none(),
          py::arg("max_step") = py::none(),
          "Adds an agent (and its travel bound 'travel/<name>'); returns its "
          "index.")
      .def(
          "add_zone",
          [](Problem& p, const std::string& name, const ConvexZone& zone,
             double margin, bool segments) {
            ZoneOptions options;
            options.margin = margin;
            options.segments = segments;
            p.AddZone(name, zone, options);
          },
          py::arg("name"), py::arg("zone"), py::arg("margin") = 0.0,
          py::arg("segments") = true,
          "Forbidden convex zone, kept `margin` away; `segments`: also the "
          "segments between positions.")
      .def(
          "add_waypoint",
          [](Problem& p, const std::string& name, const Eigen::VectorXd& point,
             double radius, std::pair<int, int> window,
             std::optional<AgentRef> agent) {
            p.AddWaypoint(name, point, radius, Window(window),
                          agent ? AgentIndex(p, *agent) : -1);
          },
          py::arg("name"), py::arg("point"), py::arg("radius"),
          py::arg("window"), py::arg("agent") = py::none(),
          "Some position (or segment) within `radius` of `point` during the "
          "steps window = (first, last); agent (index or name) or None = any.")
      .def(
          "add_meeting",
          [](Problem& p, const std::string& name, const AgentRef& a,
             const AgentRef& b, std::pair<int, int> window, double distance) {
            p.AddMeeting(name, AgentIndex(p, a), AgentIndex(p, b),
                         Window(window), distance);
          },
          py::arg("name"), py::arg("agent_a"), py::arg("agent_b"),
          py::arg("window"), py::arg("distance"),
          "The two agents within `distance` at some step of window = (first, "
          "last).")
      .def(
          "add_bounds",
          [](Problem& p, const std::string& name, const Eigen::VectorXd& min,
             const Eigen::VectorXd& max) { p.AddBounds(name, min, max); },
          py::arg("name"), py::arg("min"), py::arg("max"),
          "Every position inside the box [min, max].")
      .def(
          "add_separation",
          [](Problem& p, const std::string& name, double distance) {
            p.AddSeparation(name, distance);
          },
          py::arg("name"), py::arg("distance"),
          "Every two agents at least `distance` apart, segments included.")
      .def(
          "add_information_objective",
          [](Problem& p, InformationOptions options) {
            p.AddObjectiveTerm(
                std::make_unique<InformationObjective>(std::move(options)));
          },
          py::arg("options"), "Adds the minimum-uncertainty mapping objective.")
      .def_property_readonly(
          "constraints",
          [](const Problem& p) {
            std::vector<const Constraint*> all;
            for (int i = 0; i < p.num_constraints(); ++i) {
              all.push_back(&p.constraint(i));
            }
            return all;
          },
          py::return_value_policy::reference_internal,
          "The constraints in problem order.")
      .def_property_readonly(
          "objective_terms",
          [](const Problem& p) {
            std::vector<std::string> names;
            for (int i = 0; i < p.num_objective_terms(); ++i) {
              names.push_back(p.objective_term(i).name());
            }
            return names;
          },
          "Names of the objective terms.")
      .def(
          "straight_line",
          [](const Problem& p) { return ToArray(p.StraightLine()); },
          "Straight lines from start to goal at uniform speed, (agents, T + "
          "1, dimension).")
      .def(
          "objective",
          [](const Problem& p, py::handle q) {
            const Trajectory t = FromArray(q, p);
            double cost = 0.0;
            for (int i = 0; i < p.num_objective_terms(); ++i) {
              cost += p.objective_term(i).Evaluate(t, nullptr);
            }
            return cost;
          },
          py::arg("q"), "Sum of the objective terms' costs at q.")
      .def(
          "final_information",
          [](const Problem& p, py::handle q) {
            const InformationObjective& info = Information(p);
            const std::vector<double> y =
                info.FinalInformation(FromArray(q, p));
            const auto& locations = info.locations();
            py::array_t<double> points(
                {static_cast<py::ssize_t>(locations.size()),
                 static_cast<py::ssize_t>(info.dimension())});
            auto view = points.mutable_unchecked<2>();
            for (size_t l = 0; l < locations.size(); ++l) {
              for (int c = 0; c < info.dimension(); ++c) {
                view(l, c) = locations[l][c];
              }
            }
            return py::make_tuple(points, ToArray(y));
          },
          py::arg("q"),
          "(locations (k, dimension), information (k,)): Y_T of the "
          "information objective at every map location.")
      .def(
          "information_statistics",
          [](const Problem& p, py::handle q) {
            return Information(p).Statistics(FromArray(q, p));
          },
          py::arg("q"))
      .def("__repr__", [](const Problem& p) {
        return "<vigil.Problem " + std::to_string(p.num_agents()) +
               " agents, T = " + std::to_string(p.horizon()) + ", " +
               std::to_string(p.dimension()) + "-D, " +
               std::to_string(p.num_constraints()) + " constraints>";
      });
  BindPythonObjective(&problem_class);
}

}  // namespace vigil::python
