#include "objective/information_filter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/parallel_for.h"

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
    // Half-range cells: the rows met by a ball then waste little.
    index = LocationIndex(coords, dimension, 0.5 * *options.sensor_range);
  }
}

// ---------------------------------------------------------------------------
// PositionTerms

PositionTerms::PositionTerms(const InformationModel& model, const double* x,
                             bool curvature)
    : model_(model), x_(x), curvature_(curvature) {}

template <int Dim>
inline void PositionTerms::Add(const double* c, double p, double a, double b,
                               double e) {
  constexpr int dim = Dim;
  double diff[3];
  double u = 0.0;
  for (int d = 0; d < dim; ++d) {
    diff[d] = x_[d] - c[d];
    u += diff[d] * diff[d];
  }
  // dinfo = 2 d(K G)/du, so grad (K G) = dinfo (x - c).
  double dg, ddg = 0.0;
  if (curvature_) {
    model_.footprint.FromGaussian(u, e, &dg, &ddg);
  } else {
    model_.footprint.FromGaussian(u, e, &dg);
  }
  const double dinfo = 2.0 * dg;
  const double pa = p * a;
  for (int d = 0; d < dim; ++d) grad_[d] += pa * dinfo * diff[d];
  if (!curvature_) return;
  const double w = model_.weight;
  // F_l A_l hess g + (F_l B_l + w beta p_l A_l^2) v v^T, v = dinfo diff.
  const double along = -w * pa * 4.0 * ddg;
  const double across = -w * pa * 2.0 * dg;
  const double vv = (-w * p * b + w * model_.beta * pa * a) * dinfo * dinfo;
  for (int r = 0; r < dim; ++r) {
    for (int s = 0; s < dim; ++s) {
      hess_[r * 3 + s] += (along + vv) * diff[r] * diff[s];
    }
    hess_[r * 3 + r] += across;
  }
}

void PositionTerms::Finish(double* g, double* block) {
  const int dim = model_.dimension;
  const double w = model_.weight;
  if (g) {
    for (int d = 0; d < dim; ++d) g[d] -= w * grad_[d];
  }
  if (!block) return;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
  Mat h(dim, dim);
  // grad_ = sum p A v, so the softmin's cross term is -w beta grad grad^T.
  for (int r = 0; r < dim; ++r) {
    for (int s = 0; s < dim; ++s) {
      h(r, s) = hess_[r * 3 + s] - w * model_.beta * grad_[r] * grad_[s];
    }
  }
  const Eigen::SelfAdjointEigenSolver<Mat> eig(h);
  const Vec lambda = eig.eigenvalues().cwiseMax(0.0);
  h.noalias() =
      eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
  for (int r = 0; r < dim; ++r) {
    for (int s = 0; s < dim; ++s)
      block[r * dim + s] += 0.5 * (h(r, s) + h(s, r));
  }
}

// ---------------------------------------------------------------------------
// InformationFilter

namespace {

// v.resize(n), reserving a quarter more when v must grow, so that buffers
// whose size varies a little between evaluations settle after a few.
template <class T>
void Fit(std::vector<T>* v, size_t n) {
  if (n > v->capacity()) v->reserve(n + n / 4);
  v->resize(n);
}

}  // namespace

void LocationScratch::Reset(int n) {
  Fit(&value, n);
  Fit(&slope, n);
  Fit(&last, n);
  stamp.assign(n, -1);
}

LocationScratch* InformationWorkspace::Scratch(int count, int n) {
  if (static_cast<int>(scratch.size()) < count) scratch.resize(count);
  for (int c = 0; c < count; ++c) scratch[c].Reset(n);
  return scratch.data();
}

bool InformationWorkspace::HoldsEventsOf(const Trajectory& q) const {
  const std::vector<double>& x = q.data();
  return memo.events && memo.num_agents == q.num_agents() &&
         memo.horizon == q.horizon() && memo.q.size() == x.size() &&
         std::memcmp(memo.q.data(), x.data(), x.size() * sizeof(double)) == 0;
}

