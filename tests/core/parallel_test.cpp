#include <glint/core/parallel.h>

#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#if defined(__linux__)
#include <sched.h>
#endif

namespace glint {
namespace {

#if defined(__linux__)
// "All cores" are those the process may run on: one when it is bound to one
// (taskset, a cpuset, an MPI rank bound to a core), however many the
// machine has.
TEST(HardwareThreads, AreTheCpusTheProcessMayRunOn) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
  EXPECT_EQ(hardware_threads(), static_cast<unsigned>(CPU_COUNT(&allowed)));
  int first = 0;
  while (!CPU_ISSET(first, &allowed)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  const unsigned bound = hardware_threads();
  ASSERT_EQ(sched_setaffinity(0, sizeof allowed, &allowed), 0);
  EXPECT_EQ(bound, 1u);
}
#endif

TEST(ParallelFor, CallsEveryIndexOnceForAnyThreadCount) {
  for (unsigned threads : {0u, 1u, 2u, 3u, 5u, 2u, 1u}) {
    for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{1000}}) {
      std::vector<std::atomic<int>> calls(count);
      parallel_for(count, threads, [&](std::size_t i) { calls[i].fetch_add(1); });
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(calls[i].load(), 1) << "index " << i << " of " << count << ", " << threads << " threads";
    }
  }
}

TEST(ParallelFor, UsesMoreThanOneThreadWhenAsked) {
  // Each item waits until two of them run at once (or a second has passed),
  // so a loop run on one thread fails.
  std::atomic<int> running{0}, most{0};
  parallel_for(2, 2, [&](std::size_t) {
    most.store(std::max(most.load(), running.fetch_add(1) + 1));
    for (int spin = 0; spin < 1000 && running.load() < 2; ++spin) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    most.store(std::max(most.load(), running.load()));
    running.fetch_sub(1);
  });
  EXPECT_EQ(most.load(), 2);
}

TEST(ParallelFor, NestedLoopsRunSeriallyInsideTheOuterOne) {
  std::vector<std::atomic<int>> calls(64);
  parallel_for(8, 2, [&](std::size_t i) {
    parallel_for(8, 2, [&](std::size_t j) { calls[i * 8 + j].fetch_add(1); });
  });
  for (std::size_t k = 0; k < calls.size(); ++k) EXPECT_EQ(calls[k].load(), 1) << k;
}

TEST(ParallelFor, CallersOnSeveralThreadsEachGetTheirOwnWorkers) {
  constexpr int callers = 3, loops = 200;
  std::vector<std::atomic<long>> sums(callers);
  std::vector<std::thread> threads;
  for (int c = 0; c < callers; ++c) {
    threads.emplace_back([&, c] {
      for (int loop = 0; loop < loops; ++loop)
        parallel_for(16, 2, [&](std::size_t i) { sums[std::size_t(c)].fetch_add(long(i) + 1); });
    });
  }
  for (std::thread& t : threads) t.join();
  for (int c = 0; c < callers; ++c) EXPECT_EQ(sums[std::size_t(c)].load(), long(loops) * 136) << "caller " << c;
}

}  // namespace
}  // namespace glint
