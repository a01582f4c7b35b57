// A built-in constraint as its concrete class, checked against its spec.
//
// Sites that handle every kind (the verifier, the renderer) std::visit the
// spec with one overload per spec type, so a new ConstraintSpec
// alternative makes the compiler name each of them.  KindIf() serves sites
// that read one kind and pass over the others (initial repair, free space,
// the observation schedule, presolve, secure solve); the cast is exact
// because only Spec::Class's constructor (through BuiltinConstraint) sets
// a spec of that alternative.  Spec::Class must be complete where KindIf
// is used: include the kind's header there.
#ifndef VIGIL_CONSTRAINTS_BUILTIN_KIND_H_
#define VIGIL_CONSTRAINTS_BUILTIN_KIND_H_

#include <variant>

#include "vigil/constraints.h"
#include "vigil/reach_set_constraint.h"

namespace vigil::internal {

// c as Spec's class when c is of that kind, else null.
template <class Spec>
const typename Spec::Class* KindIf(const Constraint& c) {
  if (c.spec() == nullptr || !std::holds_alternative<Spec>(*c.spec())) {
    return nullptr;
  }
  return static_cast<const typename Spec::Class*>(&c);
}

// The same for a constraint the caller may change (the solver's presolve
// restricts the segments of waypoints).
template <class Spec>
typename Spec::Class* KindIf(Constraint& c) {
  return const_cast<typename Spec::Class*>(
      KindIf<Spec>(static_cast<const Constraint&>(c)));
}

}  // namespace vigil::internal

#endif  // VIGIL_CONSTRAINTS_BUILTIN_KIND_H_
