// The `solver:` section of a scenario: SolverOptions overrides by field name.
#ifndef VIGIL_IO_SOLVER_OPTIONS_FIELDS_H_
#define VIGIL_IO_SOLVER_OPTIONS_FIELDS_H_

#include "io/yaml_field.h"
#include "vigil/solver.h"

namespace vigil::internal {

// Reads every key of `solver` into the SolverOptions field of the same name
// and validates the result (SolverOptions::Validate).  Fails on unknown
// keys and on values of the wrong type.
void ReadSolverOptions(const YamlField& solver, SolverOptions* options);

}  // namespace vigil::internal

#endif  // VIGIL_IO_SOLVER_OPTIONS_FIELDS_H_
