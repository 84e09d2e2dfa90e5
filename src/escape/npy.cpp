#include <glint/escape/npy.h>

#include <glint/core/file.h>

namespace glint::escape {

std::string npy_u32_bytes(std::span<const std::uint32_t> values, std::size_t rows, std::size_t columns) {
  std::string header = "{'descr': '<u4', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                       std::to_string(columns) + "), }";
  const std::size_t preamble = 10;  // magic (6), version (2), header length (2)
  const std::size_t padded = (preamble + header.size() + 1 + 63) / 64 * 64;
  header.append(padded - preamble - header.size() - 1, ' ');
  header.push_back('\n');
  std::string out = "\x93NUMPY";
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>(header.size() >> 8));
  out += header;
  out.reserve(out.size() + values.size() * 4);
  for (std::uint32_t v : values) {
    for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
  }
  return out;
}

Status write_npy_u32(const std::string& path, std::span<const std::uint32_t> values, std::size_t rows,
                     std::size_t columns) {
  if (values.size() != rows * columns)
    return make_error("count array of " + std::to_string(values.size()) + " values is not " + std::to_string(rows) +
                          " x " + std::to_string(columns),
                      path);
  const std::string bytes = npy_u32_bytes(values, rows, columns);
  return write_file_atomically(path, [&](std::FILE* file) -> Status {
    if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) return make_error("write failed", path);
    return {};
  });
}

}  // namespace glint::escape
