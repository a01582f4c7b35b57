// Counts heap allocations, for tests that an inner loop allocates nothing.
// A program that includes this links tests/support/heap_counter.cc, which
// replaces global operator new: while `counting` is set, every call adds one
// to `allocations`.
#ifndef VIGIL_TESTS_SUPPORT_HEAP_COUNTER_H_
#define VIGIL_TESTS_SUPPORT_HEAP_COUNTER_H_

#include <atomic>

namespace vigil::test_support {

extern std::atomic<bool> counting;
extern std::atomic<long> allocations;

}  // namespace vigil::test_support

#endif  // VIGIL_TESTS_SUPPORT_HEAP_COUNTER_H_
