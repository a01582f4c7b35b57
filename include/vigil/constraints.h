// The built-in constraints of paper section VI, one header per kind.  Most
// users add them through Problem's Add* methods; the classes are public so
// that tools (verifier, renderer) can read their parameters, which each
// class holds as its spec (vigil/constraint_spec.h).  Constructors throw
// std::invalid_argument when the spec's Validate() fails or the dimension
// is not 2 or 3.  Term lists, values and projections are documented in
// docs/constraints.md.
#ifndef VIGIL_CONSTRAINTS_H_
#define VIGIL_CONSTRAINTS_H_

#include "vigil/bounds_constraint.h"
#include "vigil/meeting_constraint.h"
#include "vigil/separation_constraint.h"
#include "vigil/travel_bound_constraint.h"
#include "vigil/waypoint_constraint.h"
#include "vigil/zone_constraint.h"

#endif  // VIGIL_CONSTRAINTS_H_
