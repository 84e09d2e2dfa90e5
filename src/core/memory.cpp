#include <glint/core/memory.h>

#include <cstdint>

#include <sys/mman.h>

namespace glint {

void advise_huge_pages(const void* data, std::size_t bytes) {
  constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + huge_page - 1) & ~(huge_page - 1), last = (begin + bytes) & ~(huge_page - 1);
  // The advice is only a hint: a kernel without huge pages refuses it, and the memory works as before.
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

}  // namespace glint
