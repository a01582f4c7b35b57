#include "support/heap_counter.h"

#include <cstdlib>
#include <new>

namespace vigil::test_support {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

}  // namespace vigil::test_support

void* operator new(std::size_t size) {
  if (vigil::test_support::counting) ++vigil::test_support::allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
// GCC flags free() on memory from our own operator new as mismatched: it is
// not, since that operator new calls malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
