// A fork-join loop over fixed partitions, for work whose outputs are
// disjoint per item: the result is then independent of the thread count.
#ifndef VIGIL_SOLVER_PARALLEL_FOR_H_
#define VIGIL_SOLVER_PARALLEL_FOR_H_

#include <algorithm>
#include <thread>
#include <vector>

namespace vigil::internal {

// Calls fn(begin, end, thread) on contiguous chunks of [0, num_items), one
// chunk per thread; thread 0 runs on the caller.  fn must write only to
// outputs owned by its items (or to per-thread scratch indexed by thread).
template <class Fn>
void ParallelFor(int num_threads, int num_items, const Fn& fn) {
  const int threads = std::max(1, std::min(num_threads, num_items / 64 + 1));
  if (threads == 1) {
    fn(0, num_items, 0);
    return;
  }
  std::vector<std::jthread> workers;
  workers.reserve(threads - 1);
  const auto chunk = [&](int i) {
    return static_cast<int>(static_cast<long long>(num_items) * i / threads);
  };
  for (int t = 1; t < threads; ++t) {
    workers.emplace_back([&, t] { fn(chunk(t), chunk(t + 1), t); });
  }
  fn(chunk(0), chunk(1), 0);
}

}  // namespace vigil::internal

#endif  // VIGIL_SOLVER_PARALLEL_FOR_H_
