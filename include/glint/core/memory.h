#pragma once
// Memory that is filled once, front to back, in big allocations (a draw's
// vertex records, a model's arrays): asking the kernel for transparent huge
// pages before the first touch makes 512 times fewer page faults (it clears
// 2 MiB at a time instead of 4 KiB).

#include <cstddef>

namespace glint {

// Asks for transparent huge pages on the whole 2 MiB pages inside
// [data, data + bytes); only a hint: nothing happens where the system does
// not offer them or the range holds no whole huge page.
void advise_huge_pages(const void* data, std::size_t bytes);

}  // namespace glint
