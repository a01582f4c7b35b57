// The allocation tests are only as strong as the counter: it must count
// operator new and the heap allocations that bypass it (Eigen's dynamic
// matrices call malloc directly).
#include "support/heap_counter.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <vector>

namespace vigil::test_support {
namespace {

// Stores a pointer where the optimiser cannot see it unused, so that an
// allocation cannot be elided.
void* volatile sink = nullptr;
void Escape(void* p) { sink = p; }

template <typename Allocate>
long AllocationsOf(Allocate allocate) {
  allocations = 0;
  counting = true;
  allocate();
  counting = false;
  return allocations;
}

TEST(HeapCounter, CountsOperatorNew) {
  EXPECT_GE(AllocationsOf([] {
              std::vector<double> v(100);
              Escape(v.data());
            }),
            1);
}

TEST(HeapCounter, CountsEigenDynamicMatrices) {
  if (!kCountsMalloc) GTEST_SKIP() << "AddressSanitizer owns malloc";
  EXPECT_GE(AllocationsOf([] {
              Eigen::VectorXd v = Eigen::VectorXd::Ones(64);
              Escape(v.data());
            }),
            1);
}

TEST(HeapCounter, CountsNothingWithoutAllocation) {
  double stack[8] = {};
  EXPECT_EQ(AllocationsOf([&] { Escape(stack); }), 0);
}

}  // namespace
}  // namespace vigil::test_support
