// Static partition of an index range over threads, shared by the objective
// and the solver.
#ifndef VIGIL_COMMON_PARALLEL_FOR_H_
#define VIGIL_COMMON_PARALLEL_FOR_H_

#include <algorithm>
#include <cstdint>
#include <system_error>
#include <thread>
#include <type_traits>
#include <vector>

#include "common/worker_pool.h"

namespace vigil::internal {

// Number of chunks ParallelFor uses for n items: at most num_threads, and
// no chunk smaller than min_items_per_chunk (tiny work is not worth a thread).
inline int NumChunks(int num_threads, int64_t n,
                     int64_t min_items_per_chunk = 1) {
  const int64_t by_size = std::max<int64_t>(n / min_items_per_chunk, 1);
  return static_cast<int>(std::clamp<int64_t>(num_threads, 1, by_size));
}

// Calls f(begin, end, chunk) for NumChunks(...) contiguous pieces of [0, n),
// chunk 0 on the calling thread.  Callers make each item's result
// independent of the partition (outputs owned by items, or per-chunk
// scratch), which is what keeps results bit-identical for any thread count.
// f must not throw.  The chunks run on the process's WorkerPool (no thread
// started, nothing allocated once it has enough workers); when the pool is
// busy (concurrent or nested loops) on threads started for this call.
template <class F>
void ParallelFor(int num_threads, int64_t n, F&& f,
                 int64_t min_items_per_chunk = 1) {
  const int64_t chunks = NumChunks(num_threads, n, min_items_per_chunk);
  auto bound = [&](int64_t c) { return n * c / chunks; };
  if (chunks == 1) {
    f(int64_t{0}, n, 0);
    return;
  }
  struct Loop {
    std::remove_reference_t<F>* f;
    int64_t n, chunks;
  } loop{&f, n, chunks};
  const WorkerPool::Task run_chunk = [](void* context, int64_t c) {
    const Loop& l = *static_cast<const Loop*>(context);
    (*l.f)(l.n * c / l.chunks, l.n * (c + 1) / l.chunks, static_cast<int>(c));
  };
  if (WorkerPool::Instance().TryRun(chunks, run_chunk, &loop)) return;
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

}  // namespace vigil::internal

#endif  // VIGIL_COMMON_PARALLEL_FOR_H_
