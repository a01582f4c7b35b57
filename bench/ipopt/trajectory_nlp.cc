#include "trajectory_nlp.h"

#include <IpDenseVector.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <IpIteratesVector.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "vigil/constraints.h"

namespace vigil::bench {
namespace {

// IPOPT's default nlp_upper_bound_inf: bounds beyond it are "no bound".
constexpr double kNoBound = 1e19;

double SquaredDistance(const double* p, const double* q, int dimension) {
  double sum = 0.0;
  for (int c = 0; c < dimension; ++c) sum += (p[c] - q[c]) * (p[c] - q[c]);
  return sum;
}

// A meeting is smooth only at a fixed step: the window's middle, or where
// the guide's agents are closest.
int MeetingStep(const MeetingConstraint& meeting, const Trajectory* guide) {
  const StepWindow w = meeting.window();
  if (guide == nullptr) return (w.first + w.last) / 2;
  int best = w.first;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int j = w.first; j <= w.last; ++j) {
    const double d =
        SquaredDistance(guide->at(meeting.agent_a(), j),
                        guide->at(meeting.agent_b(), j), guide->dimension());
    if (d < best_distance) best = j, best_distance = d;
  }
  return best;
}

}  // namespace

double Cost(const Problem& problem, const Trajectory& q) {
  double f = 0.0;
  for (int i = 0; i < problem.num_objective_terms(); ++i) {
    f += problem.objective_term(i).Evaluate(q, nullptr);
  }
  return f;
}

TrajectoryNlp::TrajectoryNlp(const Problem& problem, const Trajectory& start,
                             double match_objective, double match_violation,
                             const Trajectory* meeting_guide)
    : problem_(&problem),
      dimension_(problem.dimension()),
      offsets_(problem.num_variables()),
      smallest_radius_(std::numeric_limits<double>::infinity()),
      q_(start),
      match_objective_(match_objective),
      match_violation_(match_violation) {
  if (!q_.SameShape(problem.NewTrajectory())) {
    throw std::invalid_argument("TrajectoryNlp: start has the wrong shape");
  }
  problem.ApplyFixedPositions(&q_);
  iterate_ = q_;
  gradient_.assign(q_.data().size(), 0.0);
  for (int a = 0; a < problem.num_agents(); ++a) {
    for (int j = 0; j <= problem.horizon(); ++j) {
      const int k = problem.VariableIndex(a, j);
      for (int c = 0; k >= 0 && c < dimension_; ++c) {
        offsets_[k + c] = q_.Offset(a, j) + c;
      }
    }
  }
  if (meeting_guide != nullptr && !meeting_guide->SameShape(q_)) {
    throw std::invalid_argument("TrajectoryNlp: guide has the wrong shape");
  }
  BuildRows(meeting_guide);
  BuildVariableBounds();
}

void TrajectoryNlp::AddRow(int agent_a, int step_a, int agent_b, int step_b,
                           double radius) {
  const int var_a = problem_->VariableIndex(agent_a, step_a);
  const int var_b = problem_->VariableIndex(agent_b, step_b);
  if (var_a < 0 && var_b < 0) return;  // data, not a constraint
  rows_.push_back({q_.Offset(agent_a, step_a), q_.Offset(agent_b, step_b),
                   var_a, var_b, radius});
  smallest_radius_ = std::min(smallest_radius_, radius);
  num_jacobian_entries_ += dimension_ * ((var_a >= 0) + (var_b >= 0));
}

void TrajectoryNlp::BuildRows(const Trajectory* meeting_guide) {
  for (int i = 0; i < problem_->num_constraints(); ++i) {
    const Constraint& constraint = problem_->constraint(i);
    if (const auto* travel =
            dynamic_cast<const TravelBoundConstraint*>(&constraint)) {
      const int a = travel->agent();
      for (int j = 1; j <= problem_->horizon(); ++j) {
        AddRow(a, j - 1, a, j, travel->max_step());
      }
    } else if (const auto* meeting =
                   dynamic_cast<const MeetingConstraint*>(&constraint)) {
      const int step = MeetingStep(*meeting, meeting_guide);
      AddRow(meeting->agent_a(), step, meeting->agent_b(), step,
             meeting->distance());
    } else if (dynamic_cast<const BoundsConstraint*>(&constraint) == nullptr) {
      throw std::invalid_argument("TrajectoryNlp: no smooth form for " +
                                  constraint.type() + " constraint " +
                                  constraint.name());
    }
  }
}

