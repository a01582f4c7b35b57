// Objective terms: smooth costs of the trajectory, minimised by the solver.
// (Vigil maximises information by minimising its negative.)
#ifndef VIGIL_OBJECTIVE_H_
#define VIGIL_OBJECTIVE_H_

#include <atomic>
#include <string>

namespace vigil {

class Trajectory;
class StencilFunction;

struct EvaluateOptions {
  int num_threads = 1;  // results must be bit-identical for any value
  // When not null and set (during or before the call), the caller no
  // longer needs the result: an evaluation may stop early and return an
  // unspecified cost, gradient or curvature, which the caller discards.
  // The solver passes its stop flag here, so that a stop request does not
  // wait for a whole evaluation.
  const std::atomic<bool>* cancel = nullptr;
};

class ObjectiveTerm {
 public:
  virtual ~ObjectiveTerm() = default;
  virtual std::string name() const = 0;

  // Cost at q.  When gradient is not null, ADDS dcost/dq to it (same layout
  // and size as q.data(); entries of fixed positions are ignored by callers).
  virtual double Evaluate(const Trajectory& q, double* gradient,
                          const EvaluateOptions& options = {}) const = 0;

  // ADDS a positive semi-definite approximation of the cost's Hessian,
  // restricted to dimension x dimension blocks per position, to `blocks`:
  // block of (agent, step) starts at blocks[q.Offset(agent, step) * dim],
  // row-major.  The default adds nothing (the solver's damping then rules).
  virtual void AddCurvature(const Trajectory& /*q*/, double* /*blocks*/,
                            const EvaluateOptions& /*options*/ = {}) const {}

  // Least-squares structure, when the cost is 1/2 |r(q)|^2 for a stencil
  // function r: the solver then adds the Gauss-Newton matrix J_r^T J_r,
  // coupling across positions included.  Null otherwise.
  virtual const StencilFunction* residuals() const { return nullptr; }
};

}  // namespace vigil

#endif  // VIGIL_OBJECTIVE_H_
