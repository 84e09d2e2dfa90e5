#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>
#include <utility>

#include <glint/core/text.h>

namespace glint::cli {
namespace {

std::string shown(const std::string& text) { return "'" + quoted_excerpt(text, 40) + "'"; }

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

CLI::Validator whole_number(std::int64_t min, std::uint64_t max) {
  const std::string range = std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::string expected = "expected a whole number from " + range + ", got " + shown(text);
        const bool negative = !text.empty() && text[0] == '-';
        const char* digits = text.data() + (negative ? 1 : 0);
        const char* end = text.data() + text.size();
        if (digits == end || (negative && min >= 0)) return expected;
        std::uint64_t magnitude = 0;
        const auto [stop, error] = std::from_chars(digits, end, magnitude);
        if (stop != end) return expected;
        if (error == std::errc::result_out_of_range) return expected;
        if (negative) {
          if (magnitude > std::uint64_t(-(min + 1)) + 1) return expected;
        } else if (magnitude > max) {
          return expected;
        }
        return {};
      },
      range);
}

CLI::Validator finite_number(double min, double max) {
  const bool above = min > -std::numeric_limits<double>::max(), below = max < std::numeric_limits<double>::max();
  const std::string range = above && below ? " from " + number_text(min) + " to " + number_text(max)
                            : above        ? " of " + number_text(min) + " or more"
                            : below        ? " of " + number_text(max) + " or less"
                                           : "";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
        const auto [stop, error] = std::from_chars(begin, text.data() + text.size(), value);
        if (text.empty() || stop != text.data() + text.size() || error != std::errc{} || !std::isfinite(value) ||
            value < min || value > max) {
          return "expected a finite number" + range + ", got " + shown(text);
        }
        return {};
      },
      "finite" + (range.empty() ? "" : "," + range.substr(range.find(' ', 1))));
}

CLI::Validator non_empty() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "must not be empty" : ""; },
                        "TEXT");
}

Error as_flag_error(Error error) { return with_flag_place(std::move(error)); }

}  // namespace glint::cli