void TrajectoryNlp::BuildVariableBounds() {
  std::vector<double> lower(dimension_, -kNoBound), upper(dimension_, kNoBound);
  for (int i = 0; i < problem_->num_constraints(); ++i) {
    const auto* bounds =
        dynamic_cast<const BoundsConstraint*>(&problem_->constraint(i));
    if (bounds == nullptr) continue;
    for (int c = 0; c < dimension_; ++c) {
      lower[c] = std::max(lower[c], bounds->min()[c]);
      upper[c] = std::min(upper[c], bounds->max()[c]);
    }
  }
  for (int c = 0; c < dimension_; ++c) {
    // Equal bounds would make IPOPT drop variables and renumber the rest.
    if (!(lower[c] < upper[c])) {
      throw std::invalid_argument("TrajectoryNlp: empty keep-in box");
    }
  }
  x_lower_.resize(offsets_.size());
  x_upper_.resize(offsets_.size());
  for (size_t k = 0; k < offsets_.size(); ++k) {
    x_lower_[k] = lower[k % dimension_];
    x_upper_[k] = upper[k % dimension_];
  }
}

void TrajectoryNlp::StartClock() {
  clock_.Restart();
  callback_time_ = {};
  history_.clear();
  first_match_.reset();
}

double TrajectoryNlp::Violation(const Trajectory& q) const {
  double worst = 0.0;
  const double* data = q.data().data();
  for (const Row& row : rows_) {
    const double d =
        std::sqrt(SquaredDistance(data + row.a, data + row.b, dimension_));
    worst = std::max(worst, d - row.radius);
  }
  for (size_t k = 0; k < offsets_.size(); ++k) {
    const double v = data[offsets_[k]];
    worst = std::max({worst, x_lower_[k] - v, v - x_upper_[k]});
  }
  return worst;
}

void TrajectoryNlp::Scatter(const Ipopt::Number* x, Trajectory* q) const {
  double* data = q->data().data();
  for (size_t k = 0; k < offsets_.size(); ++k) data[offsets_[k]] = x[k];
}

void TrajectoryNlp::Update(const Ipopt::Number* x, bool new_x) {
  if (new_x) {
    Scatter(x, &q_);
    cached_ = false;
  }
  if (cached_) return;
  std::fill(gradient_.begin(), gradient_.end(), 0.0);
  objective_ = 0.0;
  for (int i = 0; i < problem_->num_objective_terms(); ++i) {
    objective_ += problem_->objective_term(i).Evaluate(q_, gradient_.data());
  }
  cached_ = true;
}

bool TrajectoryNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m,
                                 Ipopt::Index& nnz_jac_g,
                                 Ipopt::Index& nnz_h_lag,
                                 IndexStyleEnum& index_style) {
  n = static_cast<Ipopt::Index>(offsets_.size());
  m = static_cast<Ipopt::Index>(rows_.size());
  nnz_jac_g = num_jacobian_entries_;
  nnz_h_lag = 0;  // limited-memory Hessian
  index_style = C_STYLE;
  return true;
}

bool TrajectoryNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l,
                                    Ipopt::Number* x_u, Ipopt::Index m,
                                    Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::copy_n(x_lower_.begin(), n, x_l);
  std::copy_n(x_upper_.begin(), n, x_u);
  for (Ipopt::Index i = 0; i < m; ++i) {
    g_l[i] = -kNoBound;
    g_u[i] = rows_[i].radius * rows_[i].radius;
  }
  return true;
}

bool TrajectoryNlp::get_starting_point(Ipopt::Index n, bool init_x,
                                       Ipopt::Number* x, bool init_z,
                                       Ipopt::Number* /*z_L*/,
                                       Ipopt::Number* /*z_U*/, Ipopt::Index,
                                       bool init_lambda,
                                       Ipopt::Number* /*lambda*/) {
  if (init_z || init_lambda) return false;  // primal start only
  for (Ipopt::Index k = 0; init_x && k < n; ++k) x[k] = q_.data()[offsets_[k]];
  return true;
}

bool TrajectoryNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                           Ipopt::Number& obj_value) {
  Update(x, new_x);
  obj_value = objective_;
  return std::isfinite(objective_);
}

