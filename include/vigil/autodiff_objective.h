// User objective terms from a templated residual functor (autodiff).
#ifndef VIGIL_AUTODIFF_OBJECTIVE_H_
#define VIGIL_AUTODIFF_OBJECTIVE_H_

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "vigil/autodiff_constraint.h"
#include "vigil/objective.h"
#include "vigil/trajectory.h"

namespace vigil {

// cost = 1/2 * weight * sum over stencil instances of |r(x)|^2, with
//   template <typename T> void operator()(const T* x, T* r) const;
// x: kStencil positions of dimension kDim, packed; r: kRows residuals.
// Example: kStencil = 2, r = x1 - x0 gives the sum of squared step lengths.
template <class Functor, int kDim, int kStencil, int kRows>
class AutoDiffObjectiveTerm : public ObjectiveTerm {
 public:
  AutoDiffObjectiveTerm(std::string name, Functor functor, double weight = 1.0)
      : name_(std::move(name)), residuals_(std::move(functor), weight) {}

  void AddStencil(const std::array<PositionRef, kStencil>& stencil) {
    residuals_.Add(stencil);
  }
  std::string name() const override { return name_; }
  const StencilFunction* residuals() const override { return &residuals_; }

  double Evaluate(const Trajectory& q, double* gradient,
                  const EvaluateOptions& /*options*/ = {}) const override {
    constexpr int kIn = kDim * kStencil;
    std::array<double, kIn> x;
    std::array<double, kRows> r;
    std::array<double, kRows * kIn> jac;
    double cost = 0.0;
    for (int t = 0; t < residuals_.num_terms(); ++t) {
      auto stencil = residuals_.term_stencil(t);
      for (int s = 0; s < kStencil; ++s) {
        const double* p = q.at(stencil[s].agent, stencil[s].step);
        for (int c = 0; c < kDim; ++c) x[s * kDim + c] = p[c];
      }
      residuals_.EvaluateTerm(t, x.data(), r.data(),
                              gradient ? jac.data() : nullptr);
      for (int i = 0; i < kRows; ++i) cost += 0.5 * r[i] * r[i];
      if (!gradient) continue;
      for (int s = 0; s < kStencil; ++s) {
        double* g = gradient + q.Offset(stencil[s].agent, stencil[s].step);
        for (int c = 0; c < kDim; ++c) {
          for (int i = 0; i < kRows; ++i) {
            g[c] += jac[i * kIn + s * kDim + c] * r[i];
          }
        }
      }
    }
    return cost;
  }

 private:
  // The residuals, scaled by sqrt(weight) so that cost = 1/2 |r|^2.
  class Residuals : public StencilFunction {
   public:
    Residuals(Functor functor, double weight)
        : StencilFunction(kDim),
          functor_(std::move(functor)),
          scale_(std::sqrt(weight)) {}
    void Add(const std::array<PositionRef, kStencil>& stencil) {
      AddTerm(stencil, kRows);
    }
    void EvaluateTerm(int /*t*/, const double* x, double* d,
                      double* jacobian) const override {
      AutoDiffEvaluate<kDim * kStencil, kRows>(functor_, x, d, jacobian);
      for (int i = 0; i < kRows; ++i) d[i] *= scale_;
      if (jacobian) {
        for (int i = 0; i < kRows * kDim * kStencil; ++i) jacobian[i] *= scale_;
      }
    }

   private:
    Functor functor_;
    double scale_;
  };

  std::string name_;
  Residuals residuals_;
};

}  // namespace vigil

#endif  // VIGIL_AUTODIFF_OBJECTIVE_H_
