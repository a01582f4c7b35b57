// ParallelFor on the process's worker pool: every item exactly once, nested
// and concurrent loops (the pool's fallback), no allocation once warm.
#include "common/parallel_for.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "support/heap_counter.h"

namespace vigil::internal {
namespace {

// Visits [0, n) with ParallelFor and returns how often each item was seen.
std::vector<int> VisitCounts(int threads, int64_t n) {
  std::vector<int> seen(n, 0);
  ParallelFor(threads, n, [&](int64_t b, int64_t e, int) {
    for (int64_t i = b; i < e; ++i) ++seen[i];
  });
  return seen;
}

TEST(ParallelFor, VisitsEveryItemOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    for (int64_t n : {0, 1, 2, 7, 1000}) {
      const std::vector<int> seen = VisitCounts(threads, n);
      for (int64_t i = 0; i < n; ++i) {
        ASSERT_EQ(seen[i], 1) << threads << " threads, n " << n << ", i " << i;
      }
    }
  }
}

TEST(ParallelFor, ChunksAreTheStaticPartition) {
  std::vector<int> chunk_of(10, -1);
  ParallelFor(3, 10, [&](int64_t b, int64_t e, int chunk) {
    for (int64_t i = b; i < e; ++i) chunk_of[i] = chunk;
  });
  // n * c / chunks: [0, 3), [3, 6), [6, 10).
  EXPECT_EQ(chunk_of, (std::vector<int>{0, 0, 0, 1, 1, 1, 2, 2, 2, 2}));
}

TEST(ParallelFor, NestedLoopsRunEveryInnerItem) {
  std::vector<std::atomic<int>> seen(4 * 50);
  ParallelFor(4, 4, [&](int64_t b, int64_t e, int) {
    for (int64_t outer = b; outer < e; ++outer) {
      ParallelFor(2, 50, [&](int64_t ib, int64_t ie, int) {
        for (int64_t i = ib; i < ie; ++i) ++seen[outer * 50 + i];
      });
    }
  });
  for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
}

TEST(ParallelFor, ConcurrentCallersEachGetTheirOwnResult) {
  constexpr int kCallers = 4, kLoops = 200;
  std::vector<int64_t> sums(kCallers, 0);
  std::vector<std::thread> callers;
  for (int c = 0; c < kCallers; ++c) {
    callers.emplace_back([&sums, c] {
      for (int k = 0; k < kLoops; ++k) {
        std::vector<int64_t> part(3, 0);
        ParallelFor(3, 100 + c, [&](int64_t b, int64_t e, int chunk) {
          for (int64_t i = b; i < e; ++i) part[chunk] += i;
        });
        sums[c] += part[0] + part[1] + part[2];
      }
    });
  }
  for (auto& t : callers) t.join();
  for (int c = 0; c < kCallers; ++c) {
    const int64_t n = 100 + c;
    EXPECT_EQ(sums[c], kLoops * n * (n - 1) / 2) << "caller " << c;
  }
}

// A child of fork() has none of the pool's threads: its loops must not wait
// for them (they would hang; the alarm ends the child then).
TEST(ParallelFor, ForkedChildRunsItsLoops) {
  EXPECT_EQ(VisitCounts(2, 100), std::vector<int>(100, 1));  // pool started
  const pid_t child = fork();
  ASSERT_NE(child, -1);
  if (child == 0) {
    alarm(20);
    const bool ok = VisitCounts(2, 100) == std::vector<int>(100, 1);
    _exit(ok ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child hung or crashed";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(ParallelFor, WarmLoopsAllocateNothing) {
  std::vector<double> out(1000, 0.0);
  auto loop = [&] {
    ParallelFor(2, 1000, [&](int64_t b, int64_t e, int) {
      for (int64_t i = b; i < e; ++i) out[i] += 1.0;
    });
  };
  loop();  // the pool starts its worker here
  test_support::allocations = 0;
  test_support::counting = true;
  for (int k = 0; k < 20; ++k) loop();
  test_support::counting = false;
  EXPECT_EQ(test_support::allocations.load(), 0);
  EXPECT_EQ(out[999], 21.0);
}

}  // namespace
}  // namespace vigil::internal
