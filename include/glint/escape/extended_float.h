#pragma once
// A floating-point number with a double's 53-bit mantissa and a 64-bit
// binary exponent: value = mantissa * 2^exponent, mantissa in [1, 2) (or
// negative), or exactly zero. Deep zooms need it because a pixel's offset
// from the reference orbit falls below double's smallest normal number
// (about 2.2e-308) from zoom 1e300 on; with a 64-bit exponent the range is
// about 10^(±2.7e18), far past anything a reference orbit can be computed for.
//
// Rounding: products and sums round the mantissa once, as a double does, so
// relative error per operation is at most 2^-53 (plus, for sums, the error of
// dropping an addend smaller than 2^-64 of the other).

#include <bit>
#include <cmath>
#include <cstdint>

namespace glint::escape {

class FloatExp {
 public:
  // Exponent of zero: far below any real exponent, so that sums treat zero
  // as negligible without a special case.
  static constexpr std::int64_t zero_exponent = -(std::int64_t{1} << 60);

  constexpr FloatExp() = default;
  // NOLINTNEXTLINE: converting from double is the common case
  FloatExp(double value) { *this = normalized(value, 0); }

  static FloatExp from_parts(double mantissa, std::int64_t exponent) { return normalized(mantissa, exponent); }

  [[nodiscard]] double mantissa() const { return mantissa_; }
  [[nodiscard]] std::int64_t exponent() const { return exponent_; }
  [[nodiscard]] bool is_zero() const { return mantissa_ == 0.0; }

  // The nearest double: 0 below about 4.9e-324, infinity above about 1.8e308.
  [[nodiscard]] double to_double() const {
    if (exponent_ >= -1022 && exponent_ <= 1023)
      return mantissa_ * std::bit_cast<double>(static_cast<std::uint64_t>(exponent_ + 1023) << 52);
    if (exponent_ > 1023) return mantissa_ > 0 ? HUGE_VAL : -HUGE_VAL;
    if (exponent_ < -1100) return 0.0 * mantissa_;
    return std::ldexp(mantissa_, static_cast<int>(exponent_));
  }

  // log2 of the magnitude (the exponent plus the mantissa's share).
  [[nodiscard]] double log2_magnitude() const {
    return is_zero() ? -HUGE_VAL : static_cast<double>(exponent_) + std::log2(std::fabs(mantissa_));
  }

  [[gnu::always_inline]] friend FloatExp operator*(const FloatExp& a, const FloatExp& b) {
    return normalized(a.mantissa_ * b.mantissa_, a.exponent_ + b.exponent_);
  }
  [[gnu::always_inline]] friend FloatExp operator+(const FloatExp& a, const FloatExp& b) {
    if (a.exponent_ < b.exponent_) return add_smaller(b, a);
    return add_smaller(a, b);
  }
  friend FloatExp operator-(const FloatExp& a, const FloatExp& b) { return a + (-b); }
  // Division; b must not be zero.
  friend FloatExp operator/(const FloatExp& a, const FloatExp& b) {
    return normalized(a.mantissa_ / b.mantissa_, a.exponent_ - b.exponent_);
  }
  FloatExp operator-() const {
    FloatExp result = *this;
    result.mantissa_ = -mantissa_;
    return result;
  }
  FloatExp& operator+=(const FloatExp& b) { return *this = *this + b; }
  FloatExp& operator*=(const FloatExp& b) { return *this = *this * b; }

  // Exact division by a power of two.
  [[nodiscard]] FloatExp times_pow2(std::int64_t power) const {
    if (is_zero()) return *this;
    FloatExp result = *this;
    result.exponent_ += power;
    return result;
  }

  [[nodiscard]] FloatExp abs() const {
    FloatExp result = *this;
    result.mantissa_ = std::fabs(mantissa_);
    return result;
  }

  // Square root of a non-negative value (NaN mantissa for negatives).
  [[nodiscard]] FloatExp sqrt() const {
    if (is_zero()) return *this;
    const bool odd = (exponent_ & 1) != 0;
    const double m = std::sqrt(odd ? mantissa_ * 2.0 : mantissa_);
    return normalized(m, (exponent_ - (odd ? 1 : 0)) / 2);
  }

  // Cube root of a non-negative value.
  [[nodiscard]] FloatExp cbrt() const {
    if (is_zero()) return *this;
    const std::int64_t rest = ((exponent_ % 3) + 3) % 3;  // exponent_ - rest is a multiple of 3
    return normalized(std::cbrt(std::ldexp(mantissa_, static_cast<int>(rest))), (exponent_ - rest) / 3);
  }

  // Ordering of values (exact; zero below every positive value).
  friend bool operator<(const FloatExp& a, const FloatExp& b) {
    const bool a_negative = a.mantissa_ < 0, b_negative = b.mantissa_ < 0;
    if (a_negative != b_negative) return a_negative;
    if (a.is_zero() || b.is_zero()) return a.mantissa_ < b.mantissa_;
    if (a.exponent_ != b.exponent_) return a_negative ? a.exponent_ > b.exponent_ : a.exponent_ < b.exponent_;
    return a.mantissa_ < b.mantissa_;
  }
  friend bool operator>(const FloatExp& a, const FloatExp& b) { return b < a; }
  friend bool operator<=(const FloatExp& a, const FloatExp& b) { return !(b < a); }
  friend bool operator>=(const FloatExp& a, const FloatExp& b) { return !(a < b); }
  friend bool operator==(const FloatExp& a, const FloatExp& b) {
    return a.mantissa_ == b.mantissa_ && (a.is_zero() || a.exponent_ == b.exponent_);
  }

 private:
  // Splits x * 2^exponent into a mantissa in [1, 2) and an exponent by
  // reading the double's exponent bits (no frexp call on the hot path).
  // Always inlined: it ends every product and sum, and a BLA table's merge
  // in FloatExp makes some eighty of them, which GCC otherwise left as calls.
  [[gnu::always_inline]] static FloatExp normalized(double x, std::int64_t exponent) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const auto biased = static_cast<std::int64_t>((bits >> 52) & 0x7ff);
    if (biased == 0) return zero_or_subnormal(x, exponent);
    FloatExp result;
    result.mantissa_ = std::bit_cast<double>((bits & ~(std::uint64_t{0x7ff} << 52)) | (std::uint64_t{1023} << 52));
    result.exponent_ = exponent + biased - 1023;
    return result;
  }
  // normalized for a zero or subnormal x (a negative zero becomes +0): rare.
  [[gnu::noinline]] static FloatExp zero_or_subnormal(double x, std::int64_t exponent) {
    FloatExp result;
    if (x == 0.0) return result;
    int e = 0;
    const double m = std::frexp(x, &e);
    result.mantissa_ = m * 2.0;
    result.exponent_ = exponent + e - 1;
    return result;
  }

  // a + b where b's exponent is at most a's.
  [[gnu::always_inline]] static FloatExp add_smaller(const FloatExp& a, const FloatExp& b) {
    const std::int64_t shift = a.exponent_ - b.exponent_;
    if (shift > 64) return a;
    const double scaled = b.mantissa_ * std::bit_cast<double>(static_cast<std::uint64_t>(1023 - shift) << 52);
    return normalized(a.mantissa_ + scaled, a.exponent_);
  }

  double mantissa_ = 0.0;
  std::int64_t exponent_ = zero_exponent;
};

// Conversions used by code templated on the real type (double or FloatExp).
inline double to_double(double x) { return x; }
inline double to_double(const FloatExp& x) { return x.to_double(); }

}  // namespace glint::escape
