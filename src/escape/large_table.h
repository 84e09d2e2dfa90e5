#pragma once
// Storage for a deep view's large tables (not installed): the BLA table of
// 5e227 is about 110 MB and the kernel's copy of the orbit 37 MB, and every
// pixel reads them at scattered indices. On Linux a table of 2 MiB or more
// asks for transparent huge pages (madvise), so that those reads do not miss
// the TLB on every index and filling the table faults once per 2 MiB instead
// of per 4 KiB; and elements are not zeroed first (std::vector's resize would
// write every byte of it on one thread before the parallel merges write it
// again), so every element must be written before it is read.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace glint::escape::detail {

inline constexpr std::size_t huge_page_bytes = std::size_t{2} << 20;

template <class T>
struct LargeTableAllocator {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "elements are left unconstructed until written");
  using value_type = T;

  LargeTableAllocator() = default;
  template <class U>
  explicit LargeTableAllocator(const LargeTableAllocator<U>&) noexcept {}

  static std::size_t huge_bytes(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    return bytes < huge_page_bytes ? 0 : (bytes + huge_page_bytes - 1) / huge_page_bytes * huge_page_bytes;
  }
  T* allocate(std::size_t n) {
    const std::size_t huge = huge_bytes(n);
    if (huge == 0) return static_cast<T*>(::operator new(n * sizeof(T)));
    void* p = std::aligned_alloc(huge_page_bytes, huge);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__)
    madvise(p, huge, MADV_HUGEPAGE);  // a request: without huge pages the table works as well, only slower
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (huge_bytes(n) == 0)
      ::operator delete(p);
    else
      std::free(p);
  }
  // resize() without values leaves the elements as the allocation made them
  // (implicitly created, their values indeterminate until written).
  template <class U>
  void construct(U*) noexcept {}
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  friend bool operator==(const LargeTableAllocator&, const LargeTableAllocator&) { return true; }
};

template <class T>
using LargeTable = std::vector<T, LargeTableAllocator<T>>;

}  // namespace glint::escape::detail
