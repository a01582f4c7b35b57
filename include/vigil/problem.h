// The planning problem: agents, horizon, constraints and objective terms.
#ifndef VIGIL_PROBLEM_H_
#define VIGIL_PROBLEM_H_

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "vigil/constraint.h"
#include "vigil/constraints.h"
#include "vigil/objective.h"
#include "vigil/trajectory.h"

namespace vigil {

// Thrown for invalid problem data; the message says what and where.
class ProblemError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct Agent {
  std::string name;
  // Fixed position at step 0.
  Eigen::VectorXd start;
  // Fixed position at step T; unset = free end position.
  std::optional<Eigen::VectorXd> goal;
  // Travel bound per step; unset = the problem's.
  std::optional<double> max_step;
};

// n agents in dimension 2 or 3 at steps 0..T.  Starts (and goals, when
// given) are fixed; every other position is an optimisation variable.
//
// Add every agent before adding constraints that span agents (zones,
// bounds, separation, waypoints for "any agent"): they are built for the
// agents present when they are added.  Each agent gets its travel-bound
// constraint, named "travel/<agent name>", when it is added.
class Problem {
 public:
  Problem(int dimension, int horizon, double max_step);
  Problem(Problem&&) noexcept;
  Problem& operator=(Problem&&) noexcept;
  ~Problem();

  int dimension() const { return dimension_; }
  int horizon() const { return horizon_; }
  double default_max_step() const { return max_step_; }

  // Returns the agent's index.  Throws ProblemError on a duplicate name,
  // wrong dimension, non-finite data, or after multi-agent constraints.
  int AddAgent(const Agent& agent);
  int num_agents() const { return static_cast<int>(agents_.size()); }
  const Agent& agent(int i) const { return agents_[i]; }
  const std::vector<Agent>& agents() const { return agents_; }
  // -1 when absent.  Constant time (hashed names).
  int FindAgent(const std::string& name) const;
  double max_step(int agent) const;
  bool IsFixed(int agent, int step) const;

  // Optimisation variables: the free positions, agent-major then step, each
  // `dimension` doubles.  VariableIndex returns the first coordinate's index,
  // or -1 for a fixed position.
  int num_variables() const { return num_variables_; }
  int VariableIndex(int agent, int step) const;

  // Constraints.  All names must be unique; Add* throw ProblemError on bad
  // data: "<kind> '<name>': <field> = <value>: <rule>", with the rule from
  // the kind's spec (vigil/constraint_spec.h) or, for an unknown agent, a
  // window beyond T or a wrong dimension, from the problem.
  Constraint& AddConstraint(std::unique_ptr<Constraint> constraint);
  ZoneConstraint& AddZone(const std::string& name, const ConvexZone& zone,
                          ZoneOptions options = {});
  // agent = -1: any agent may visit.
  WaypointConstraint& AddWaypoint(const std::string& name,
                                  const Eigen::VectorXd& point, double radius,
                                  StepWindow window, int agent = -1);
  MeetingConstraint& AddMeeting(const std::string& name, int agent_a,
                                int agent_b, StepWindow window,
                                double distance);
  BoundsConstraint& AddBounds(const std::string& name,
                              const Eigen::VectorXd& min,
                              const Eigen::VectorXd& max);
  SeparationConstraint& AddSeparation(const std::string& name, double distance);
  int num_constraints() const { return static_cast<int>(constraints_.size()); }
  const Constraint& constraint(int i) const { return *constraints_[i]; }
  Constraint& mutable_constraint(int i) { return *constraints_[i]; }
  // Null when absent.  Constant time (hashed names).
  const Constraint* FindConstraint(const std::string& name) const;

  // Objective terms (costs, summed and minimised).
  ObjectiveTerm& AddObjectiveTerm(std::unique_ptr<ObjectiveTerm> term);
  int num_objective_terms() const {
    return static_cast<int>(objective_terms_.size());
  }
  const ObjectiveTerm& objective_term(int i) const {
    return *objective_terms_[i];
  }
  // The first InformationObjective among the terms, or null.
  const class InformationObjective* information() const;

  // A trajectory of this problem's shape.
  Trajectory NewTrajectory() const;
  // Straight lines at uniform speed from start to goal (agents without a
  // goal stay at their start): the paper's initialisation.
  Trajectory StraightLine() const;
  // Overwrites the fixed positions (starts, goals) of q.  Throws
  // ProblemError if q has another shape.
  void ApplyFixedPositions(Trajectory* q) const;

 private:
  friend class Solver;
  // Shallow: both problems share every constraint and objective term.
  Problem(const Problem&) = default;
  // The copy a solver works on: agents, objective terms and the constraints
  // whose terms never change are shared with this problem, the others are
  // copies (Constraint::Clone) to which the solves append their terms, so
  // that solving leaves this problem as it is.  With `earlier` (such a copy
  // made before constraints were appended to this problem), the copy keeps
  // earlier's constraints, with the terms solves appended to them.
  Problem CopyForSolving(const Problem* earlier = nullptr) const;

  void CheckName(const std::string& name) const;
  // Throws unless the window ends by the horizon (its order is the spec's
  // rule).
  void CheckWindow(const std::string& what, StepWindow window) const;
  // Throws unless `field` p has the problem's dimension.
  void CheckDimension(const std::string& what, const char* field,
                      const Eigen::VectorXd& p) const;
  void RebuildVariables();
  // Appends a constraint whose name CheckName accepted.
  template <class T>
  T& Append(std::unique_ptr<T> constraint);

  int dimension_, horizon_;
  double max_step_;
  std::vector<Agent> agents_;
  // Shared with the solvers' copies (CopyForSolving).
  std::vector<std::shared_ptr<Constraint>> constraints_;
  std::vector<std::shared_ptr<ObjectiveTerm>> objective_terms_;
  std::vector<int> variable_index_;  // per (agent, step)
  std::unordered_map<std::string, int> agent_index_, constraint_index_;
  int num_variables_ = 0;
  bool has_multi_agent_constraint_ = false;
};

}  // namespace vigil

#endif  // VIGIL_PROBLEM_H_
