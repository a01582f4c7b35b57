// The q-step's damping policy: Levenberg-Marquardt's lambda and its update
// from the gain ratio of each trial (Nielsen's rule, as in Ceres'
// LevenbergMarquardtStrategy with the trust radius 1 / lambda).
#ifndef VIGIL_SOLVER_LEVENBERG_MARQUARDT_DAMPING_H_
#define VIGIL_SOLVER_LEVENBERG_MARQUARDT_DAMPING_H_

namespace vigil::internal {

class LevenbergMarquardtDamping {
 public:
  struct Options {
    double initial = 1e-4;
    double min = 1e-12;
    double max = 1e12;
    // Each q-step starts at most here: after a q-step whose trials were all
    // rejected lambda sits at its cap, and every later q-step would stall.
    double max_start = 1.0;
    // A trial is accepted when actual > min_gain_ratio * predicted.
    double min_gain_ratio = 1e-3;
    // A rejection raises lambda to at least this: after good steps lambda
    // may sit near min, where doubling would take many trials (each an
    // objective evaluation) to change the step at all.
    double reject_floor = 0.0;
    // lambda *= this when the damped matrix is not positive definite.
    double not_positive_definite_factor = 10.0;
  };

  explicit LevenbergMarquardtDamping(const Options& options);

  double lambda() const { return lambda_; }
  // A warm start's lambda (the last q-step's).
  void set_lambda(double lambda) { lambda_ = lambda; }

  // A new q-step: lambda = min(lambda, max_start).
  void StartQStep();
  // A new step: the next rejection raises lambda by 2 (then 4, 8, ...).
  void StartStep() { growth_ = 2.0; }
  // Whether a finite trial with these decreases of F is accepted.
  bool Accepts(double actual, double predicted) const;
  // An accepted trial of gain ratio gain = actual / predicted:
  // lambda *= max(1/3, 1 - (2 gain - 1)^3), at least min.  A good model
  // (gain near 1) thus lets the next step go three times as far.
  void Accept(double gain);
  // A rejected trial: lambda = max(lambda * growth, reject_floor),
  // growth *= 2, at most max.
  void Reject();
  // The damped matrix was not positive definite: lambda *= 10, at most max.
  void NotPositiveDefinite();

 private:
  Options options_;
  double lambda_;
  double growth_ = 2.0;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_LEVENBERG_MARQUARDT_DAMPING_H_
