// The minimum-uncertainty mapping objective (paper section V).
//
// Each map location c_l carries the information Y[l] (inverse variance) of a
// scalar field that follows a random walk with variance q per step.  A
// position x measures location l with information K G(|c_l - x|^2).  The
// cost rewards the softly smallest final information, so minimising it
// drives the team to leave no location poorly observed.  Formulas, fusion
// modes, cost and complexity: docs/objective.md.
#ifndef VIGIL_INFORMATION_OBJECTIVE_H_
#define VIGIL_INFORMATION_OBJECTIVE_H_

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vigil/objective.h"

namespace vigil {

class Trajectory;

enum class Fusion {
  kJoint,     // one filter; all agents measured at the same step (Eq. 15)
  kPerAgent,  // one filter per agent over its own steps; final maps summed
              // (what the authors' toolbox computed)
};

// Regular grid points min + k * spacing (k = 0, 1, ... per axis) that are
// at most max + 1e-9 in every coordinate.  Dimension 2 or 3.
struct MapGrid {
  Eigen::VectorXd min, max;  // inclusive corners
  double spacing = 1.0;
};

struct InformationOptions {
  // Map locations c_l: an explicit list, or a grid (set exactly one).  Grid
  // points are ordered with the first coordinate fastest: index = ix + nx *
  // (iy + ny * iz).
  std::vector<Eigen::VectorXd> locations;
  std::optional<MapGrid> grid;
  double sigma = 1.0;           // RBF width: K exp(-|c - q|^2 / (2 sigma^2))
  double gain = 1.0;            // K
  double process_noise = 0.01;  // q of the random walk (diagonal Q = q I)
  Fusion fusion = Fusion::kJoint;
  double softmin_temperature = 1.0;  // beta
  // Zero information beyond this distance r: G is multiplied by a quintic
  // smootherstep in d^2 over [(0.8 r)^2, r^2] (C2).  Unset = exact RBF over
  // all locations.  Setting it makes an evaluation O(n T k), k = locations
  // within r of a position, instead of O(n T locations).
  std::optional<double> sensor_range;
  // Which steps measure: 1..T-1 always; step 0 and step T when these are set.
  // Defaults follow the authors' toolbox (fixed start and goal not measured).
  // The final map is Y at the last measured step.
  bool measure_start = false;
  bool measure_goal = false;
  double weight = 1.0;  // cost = -weight * softmin(Y_T); must be >= 0

  // Empty when valid, else a message naming the field, e.g.
  // "sigma = -1: must be > 0".
  std::string Validate() const;
};

struct InformationStatistics {
  double min = 0, max = 0, mean = 0;  // exact, over all locations of Y_T
  double softmin = 0;                 // -(1/beta) log sum_l exp(-beta Y_T[l])
};

// Cost = -weight * softmin_beta(Y_T), Y from the information-form Kalman
// filter Y_j = Y_{j-1} / (1 + q Y_{j-1}) + I_j(q).
//
// Thread-safe: every method is const and keeps its buffers per call.
// Methods taking a Trajectory throw std::invalid_argument when its
// dimension differs from the map's.
class InformationObjective : public ObjectiveTerm {
 public:
  // Throws std::invalid_argument with the Validate() message when invalid.
  explicit InformationObjective(InformationOptions options);
  ~InformationObjective() override;

  std::string name() const override { return "information"; }
  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& options = {}) const override;
  // Adds, for every measured position, the exact Hessian block of the cost
  // with respect to that position alone (all others held), projected onto
  // the PSD cone (negative eigenvalues set to zero).  Unmeasured positions
  // get nothing.
  void AddCurvature(const Trajectory& q, double* blocks,
                    const EvaluateOptions& options = {}) const override;

  const InformationOptions& options() const { return options_; }
  int dimension() const;  // of the map (and of the trajectories)
  const std::vector<Eigen::VectorXd>& locations() const;
  // Y_T at every location (in the order of locations()).
  std::vector<double> FinalInformation(
      const Trajectory& q, const EvaluateOptions& options = {}) const;
  InformationStatistics Statistics(const Trajectory& q,
                                   const EvaluateOptions& options = {}) const;

 private:
  struct Impl;
  InformationOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vigil

#endif  // VIGIL_INFORMATION_OBJECTIVE_H_
