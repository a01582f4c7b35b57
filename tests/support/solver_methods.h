// The solver methods as a gtest parameter: tests that must hold under
// either method instantiate over MethodValues(), named by MethodName.
#ifndef VIGIL_TESTS_SUPPORT_SOLVER_METHODS_H_
#define VIGIL_TESTS_SUPPORT_SOLVER_METHODS_H_

#include <gtest/gtest.h>

#include <string>

#include "vigil/solver.h"

namespace vigil::testing {

inline auto MethodValues() {
  return ::testing::Values(SolverMethod::kAdmm,
                           SolverMethod::kAugmentedLagrangian);
}

inline std::string MethodName(
    const ::testing::TestParamInfo<SolverMethod>& info) {
  return ToString(info.param);
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SUPPORT_SOLVER_METHODS_H_