InformationFilter::InformationFilter(const InformationModel& model,
                                     const Trajectory& q,
                                     const EvaluateOptions& options,
                                     InformationWorkspace* workspace)
    : model_(model),
      q_(q),
      num_threads_(std::max(1, options.num_threads)),
      cancel_(options.cancel),
      workspace_(*workspace),
      begin_(workspace->begin),
      loc_(workspace->loc),
      gaussian_(workspace->gaussian),
      aux_(workspace->aux),
      second_(workspace->second),
      final_map_(workspace->final_map),
      weights_(workspace->weights) {
  const int horizon = q.horizon();
  first_step_ = model.measure_start ? 0 : 1;
  last_step_ = model.measure_goal ? horizon : horizon - 1;
  num_steps_ = std::max(0, last_step_ - first_step_ + 1);
  num_positions_ = static_cast<int64_t>(q.num_agents()) * num_steps_;
  InformationWorkspace::Memo& memo = workspace->memo;
  if (!workspace->HoldsEventsOf(q)) {
    memo.forward_current = false;  // until it is rebuilt
    // Without a range the events are every (position, location) pair:
    // they depend on the trajectory's shape only.
    const bool same_pattern = !model.footprint.has_range() && memo.events &&
                              memo.num_agents == q.num_agents() &&
                              memo.horizon == horizon;
    if (!same_pattern) {
      memo.events = false;
      CollectEvents();
    }
    memo.q.assign(q.data().begin(), q.data().end());
    memo.num_agents = q.num_agents();
    memo.horizon = horizon;
    memo.events = true;
  }
  if (!memo.forward_current) {
    ForwardAndStatistics();
  } else {
    min_ = memo.min;
    max_ = memo.max;
    mean_ = memo.mean;
    softmin_ = memo.softmin;
  }
}

void InformationFilter::ForwardAndStatistics() {
  InformationWorkspace::Memo& memo = workspace_.memo;
  memo.forward_current = false;
  Forward();
  ComputeStatistics();
  if (Cancelled()) return;  // a partial pass: not to be reused
  memo.min = min_;
  memo.max = max_;
  memo.mean = mean_;
  memo.softmin = softmin_;
  memo.forward_current = true;
}

InformationStatistics InformationFilter::Statistics() const {
  InformationStatistics s;
  s.min = min_;
  s.max = max_;
  s.mean = mean_;
  s.softmin = softmin_;
  return s;
}

int64_t InformationFilter::PositionOffset(int64_t p) const {
  const int agent = static_cast<int>(p / num_steps_);
  const int step = first_step_ + static_cast<int>(p % num_steps_);
  return static_cast<int64_t>(q_.Offset(agent, step));
}

const double* InformationFilter::Position(int64_t p) const {
  return q_.data().data() + PositionOffset(p);
}

template <int Dim>
inline double InformationFilter::EventInfo(int64_t ev, const double* x) {
  const double* c = Location(loc_[ev]);
  double u = 0.0;
  for (int d = 0; d < Dim; ++d) {
    const double diff = c[d] - x[d];
    u += diff * diff;
  }
  const double e = model_.footprint.Gaussian(u);
  gaussian_[ev] = e;
  double dg;
  return model_.footprint.FromGaussian(u, e, &dg);
}

