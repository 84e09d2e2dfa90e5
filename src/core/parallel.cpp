// parallel_for on a team of worker threads kept by each calling thread (as
// libgomp keeps one per thread that opens a parallel region), woken for each
// loop and put to sleep soon after it: a worker spins only briefly before it
// blocks, so that a program's serial stretches between loops (immediate-mode
// calls, a frame's output) do not keep a second core busy, and on a loaded
// machine the spinning thread does not take the time slices the working
// one needs (libgomp's default policy spins for hundreds of microseconds).
#include <glint/core/parallel.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sched.h>
#include <unistd.h>
#endif

namespace glint {
namespace {

// How long a waiting thread spins before it blocks: long enough to catch the
// next loop of a draw (its stages follow one another within microseconds,
// and idle, a worker asleep after 30 us cost the lit sphere on two threads a
// third of its frame rate), short next to a frame.
constexpr auto spin_limit = std::chrono::microseconds(300);

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Waits until `value` no longer holds `old`: spins for spin_limit, then sleeps.
template <class T>
void wait_while(const std::atomic<T>& value, T old) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 1;; ++i) {
    if (value.load(std::memory_order_acquire) != old) return;
    relax();
    if (i % 64 == 0 && std::chrono::steady_clock::now() - start > spin_limit) break;
  }
  while (value.load(std::memory_order_acquire) == old) value.wait(old, std::memory_order_acquire);
}

// True on a team's worker threads and on a caller inside its own loop: a
// parallel_for there runs serially, as a nested OpenMP region does.
thread_local bool inside_loop = false;

class Team {
 public:
  Team() = default;
  Team(const Team&) = delete;
  Team& operator=(const Team&) = delete;
  ~Team() {
    stop_ = true;
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    for (std::thread& worker : workers_) worker.join();
  }

  // Runs body(i) for i in [0, count) on the calling thread and threads - 1
  // workers. An exception out of body ends the program, as out of an OpenMP region.
  void run(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body) noexcept {
    while (workers_.size() + 1 < threads) {
      const auto index = unsigned(workers_.size());
      const std::uint32_t seen = generation_.load(std::memory_order_relaxed);
      workers_.emplace_back([this, index, seen] { work(index, seen); });
    }
    body_ = &body;
    count_ = count;
    helpers_ = threads - 1;
    next_.store(0, std::memory_order_relaxed);
    pending_.store(unsigned(workers_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    drain();
    // Every worker acknowledges the loop, so none still reads its fields when the next begins.
    for (unsigned left = pending_.load(std::memory_order_acquire); left != 0;
         left = pending_.load(std::memory_order_acquire))
      wait_while(pending_, left);
  }

 private:
  void drain() {
    for (std::size_t i = next_.fetch_add(1, std::memory_order_relaxed); i < count_;
         i = next_.fetch_add(1, std::memory_order_relaxed))
      (*body_)(i);
  }

  void work(unsigned index, std::uint32_t seen) noexcept {
    inside_loop = true;
    for (;;) {
      wait_while(generation_, seen);
      seen = generation_.load(std::memory_order_acquire);
      if (stop_) return;
      if (index < helpers_) drain();
      if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  // The loop being run, written before generation_ is raised.
  const std::function<void(std::size_t)>* body_ = nullptr;
  std::size_t count_ = 0;
  unsigned helpers_ = 0;  // workers that take items (the others only acknowledge)
  bool stop_ = false;
  std::atomic<std::uint32_t> generation_{0};  // raised for each loop (32 bits: a plain futex)
  std::atomic<std::size_t> next_{0};
  std::atomic<unsigned> pending_{0};  // workers yet to finish the loop
};

}  // namespace

unsigned hardware_threads() {
#if defined(__linux__)
  // The CPUs this process may run on (taskset, a container's cpuset, an MPI
  // rank bound to its cores), not every CPU the machine has: more threads
  // than those would only take turns. The process's own mask (its main
  // thread's), as a worker may have narrowed its own.
  cpu_set_t allowed;
  if (sched_getaffinity(getpid(), sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) > 0)
    return static_cast<unsigned>(CPU_COUNT(&allowed));
#endif
  return std::max(1u, std::thread::hardware_concurrency());
}

void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body) {
  if (threads == 0) threads = hardware_threads();
  threads = unsigned(std::min<std::size_t>(threads, count));
  if (threads <= 1 || inside_loop) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  thread_local std::unique_ptr<Team> team;
  if (!team) team = std::make_unique<Team>();
  inside_loop = true;
  team->run(count, threads, body);
  inside_loop = false;
}

}  // namespace glint
