#include <glint/color/intensity.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace glint::color {

std::uint32_t to_integer(double unit, std::uint32_t max) {
  const double clamped = unit > 0.0 ? std::min(unit, 1.0) : 0.0;
  return static_cast<std::uint32_t>(std::lround(clamped * static_cast<double>(max)));
}

double to_unit(std::uint32_t integer, std::uint32_t max) {
  assert(integer <= max && max > 0);
  return static_cast<double>(integer) / static_cast<double>(max);
}

IntegerRgb to_integer(const Rgb& rgb, std::uint32_t max) {
  return {to_integer(rgb.r, max), to_integer(rgb.g, max), to_integer(rgb.b, max)};
}

Rgb to_unit(const IntegerRgb& rgb, std::uint32_t max) {
  return {to_unit(rgb.r, max), to_unit(rgb.g, max), to_unit(rgb.b, max)};
}

std::string to_hex(const Rgb& rgb) {
  static constexpr char digits[] = "0123456789abcdef";
  const IntegerRgb bytes = to_integer(rgb, max_8bit);
  std::string out = "#";
  for (std::uint32_t byte : {bytes.r, bytes.g, bytes.b}) {
    out += digits[byte >> 4];
    out += digits[byte & 15];
  }
  return out;
}

glint::Result<Rgb> parse_hex(std::string_view text) {
  const std::string_view digits = text.starts_with('#') ? text.substr(1) : text;
  if (digits.size() != 6) {
    return make_error("expected #rrggbb (6 hexadecimal digits), got " + std::to_string(digits.size()) + " characters");
  }
  std::uint32_t bytes[3] = {0, 0, 0};
  for (std::size_t i = 0; i < 6; ++i) {
    const char c = digits[i];
    std::uint32_t nibble = 0;
    if (c >= '0' && c <= '9') {
      nibble = static_cast<std::uint32_t>(c - '0');
    } else if (c >= 'a' && c <= 'f') {
      nibble = static_cast<std::uint32_t>(c - 'a' + 10);
    } else if (c >= 'A' && c <= 'F') {
      nibble = static_cast<std::uint32_t>(c - 'A' + 10);
    } else {
      const bool printable = c > ' ' && c < 127;
      return make_error((printable ? std::string("'") + c + "'" : "character " + std::to_string(i + 1)) +
                        " is not a hexadecimal digit; expected #rrggbb");
    }
    bytes[i / 2] = bytes[i / 2] * 16 + nibble;
  }
  return to_unit(IntegerRgb{bytes[0], bytes[1], bytes[2]}, max_8bit);
}

}  // namespace glint::color