bool TrajectoryNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x,
                                bool new_x, Ipopt::Number* grad_f) {
  Update(x, new_x);
  for (Ipopt::Index k = 0; k < n; ++k) grad_f[k] = gradient_[offsets_[k]];
  return true;
}

bool TrajectoryNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                           Ipopt::Index m, Ipopt::Number* g) {
  if (new_x) {
    Scatter(x, &q_);
    cached_ = false;
  }
  const double* data = q_.data().data();
  for (Ipopt::Index i = 0; i < m; ++i) {
    g[i] = SquaredDistance(data + rows_[i].a, data + rows_[i].b, dimension_);
  }
  return true;
}

bool TrajectoryNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                               Ipopt::Index m, Ipopt::Index, Ipopt::Index* iRow,
                               Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {  // structure: per row, a's then b's coordinates
    int e = 0;
    for (Ipopt::Index i = 0; i < m; ++i) {
      for (const int var : {rows_[i].var_a, rows_[i].var_b}) {
        for (int c = 0; var >= 0 && c < dimension_; ++c, ++e) {
          iRow[e] = i;
          jCol[e] = var + c;
        }
      }
    }
    return true;
  }
  if (new_x) {
    Scatter(x, &q_);
    cached_ = false;
  }
  const double* data = q_.data().data();
  int e = 0;
  for (Ipopt::Index i = 0; i < m; ++i) {
    const Row& row = rows_[i];
    for (int c = 0; row.var_a >= 0 && c < dimension_; ++c) {
      values[e++] = 2.0 * (data[row.a + c] - data[row.b + c]);
    }
    for (int c = 0; row.var_b >= 0 && c < dimension_; ++c) {
      values[e++] = -2.0 * (data[row.a + c] - data[row.b + c]);
    }
  }
  return true;
}

void TrajectoryNlp::finalize_solution(
    Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number* x,
    const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
    const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
    const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  solution_ = q_;
  Scatter(x, &solution_);
  // Recomputed: IPOPT 3.11 gave obj_value = 0 after stopping on its time
  // limit.
  final_objective_ = Cost(*problem_, solution_);
}

// Reads the current iterate from IPOPT's internal vector.  With no fixed
// variables (the box is never empty) and no x scaling (IPOPT's
// gradient-based scaling scales f and g only), it is x itself; the first
// call checks that by re-evaluating the objective.
bool TrajectoryNlp::intermediate_callback(
    Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
    Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
    Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData* ip_data,
    Ipopt::IpoptCalculatedQuantities* ip_cq) {
  const Elapsed entered = clock_.Read();
  const Elapsed now = entered - callback_time_;
  if (mode == Ipopt::RegularMode && ip_data != nullptr && ip_cq != nullptr) {
    RecordIterate(iter, now, *ip_data, ip_cq);
  }
  callback_time_ += clock_.Read() - entered;
  return true;
}

void TrajectoryNlp::RecordIterate(int iteration, Elapsed time,
                                  const Ipopt::IpoptData& ip_data,
                                  Ipopt::IpoptCalculatedQuantities* ip_cq) {
  const auto* x = dynamic_cast<const Ipopt::DenseVector*>(
      Ipopt::GetRawPtr(ip_data.curr()->x()));
  if (x == nullptr || x->Dim() != static_cast<Ipopt::Index>(offsets_.size())) {
    throw std::logic_error("TrajectoryNlp: unexpected iterate layout");
  }
  if (x->IsHomogeneous()) {
    for (const size_t offset : offsets_) iterate_.data()[offset] = x->Scalar();
  } else {
    Scatter(x->Values(), &iterate_);
  }
  IpoptIterate record;
  record.iteration = iteration;
  record.time = time;
  record.objective = ip_cq->unscaled_curr_f();
  record.violation = Violation(iterate_);
  if (history_.empty()) CheckIterate(record.objective);
  history_.push_back(record);
  if (!first_match_ && record.objective <= match_objective_ &&
      record.violation <= match_violation_) {
    first_match_ = record;
  }
}

void TrajectoryNlp::CheckIterate(double objective) const {
  const double f = Cost(*problem_, iterate_);
  if (!(std::abs(f - objective) <= 1e-9 * (1.0 + std::abs(objective)))) {
    throw std::logic_error(
        "TrajectoryNlp: the iterate read from IPOPT is not x (f = " +
        std::to_string(f) + ", IPOPT's f = " + std::to_string(objective) + ")");
  }
}

}  // namespace vigil::bench
