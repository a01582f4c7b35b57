// Dispatch on the built-in constraint kinds through their specs.
//
// VisitBuiltin() is exhaustive: a visitor without an overload for some
// kind does not compile, so a new ConstraintSpec alternative makes the
// compiler name every site that must handle each kind (the verifier and
// the renderer).  KindIf() serves sites that read one kind and pass over
// the others (initial repair, free space, the observation schedule,
// presolve, secure solve).
#ifndef VIGIL_CONSTRAINTS_BUILTIN_KIND_H_
#define VIGIL_CONSTRAINTS_BUILTIN_KIND_H_

#include <type_traits>
#include <variant>

#include "vigil/constraints.h"
#include "vigil/reach_set_constraint.h"

namespace vigil::internal {

// The lambdas' call operators as one overload set.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// Clang before 17 does not deduce an aggregate's template arguments.
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// visitor(const Spec::Class&) for a built-in constraint c (c.spec() not
// null).  The cast is exact: only Spec::Class's constructor (through
// BuiltinConstraint) sets a spec of that alternative.
template <class Visitor>
decltype(auto) VisitBuiltin(const Constraint& c, Visitor&& visitor) {
  return std::visit(
      [&](const auto& spec) -> decltype(auto) {
        using Class = typename std::decay_t<decltype(spec)>::Class;
        return visitor(static_cast<const Class&>(c));
      },
      *c.spec());
}

// c as Spec's class when c is of that kind, else null.
template <class Spec>
const typename Spec::Class* KindIf(const Constraint& c) {
  if (c.spec() == nullptr || !std::holds_alternative<Spec>(*c.spec())) {
    return nullptr;
  }
  return static_cast<const typename Spec::Class*>(&c);
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_BUILTIN_KIND_H_
