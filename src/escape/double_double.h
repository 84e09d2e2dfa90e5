#pragma once
// A double-double mantissa (hi + lo, about 106 bits) with a 64-bit binary
// exponent: value = (hi + lo) * 2^exponent, |hi| in [1, 2) and
// |lo| <= ulp(hi) / 2, or exactly zero. It is the wide representation for
// the pixels whose counts double (or FloatExp, with the same 53-bit
// mantissa) perturbation cannot get right: orbits of 10^6 iterations whose
// count changes under a shift of c by 2^-40 pixel (not installed).
//
// Products and sums are the usual double-double ones (Dekker, Knuth) on the
// mantissas, with exact power-of-two rescaling; relative error per operation
// is a small multiple of 2^-106.

#include <bit>
#include <cmath>
#include <cstdint>

#include <glint/escape/extended_float.h>

namespace glint::escape::detail {

class DoubleDoubleExp {
 public:
  constexpr DoubleDoubleExp() = default;
  // NOLINTNEXTLINE: converting from double is the common case
  DoubleDoubleExp(double value) { *this = normalized(value, 0.0, 0); }
  // NOLINTNEXTLINE: FloatExp values convert exactly
  DoubleDoubleExp(const FloatExp& value) { *this = normalized(value.mantissa(), 0.0, value.exponent()); }

  // (hi + lo) * 2^exponent for any finite hi, lo with |lo| <= ulp(hi) / 2.
  static DoubleDoubleExp from_parts(double hi, double lo, std::int64_t exponent) {
    return normalized(hi, lo, exponent);
  }

  [[nodiscard]] bool is_zero() const { return hi_ == 0.0; }
  [[nodiscard]] std::int64_t exponent() const { return exponent_; }
  // The nearest FloatExp (the high part): enough for comparisons and escape tests.
  [[nodiscard]] FloatExp to_extended() const {
    return is_zero() ? FloatExp(0.0) : FloatExp::from_parts(hi_, exponent_);
  }
  [[nodiscard]] double to_double() const { return to_extended().to_double(); }

  friend DoubleDoubleExp operator*(const DoubleDoubleExp& a, const DoubleDoubleExp& b) {
    if (a.is_zero() || b.is_zero()) return {};
    const double p = a.hi_ * b.hi_;
    double e = std::fma(a.hi_, b.hi_, -p);
    e += a.hi_ * b.lo_ + a.lo_ * b.hi_;
    return normalized(p, e, a.exponent_ + b.exponent_);
  }
  friend DoubleDoubleExp operator+(const DoubleDoubleExp& a, const DoubleDoubleExp& b) {
    if (b.is_zero()) return a;
    if (a.is_zero()) return b;
    if (a.exponent_ < b.exponent_) return add_smaller(b, a);
    return add_smaller(a, b);
  }
  friend DoubleDoubleExp operator-(const DoubleDoubleExp& a, const DoubleDoubleExp& b) { return a + (-b); }
  DoubleDoubleExp operator-() const {
    DoubleDoubleExp result = *this;
    result.hi_ = -hi_;
    result.lo_ = -lo_;
    return result;
  }

 private:
  static double pow2(std::int64_t k) {  // 2^k for |k| <= 1022
    return std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
  }

  // Splits (hi + lo) * 2^exponent into the normal form: the sum renormalised
  // (quick two-sum, |lo| below hi's), then both scaled by the power of two
  // that brings hi into [1, 2).
  static DoubleDoubleExp normalized(double hi, double lo, std::int64_t exponent) {
    DoubleDoubleExp result;
    const double s = hi + lo;
    const double t = lo - (s - hi);
    if (s == 0.0) return result;
    // s's exponent from its bits (no frexp call on the hot path).
    const auto biased = static_cast<std::int64_t>((std::bit_cast<std::uint64_t>(s) >> 52) & 0x7ff);
    if (biased == 0) {  // subnormal (from_parts with tiny parts): rare, the slow path
      int e = 0;
      std::frexp(s, &e);
      result.hi_ = std::ldexp(s, 1 - e);
      result.lo_ = std::ldexp(t, 1 - e);
      result.exponent_ = exponent + e - 1;
      return result;
    }
    const double scale = pow2(1023 - biased);
    result.hi_ = s * scale;
    result.lo_ = t * scale;
    result.exponent_ = exponent + biased - 1023;
    return result;
  }

  // a + b where b's exponent is at most a's: b is scaled to a's exponent
  // (exact, or negligible past 2^-120), then an accurate double-double sum.
  static DoubleDoubleExp add_smaller(const DoubleDoubleExp& a, const DoubleDoubleExp& b) {
    const std::int64_t shift = a.exponent_ - b.exponent_;
    if (shift > 120) return a;
    const double scale = pow2(-shift);
    const double bh = b.hi_ * scale, bl = b.lo_ * scale;
    double s = a.hi_ + bh;
    const double v = s - a.hi_;
    double e = (a.hi_ - (s - v)) + (bh - v);  // two-sum of the high parts
    const double t = a.lo_ + bl;
    const double w = t - a.lo_;
    const double f = (a.lo_ - (t - w)) + (bl - w);  // two-sum of the low parts
    e += t;
    const double s2 = s + e;
    e = e - (s2 - s);
    s = s2;
    e += f;
    return normalized(s, e, a.exponent_);
  }

  double hi_ = 0.0, lo_ = 0.0;
  std::int64_t exponent_ = FloatExp::zero_exponent;
};

}  // namespace glint::escape::detail
