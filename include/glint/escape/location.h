#pragma once
// Location files, the format deep-zoom renderers share (Kalles Fraktaler's
// benchmark set in ../shared/mandelbrot uses it):
//   Re: -1.7598171308...
//   Im: -0.0125933107...
//   Zoom: 1.00e014
//   Iterations: 4036
// One "Key: value" per line, keys case-insensitive, other keys ignored; Re, Im
// and Zoom are decimals as decimal.h checks them.

#include <cstdint>
#include <string>
#include <string_view>

#include <glint/core/result.h>
#include <glint/escape/escape_time.h>

namespace glint::escape {

struct Location {
  View view;
  std::uint32_t iterations = 256;
};

Result<Location> parse_location(std::string_view text, const std::string& where);
Result<Location> read_location(const std::string& path);
std::string format_location(const Location& location);
Status write_location(const std::string& path, const Location& location);

}  // namespace glint::escape
