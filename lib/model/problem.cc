#include "vigil/problem.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "vigil/information_objective.h"

namespace vigil {
namespace {

// Throws "<what>: <rule>" when a spec's Validate() found a broken rule.
void RequireValid(const std::string& what, const std::string& rule) {
  if (!rule.empty()) throw ProblemError(what + ": " + rule);
}

std::string Describe(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out << "[";
  for (int i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << "]";
  return out.str();
}

// Whether agents x (horizon + 1) x dimension coordinates fit the int
// indices of variables, rows and trajectories.
bool FitsIndex(std::int64_t agents, std::int64_t horizon,
               std::int64_t dimension) {
  return agents * (horizon + 1) * dimension <= std::numeric_limits<int>::max();
}

}  // namespace

Problem::Problem(int dimension, int horizon, double max_step)
    : dimension_(dimension), horizon_(horizon), max_step_(max_step) {
  if (dimension != 2 && dimension != 3) {
    throw ProblemError("dimension = " + std::to_string(dimension) +
                       ": must be 2 or 3");
  }
  if (horizon < 1) {
    throw ProblemError("horizon = " + std::to_string(horizon) +
                       ": must be at least 1");
  }
  if (!FitsIndex(1, horizon, dimension)) {
    throw ProblemError("horizon = " + std::to_string(horizon) +
                       ": one agent's coordinates would exceed 2^31 - 1");
  }
  if (!(std::isfinite(max_step) && max_step > 0.0)) {
    throw ProblemError("max_step: must be a finite number > 0");
  }
}

Problem::Problem(Problem&&) noexcept = default;
Problem& Problem::operator=(Problem&&) noexcept = default;
Problem::~Problem() = default;

void Problem::CheckName(const std::string& name) const {
  if (name.empty()) throw ProblemError("constraint name must not be empty");
  if (FindConstraint(name) != nullptr) {
    throw ProblemError("constraint name '" + name + "' is used twice");
  }
}

void Problem::CheckWindow(const std::string& what, StepWindow window) const {
  if (window.last > horizon_) {
    throw ProblemError(what + ": window = [" + std::to_string(window.first) +
                       ", " + std::to_string(window.last) +
                       "]: must end by the horizon " +
                       std::to_string(horizon_));
  }
}

void Problem::CheckDimension(const std::string& what, const char* field,
                             const Eigen::VectorXd& p) const {
  if (p.size() != dimension_) {
    throw ProblemError(what + ": " + field + " = " + Describe(p) +
                       ": expected " + std::to_string(dimension_) +
                       " coordinates");
  }
}

template <class T>
T& Problem::Append(std::unique_ptr<T> constraint) {
  T& ref = *constraint;
  constraint_index_.emplace(ref.name(), num_constraints());
  constraints_.push_back(std::move(constraint));
  return ref;
}

int Problem::AddAgent(const Agent& agent) {
  const std::string what = "agent '" + agent.name + "'";
  if (agent.name.empty()) throw ProblemError("agent name must not be empty");
  if (FindAgent(agent.name) >= 0) {
    throw ProblemError(what + " is defined twice");
  }
  if (has_multi_agent_constraint_) {
    throw ProblemError(what +
                       ": add every agent before zones, bounds, separation "
                       "and any-agent waypoints");
  }
  CheckDimension(what, "start", agent.start);
  if (!agent.start.allFinite()) {
    throw ProblemError(what + ": start = " + Describe(agent.start) +
                       ": must be finite");
  }
  if (agent.goal) {
    CheckDimension(what, "goal", *agent.goal);
    if (!agent.goal->allFinite()) {
      throw ProblemError(what + ": goal = " + Describe(*agent.goal) +
                         ": must be finite");
    }
  }
  if (agent.max_step) {
    RequireValid(what,
                 TravelBoundSpec{num_agents(), *agent.max_step}.Validate());
  }
  if (!FitsIndex(num_agents() + 1, horizon_, dimension_)) {
    throw ProblemError(what + ": " + std::to_string(num_agents() + 1) +
                       " agents x " + std::to_string(horizon_ + 1) +
                       " steps have more than 2^31 - 1 coordinates");
  }
  // Checked before anything changes, so that a throw leaves no agent
  // without its travel bound.
  const std::string travel_name = "travel/" + agent.name;
  CheckName(travel_name);
  const int index = num_agents();
  agents_.push_back(agent);
  agent_index_.emplace(agent.name, index);
  RebuildVariables();
  Append(std::make_unique<TravelBoundConstraint>(travel_name, dimension_, index,
                                                 horizon_, max_step(index)));
  return index;
}

int Problem::FindAgent(const std::string& name) const {
  const auto it = agent_index_.find(name);
  return it == agent_index_.end() ? -1 : it->second;
}

double Problem::max_step(int agent) const {
  return agents_[agent].max_step.value_or(max_step_);
}

bool Problem::IsFixed(int agent, int step) const {
  return step == 0 || (step == horizon_ && agents_[agent].goal.has_value());
}

// Indexes the agents added since the last call.  The layout is agent-major
// and an agent's fixed steps depend on it alone, so earlier agents keep their
// indices: adding n agents costs O(n T), not O(n^2 T).
void Problem::RebuildVariables() {
  const size_t steps = static_cast<size_t>(horizon_) + 1;
  const int first = static_cast<int>(variable_index_.size() / steps);
  variable_index_.resize(static_cast<size_t>(num_agents()) * steps, -1);
  for (int a = first; a < num_agents(); ++a) {
    for (int j = 0; j <= horizon_; ++j) {
      if (IsFixed(a, j)) continue;
      variable_index_[static_cast<size_t>(a) * steps + j] = num_variables_;
      num_variables_ += dimension_;
    }
  }
}

int Problem::VariableIndex(int agent, int step) const {
  return variable_index_[static_cast<size_t>(agent) * (horizon_ + 1) + step];
}

Constraint& Problem::AddConstraint(std::unique_ptr<Constraint> constraint) {
  if (!constraint) throw ProblemError("AddConstraint: null constraint");
  CheckName(constraint->name());
  if (constraint->dimension() != dimension_) {
    throw ProblemError("constraint '" + constraint->name() + "': dimension " +
                       std::to_string(constraint->dimension()) +
                       " does not match the problem's " +
                       std::to_string(dimension_));
  }
  for (int t = 0; t < constraint->num_terms(); ++t) {
    for (const PositionRef& p : constraint->term_stencil(t)) {
      if (p.agent < 0 || p.agent >= num_agents() || p.step < 0 ||
          p.step > horizon_) {
        throw ProblemError("constraint '" + constraint->name() + "': term " +
                           std::to_string(t) +
                           " reads a position outside the problem");
      }
    }
  }
  return Append(std::move(constraint));
}

Problem Problem::CopyForSolving(const Problem* earlier) const {
  Problem copy(*this);
  for (int c = 0; c < num_constraints(); ++c) {
    std::shared_ptr<Constraint>& constraint = copy.constraints_[c];
    if (earlier != nullptr && c < earlier->num_constraints()) {
      constraint = earlier->constraints_[c];
    } else if (std::unique_ptr<Constraint> own = constraint->Clone()) {
      constraint = std::move(own);
    }
  }
  return copy;
}

ZoneConstraint& Problem::AddZone(const std::string& name,
                                 const ConvexZone& zone, ZoneOptions options) {
  const std::string what = "zone '" + name + "'";
  CheckName(name);
  if (zone.dimension() != dimension_) {
    throw ProblemError(
        what + ": dimension " + std::to_string(zone.dimension()) +
        " does not match the problem's " + std::to_string(dimension_));
  }
  RequireValid(what, ZoneSpec{zone, options}.Validate());
  has_multi_agent_constraint_ = true;
  auto c = std::make_unique<ZoneConstraint>(name, zone, num_agents(), horizon_,
                                            options);
  return Append(std::move(c));
}

WaypointConstraint& Problem::AddWaypoint(const std::string& name,
                                         const Eigen::VectorXd& point,
                                         double radius, StepWindow window,
                                         int agent) {
  const std::string what = "waypoint '" + name + "'";
  CheckName(name);
  std::vector<int> agents;
  if (agent < 0) {
    for (int a = 0; a < num_agents(); ++a) agents.push_back(a);
  } else if (agent < num_agents()) {
    agents.push_back(agent);
  } else {
    throw ProblemError(what + ": agent = " + std::to_string(agent) +
                       ": unknown agent index");
  }
  RequireValid(what, WaypointSpec{point, radius, window, agents}.Validate());
  CheckDimension(what, "point", point);
  CheckWindow(what, window);
  if (agent < 0) has_multi_agent_constraint_ = true;
  auto c = std::make_unique<WaypointConstraint>(name, point, radius, window,
                                                std::move(agents));
  return Append(std::move(c));
}

MeetingConstraint& Problem::AddMeeting(const std::string& name, int agent_a,
                                       int agent_b, StepWindow window,
                                       double distance) {
  const std::string what = "meeting '" + name + "'";
  CheckName(name);
  RequireValid(what,
               MeetingSpec{{agent_a, agent_b}, window, distance}.Validate());
  for (const int a : {agent_a, agent_b}) {
    if (a >= num_agents()) {
      throw ProblemError(what + ": agents = [" + std::to_string(agent_a) +
                         ", " + std::to_string(agent_b) +
                         "]: unknown agent index " + std::to_string(a));
    }
  }
  CheckWindow(what, window);
  auto c = std::make_unique<MeetingConstraint>(name, dimension_, agent_a,
                                               agent_b, window, distance);
  return Append(std::move(c));
}

BoundsConstraint& Problem::AddBounds(const std::string& name,
                                     const Eigen::VectorXd& min,
                                     const Eigen::VectorXd& max) {
  const std::string what = "bounds '" + name + "'";
  CheckName(name);
  RequireValid(what, BoundsSpec{min, max}.Validate());
  CheckDimension(what, "min", min);
  has_multi_agent_constraint_ = true;
  auto c = std::make_unique<BoundsConstraint>(name, min, max, num_agents(),
                                              horizon_);
  return Append(std::move(c));
}

SeparationConstraint& Problem::AddSeparation(const std::string& name,
                                             double distance) {
  CheckName(name);
  RequireValid("separation '" + name + "'",
               SeparationSpec{distance}.Validate());
  has_multi_agent_constraint_ = true;
  std::vector<double> steps;
  for (int a = 0; a < num_agents(); ++a) steps.push_back(max_step(a));
  auto c = std::make_unique<SeparationConstraint>(
      name, dimension_, distance, num_agents(), horizon_, std::move(steps));
  return Append(std::move(c));
}

const Constraint* Problem::FindConstraint(const std::string& name) const {
  const auto it = constraint_index_.find(name);
  return it == constraint_index_.end() ? nullptr
                                       : constraints_[it->second].get();
}

ObjectiveTerm& Problem::AddObjectiveTerm(std::unique_ptr<ObjectiveTerm> term) {
  if (!term) throw ProblemError("AddObjectiveTerm: null term");
  objective_terms_.push_back(std::move(term));
  return *objective_terms_.back();
}

const InformationObjective* Problem::information() const {
  for (const auto& term : objective_terms_) {
    if (auto* info = dynamic_cast<const InformationObjective*>(term.get())) {
      return info;
    }
  }
  return nullptr;
}

Trajectory Problem::NewTrajectory() const {
  return Trajectory(num_agents(), horizon_, dimension_);
}

Trajectory Problem::StraightLine() const {
  Trajectory q = NewTrajectory();
  for (int a = 0; a < num_agents(); ++a) {
    const Eigen::VectorXd& start = agents_[a].start;
    const Eigen::VectorXd goal = agents_[a].goal.value_or(start);
    for (int j = 0; j <= horizon_; ++j) {
      const double s = static_cast<double>(j) / horizon_;
      q.position(a, j) = (1.0 - s) * start + s * goal;
    }
  }
  return q;
}

void Problem::ApplyFixedPositions(Trajectory* q) const {
  if (q->num_agents() != num_agents() || q->horizon() != horizon_ ||
      q->dimension() != dimension_) {
    throw ProblemError("trajectory shape does not match the problem");
  }
  for (int a = 0; a < num_agents(); ++a) {
    q->position(a, 0) = agents_[a].start;
    if (agents_[a].goal) q->position(a, horizon_) = *agents_[a].goal;
  }
}

}  // namespace vigil
