#pragma once
// Character-level helpers shared by the OBJ and MTL readers: blanks, line
// continuations, numbers through fast_float, and line:column of an offset.

#include <bit>
#include <cmath>
#include <cstring>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fast_float/fast_float.h>

#include <glint/core/text.h>

namespace glint::io::detail {

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// A backslash that ends its line (before \n or \r\n) joins the next line.
inline std::size_t continuation_length(const char* p, const char* end) {
  if (p >= end || *p != '\\') return 0;
  if (p + 1 < end && p[1] == '\n') return 2;
  if (p + 2 < end && p[1] == '\r' && p[2] == '\n') return 3;
  return 0;
}

inline void skip_blanks(const char*& p, const char* end) {
  while (p < end) {
    if (is_blank(*p)) {
      ++p;
    } else if (const std::size_t n = continuation_length(p, end)) {
      p += n;
    } else {
      return;
    }
  }
}

// The end of a statement: the line's end, the file's end or a trailing comment.
inline bool at_statement_end(const char* p, const char* end) { return p >= end || *p == '\n' || *p == '#'; }

// Where the physical line holding p ends (its '\n', or end).
inline const char* line_end(const char* p, const char* end) {
  if (p >= end) return p;
  const void* found = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
  return found != nullptr ? static_cast<const char*>(found) : end;
}

// Moves past the rest of the statement, honouring continuations, and past its '\n'.
inline void skip_statement(const char*& p, const char* end) {
  while (p < end) {
    if (*p == '\n') {
      ++p;
      return;
    }
    if (const std::size_t n = continuation_length(p, end)) {
      p += n;
    } else {
      ++p;
    }
  }
}

// Whether c may follow a number or index: blank, line end, file end, continuation.
inline bool ends_token(const char* p, const char* end) {
  return p >= end || is_blank(*p) || *p == '\n' || continuation_length(p, end) != 0;
}

// The token starting at p (up to the next blank or line end; at most 64
// bytes, more than a message quotes).
inline std::string_view token_at(const char* p, const char* end) {
  const char* q = p;
  while (q < end && !is_blank(*q) && *q != '\n' && q - p < 64) ++q;
  return {p, static_cast<std::size_t>(q - p)};
}

// Text of the file quoted in a message: in quotes, control characters and
// bytes that are not UTF-8 escaped, cut after 40 characters.
inline std::string quote(std::string_view text) { return "'" + quoted_excerpt(text, 40) + "'"; }

// A file name from the file, quoted the same way but cut only past 1000
// characters: a path is no use to the reader without its end.
inline std::string quote_path(std::string_view path) { return "'" + quoted_excerpt(path, 1000) + "'"; }

// Reads up to 12 decimal digits at p into value, advancing p; returns how
// many were read. Eight bytes at a time where the text allows (SWAR: a
// byte is a digit when b - '0' < 10, and the digits are combined by three
// multiplications), the rest one by one.
[[gnu::always_inline]] inline std::size_t read_digits(const char*& p, const char* end, std::uint64_t& value) {
  const char* start = p;
  value = 0;
  if (end - p >= 8) {
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, p, 8);
    const std::uint64_t x = bytes - 0x3030303030303030ull;
    const std::uint64_t non_digits = (x | (x + 0x7676767676767676ull)) & 0x8080808080808080ull;
    const int n = non_digits == 0 ? 8 : std::countr_zero(non_digits) / 8;
    if (n == 0) return 0;
    // Align the n digits to the top bytes; the zero bytes below act as leading zeros.
    std::uint64_t v = (x << (8 * (8 - n))) & 0x0F0F0F0F0F0F0F0Full;
    v = (v * 2561) >> 8;
    v = ((v & 0x00FF00FF00FF00FFull) * 6553601) >> 16;
    value = ((v & 0x0000FFFF0000FFFFull) * 42949672960001ull) >> 32;
    p += n;
    if (n < 8) return static_cast<std::size_t>(n);
  }
  while (p < end && *p >= '0' && *p <= '9' && p - start < 12) {
    value = value * 10 + static_cast<std::uint64_t>(*p - '0');
    ++p;
  }
  return static_cast<std::size_t>(p - start);
}