// Two passes over the positions: count the locations in range, then (after
// a prefix sum) record them.  Only the location index is stored here; the
// filter computes K G when it reaches the event.
void InformationFilter::CollectEvents() {
  const int n_loc = model_.num_locations;
  const SensorFootprint& fp = model_.footprint;
  Fit(&begin_, num_positions_ + 1);
  std::fill(begin_.begin(), begin_.end(), 0);
  if (!fp.has_range()) {
    for (int64_t p = 0; p <= num_positions_; ++p) begin_[p] = p * n_loc;
  } else {
    ParallelFor(num_threads_, num_positions_, [&](int64_t b, int64_t e, int) {
      for (int64_t p = b; p < e; ++p) {
        int64_t count = 0;
        model_.index.ForEachWithin(Position(p), fp.range2(),
                                   [&count](int, double) { ++count; });
        begin_[p + 1] = count;
      }
    });
    for (int64_t p = 0; p < num_positions_; ++p) begin_[p + 1] += begin_[p];
  }
  const int64_t num_events = begin_[num_positions_];
  Fit(&loc_, num_events);
  Fit(&gaussian_, num_events);
  Fit(&aux_, num_events);
  ParallelFor(num_threads_, num_positions_, [&](int64_t b, int64_t e, int) {
    for (int64_t p = b; p < e; ++p) {
      int* out = loc_.data() + begin_[p];
      if (fp.has_range()) {
        model_.index.ForEachWithin(Position(p), fp.range2(),
                                   [&out](int l, double) { *out++ = l; });
      } else {
        for (int l = 0; l < n_loc; ++l) out[l] = l;
      }
    }
  });
}

void InformationFilter::Forward() {
  const int n_loc = model_.num_locations;
  Fit(&final_map_, n_loc);
  std::fill(final_map_.begin(), final_map_.end(), 0.0);
  if (model_.fusion == Fusion::kPerAgent) {
    const int n = q_.num_agents();
    FilterState* states = workspace_.Scratch(NumChunks(num_threads_, n), n_loc);
    Fit(&workspace_.agent_locations, n);
    ParallelFor(num_threads_, n, [&](int64_t b, int64_t e, int chunk) {
      for (int64_t a = b; a < e && !Cancelled(); ++a) {
        if (model_.dimension == 2) {
          ForwardAgent<2>(static_cast<int>(a), &states[chunk]);
        } else {
          ForwardAgent<3>(static_cast<int>(a), &states[chunk]);
        }
      }
    });
    SumAgentMaps();
    return;
  }
  // Chunks own disjoint location ranges of one state.
  FilterState* state = workspace_.Scratch(1, n_loc);
  ParallelFor(num_threads_, n_loc, [&](int64_t lo, int64_t hi, int) {
    if (model_.dimension == 2) {
      ForwardJoint<2>(static_cast<int>(lo), static_cast<int>(hi), state);
    } else {
      ForwardJoint<3>(static_cast<int>(lo), static_cast<int>(hi), state);
    }
  });
}

template <int Dim>
void InformationFilter::ForwardAgent(int agent, FilterState* state) {
  std::vector<double>& y = state->value;
  std::vector<int>& last = state->last;
  std::vector<int>& stamp = state->stamp;
  const int64_t p0 = static_cast<int64_t>(agent) * num_steps_;
  int met = 0;
  for (int s = 0; s < num_steps_; ++s) {
    const int j = first_step_ + s;
    const double* x = Position(p0 + s);
    for (int64_t ev = begin_[p0 + s]; ev < begin_[p0 + s + 1]; ++ev) {
      const int l = loc_[ev];
      if (stamp[l] != agent) {  // first visit: Y = 0 before it
        stamp[l] = agent;
        y[l] = 0.0;
        last[l] = j;
        ++met;
      }
      y[l] = Decay(y[l], j - last[l]) + EventInfo<Dim>(ev, x);
      last[l] = j;
      aux_[ev] = y[l];
    }
  }
  workspace_.agent_locations[agent] = met;
}

