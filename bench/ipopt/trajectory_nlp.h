// A vigil::Problem as a smooth nonlinear program for IPOPT (Ipopt::TNLP),
// for the peer benchmark.  See README.md beside this file.
//
//   variables    the free positions, in Problem::VariableIndex order
//   objective    the sum of the problem's objective terms (value + gradient)
//   rows         smooth forms that imply each constraint (README.md):
//                travel   |q_j - q_{j-1}|^2 <= v^2
//                meeting  |q_{a,s} - q_{b,s}|^2 <= d^2 at one step s
//                waypoint |q_{a,s} - w|^2 <= r^2 at one agent and step
//                         (distance or radius 0: linear equalities)
//                zone     per unit (segment or position) either both ends
//                         outside one face, n . p >= b, or, for units far
//                         from the zone, both ends outside a ball round it
//                separation per pair and segment either both relative
//                         positions outside one face, n . d >= s, or, for
//                         pairs far apart, |d|^2 >= s^2 + ((v_a + v_b)/2)^2
//   bounds       keep-in boxes (BoundsConstraint) as variable bounds
//
// The pinned steps, faces and forms are chosen on a guide trajectory.  The
// Hessian is left to IPOPT's limited-memory quasi-Newton update.  Other
// constraint types have no smooth form here and are refused.
#ifndef VIGIL_BENCH_IPOPT_TRAJECTORY_NLP_H_
#define VIGIL_BENCH_IPOPT_TRAJECTORY_NLP_H_

#include <IpTNLP.hpp>
#include <array>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "stopwatch.h"
#include "vigil/constraints.h"
#include "vigil/problem.h"
#include "vigil/trajectory.h"

namespace vigil::bench {

// One accepted IPOPT iterate (regular mode; restoration steps are skipped).
struct IpoptIterate {
  int iteration = 0;
  Elapsed time;            // since StartClock(), callbacks excluded
  double objective = 0.0;  // unscaled objective
  double violation = 0.0;  // worst violation of this formulation, metres
};

// The sum of the problem's objective terms at q (Vigil's objective).
double Cost(const Problem& problem, const Trajectory& q);

class TrajectoryNlp : public Ipopt::TNLP {
 public:
  // `start` gives the initial free positions (its fixed ones are replaced
  // by the problem's).  An iterate "matches" once its objective is <=
  // match_objective and its violation <= match_violation (metres).  Each
  // meeting and waypoint is pinned to the middle step of its window (a
  // waypoint for any agent: the agent closest to it there in `start`) or,
  // when `guide` is given, to the step (and agent) of the window where the
  // guide is closest (earliest on ties).  Zone faces and separation forms
  // are chosen on the guide, else on the start.  Throws
  // std::invalid_argument for a constraint type without a smooth form.
  TrajectoryNlp(const Problem& problem, const Trajectory& start,
                double match_objective, double match_violation,
                const Trajectory* guide = nullptr);

  // Starts the clock of IpoptIterate::time; call right before
  // IpoptApplication::OptimizeTNLP.
  void StartClock();

  // Smallest radius r over the quadratic rows: a violation delta of
  // |p - p'|^2 <= r^2 is about delta / (2 r) metres, which sets
  // constr_viol_tol (linear rows are in metres).
  double smallest_radius() const { return smallest_radius_; }
  int num_rows() const { return static_cast<int>(rows_.size()); }

  const std::vector<IpoptIterate>& history() const { return history_; }
  // The first matching iterate; unset if none matched.
  const std::optional<IpoptIterate>& first_match() const {
    return first_match_;
  }
  // The iterate of lowest objective among those with violation <=
  // match_violation, and its record; unset if none.
  const std::optional<IpoptIterate>& best_feasible() const {
    return best_feasible_;
  }
  const Trajectory& best_feasible_point() const { return best_point_; }
  // Set by finalize_solution.
  const Trajectory& solution() const { return solution_; }
  Ipopt::SolverReturn status() const { return status_; }
  double final_objective() const { return final_objective_; }
  // Worst violation of this formulation at q, metres (>= the verifier's,
  // since a meeting pinned to one step implies the window's meeting).
  double Violation(const Trajectory& q) const;

