#pragma once
// Number formatting and parsing shared by the curve code: locale-independent
// and identical on every machine (std::to_chars / std::from_chars).

#include <charconv>
#include <optional>
#include <string>
#include <string_view>

namespace glint::curves::detail {

// The shortest text that reads back to the same double; -0 is written as 0.
inline std::string shortest_text(double value) {
  if (value == 0) value = 0;
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// `digits` significant digits, %g style; -0 (also after rounding) is written as 0.
inline std::string significant_text(double value, int digits) {
  if (value == 0) value = 0;
  char buffer[48];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
  std::string text(buffer, result.ptr);
  if (text == "-0") text = "0";
  return text;
}

// Appending forms, for writing millions of coordinates without temporaries.
inline void append_shortest(std::string& out, double value) {
  if (value == 0) value = 0;
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}
inline void append_significant(std::string& out, double value, int digits) {
  if (value == 0) value = 0;
  char buffer[48];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
  const std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  out.append(text == "-0" ? std::string_view("0") : text);
}

// A whole string_view as a double, or nothing.
inline std::optional<double> parse_double(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace glint::curves::detail
