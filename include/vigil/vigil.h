// Umbrella header of the Vigil library.
#ifndef VIGIL_VIGIL_H_
#define VIGIL_VIGIL_H_

#include "vigil/audit.h"
#include "vigil/autodiff_constraint.h"
#include "vigil/autodiff_objective.h"
#include "vigil/constraint.h"
#include "vigil/constraints.h"
#include "vigil/generator.h"
#include "vigil/geometry.h"
#include "vigil/information_objective.h"
#include "vigil/memory_estimate.h"
#include "vigil/objective.h"
#include "vigil/plan.h"
#include "vigil/problem.h"
#include "vigil/reach_set_constraint.h"
#include "vigil/render.h"
#include "vigil/scenario.h"
#include "vigil/secure_solve.h"
#include "vigil/solver.h"
#include "vigil/trajectory.h"
#include "vigil/verifier.h"
#include "vigil/version.h"

#endif  // VIGIL_VIGIL_H_
