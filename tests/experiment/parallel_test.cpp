#include "experiment/parallel.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <thread>

namespace wmr {
namespace {

// --jobs 10000 over 10,000 values once started 10,000 threads (614 MB). The pool never has
// more threads than cores, whatever is asked.
TEST(ParallelFor, NeverRunsMoreThreadsThanCores) {
  std::mutex mutex;
  std::set<std::thread::id> threads;
  std::vector<int> done(10'000, 0);
  parallel_for(done.size(), 10'000, [&](std::size_t i) {
    done[i] = 1;
    std::lock_guard lock(mutex);
    threads.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(std::count(done.begin(), done.end(), 1), 10'000);
  EXPECT_GE(threads.size(), 1u);
  EXPECT_LE(threads.size(), available_cores());
}

// A sweep of 3 values on 64 cores has 3 threads, whatever --jobs asks; of 100 values, as many
// as asked, or one per core, never more than the cores.
TEST(ParallelFor, NeverRunsMoreThreadsThanValues) {
  EXPECT_EQ(worker_threads(3, 0, 64), 3u);
  EXPECT_EQ(worker_threads(3, 10, 64), 3u);
  EXPECT_EQ(worker_threads(1, 64, 64), 1u);
  EXPECT_EQ(worker_threads(100, 10, 64), 10u);
  EXPECT_EQ(worker_threads(100, 0, 64), 64u);
  EXPECT_EQ(worker_threads(100, 1000, 64), 64u);
  EXPECT_EQ(worker_threads(0, 4, 64), 0u);
}

}  // namespace
}  // namespace wmr
