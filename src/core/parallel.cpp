#include <glint/core/parallel.h>

#include <algorithm>
#include <thread>

#include <omp.h>

namespace glint {

unsigned hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body) {
  if (threads == 0) threads = hardware_threads();
  if (threads == 1 || count <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  const auto n = static_cast<long long>(count);
#pragma omp parallel for schedule(dynamic, 1) num_threads(static_cast <int>(threads))
  for (long long i = 0; i < n; ++i) body(static_cast<std::size_t>(i));
}

}  // namespace glint
