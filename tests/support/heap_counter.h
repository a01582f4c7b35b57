// Counts heap allocations, for tests that an inner loop allocates nothing.
// A program that includes this links tests/support/heap_counter.cc, which
// replaces malloc, calloc, realloc, posix_memalign, aligned_alloc and global
// operator new: while `counting` is set, every allocation adds one to
// `allocations`.  Under AddressSanitizer, which owns malloc, only operator
// new is counted.
#ifndef VIGIL_TESTS_SUPPORT_HEAP_COUNTER_H_
#define VIGIL_TESTS_SUPPORT_HEAP_COUNTER_H_

#include <atomic>

namespace vigil::test_support {

extern std::atomic<bool> counting;
extern std::atomic<long> allocations;
// False under AddressSanitizer, where only operator new is counted.
extern const bool kCountsMalloc;

}  // namespace vigil::test_support

#endif  // VIGIL_TESTS_SUPPORT_HEAP_COUNTER_H_
