// The minimum-uncertainty mapping objective (paper section V).
#ifndef VIGIL_INFORMATION_OBJECTIVE_H_
#define VIGIL_INFORMATION_OBJECTIVE_H_

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vigil/objective.h"

namespace vigil {

enum class Fusion {
  kJoint,     // one filter; all agents measured at the same step (Eq. 15)
  kPerAgent,  // one filter per agent over its own steps; final maps summed
              // (what the authors' toolbox computed)
};

struct MapGrid {
  Eigen::VectorXd min, max;  // inclusive corners
  double spacing = 1.0;
};

struct InformationOptions {
  // Map locations c_l: an explicit list, or a grid when `locations` is empty.
  std::vector<Eigen::VectorXd> locations;
  std::optional<MapGrid> grid;
  double sigma = 1.0;           // RBF width: K exp(-|c - q|^2 / (2 sigma^2))
  double gain = 1.0;            // K
  double process_noise = 0.01;  // q of the random walk (diagonal Q = q I)
  Fusion fusion = Fusion::kJoint;
  double softmin_temperature = 1.0;  // beta
  // Zero information beyond this distance, with a C1 taper; unset = exact.
  std::optional<double> sensor_range;
  // Which steps measure: 1..T-1 always; step 0 and step T when these are set.
  // Defaults follow the authors' toolbox (fixed start and goal not measured).
  bool measure_start = false;
  bool measure_goal = false;
  double weight = 1.0;  // cost = -weight * softmin(Y_T)

  // Empty when valid, else a message naming the field.
  std::string Validate() const;
};

struct InformationStatistics {
  double min = 0, max = 0, mean = 0;
  double softmin = 0;  // -(1/beta) log sum_l exp(-beta Y_T[l])
};

// Cost = -weight * softmin_beta(Y_T), Y from the information-form Kalman
// filter Y_j = Y_{j-1} / (1 + q Y_{j-1}) + I_j(q).
class InformationObjective : public ObjectiveTerm {
 public:
  explicit InformationObjective(InformationOptions options);
  ~InformationObjective() override;

  std::string name() const override { return "information"; }
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& options = {}) const override;
  void AddCurvature(const Trajectory& q, double* blocks,
                    const EvaluateOptions& options = {}) const override;

  const InformationOptions& options() const { return options_; }
  const std::vector<Eigen::VectorXd>& locations() const;
  // Y_T at every location (in the order of locations()).
  std::vector<double> FinalInformation(const Trajectory& q) const;
  InformationStatistics Statistics(const Trajectory& q) const;

 private:
  struct Impl;
  InformationOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vigil

#endif  // VIGIL_INFORMATION_OBJECTIVE_H_
