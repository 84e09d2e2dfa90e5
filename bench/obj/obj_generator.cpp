#include "obj_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace glint::bench {

bool write_grid_obj(const std::string& path, double target_mb, GridKind kind) {
  const bool full = kind == GridKind::full;
  const long width = 2000;
  // Bytes per grid row, measured on one formatted row of each kind.
  const double row_bytes = full ? 2000.0 * (30 + 22 + 31 + 2 * 50) : 2000.0 * (30 + 2 * 26);
  const long rows = std::max(2L, static_cast<long>(target_mb * 1e6 / row_bytes));
  const double width_f = static_cast<double>(width), rows_f = static_cast<double>(rows);
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (out == nullptr) return false;
  std::vector<char> buffer(1 << 20);
  std::setvbuf(out, buffer.data(), _IOFBF, buffer.size());
  std::fprintf(out, "# glint benchmark grid %ld x %ld%s\n", width, rows, full ? " with vt and vn" : "");
  for (long j = 0; j < rows; ++j) {
    for (long i = 0; i < width; ++i) {
      const double x = static_cast<double>(i) / width_f, y = static_cast<double>(j) / rows_f;
      const double z = 0.05 * std::sin(40 * x) * std::cos(30 * y);
      std::fprintf(out, "v %.6f %.6f %.6f\n", x, y, z);
    }
  }
  if (full) {
    for (long j = 0; j < rows; ++j) {
      for (long i = 0; i < width; ++i) std::fprintf(out, "vt %.6f %.6f\n", double(i) / width_f, double(j) / rows_f);
    }
    for (long j = 0; j < rows; ++j) {
      for (long i = 0; i < width; ++i) {
        const double x = static_cast<double>(i) / width_f, y = static_cast<double>(j) / rows_f;
        const double dx = 2.0 * std::cos(40 * x) * std::cos(30 * y), dy = -1.5 * std::sin(40 * x) * std::sin(30 * y);
        const double length = std::sqrt(dx * dx + dy * dy + 1.0);
        std::fprintf(out, "vn %.6f %.6f %.6f\n", -dx / length, -dy / length, 1.0 / length);
      }
    }
  }
  for (long j = 0; j + 1 < rows; ++j) {
    for (long i = 0; i + 1 < width; ++i) {
      const long a = j * width + i + 1, b = a + 1, c = a + width, d = c + 1;
      if (full) {
        std::fprintf(out, "f %ld/%ld/%ld %ld/%ld/%ld %ld/%ld/%ld\n", a, a, a, b, b, b, d, d, d);
        std::fprintf(out, "f %ld/%ld/%ld %ld/%ld/%ld %ld/%ld/%ld\n", a, a, a, d, d, d, c, c, c);
      } else {
        std::fprintf(out, "f %ld %ld %ld\nf %ld %ld %ld\n", a, b, d, a, d, c);
      }
    }
  }
  const bool written = std::ferror(out) == 0;
  return std::fclose(out) == 0 && written;
}

}  // namespace glint::bench