// Y_T = sum of the agents' final maps, added in agent order (fixed for any
// thread count).  An agent's final value at a location is its Y after the
// last event there (the first one seen backwards), decayed to step j1.  The
// backward scan of an agent ends once it has met every location the agent
// met (without a range: after the last step).
void InformationFilter::SumAgentMaps() {
  std::vector<int>& stamp = workspace_.map_stamp;
  Fit(&stamp, model_.num_locations);
  std::fill(stamp.begin(), stamp.end(), -1);
  for (int a = 0; a < q_.num_agents(); ++a) {
    const int64_t p0 = static_cast<int64_t>(a) * num_steps_;
    int remaining = workspace_.agent_locations[a];
    for (int s = num_steps_ - 1; s >= 0 && remaining > 0; --s) {
      const int j = first_step_ + s;
      for (int64_t ev = begin_[p0 + s + 1] - 1; ev >= begin_[p0 + s]; --ev) {
        const int l = loc_[ev];
        if (stamp[l] == a) continue;
        stamp[l] = a;
        --remaining;
        final_map_[l] += Decay(aux_[ev], last_step_ - j);
      }
    }
  }
}

// Joint fusion: one filter, visited step by step (all agents of a step
// before the next step).  This chunk owns locations [lo, hi).
template <int Dim>
void InformationFilter::ForwardJoint(int lo, int hi, FilterState* state) {
  std::vector<double>& y = state->value;
  std::vector<int>& last = state->last;
  for (int l = lo; l < hi; ++l) {
    y[l] = 0.0;
    last[l] = first_step_;
  }
  const bool dense = !model_.footprint.has_range();
  const int n = q_.num_agents();
  for (int s = 0; s < num_steps_ && !Cancelled(); ++s) {
    const int j = first_step_ + s;
    for (int a = 0; a < n; ++a) {
      const int64_t p = static_cast<int64_t>(a) * num_steps_ + s;
      const double* x = Position(p);
      // Dense events are in location order: read only the owned slice.
      const int64_t first = dense ? begin_[p] + lo : begin_[p];
      const int64_t end = dense ? begin_[p] + hi : begin_[p + 1];
      for (int64_t ev = first; ev < end; ++ev) {
        const int l = loc_[ev];
        if (l < lo || l >= hi) continue;
        y[l] = Decay(y[l], j - last[l]) + EventInfo<Dim>(ev, x);
        last[l] = j;
        aux_[ev] = y[l];
      }
    }
  }
  for (int l = lo; l < hi; ++l) {
    final_map_[l] = Decay(y[l], last_step_ - last[l]);
  }
}

