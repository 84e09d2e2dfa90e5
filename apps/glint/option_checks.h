#pragma once
// Checks on an option's text, run before CLI11 converts it: CLI11 alone
// would turn --seed -1 or --seed 99999999999999999999 into 2^64 - 1 and take
// --min-frequency nan, so every numeric option is read strictly here, and a
// refusal names the option (exit status 2).

#include <cstdint>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include <glint/core/result.h>

namespace glint::cli {

// A whole decimal number in [min, max]: digits, with a '-' only when min < 0.
CLI::Validator whole_number(std::int64_t min, std::uint64_t max);

// A finite decimal number (exponents allowed; no nan or inf) in [min, max].
CLI::Validator finite_number(double min = -std::numeric_limits<double>::max(),
                             double max = std::numeric_limits<double>::max());

// Any text but the empty one (--size "" is not "the default").
CLI::Validator non_empty();

// A library error's key (widePrecision, the option's name in the library and
// the scene format) written as the command line's flag (--wide-precision).
Error as_flag_error(Error error);

}  // namespace glint::cli
