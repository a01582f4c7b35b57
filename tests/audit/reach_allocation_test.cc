// The reach-set constraint's EvaluateTerm and Project allocate nothing (the
// solver calls them in its inner loops).  Heap allocations are counted by
// tests/support/heap_counter.cc.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "audit/random_zones.h"
#include "support/heap_counter.h"
#include "vigil/reach_set_constraint.h"

using vigil::test_support::allocations;
using vigil::test_support::counting;

namespace vigil {
namespace {

TEST(ReachAllocationTest, EvaluateAndProjectDoNotAllocate) {
  for (int dim : {2, 3}) {
    std::mt19937 rng(41 + dim);
    std::vector<ProtectedZone> zones;
    for (const char* name : {"z0", "z1", "z2"}) {
      zones.push_back(
          {name, testing::RandomBoundedZone(
                     rng, dim, testing::RandomPoint(rng, dim, -3, 3))});
    }
    const ReachSetConstraint c("reach", dim, 0, 1, 4, 1.0, zones, 0.2);
    std::vector<double> x(2 * dim), d(c.num_rows()), z(c.num_rows()),
        jacobian(2 * dim);
    std::uniform_real_distribution<double> u(-6.0, 6.0);
    long during = 0;
    for (int trial = 0; trial < 50; ++trial) {
      for (double& xi : x) xi = u(rng);
      counting = true;
      for (int t = 0; t < c.num_terms(); ++t) {
        c.EvaluateTerm(t, x.data(), d.data() + t, jacobian.data());
        c.EvaluateTerm(t, x.data(), d.data() + t, nullptr);
      }
      c.Project(d.data(), z.data());
      counting = false;
      during += allocations.exchange(0);
    }
    EXPECT_EQ(during, 0) << "dimension " << dim;
  }
}

}  // namespace
}  // namespace vigil
