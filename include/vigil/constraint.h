// The constraint interface of generalised ADMM: a map D(q) with a cheap
// Euclidean projection onto a simple set Z.  The problem is feasible when
// D(q) lies in Z for every constraint.
#ifndef VIGIL_CONSTRAINT_H_
#define VIGIL_CONSTRAINT_H_

#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "vigil/constraint_spec.h"

namespace vigil {

class Trajectory;
namespace internal {
template <class Base, class Spec>
class BuiltinConstraint;
}  // namespace internal

// One position of the trajectory: agent index and step (0..T).
struct PositionRef {
  int agent = 0;
  int step = 0;
  bool operator==(const PositionRef&) const = default;
};

// A vector function of the trajectory made of small terms.
//
// Term t reads the positions of its stencil (a few agents x steps) and
// writes term_rows(t) values; its Jacobian is dense over the stencil.
// Keeping terms small keeps the Gauss-Newton normal matrix sparse.  The
// term list is fixed after construction, except that a constraint's
// UpdateTerms() may append terms (never remove or reorder them).
class StencilFunction {
 public:
  explicit StencilFunction(int dimension) : dimension_(dimension) {}
  virtual ~StencilFunction() = default;
  StencilFunction& operator=(const StencilFunction&) = delete;

  int dimension() const { return dimension_; }
  int num_terms() const { return static_cast<int>(row_offsets_.size()) - 1; }
  int num_rows() const { return row_offsets_.back(); }
  int term_rows(int t) const { return row_offsets_[t + 1] - row_offsets_[t]; }
  int row_offset(int t) const { return row_offsets_[t]; }
  std::span<const PositionRef> term_stencil(int t) const {
    return {stencil_.data() + stencil_offsets_[t],
            stencil_.data() + stencil_offsets_[t + 1]};
  }

  // Evaluates term t.  x holds the stencil's positions packed
  // (stencil size x dimension).  Writes term_rows(t) values to d and, when
  // jacobian is not null, the row-major term_rows(t) x (stencil size x
  // dimension) Jacobian.  Must be thread-safe (const, no shared state).
  virtual void EvaluateTerm(int t, const double* x, double* d,
                            double* jacobian) const = 0;

 protected:
  // Registers a term reading `stencil` and writing `rows` values.
  void AddTerm(std::span<const PositionRef> stencil, int rows) {
    stencil_.insert(stencil_.end(), stencil.begin(), stencil.end());
    stencil_offsets_.push_back(static_cast<int>(stencil_.size()));
    row_offsets_.push_back(row_offsets_.back() + rows);
  }
  // For a Constraint's Clone(): the copy has the same terms.
  StencilFunction(const StencilFunction&) = default;

 private:
  int dimension_;
  std::vector<PositionRef> stencil_;
  std::vector<int> stencil_offsets_{0};
  std::vector<int> row_offsets_{0};
};

// How a term update may be cut short (Constraint::UpdateTerms).
struct TermUpdateOptions {
  // Polled between chunks of the update (an agent's units, a step's pairs);
  // once it returns true the update returns with the terms appended so far,
  // and a later update appends the rest.  Empty: the update runs to its end.
  std::function<bool()> cancel;
  bool Cancelled() const { return cancel && cancel(); }
};

// A named constraint D(q) in Z, D a StencilFunction.
//
// The projection onto Z acts on the whole of D at once, so a set like "some
// step of the window is close" (a union) is projected exactly even though
// its terms are separate.
class Constraint : public StencilFunction {
 public:
  Constraint(std::string name, int dimension)
      : StencilFunction(dimension), name_(std::move(name)) {}

  const std::string& name() const { return name_; }
  // Short kind name: "travel", "zone", "waypoint", "meeting", "bounds",
  // "separation", or a user's own.
  virtual std::string type() const = 0;

  // Euclidean projection of v (num_rows() values) onto Z, written to z.
  // z and v may be the same array.
  virtual void Project(const double* v, double* z) const = 0;

  // Appends terms that the trajectory q makes relevant (e.g. pairs of
  // agents that came close): DoUpdateTerms().  Returns true when terms were
  // added; the solver then rebuilds the sparsity pattern.
  bool UpdateTerms(const Trajectory& q, const TermUpdateOptions& options = {}) {
    return DoUpdateTerms(q, options);
  }

