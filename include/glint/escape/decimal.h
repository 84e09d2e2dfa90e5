#pragma once
// Decimal numbers as text, the form deep-zoom coordinates and zooms take: a
// View keeps them as strings because a double holds 17 of their thousands of
// digits. The location-file reader and escape-time validation both check
// them here.

#include <cstddef>
#include <string_view>

#include <glint/core/result.h>

namespace glint::escape {

inline constexpr std::size_t max_decimal_length = 200000;  // characters in one coordinate

// Checks that text is a decimal number ([+-]digits[.digits][e[+-]digits]),
// at most max_decimal_length characters, exponent within +-10^9. `what`
// names the number in the error.
Status check_decimal(std::string_view text, std::string_view what);

// The base-10 logarithm of a decimal > 0 (any exponent, so zooms beyond
// double's range), or an error if it is not one.
Result<double> log10_of_decimal(std::string_view text, std::string_view what);

}  // namespace glint::escape
