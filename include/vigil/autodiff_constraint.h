// Define a constraint from a templated functor; its Jacobian comes from
// forward-mode automatic differentiation with ceres::Jet.
#ifndef VIGIL_AUTODIFF_CONSTRAINT_H_
#define VIGIL_AUTODIFF_CONSTRAINT_H_

#include <ceres/jet.h>

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "vigil/constraint.h"

namespace vigil {

// Evaluates `functor(x, d)` on Jets to obtain the value and the dense
// row-major Jacobian.  kInputs is the number of scalar inputs (stencil size x
// dimension), kRows the number of outputs.
template <int kInputs, int kRows, class Functor>
void AutoDiffEvaluate(const Functor& functor, const double* x, double* d,
                      double* jacobian) {
  if (jacobian == nullptr) {
    functor(x, d);
    return;
  }
  using Jet = ceres::Jet<double, kInputs>;
  std::array<Jet, kInputs> xj;
  for (int i = 0; i < kInputs; ++i) xj[i] = Jet(x[i], i);
  std::array<Jet, kRows> dj;
  functor(xj.data(), dj.data());
  for (int r = 0; r < kRows; ++r) {
    d[r] = dj[r].a;
    for (int i = 0; i < kInputs; ++i) jacobian[r * kInputs + i] = dj[r].v[i];
  }
}

// A separable constraint built from a functor with
//   template <typename T> void operator()(const T* x, T* d) const;
//     x: kStencil positions of dimension kDim, packed; d: kRows values.
//   void Project(const double* v, double* z) const;
//     Euclidean projection of one term's kRows values onto its set.
// Each AddTerm() call adds one term reading the given positions.
template <class Functor, int kDim, int kStencil, int kRows>
class AutoDiffConstraint : public SeparableConstraint {
 public:
  AutoDiffConstraint(std::string name, std::string type, Functor functor)
      : SeparableConstraint(std::move(name), kDim),
        type_(std::move(type)),
        functor_(std::move(functor)) {}

  void AddTerm(const std::array<PositionRef, kStencil>& stencil) {
    Constraint::AddTerm(stencil, kRows);
  }
  std::string type() const override { return type_; }
  void EvaluateTerm(int /*t*/, const double* x, double* d,
                    double* jacobian) const override {
    AutoDiffEvaluate<kDim * kStencil, kRows>(functor_, x, d, jacobian);
  }
  void ProjectTerm(int /*t*/, const double* v, double* z) const override {
    functor_.Project(v, z);
  }
  const Functor& functor() const { return functor_; }

 private:
  std::string type_;
  Functor functor_;
};

}  // namespace vigil

#endif  // VIGIL_AUTODIFF_CONSTRAINT_H_