  // Appends the term that reads `stencil`, one that UpdateTerms() could
  // have appended, when the constraint lacks it: how a saved solver state
  // gives a new copy of the problem the terms a solve appended.  Returns
  // false (nothing appended) for any other stencil, and always for a
  // constraint whose terms are fixed.
  virtual bool RestoreTerm(std::span<const PositionRef> /*stencil*/) {
    return false;
  }

  // A copy with the same terms and parameters, to which a solver appends
  // the terms of its solve, so that the problem solved keeps its own.  A
  // constraint whose terms change (it overrides DoUpdateTerms or
  // RestoreTerm) must override it; the default, null, says that the terms
  // never change: solvers then share the constraint and never update it.
  virtual std::unique_ptr<Constraint> Clone() const { return nullptr; }

  // The parameters of a built-in kind, which tools read through it; null
  // for a user's constraint.  Only the built-in classes can set it, so a
  // spec alternative always names the constraint's class (Spec::Class).
  const ConstraintSpec* spec() const { return spec_; }

  // Whether Project() acts on each term alone (SeparableConstraint); the
  // solver then gives every row its own multiplier, else one for the set.
  virtual bool separable() const { return false; }

 protected:
  Constraint(const Constraint&) = default;
  // UpdateTerms(): appends the terms q makes relevant, polling
  // options.cancel between chunks of the work.  The default appends none.
  virtual bool DoUpdateTerms(const Trajectory& /*q*/,
                             const TermUpdateOptions& /*options*/) {
    return false;
  }

 private:
  template <class Base, class Spec>
  friend class internal::BuiltinConstraint;

  std::string name_;
  const ConstraintSpec* spec_ = nullptr;
};

// A constraint whose set is a product of per-term sets, so that each term is
// projected on its own (travel bounds, zones, keep-in boxes, separation).
class SeparableConstraint : public Constraint {
 public:
  using Constraint::Constraint;
  bool separable() const final { return true; }
  // Projection of term t's values v (term_rows(t)) onto its set.
  virtual void ProjectTerm(int t, const double* v, double* z) const = 0;
  void Project(const double* v, double* z) const override {
    for (int t = 0; t < num_terms(); ++t) {
      ProjectTerm(t, v + row_offset(t), z + row_offset(t));
    }
  }
};

// A constraint whose set is a union of per-term sets: D(q) is in Z when
// the values of some term t lie in its member set Z_t (a meeting at some
// step, a waypoint passed on some segment).  The Euclidean projection onto
// such a union is exact and moves only the nearest member: when some term
// is in its member set nothing moves; otherwise the term nearest its member
// set (the first of equals) is projected onto it and the others are kept.
class UnionConstraint : public Constraint {
 public:
  using Constraint::Constraint;
  // How far term t's values v (term_rows(t)) lie outside its member set: the
  // Euclidean distance to it, <= 0 inside.
  virtual double MemberGap(int t, const double* v) const = 0;
  // Projection of term t's values v onto its member set.
  virtual void ProjectMember(int t, const double* v, double* z) const = 0;
  void Project(const double* v, double* z) const final;
};

namespace internal {

// The base of the built-in kinds: Base (SeparableConstraint or
// UnionConstraint) with
// its Spec, validated by the constructor (which throws std::invalid_argument
// "'<name>': <Spec::Validate() message>").
template <class Base, class Spec>
class BuiltinConstraint : public Base {
 public:
  // This kind's parameters (the alternative that spec() holds).
  const Spec& params() const { return *std::get_if<Spec>(&own_spec_); }

 protected:
  BuiltinConstraint(std::string name, int dimension, Spec spec)
      : Base(std::move(name), dimension), own_spec_(std::move(spec)) {
    const std::string message = params().Validate();
    if (!message.empty()) {
      throw std::invalid_argument("'" + this->name() + "': " + message);
    }
    Constraint::spec_ = &own_spec_;
  }
  // The copy's spec() is its own.
  BuiltinConstraint(const BuiltinConstraint& other)
      : Base(other), own_spec_(other.own_spec_) {
    Constraint::spec_ = &own_spec_;
  }

 private:
  ConstraintSpec own_spec_;
};

}  // namespace internal

}  // namespace vigil

#endif  // VIGIL_CONSTRAINT_H_