void InformationFilter::ComputeStatistics() {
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

// p_l = exp(-beta (Y_l - min)) / sum, so dCost/dY_T[l] = -weight p_l.
void InformationFilter::ComputeWeights() {
  const int n_loc = model_.num_locations;
  Fit(&weights_, n_loc);
  const double at_zero = std::exp(model_.beta * min_);  // unvisited: Y_T = 0
  double sum = 0.0;
  for (int l = 0; l < n_loc; ++l) {
    const double y = final_map_[l];
    weights_[l] = y == 0.0 ? at_zero : std::exp(-model_.beta * (y - min_));
    sum += weights_[l];
  }
  const double inv = 1.0 / sum;
  for (int l = 0; l < n_loc; ++l) weights_[l] *= inv;
}

namespace {

// One step of the reverse recursion.  Per location the state is A =
// dY_T/dY_s and B = d2Y_T/dY_s^2 at the step s of the event seen last.
// Going back to an event at step j = s - m with y = Y_j (after its update):
// Y_s = y / (1 + m q y) + (terms free of Y_j), so with D = 1 / (1 + m q y)
//   A_j = A_s D^2,   B_j = B_s D^4 - 2 m q A_s D^3.
// m = 0 (several agents at one step, joint fusion) leaves both unchanged.
inline void PullBack(double y, int m, double q, double* a, double* b,
                     bool second_order) {
  const double d = 1.0 / (1.0 + m * q * y);
  const double d2 = d * d;
  if (second_order) *b = *b * d2 * d2 - 2.0 * m * q * *a * d2 * d;
  *a *= d2;
}

}  // namespace

void InformationFilter::Reverse(double* gradient, double* blocks) {
  // The joint pass overwrites the forward values.
  if (!workspace_.memo.forward_current) ForwardAndStatistics();
  ComputeWeights();
  const int n_loc = model_.num_locations;
  if (model_.fusion == Fusion::kPerAgent) {
    const int n = q_.num_agents();
    FilterState* states = workspace_.Scratch(NumChunks(num_threads_, n), n_loc);
    ParallelFor(num_threads_, n, [&](int64_t b, int64_t e, int chunk) {
      for (int64_t a = b; a < e && !Cancelled(); ++a) {
        if (model_.dimension == 2) {
          ReverseAgent<2>(static_cast<int>(a), &states[chunk], gradient,
                          blocks);
        } else {
          ReverseAgent<3>(static_cast<int>(a), &states[chunk], gradient,
                          blocks);
        }
      }
    });
    return;
  }
  const bool second_order = blocks != nullptr;
  if (second_order) Fit(&second_, loc_.size());
  workspace_.memo.forward_current = false;
  FilterState* state = workspace_.Scratch(1, n_loc);
  ParallelFor(num_threads_, n_loc, [&](int64_t lo, int64_t hi, int) {
    ReverseJoint(static_cast<int>(lo), static_cast<int>(hi), second_order,
                 state);
  });
  if (model_.dimension == 2) {
    GatherJoint<2>(gradient, blocks);
  } else {
    GatherJoint<3>(gradient, blocks);
  }
}

// Per-agent fusion: the agent's positions are its own, so each position's
// terms are summed right here, in reverse event order.
template <int Dim>
void InformationFilter::ReverseAgent(int agent, FilterState* state,
                                     double* gradient, double* blocks) {
  std::vector<double>& a = state->value;
  std::vector<double>& b = state->slope;
  std::vector<int>& last = state->last;
  std::vector<int>& stamp = state->stamp;
  const bool second_order = blocks != nullptr;
  const double q = model_.process_noise;
  constexpr int dim = Dim;
  const int64_t p0 = static_cast<int64_t>(agent) * num_steps_;
  for (int s = num_steps_ - 1; s >= 0; --s) {
    const int j = first_step_ + s;
    PositionTerms terms(model_, Position(p0 + s), second_order);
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
      terms.Add<Dim>(Location(l), weights_[l], a[l], b[l], gaussian_[ev]);
    }
    const int64_t offset = PositionOffset(p0 + s);
    terms.Finish(gradient ? gradient + offset : nullptr,
                 blocks ? blocks + offset * dim : nullptr);
  }
}

// Joint fusion, locations [lo, hi): stores A (in aux_) and B per event.
void InformationFilter::ReverseJoint(int lo, int hi, bool second_order,
                                     FilterState* state) {
  std::vector<double>& a = state->value;
  std::vector<double>& b = state->slope;
  std::vector<int>& last = state->last;
  for (int l = lo; l < hi; ++l) {
    a[l] = 1.0;
    b[l] = 0.0;
    last[l] = last_step_;
  }
  const double q = model_.process_noise;
  const bool dense = !model_.footprint.has_range();
  for (int s = num_steps_ - 1; s >= 0 && !Cancelled(); --s) {
    const int j = first_step_ + s;
    for (int ag = q_.num_agents() - 1; ag >= 0; --ag) {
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

template <int Dim>
void InformationFilter::GatherJoint(double* gradient, double* blocks) {
  constexpr int dim = Dim;
  ParallelFor(num_threads_, num_positions_, [&](int64_t b, int64_t e, int) {
    for (int64_t p = b; p < e && !Cancelled(); ++p) {
      PositionTerms terms(model_, Position(p), blocks != nullptr);
      for (int64_t ev = begin_[p]; ev < begin_[p + 1]; ++ev) {
        const int l = loc_[ev];
        terms.Add<Dim>(Location(l), weights_[l], aux_[ev],
                       blocks ? second_[ev] : 0.0, gaussian_[ev]);
      }
      const int64_t offset = PositionOffset(p);
      terms.Finish(gradient ? gradient + offset : nullptr,
                   blocks ? blocks + offset * dim : nullptr);
    }
  });
}

}  // namespace vigil::internal
