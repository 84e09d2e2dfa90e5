#pragma once
// NumPy .npy files (format version 1.0) of unsigned 32-bit counts.

#include <cstdint>
#include <span>
#include <string>

#include <glint/core/result.h>

namespace glint::escape {

// The file's bytes: the magic, the header dict {'descr': '<u4',
// 'fortran_order': False, 'shape': (rows, columns), } padded with spaces to a
// multiple of 64 bytes, then the values little-endian, row-major.
std::string npy_u32_bytes(std::span<const std::uint32_t> values, std::size_t rows, std::size_t columns);

// Writes atomically (no partial file on failure); values.size() must be rows * columns.
Status write_npy_u32(const std::string& path, std::span<const std::uint32_t> values, std::size_t rows,
                     std::size_t columns);

}  // namespace glint::escape
