// The event-based information filter behind InformationObjective.
//
// An event is one (position, location) pair with the location inside the
// sensor range: it carries the information K G(u) that the position adds to
// the location.  Each location's filter only changes at its events; between
// them the prediction steps are applied in closed form (m steps without a
// measurement map Y to Y / (1 + m q Y), exact because 1/Y grows by q per
// step).  One evaluation therefore costs O(events) = O(n T k) with a range.
#ifndef VIGIL_OBJECTIVE_INFORMATION_FILTER_H_
#define VIGIL_OBJECTIVE_INFORMATION_FILTER_H_

#include <cstdint>
#include <vector>

#include "objective/location_index.h"
#include "objective/sensor_footprint.h"
#include "vigil/information_objective.h"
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
  LocationIndex index;  // over coords; used only with a sensor range
  double process_noise;
  double beta;
  double weight;
  Fusion fusion;
  bool measure_start;
  bool measure_goal;
};

// One evaluation at trajectory q.  The constructor collects the events and
// runs the forward filter; the gradient and curvature run the adjoint pass.
// All buffers belong to this object, so concurrent evaluations are safe.
class InformationFilter {
 public:
  InformationFilter(const InformationModel& model, const Trajectory& q,
                    int num_threads);

  const std::vector<double>& final_map() const { return final_map_; }
  InformationStatistics Statistics() const;
  // -weight * softmin(Y_T).
  double Cost() const;
  // Adds dCost/dq to gradient (layout of q.data()).
  void AddGradient(double* gradient);
  // Adds the PSD-projected exact per-position Hessian blocks.
  void AddCurvature(double* blocks);

 private:
  struct FilterState;  // per-location scratch of one chunk of work

  const double* Position(int64_t p) const;
  int64_t PositionOffset(int64_t p) const;
  void CollectEvents();
  void Forward();
  void ForwardAgent(int agent, FilterState* state);
  void ForwardJoint(int lo, int hi, std::vector<double>* y,
                    std::vector<int>* last);
  void ComputeWeights();
  void Backward(bool second_order);
  void BackwardAgent(int agent, bool second_order, FilterState* state);
  void BackwardJoint(int lo, int hi, bool second_order, std::vector<double>* a,
                     std::vector<double>* b, std::vector<int>* last);
  // Decay of information y over m prediction steps, and its derivatives.
  double Decay(double y, int m) const {
    return y / (1.0 + m * model_.process_noise * y);
  }

  const InformationModel& model_;
  const Trajectory& q_;
  int num_threads_;
  int first_step_, last_step_, num_steps_;  // measured steps j0..j1
  int64_t num_positions_;                   // agents x measured steps

  // Events, position-major: position p = agent * num_steps_ + (j - j0).
  std::vector<int64_t> begin_;  // num_positions_ + 1
  std::vector<int> loc_;        // location of each event
  std::vector<double> info_;    // K G(u)
  std::vector<double> dinfo_;   // 2 d(K G)/du: gradient = dinfo * (q - c)
  // Forward: Y just after the event's update.  Backward: A = dY_T/dY_j.
  std::vector<double> aux_;
  std::vector<double> second_;   // B = d2Y_T/dY_j^2 (curvature only)
  std::vector<double> contrib_;  // per-agent fusion: agent's final Y or 0

  std::vector<double> final_map_;  // Y_T
  std::vector<double> weights_;    // softmax weights p_l of -beta Y_T
  double min_ = 0, max_ = 0, mean_ = 0, softmin_ = 0;
  bool backward_done_ = false, second_done_ = false;
};

}  // namespace vigil::internal

#endif  // VIGIL_OBJECTIVE_INFORMATION_FILTER_H_
