#include "support/heap_counter.h"

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace vigil::test_support {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

}  // namespace vigil::test_support

namespace {

void Count() {
  if (vigil::test_support::counting) ++vigil::test_support::allocations;
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define VIGIL_HEAP_COUNTER_OPERATOR_NEW_ONLY 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VIGIL_HEAP_COUNTER_OPERATOR_NEW_ONLY 1
#endif
#endif

#ifdef VIGIL_HEAP_COUNTER_OPERATOR_NEW_ONLY
const bool vigil::test_support::kCountsMalloc = false;
#else
const bool vigil::test_support::kCountsMalloc = true;
// Eigen's dynamic matrices and C libraries call malloc directly, so the count
// is taken there (glibc lets a program replace its allocation functions; the
// replacements forward to glibc's own).  ASan owns malloc, so under ASan only
// operator new is counted.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  Count();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  Count();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  Count();
  return __libc_realloc(p, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  Count();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : ENOMEM;
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  Count();
  return __libc_memalign(alignment, size);
}
}  // extern "C"
#endif

void* operator new(std::size_t size) {
#ifdef VIGIL_HEAP_COUNTER_OPERATOR_NEW_ONLY
  Count();
#endif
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
