// A limited-memory BFGS correction of the q-step's sparse model, in the
// compact representation of Byrd, Nocedal and Schnabel (1994, Thm 2.3):
//   B = A - U M^{-1} U^T,  U = [A S, Y],  M = [S^T A S, L; L^T, -D],
// A the sparse model (SPD), S and Y the stored steps and secant vectors
// (oldest first), L the strictly lower triangle of S^T Y and D its
// diagonal.  B is A updated by BFGS with every pair in turn.  The pairs
// learn what A misses of the objective: a step s with objective gradient
// change g_f gives y = A s + theta (g_f - C s), C the objective's block
// curvature in A, theta < 1 only to keep s^T y >= 0.2 s^T A s (Powell's
// damping; B stays positive definite).  Damped systems are solved by
// Woodbury on top of A_d = A + diag (the caller's factorisation):
//   B_d^{-1} b = A_d^{-1} b + V K^{-1} U^T A_d^{-1} b,
//   V = A_d^{-1} U,  K = M - U^T V,
// 2m extra solves per factorisation and O(n m) per solve.  See
// docs/q-step.md.
#ifndef VIGIL_SOLVER_QUASI_NEWTON_CORRECTION_H_
#define VIGIL_SOLVER_QUASI_NEWTON_CORRECTION_H_

#include <Eigen/Dense>
#include <functional>
#include <span>

namespace vigil::internal {

class QuasiNewtonCorrection {
 public:
  // y = A x (or C x) for vectors of the model's size.
  using Product = std::function<void(const double* x, double* y)>;
  // x = A_d^{-1} x in place; false when the solve failed.
  using Solve = std::function<bool(double* x)>;

  // n variables, at most `memory` pairs (0: no correction).
  QuasiNewtonCorrection(int n, int memory);

  int memory() const { return memory_; }
  int num_stored() const { return stored_; }
  // Pairs in the correction built by the last Update (0: B = A).
  int num_used() const { return used_; }
  void Clear();

  // Stores step s and the objective's gradient change along it, dropping
  // the oldest pair when full.  Ignored when s is zero or not finite.
  void AddPair(std::span<const double> step,
               std::span<const double> gradient_change);

  // Builds U and M against the sparse model A (base) holding the block
  // curvature C (curvature).  Pairs with s^T A s <= 0 are left out.
  void Update(const Product& base, const Product& curvature);

  // y += (B - A) x = -U M^{-1} U^T x.
  void AddCorrection(const double* x, double* y) const;

  // V and K for the damped base just factorised; false when a solve fails
  // or K is singular (CorrectSolve then leaves x alone: solve with A_d).
  bool PrepareSolve(const Solve& solve);
  // x = B_d^{-1} b, given x = A_d^{-1} b on entry (B_d = B + A_d - A).
  void CorrectSolve(double* x) const;

 private:
  int Column(int age) const;  // storage column of the age-th oldest pair

  int n_, memory_;
  int stored_ = 0, newest_ = -1, used_ = 0;
  bool solve_ready_ = false;
  Eigen::MatrixXd steps_, gradient_changes_;  // n x memory, circular
  // The used pairs, oldest first: S, A S and Y (n x memory each), and
  // V = A_d^{-1} [A S, Y] (n x 2 memory).
  Eigen::MatrixXd used_steps_, a_steps_, secants_, v_;
  Eigen::MatrixXd m_;  // 2 used x 2 used
  Eigen::FullPivLU<Eigen::MatrixXd> m_lu_, k_lu_;
  Eigen::VectorXd c_s_;
  mutable Eigen::VectorXd t_, z_;
};

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_QUASI_NEWTON_CORRECTION_H_
