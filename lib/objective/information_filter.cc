#include "objective/information_filter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "objective/parallel_for.h"

namespace vigil::internal {

InformationModel::InformationModel(const InformationOptions& options,
                                   std::vector<double> packed_locations,
                                   int dim)
    : dimension(dim),
      num_locations(static_cast<int>(packed_locations.size() / dim)),
      coords(std::move(packed_locations)),
      footprint(options.sigma, options.gain, options.sensor_range),
      process_noise(options.process_noise),
      beta(options.softmin_temperature),
      weight(options.weight),
      fusion(options.fusion),
      measure_start(options.measure_start),
      measure_goal(options.measure_goal) {
  if (options.sensor_range) {
    index = LocationIndex(coords, dimension, *options.sensor_range);
  }
}

// Per-location scratch.  `stamp` marks which filter last touched a
// location, so one state serves many agents without O(locations) resets.
struct InformationFilter::FilterState {
  explicit FilterState(int num_locations)
      : value(num_locations),
        slope(num_locations),
        last(num_locations),
        stamp(num_locations, -1) {}
  std::vector<double> value;  // forward: Y; backward: A
  std::vector<double> slope;  // backward: B
  std::vector<int> last;      // step of the last update
  std::vector<int> stamp;
};

InformationFilter::InformationFilter(const InformationModel& model,
                                     const Trajectory& q, int num_threads)
    : model_(model), q_(q), num_threads_(std::max(1, num_threads)) {
  const int horizon = q.horizon();
  first_step_ = model.measure_start ? 0 : 1;
  last_step_ = model.measure_goal ? horizon : horizon - 1;
  num_steps_ = std::max(0, last_step_ - first_step_ + 1);
  num_positions_ = static_cast<int64_t>(q.num_agents()) * num_steps_;
  CollectEvents();
  Forward();

  const std::vector<double>& y = final_map_;
  const int n = model_.num_locations;
  min_ = *std::min_element(y.begin(), y.end());
  max_ = *std::max_element(y.begin(), y.end());
  double sum = 0.0, shifted = 0.0;
  for (int l = 0; l < n; ++l) {
    sum += y[l];
    shifted += std::exp(-model_.beta * (y[l] - min_));
  }
  mean_ = sum / n;
  softmin_ = min_ - std::log(shifted) / model_.beta;
}

InformationStatistics InformationFilter::Statistics() const {
  InformationStatistics s;
  s.min = min_;
  s.max = max_;
  s.mean = mean_;
  s.softmin = softmin_;
  return s;
}

double InformationFilter::Cost() const { return -model_.weight * softmin_; }

int64_t InformationFilter::PositionOffset(int64_t p) const {
  const int agent = static_cast<int>(p / num_steps_);
  const int step = first_step_ + static_cast<int>(p % num_steps_);
  return static_cast<int64_t>(q_.Offset(agent, step));
}

const double* InformationFilter::Position(int64_t p) const {
  return q_.data().data() + PositionOffset(p);
}

void InformationFilter::CollectEvents() {
  const int n_loc = model_.num_locations;
  const int dim = model_.dimension;
  const SensorFootprint& fp = model_.footprint;
  begin_.assign(num_positions_ + 1, 0);
  if (fp.has_range()) {
    ParallelFor(num_threads_, num_positions_, [&](int64_t b, int64_t e, int) {
      for (int64_t p = b; p < e; ++p) {
        int64_t count = 0;
        model_.index.ForEachWithin(Position(p), fp.range2(),
                                   [&count](int, double) { ++count; });
        begin_[p + 1] = count;
      }
    });
    for (int64_t p = 0; p < num_positions_; ++p) begin_[p + 1] += begin_[p];
  } else {
    for (int64_t p = 0; p <= num_positions_; ++p) begin_[p] = p * n_loc;
  }
  const int64_t num_events = begin_[num_positions_];
  loc_.resize(num_events);
  info_.resize(num_events);
  dinfo_.resize(num_events);
  aux_.resize(num_events);
  ParallelFor(num_threads_, num_positions_, [&](int64_t b, int64_t e, int) {
    for (int64_t p = b; p < e; ++p) {
      int64_t ev = begin_[p];
      auto record = [&](int l, double u) {
        double dg;
        loc_[ev] = l;
        info_[ev] = fp.Value(u, &dg);
        dinfo_[ev] = 2.0 * dg;
        ++ev;
      };
      const double* x = Position(p);
      if (fp.has_range()) {
        model_.index.ForEachWithin(x, fp.range2(), record);
        continue;
      }
      for (int l = 0; l < n_loc; ++l) {
        const double* c = model_.coords.data() + static_cast<size_t>(l) * dim;
        double u = 0.0;
        for (int d = 0; d < dim; ++d) u += (c[d] - x[d]) * (c[d] - x[d]);
        record(l, u);
      }
    }
  });
}

void InformationFilter::Forward() {
  const int n_loc = model_.num_locations;
  final_map_.assign(n_loc, 0.0);
  if (model_.fusion == Fusion::kPerAgent) {
    const int n = q_.num_agents();
    contrib_.assign(loc_.size(), 0.0);
    std::vector<FilterState> states(NumChunks(num_threads_, n),
                                    FilterState(n_loc));
    ParallelFor(num_threads_, n, [&](int64_t b, int64_t e, int chunk) {
      for (int64_t a = b; a < e; ++a) {
        ForwardAgent(static_cast<int>(a), &states[chunk]);
      }
    });
    // Sum the agents' maps in agent order (fixed, whatever the threads).
    for (size_t ev = 0; ev < loc_.size(); ++ev) {
      final_map_[loc_[ev]] += contrib_[ev];
    }
    return;
  }
  std::vector<double> y(n_loc);
  std::vector<int> last(n_loc);
  ParallelFor(num_threads_, n_loc, [&](int64_t lo, int64_t hi, int) {
    ForwardJoint(static_cast<int>(lo), static_cast<int>(hi), &y, &last);
  });
}

void InformationFilter::ForwardAgent(int agent, FilterState* state) {
  std::vector<double>& y = state->value;
  std::vector<int>& last = state->last;
  std::vector<int>& stamp = state->stamp;
  const int active = 2 * agent, finished = 2 * agent + 1;
  const int64_t p0 = static_cast<int64_t>(agent) * num_steps_;
  for (int s = 0; s < num_steps_; ++s) {
    const int j = first_step_ + s;
    for (int64_t ev = begin_[p0 + s]; ev < begin_[p0 + s + 1]; ++ev) {
      const int l = loc_[ev];
      if (stamp[l] != active) {
        stamp[l] = active;
        y[l] = 0.0;
        last[l] = j;
      }
      y[l] = Decay(y[l], j - last[l]) + info_[ev];
      last[l] = j;
      aux_[ev] = y[l];
    }
  }
  // The last event of each location (first seen backwards) carries the
  // agent's final map value, decayed to the last measured step.
  for (int64_t ev = begin_[p0 + num_steps_] - 1; ev >= begin_[p0]; --ev) {
    const int l = loc_[ev];
    if (stamp[l] != active) continue;
    stamp[l] = finished;
    contrib_[ev] = Decay(y[l], last_step_ - last[l]);
  }
}

void InformationFilter::ForwardJoint(int lo, int hi, std::vector<double>* y_ptr,
                                     std::vector<int>* last_ptr) {
  std::vector<double>& y = *y_ptr;
  std::vector<int>& last = *last_ptr;
  for (int l = lo; l < hi; ++l) {
    y[l] = 0.0;
    last[l] = first_step_;
  }
  const bool dense = !model_.footprint.has_range();
  const int n = q_.num_agents();
  for (int s = 0; s < num_steps_; ++s) {
    const int j = first_step_ + s;
    for (int a = 0; a < n; ++a) {
      const int64_t p = static_cast<int64_t>(a) * num_steps_ + s;
      // Dense events are in location order, so a chunk reads only its own.
      const int64_t first = dense ? begin_[p] + lo : begin_[p];
      const int64_t end = dense ? begin_[p] + hi : begin_[p + 1];
      for (int64_t ev = first; ev < end; ++ev) {
        const int l = loc_[ev];
        if (l < lo || l >= hi) continue;
        y[l] = Decay(y[l], j - last[l]) + info_[ev];
        last[l] = j;
        aux_[ev] = y[l];
      }
    }
  }
  for (int l = lo; l < hi; ++l) {
    final_map_[l] = Decay(y[l], last_step_ - last[l]);
  }
}

void InformationFilter::ComputeWeights() {
  const int n_loc = model_.num_locations;
  weights_.resize(n_loc);
  const double at_zero = std::exp(model_.beta * min_);  // Y_T = 0
  double sum = 0.0;
  for (int l = 0; l < n_loc; ++l) {
    const double y = final_map_[l];
    weights_[l] = y == 0.0 ? at_zero : std::exp(-model_.beta * (y - min_));
    sum += weights_[l];
  }
  const double inv = 1.0 / sum;
  for (int l = 0; l < n_loc; ++l) weights_[l] *= inv;
}

// Reverse pass.  Per location the state is A = dY_T/dY_s (and B =
// d2Y_T/dY_s^2) at the step s of the event seen last.  Going back from s to
// an event at step j < s, Y_s = Y_j / (1 + m q Y_j) + (terms not in Y_j),
// m = s - j, so with D = 1 / (1 + m q Y_j):
//   A_j = A_s D^2,   B_j = B_s D^4 - 2 m q A_s D^3.
// For m = 0 (several agents at one step, joint fusion) both stay.
void InformationFilter::Backward(bool second_order) {
  if (backward_done_) {
    if (second_done_ || !second_order) return;
    Forward();  // the first-order pass overwrote the forward values
  }
  ComputeWeights();
  if (second_order) second_.resize(loc_.size());
  const int n_loc = model_.num_locations;
  if (model_.fusion == Fusion::kPerAgent) {
    const int n = q_.num_agents();
    std::vector<FilterState> states(NumChunks(num_threads_, n),
                                    FilterState(n_loc));
    ParallelFor(num_threads_, n, [&](int64_t b, int64_t e, int chunk) {
      for (int64_t a = b; a < e; ++a) {
        BackwardAgent(static_cast<int>(a), second_order, &states[chunk]);
      }
    });
  } else {
    std::vector<double> a(n_loc), b(n_loc);
    std::vector<int> last(n_loc);
    ParallelFor(num_threads_, n_loc, [&](int64_t lo, int64_t hi, int) {
      BackwardJoint(static_cast<int>(lo), static_cast<int>(hi), second_order,
                    &a, &b, &last);
    });
  }
  backward_done_ = true;
  second_done_ = second_done_ || second_order;
}

namespace {

// One step of the reverse recursion; y = Y_j just after its update.
inline void PullBack(double y, int m, double q, double* a, double* b,
                     bool second_order) {
  const double d = 1.0 / (1.0 + m * q * y);
  const double d2 = d * d;
  if (second_order) *b = *b * d2 * d2 - 2.0 * m * q * *a * d2 * d;
  *a *= d2;
}

}  // namespace

void InformationFilter::BackwardAgent(int agent, bool second_order,
                                      FilterState* state) {
  std::vector<double>& a = state->value;
  std::vector<double>& b = state->slope;
  std::vector<int>& last = state->last;
  std::vector<int>& stamp = state->stamp;
  const double q = model_.process_noise;
  const int64_t p0 = static_cast<int64_t>(agent) * num_steps_;
  for (int s = num_steps_ - 1; s >= 0; --s) {
    const int j = first_step_ + s;
    for (int64_t ev = begin_[p0 + s + 1] - 1; ev >= begin_[p0 + s]; --ev) {
      const int l = loc_[ev];
      if (stamp[l] != agent) {
        stamp[l] = agent;
        a[l] = 1.0;
        b[l] = 0.0;
        last[l] = last_step_;
      }
      PullBack(aux_[ev], last[l] - j, q, &a[l], &b[l], second_order);
      last[l] = j;
      aux_[ev] = a[l];
      if (second_order) second_[ev] = b[l];
    }
  }
}

void InformationFilter::BackwardJoint(int lo, int hi, bool second_order,
                                      std::vector<double>* a_ptr,
                                      std::vector<double>* b_ptr,
                                      std::vector<int>* last_ptr) {
  std::vector<double>& a = *a_ptr;
  std::vector<double>& b = *b_ptr;
  std::vector<int>& last = *last_ptr;
  for (int l = lo; l < hi; ++l) {
    a[l] = 1.0;
    b[l] = 0.0;
    last[l] = last_step_;
  }
  const double q = model_.process_noise;
  const bool dense = !model_.footprint.has_range();
  const int n = q_.num_agents();
  for (int s = num_steps_ - 1; s >= 0; --s) {
    const int j = first_step_ + s;
    for (int ag = n - 1; ag >= 0; --ag) {
      const int64_t p = static_cast<int64_t>(ag) * num_steps_ + s;
      const int64_t first = dense ? begin_[p] + lo : begin_[p];
      const int64_t end = dense ? begin_[p] + hi : begin_[p + 1];
      for (int64_t ev = end - 1; ev >= first; --ev) {
        const int l = loc_[ev];
        if (l < lo || l >= hi) continue;
        PullBack(aux_[ev], last[l] - j, q, &a[l], &b[l], second_order);
        last[l] = j;
        aux_[ev] = a[l];
        if (second_order) second_[ev] = b[l];
      }
    }
  }
}

// dCost/dY_T[l] = -weight p_l, so dCost/dq_ij = -weight sum over the
// position's events of p_l A_e d(K G)/dq.
void InformationFilter::AddGradient(double* gradient) {
  Backward(false);
  const int dim = model_.dimension;
  const double w = model_.weight;
  ParallelFor(num_threads_, num_positions_, [&](int64_t b, int64_t e, int) {
    for (int64_t p = b; p < e; ++p) {
      const double* x = Position(p);
      double acc[3] = {0.0, 0.0, 0.0};
      for (int64_t ev = begin_[p]; ev < begin_[p + 1]; ++ev) {
        const int l = loc_[ev];
        const double* c = model_.coords.data() + static_cast<size_t>(l) * dim;
        const double coef = weights_[l] * aux_[ev] * dinfo_[ev];
        for (int d = 0; d < dim; ++d) acc[d] += coef * (x[d] - c[d]);
      }
      double* g = gradient + PositionOffset(p);
      for (int d = 0; d < dim; ++d) g[d] -= w * acc[d];
    }
  });
}

// Exact Hessian of the cost with respect to one position x (all others
// fixed).  With g_l = K G(|x - c_l|^2), v_l = grad g_l, F = cost(Y_T):
//   H = sum_l F_l A_l hess g_l + F_l B_l v_l v_l^T
//       + sum_{l,l'} F_ll' A_l A_l' v_l v_l'^T,
// F_l = -w p_l and F_ll' = w beta (p_l delta_ll' - p_l p_l').  The last two
// terms are PSD (B <= 0 as the filter is concave in Y); hess g is not, so
// the block is projected onto the PSD cone (negative eigenvalues -> 0).
void InformationFilter::AddCurvature(double* blocks) {
  Backward(true);
  const int dim = model_.dimension;
  const double w = model_.weight;
  const double beta = model_.beta;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
  ParallelFor(num_threads_, num_positions_, [&](int64_t b, int64_t e, int) {
    Mat h(dim, dim), outer(dim, dim);
    Vec diff(dim), v(dim), mean(dim);
    Eigen::SelfAdjointEigenSolver<Mat> eig(dim);
    for (int64_t p = b; p < e; ++p) {
      const double* x = Position(p);
      h.setZero();
      mean.setZero();
      for (int64_t ev = begin_[p]; ev < begin_[p + 1]; ++ev) {
        const int l = loc_[ev];
        const double* c = model_.coords.data() + static_cast<size_t>(l) * dim;
        for (int d = 0; d < dim; ++d) diff[d] = x[d] - c[d];
        double dg, ddg;
        model_.footprint.Value(diff.squaredNorm(), &dg, &ddg);
        v = 2.0 * dg * diff;
        const double pa = weights_[l] * aux_[ev];
        outer.noalias() = diff * diff.transpose();
        h.noalias() -= w * pa * 4.0 * ddg * outer;
        h.diagonal().array() -= w * pa * 2.0 * dg;
        const double vv =
            -w * weights_[l] * second_[ev] + w * beta * pa * aux_[ev];
        outer.noalias() = v * v.transpose();
        h.noalias() += vv * outer;
        mean.noalias() += pa * v;
      }
      outer.noalias() = mean * mean.transpose();
      h.noalias() -= w * beta * outer;
      eig.compute(h);
      const Vec lambda = eig.eigenvalues().cwiseMax(0.0);
      h.noalias() = eig.eigenvectors() * lambda.asDiagonal() *
                    eig.eigenvectors().transpose();
      double* block = blocks + PositionOffset(p) * dim;
      for (int r = 0; r < dim; ++r) {
        for (int col = 0; col < dim; ++col) {
          block[r * dim + col] += 0.5 * (h(r, col) + h(col, r));
        }
      }
    }
  });
}

}  // namespace vigil::internal
