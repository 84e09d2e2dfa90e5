#pragma once
// glint's one threading primitive: a parallel loop over independent items
// (rows, tiles, chunks) with dynamic scheduling. Callers make the work of an
// item depend only on its index, so results are identical for any thread count.

#include <cstddef>
#include <functional>

namespace glint {

// The number of threads used when the caller asks for 0 ("all cores"): the
// CPUs this process may run on.
unsigned hardware_threads();

// Calls body(i) for every i in [0, count), on up to `threads` threads
// (0 = hardware_threads()). Returns when all calls have finished.
void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body);

}  // namespace glint
