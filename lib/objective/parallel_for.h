// Static partition of an index range over std::threads.
#ifndef VIGIL_OBJECTIVE_PARALLEL_FOR_H_
#define VIGIL_OBJECTIVE_PARALLEL_FOR_H_

#include <algorithm>
#include <cstdint>
#include <system_error>
#include <thread>
#include <vector>

namespace vigil::internal {

// Calls f(begin, end, chunk) for `chunks` contiguous pieces of [0, n),
// chunks = min(num_threads, n), chunk 0 on the calling thread.  Callers make
// each item's result independent of the partition, which is what keeps
// results bit-identical for any thread count.  f must not throw.
template <class F>
void ParallelFor(int num_threads, int64_t n, F&& f) {
  const int64_t chunks =
      std::clamp<int64_t>(num_threads, 1, std::max<int64_t>(n, 1));
  auto bound = [&](int64_t c) { return n * c / chunks; };
  if (chunks == 1) {
    f(int64_t{0}, n, 0);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(chunks - 1);
  for (int64_t c = 1; c < chunks; ++c) {
    try {
      pool.emplace_back(
          [&f, &bound, c] { f(bound(c), bound(c + 1), static_cast<int>(c)); });
    } catch (const std::system_error&) {
      f(bound(c), bound(c + 1), static_cast<int>(c));  // no thread: run here
    }
  }
  f(bound(0), bound(1), 0);
  for (auto& t : pool) t.join();
}

// Number of chunks ParallelFor uses for n items.
inline int NumChunks(int num_threads, int64_t n) {
  return static_cast<int>(
      std::clamp<int64_t>(num_threads, 1, std::max<int64_t>(n, 1)));
}

}  // namespace vigil::internal

#endif  // VIGIL_OBJECTIVE_PARALLEL_FOR_H_
