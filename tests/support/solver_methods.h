// The solver's outer methods, for the tests of a contract that holds under
// each: TEST_P over SolverMethod, instantiated with every method.
#ifndef VIGIL_TESTS_SUPPORT_SOLVER_METHODS_H_
#define VIGIL_TESTS_SUPPORT_SOLVER_METHODS_H_

#include <gtest/gtest.h>

#include <string>

#include "vigil/solver.h"

namespace vigil::testing {

inline const auto kEveryMethod =
    ::testing::Values(SolverMethod::kAdmm, SolverMethod::kAugmentedLagrangian);

// The test's name suffix: the method's option value (admm, ...).
inline std::string MethodName(
    const ::testing::TestParamInfo<SolverMethod>& info) {
  return ToString(info.param);
}

// A fixture whose parameter is the method; Options() selects it.
class EveryMethod : public ::testing::TestWithParam<SolverMethod> {
 protected:
  SolverOptions Options() const {
    SolverOptions options;
    options.method = GetParam();
    return options;
  }
};

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SUPPORT_SOLVER_METHODS_H_
