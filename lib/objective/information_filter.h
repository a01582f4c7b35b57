// The event-based information filter behind InformationObjective.
//
// An event is one (position, location) pair with the location inside the
// sensor range (every pair without a range): the position adds K G(u) to
// the location's information.  Each location's filter only changes at its
// events; between them the prediction steps are applied in closed form (m steps
// without a measurement map Y to Y / (1 + m q Y), exact because 1/Y grows by q
// per step).  One evaluation therefore costs O(events) = O(n T k) with a range.
#ifndef VIGIL_OBJECTIVE_INFORMATION_FILTER_H_
#define VIGIL_OBJECTIVE_INFORMATION_FILTER_H_

#include <atomic>
#include <cstdint>
#include <vector>

#include "objective/location_index.h"
#include "objective/sensor_footprint.h"
#include "vigil/information_objective.h"
#include "vigil/objective.h"
#include "vigil/trajectory.h"

namespace vigil::internal {

// The fixed part of the model (built once per objective).
struct InformationModel {
  InformationModel(const InformationOptions& options,
                   std::vector<double> packed_locations, int dim);
  InformationModel(const InformationModel&) = delete;
  InformationModel& operator=(const InformationModel&) = delete;

  int dimension;
  int num_locations;
  std::vector<double> coords;  // packed, location-major
  SensorFootprint footprint;
  LocationIndex index;  // over coords (which it points to); range only
  double process_noise;
  double beta;
  double weight;
  Fusion fusion;
  bool measure_start;
  bool measure_goal;
};

// Sums one position's gradient and PSD-projected Hessian block over its
// events.  The block is the exact Hessian of the cost with respect to that
// position alone, projected onto the PSD cone (docs/objective.md).
class PositionTerms {
 public:
  PositionTerms(const InformationModel& model, const double* x, bool curvature);
  // One event at location c: softmax weight p of c, A = dY_T/dY_j and
  // B = d2Y_T/dY_j^2 of its update, e = SensorFootprint::Gaussian(u).
  // Dim = the model's dimension (2 or 3): the loops unroll, and the call
  // (one per event) is inlined into the passes' event loops.
  template <int Dim>
  [[gnu::always_inline]] inline void Add(const double* c, double p, double a,
                                         double b, double e);
  // Adds dCost/dx to g (dimension entries) when g is not null, and the
  // projected block to block (row-major) when block is not null.
  void Finish(double* g, double* block);

 private:
  const InformationModel& model_;
  const double* x_;
  bool curvature_;
  double grad_[3] = {0, 0, 0};  // sum p A v: dCost/dx = -weight grad_
  double hess_[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
};

// Per-location scratch of one chunk of work.  `stamp` marks which agent's
// filter last touched a location, so one state serves many agents without
// O(locations) resets.
struct LocationScratch {
  std::vector<double> value;  // forward: Y; reverse: A
  std::vector<double> slope;  // reverse: B
  std::vector<int> last;      // step of the last update
  std::vector<int> stamp;
  // Sizes the arrays to n locations and clears the stamps.
  void Reset(int n);
};

// Every buffer of one evaluation.  An InformationFilter only resizes them,
// so a workspace reused for evaluations of one problem allocates nothing
// after the first (a buffer that must grow reserves a quarter more).
struct InformationWorkspace {
  // Events, position-major: position p = agent * num_steps + (j - j0);
  // within a position, in LocationIndex order (location order without a
  // range).  About 20 bytes per event.
  std::vector<int64_t> begin;  // num_positions + 1
  std::vector<int> loc;        // location of each event
  // K exp(-u / 2 sigma^2): the reverse pass derives K G and its
  // derivatives from it without an exponential.
  std::vector<double> gaussian;
  // Forward: Y just after the event's update.  Joint reverse: A.
  std::vector<double> aux;
  std::vector<double> second;            // joint reverse with curvature: B
  std::vector<double> final_map;         // Y_T
  std::vector<double> weights;           // softmax weights p_l of -beta Y_T
  std::vector<int> map_stamp;            // per-agent fusion: summing the maps
  std::vector<int> agent_locations;      // per-agent fusion: locations met
  std::vector<LocationScratch> scratch;  // one per chunk

