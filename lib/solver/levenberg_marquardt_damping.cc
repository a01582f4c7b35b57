#include "solver/levenberg_marquardt_damping.h"

#include <algorithm>
#include <cmath>

namespace vigil::internal {

LevenbergMarquardtDamping::LevenbergMarquardtDamping(const Options& options)
    : options_(options),
      lambda_(std::clamp(options.initial, options.min, options.max)) {}

void LevenbergMarquardtDamping::StartQStep() {
  lambda_ = std::min(lambda_, options_.max_start);
  growth_ = 2.0;
}

bool LevenbergMarquardtDamping::Accepts(double actual, double predicted) const {
  return predicted > 0.0 && actual > options_.min_gain_ratio * predicted;
}

void LevenbergMarquardtDamping::Accept(double gain) {
  const double factor =
      std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3));
  lambda_ = std::max(options_.min, lambda_ * factor);
  growth_ = 2.0;
}

void LevenbergMarquardtDamping::Reject() {
  lambda_ = std::min(options_.max,
                     std::max(lambda_ * growth_, options_.reject_floor));
  growth_ *= 2.0;
}

void LevenbergMarquardtDamping::NotPositiveDefinite() {
  lambda_ =
      std::min(options_.max, lambda_ * options_.not_positive_definite_factor);
}

}  // namespace vigil::internal