  // Ipopt::TNLP.
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                       Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x,
                          bool init_z, Ipopt::Number* z_L, Ipopt::Number* z_U,
                          Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                  Ipopt::Index m, Ipopt::Index nele_jac, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n,
                         const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value,
                         const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter,
                             Ipopt::Number obj_value, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm,
                             Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  // lower <= g <= upper on the difference d = q[a] - q[b] (or q[a] -
  // anchor when b is an anchor): g = |d|^2 when quadratic, else normal . d.
  // a, b are offsets into Trajectory::data(), anchors into anchors_.
  struct Row {
    size_t a = 0, b = 0;
    int var_a = -1, var_b = -1;  // first variable index, -1 when fixed
    bool b_is_anchor = false;
    bool quadratic = true;
    double lower = 0.0, upper = 0.0;
    std::array<double, 3> normal{};
  };
  // A row's ends: (agent, step) pairs, or an anchored point.
  struct End {
    int agent, step;
  };

  void AddRow(End a, End b, Row row);
  void AddAnchoredRow(End a, const double* point, Row row);
  void AddWithin(End a, End b, const double* point, double radius);
  void BuildRows(const Trajectory& guide, bool pin_closest);
  void AddZoneRows(const ZoneConstraint& zone, const Trajectory& guide);
  void AddFaceRows(const ConvexZone& zone, int face, int agent,
                   const std::vector<int>& steps);
  void AddSeparationRows(const SeparationConstraint& separation,
                         const Trajectory& guide);
  void AddWaypointRows(const WaypointConstraint& waypoint,
                       const Trajectory& guide, bool pin_closest);
  bool FaceReachable(const Eigen::VectorXd& n, double b) const;
  void Difference(const Row& row, const double* data, double* d) const;
  double RowValue(const Row& row, const double* data) const;
  double RowViolation(const Row& row, const double* data) const;
  void BuildVariableBounds();
  // Scatters x into q_ and, when x differs from the cached point, evaluates
  // the objective and its gradient there.
  void Update(const Ipopt::Number* x, bool new_x);
  void Scatter(const Ipopt::Number* x, Trajectory* q) const;
  void RecordIterate(int iteration, Elapsed time,
                     const Ipopt::IpoptData& ip_data,
                     Ipopt::IpoptCalculatedQuantities* ip_cq);
  // Throws std::logic_error unless iterate_ has IPOPT's objective value.
  void CheckIterate(double objective) const;

  const Problem* problem_;
  int dimension_;
  std::vector<size_t> offsets_;  // variable -> index into Trajectory::data()
  std::vector<double> x_lower_, x_upper_;
  std::vector<Row> rows_;
  std::vector<double> anchors_;  // fixed points of anchored rows
  // Position rows already added: (constraint, agent(s), step, form).
  std::set<std::tuple<int, int, int, int>> position_rows_;
  int current_constraint_ = 0;
  double smallest_radius_;
  int num_jacobian_entries_ = 0;

  Trajectory q_;                  // current point, fixed positions set
  Trajectory iterate_;            // scratch for the callback
  std::vector<double> gradient_;  // full-trajectory gradient at q_
  double objective_ = 0.0;
  bool cached_ = false;

  double match_objective_, match_violation_;
  Stopwatch clock_;
  Elapsed callback_time_;  // excluded from the reported times
  std::vector<IpoptIterate> history_;
  std::optional<IpoptIterate> first_match_;
  std::optional<IpoptIterate> best_feasible_;
  Trajectory best_point_;

  Trajectory solution_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  double final_objective_ = 0.0;
};

}  // namespace vigil::bench

#endif  // VIGIL_BENCH_IPOPT_TRAJECTORY_NLP_H_