  // The trajectory whose events the buffers hold, so that a filter at the
  // same positions (the curvature after the gradient at an accepted trial
  // point) skips collecting them and, while `forward_current`, the forward
  // pass: the same arithmetic on the same inputs, so the same bits.
  struct Memo {
    std::vector<double> q;  // positions, bit for bit
    int num_agents = -1, horizon = -1;
    bool events = false;           // begin / loc hold the events of q
    bool forward_current = false;  // aux / gaussian / final_map: forward of q
    double min = 0, max = 0, mean = 0, softmin = 0;  // of final_map
  } memo;

  // The first `count` scratch states, reset for n locations.
  LocationScratch* Scratch(int count, int n);
  // Whether the events held are those of q.
  bool HoldsEventsOf(const Trajectory& q) const;
};

// One evaluation at trajectory q.  The constructor collects the events and
// runs the forward filter; AddGradient / AddCurvature run the reverse pass.
// All buffers belong to `workspace`, which must outlive the filter and serve
// one filter at a time; distinct workspaces make concurrent evaluations
// safe.
class InformationFilter {
 public:
  // options.cancel, once set, cuts the forward and reverse passes short
  // (between agents, or steps of the joint filter): the results are then
  // unspecified, and the workspace no longer claims to hold a forward pass.
  InformationFilter(const InformationModel& model, const Trajectory& q,
                    const EvaluateOptions& options,
                    InformationWorkspace* workspace);

  const std::vector<double>& final_map() const { return final_map_; }
  InformationStatistics Statistics() const;
  // -weight * softmin(Y_T).
  double Cost() const { return -model_.weight * softmin_; }
  // Adds dCost/dq to gradient (layout of q.data()).
  void AddGradient(double* gradient) { Reverse(gradient, nullptr); }
  // Adds the PSD-projected exact per-position Hessian blocks.
  void AddCurvature(double* blocks) { Reverse(nullptr, blocks); }

 private:
  using FilterState = LocationScratch;

  bool Cancelled() const {
    return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed);
  }
  const double* Position(int64_t p) const;
  int64_t PositionOffset(int64_t p) const;
  const double* Location(int l) const {
    return model_.coords.data() + static_cast<size_t>(l) * model_.dimension;
  }
  double Decay(double y, int m) const {
    return y / (1.0 + m * model_.process_noise * y);
  }
  // K G at event ev of position x; sets gaussian_[ev].
  template <int Dim>
  [[gnu::always_inline]] inline double EventInfo(int64_t ev, const double* x);
  void CollectEvents();
  // Forward() and ComputeStatistics(), recorded in the workspace's memo.
  void ForwardAndStatistics();
  void Forward();
  // Dim = model_.dimension, as in PositionTerms::Add.
  template <int Dim>
  void ForwardAgent(int agent, FilterState* state);
  void SumAgentMaps();
  template <int Dim>
  void ForwardJoint(int lo, int hi, FilterState* state);
  void ComputeStatistics();
  void ComputeWeights();
  void Reverse(double* gradient, double* blocks);
  template <int Dim>
  void ReverseAgent(int agent, FilterState* state, double* gradient,
                    double* blocks);
  void ReverseJoint(int lo, int hi, bool second_order, FilterState* state);
  template <int Dim>
  void GatherJoint(double* gradient, double* blocks);

  const InformationModel& model_;
  const Trajectory& q_;
  int num_threads_;
  const std::atomic<bool>* cancel_;
  int first_step_, last_step_, num_steps_;  // measured steps j0..j1
  int64_t num_positions_;                   // agents x measured steps

  // The workspace's buffers (see InformationWorkspace).
  InformationWorkspace& workspace_;
  std::vector<int64_t>& begin_;
  std::vector<int>& loc_;
  std::vector<double>& gaussian_;
  std::vector<double>& aux_;
  std::vector<double>& second_;
  std::vector<double>& final_map_;
  std::vector<double>& weights_;

  double min_ = 0, max_ = 0, mean_ = 0, softmin_ = 0;
};

}  // namespace vigil::internal

#endif  // VIGIL_OBJECTIVE_INFORMATION_FILTER_H_
