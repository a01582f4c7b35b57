// A process-wide pool of worker threads behind ParallelFor, so that a
// parallel loop in an iteration starts no thread and allocates nothing
// (threads are created once, when a loop first needs more than exist).
#ifndef VIGIL_COMMON_WORKER_POOL_H_
#define VIGIL_COMMON_WORKER_POOL_H_

#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace vigil::internal {

class WorkerPool {
 public:
  // Runs task(context, c) for c = 1 .. chunks - 1 on pool workers and
  // chunk 0 on the calling thread, and returns when all are done.  Returns
  // false without running anything when the pool is busy (another
  // caller's loop, or a loop nested inside one), cannot start its
  // threads, or lives in a child of the process that started them (fork
  // copies no thread): the caller then runs the chunks some other way.
  using Task = void (*)(void* context, int64_t chunk);
  bool TryRun(int64_t chunks, Task task, void* context);

  static WorkerPool& Instance() {
    static WorkerPool pool;
    return pool;
  }
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

 private:
  WorkerPool() = default;
  bool EnsureWorkers(int64_t count);  // by the caller that set busy_
  void WorkerLoop(int64_t chunk, uint64_t seen);

  std::atomic<bool> busy_{false};  // a loop is running
  const pid_t owner_ = getpid();   // the process whose threads these are
  std::mutex mutex_;
  std::condition_variable start_, done_;
  std::vector<std::thread> workers_;
  Task task_ = nullptr;
  void* context_ = nullptr;
  int64_t chunks_ = 0, pending_ = 0;
  uint64_t generation_ = 0;  // one per loop: wakes the workers
  bool stop_ = false;
};

inline bool WorkerPool::TryRun(int64_t chunks, Task task, void* context) {
  if (getpid() != owner_) return false;
  if (busy_.exchange(true, std::memory_order_acquire)) return false;
  if (!EnsureWorkers(chunks - 1)) {
    busy_.store(false, std::memory_order_release);
    return false;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    context_ = context;
    chunks_ = chunks;
    pending_ = chunks - 1;
    ++generation_;
  }
  start_.notify_all();
  task(context, 0);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
  }
  busy_.store(false, std::memory_order_release);
  return true;
}

inline bool WorkerPool::EnsureWorkers(int64_t count) {
  if (static_cast<int64_t>(workers_.size()) >= count) return true;
  uint64_t seen;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    seen = generation_;  // a new worker waits for the next loop
  }
  try {
    workers_.reserve(count);
    while (static_cast<int64_t>(workers_.size()) < count) {
      const int64_t chunk = static_cast<int64_t>(workers_.size()) + 1;
      workers_.emplace_back([this, chunk, seen] { WorkerLoop(chunk, seen); });
    }
  } catch (const std::exception&) {  // no memory or no thread
    return false;
  }
  return true;
}

// Worker w runs chunk w + 1 of every loop that has that many chunks.
inline void WorkerPool::WorkerLoop(int64_t chunk, uint64_t seen) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    start_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    if (chunk >= chunks_) continue;
    const Task task = task_;
    void* const context = context_;
    lock.unlock();
    task(context, chunk);
    lock.lock();
    if (--pending_ == 0) done_.notify_one();
  }
}

inline WorkerPool::~WorkerPool() {
  if (getpid() != owner_) return;  // a forked child: no thread to join
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

}  // namespace vigil::internal

#endif  // VIGIL_COMMON_WORKER_POOL_H_