enum class NumberStatus { ok, missing, malformed, not_finite, too_large };

// Plain decimals with few digits ("-0.123456", "12", ".5"), as exporters
// write them: the digits form an integer w and the fraction's length k.
// When w <= 2^24 and k <= 10, w and 10^k are exact floats, so one division
// (correctly rounded by IEEE 754) gives the float nearest to the decimal:
// the same bits fast_float returns (this is its own exact path, Clinger's,
// without its general set-up). Returns false, touching nothing, for every
// other token: exponents, long mantissas, nan/inf, malformed text.
[[gnu::always_inline]] inline bool parse_short_decimal(const char* p, const char* end, const char*& stop,
                                                       float& value) {
  static constexpr std::uint64_t powers[11] = {1,       10,       100,       1000,       10000,      100000,
                                               1000000, 10000000, 100000000, 1000000000, 10000000000};
  static constexpr float float_powers[11] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
  const bool negative = p < end && *p == '-';
  const char* q = p + (negative ? 1 : 0);
  std::uint64_t whole = 0, fraction = 0;
  const std::size_t whole_digits = read_digits(q, end, whole);
  std::size_t fraction_digits = 0;
  if (q < end && *q == '.') {
    ++q;
    fraction_digits = read_digits(q, end, fraction);
    if (fraction_digits == 0) return false;  // "5." is left to fast_float
  }
  if (whole_digits == 0 && fraction_digits == 0) return false;
  // 12 digits at most were read on each side: a digit after them fails ends_token.
  if (fraction_digits > 10 || whole_digits + fraction_digits > 19 || !ends_token(q, end)) return false;
  const std::uint64_t mantissa = whole * powers[fraction_digits] + fraction;
  if (mantissa > (std::uint64_t{1} << 24)) return false;
  const float magnitude = static_cast<float>(mantissa) / float_powers[fraction_digits];
  value = negative ? -magnitude : magnitude;
  stop = q;
  return true;
}

// Parses a float token: fast_float's grammar plus a leading '+'. On
// `malformed`, value holds the longest valid prefix (0 if none).
inline NumberStatus parse_float(const char*& p, const char* end, float& value) {
  if (at_statement_end(p, end)) return NumberStatus::missing;
  const char* start = p;
  const char* digits = (*p == '+' && p + 1 < end && p[1] != '-' && p[1] != '+') ? p + 1 : p;
  if (parse_short_decimal(digits, end, p, value)) return NumberStatus::ok;
  const fast_float::from_chars_result result = fast_float::from_chars(digits, end, value);
  if (result.ec != std::errc() || result.ptr == digits) {
    value = 0.0f;
    p = start;
    return NumberStatus::malformed;
  }
  if (!ends_token(result.ptr, end)) {
    p = result.ptr;
    return NumberStatus::malformed;
  }
  p = result.ptr;
  if (!std::isfinite(value)) {
    const char lead = (*digits == '-' || *digits == '+') ? digits[1] : *digits;
    return (lead >= '0' && lead <= '9') || lead == '.' ? NumberStatus::too_large : NumberStatus::not_finite;
  }
  return NumberStatus::ok;
}

// "line:column" (1-based, columns in bytes) of sorted offsets, in one pass.
class LineCounter {
 public:
  LineCounter(const char* data, std::size_t size) : data_(data), size_(size) {}
  // Offsets must not decrease between calls.
  std::string where(std::size_t offset) {
    if (offset > size_) offset = size_;
    for (; position_ < offset; ++position_) {
      if (data_[position_] == '\n') {
        ++line_;
        line_start_ = position_ + 1;
      }
    }
    return std::to_string(line_) + ":" + std::to_string(offset - line_start_ + 1);
  }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t position_ = 0, line_ = 1, line_start_ = 0;
};

// A message found at a byte offset, turned into "name:line:col: what" later.
struct LocatedMessage {
  std::size_t offset = 0;
  std::string what;
};

// Sorts messages by offset and formats them, keeping `limit` in full.
std::vector<std::string> format_messages(std::vector<LocatedMessage> messages, const char* data, std::size_t size,
                                         const std::string& name, std::size_t limit, std::size_t dropped);

}  // namespace glint::io::detail
