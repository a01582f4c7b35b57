// The shipped patrol scenario's layout, built through the public API: a
// courier and a guard 1.6 m apart (out of a 1 m observation range) pass a
// protected vault.  For the secure-solve and solver-lifecycle tests.
#ifndef VIGIL_TESTS_SUPPORT_PATROL_PROBLEM_H_
#define VIGIL_TESTS_SUPPORT_PATROL_PROBLEM_H_

#include <vector>

#include "vigil/audit.h"
#include "vigil/problem.h"

namespace vigil::testing {

// Two agents over 20 steps (1 m per step) and the vault as a zone; *zones
// receives the vault as the protected zone.
inline Problem PatrolProblem(std::vector<ProtectedZone>* zones) {
  Problem problem(2, 20, 1.0);
  problem.AddAgent(
      {"courier", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), {}});
  problem.AddAgent(
      {"guard", Eigen::Vector2d(0, 1.6), Eigen::Vector2d(10, 1.6), {}});
  const ConvexZone vault =
      ConvexZone::Box(Eigen::Vector2d(4, -3), Eigen::Vector2d(6, -2));
  problem.AddZone("vault", vault);
  *zones = {{"vault", vault}};
  return problem;
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SUPPORT_PATROL_PROBLEM_H_
