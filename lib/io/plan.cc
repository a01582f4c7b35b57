// Plans from solves, and plans as starts of new solves.
#include "vigil/plan.h"

#include <algorithm>
#include <cmath>

namespace vigil {
namespace {

[[noreturn]] void Reject(const std::string& source, const std::string& what) {
  throw PlanError(PlanError::Kind::kBadData, source + ": " + what);
}

// Position of agent `a` at fractional step s (0..T of the plan), linear
// between the plan's steps.
void Interpolate(const Trajectory& q, int a, double s, double* out) {
  const int j = std::clamp(static_cast<int>(std::floor(s)), 0, q.horizon() - 1);
  const double w = std::clamp(s - j, 0.0, 1.0);
  for (int k = 0; k < q.dimension(); ++k) {
    out[k] = (1.0 - w) * q.at(a, j)[k] + w * q.at(a, j + 1)[k];
  }
}

}  // namespace

Plan MakePlan(const std::string& scenario_name, double dt,
              const Problem& problem, const Trajectory& q,
              const SolverSummary* summary, const SolverState* state) {
  Plan plan;
  plan.scenario = scenario_name;
  plan.horizon = problem.horizon();
  plan.dimension = problem.dimension();
  plan.dt = dt;
  for (const Agent& agent : problem.agents()) {
    plan.agent_names.push_back(agent.name);
  }
  plan.trajectory = q;
  plan.violations = Verify(problem, q);
  if (const InformationObjective* info = problem.information()) {
    plan.information = info->Statistics(q);
  }
  if (summary != nullptr) {
    plan.status = ToString(summary->status);
    plan.message = summary->message;
    plan.iterations = summary->iterations;
    plan.objective = summary->final_objective;
    plan.infeasible = summary->infeasible_constraints;
    plan.timing = {{"total", summary->total_seconds},
                   {"objective", summary->objective_seconds},
                   {"jacobian", summary->jacobian_seconds},
                   {"factorization", summary->factorization_seconds},
                   {"projection", summary->projection_seconds},
                   {"analysis", summary->analysis_seconds}};
  } else {
    double objective = 0.0;
    for (int t = 0; t < problem.num_objective_terms(); ++t) {
      objective += problem.objective_term(t).Evaluate(q, nullptr);
    }
    plan.objective = objective;
  }
  if (state != nullptr) plan.state = *state;
  return plan;
}

Trajectory PlanTrajectoryFor(const Plan& plan, const Problem& problem,
                             bool allow_resample, const std::string& source) {
  if (plan.dimension != problem.dimension()) {
    Reject(source, "dimension " + std::to_string(plan.dimension) +
                       " does not match the scenario's " +
                       std::to_string(problem.dimension()));
  }
  if (plan.horizon != problem.horizon() && !allow_resample) {
    Reject(source, "horizon " + std::to_string(plan.horizon) +
                       " does not match the scenario's " +
                       std::to_string(problem.horizon()));
  }
  if (static_cast<int>(plan.agent_names.size()) != problem.num_agents()) {
    Reject(source, "agents: " + std::to_string(plan.agent_names.size()) +
                       " agents, the scenario has " +
                       std::to_string(problem.num_agents()));
  }
  Trajectory q = problem.NewTrajectory();
  const double scale = static_cast<double>(plan.horizon) /
                       static_cast<double>(problem.horizon());
  for (int a = 0; a < problem.num_agents(); ++a) {
    const auto found = std::find(plan.agent_names.begin(),
                                 plan.agent_names.end(), problem.agent(a).name);
    if (found == plan.agent_names.end()) {
      Reject(source, "agents: no agent named '" + problem.agent(a).name + "'");
    }
    const int from = static_cast<int>(found - plan.agent_names.begin());
    for (int j = 0; j <= problem.horizon(); ++j) {
      Interpolate(plan.trajectory, from, j * scale, q.at(a, j));
    }
  }
  return q;
}

}  // namespace vigil
