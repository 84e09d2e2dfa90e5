#pragma once
// The reference orbit of z^2 + c in fixed point on GMP's mpn layer (not
// installed): the orbit's hot loop for power 2, in place of MPFR's floating
// point (perturbation.cpp's compute_reference keeps MPFR for higher powers
// and for a z0 or c of 4 or more in a coordinate).
//
// Until the orbit escapes (|Z|^2 > 4 ends it) every value it computes is
// below 16 in magnitude, so a value is a sign and a magnitude M of n 64-bit
// limbs (least significant first) with 4 integer bits: value = +-M 2^-F,
// F = 64 n - 4. Products are short squarings (x^2, y^2 and (x + y)^2 give
// x^2 - y^2 and 2xy), each truncated with an absolute error below
// 32 n 2^-F; sums are exact. MPFR at precision p keeps relative precision,
// which looks better near Z ~ 0, but each Z_n is a sum with c (|c| ~ 1) and
// so carries an absolute error of 2^-p anyway; limbs_for makes the
// squarings' error below 2^-(p+10), finer than that.

#include <gmp.h>
#include <mpfr.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glint/escape/extended_float.h>

#include "double_double.h"
#include "reference.h"

namespace glint::escape::detail {

// An MPFR number that clears itself.
struct Mpfr {
  mpfr_t v;
  explicit Mpfr(long precision) { mpfr_init2(v, precision); }
  ~Mpfr() { mpfr_clear(v); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
};

// A fixed-point number's magnitude M (least significant limb first) and the
// position of its binary point: |value| = M 2^-fraction_bits.
struct FixedMagnitude {
  std::span<const mp_limb_t> limbs;
  long fraction_bits = 0;
};

// The nearest double (ties to even, subnormals rounded as a double's are):
// mpfr_get_d's answer for the same value.
double fixed_to_double(const FixedMagnitude& x, bool negative);
// The nearest FloatExp (53 bits, any exponent): extended_of's answer.
FloatExp fixed_to_extended(const FixedMagnitude& x, bool negative);
// Both, rounding once where the double is normal (the same bit then).
void fixed_to_double_and_extended(const FixedMagnitude& x, bool negative, double& as_double, FloatExp& as_extended);
// About 106 bits, as wide_of splits it (the nearest 53 bits, then the
// nearest double of the rest); `scratch` holds at least x.limbs.size() limbs.
DoubleDoubleExp fixed_to_wide(const FixedMagnitude& x, bool negative, std::span<mp_limb_t> scratch);

// The same conversions from MPFR (the orbit's path where fixed point does
// not apply, and the tests' reference); `remainder` has x's precision.
FloatExp extended_of(mpfr_srcptr x);
DoubleDoubleExp wide_of(mpfr_srcptr x, mpfr_ptr remainder);

// An orbit of z^2 + c in fixed point: FixedOrbit's (GMP's mpn layer) or,
// where the CPU has AVX-512 IFMA, IfmaOrbit's (ifma_orbit.h).
class FixedPointOrbit {
 public:
  virtual ~FixedPointOrbit() = default;
  // Z <- Z^2 + c; Z must have |Z|^2 <= 4 (plus a double's rounding), which
  // keeps every value of the step below 16.
  virtual void step() = 0;
  [[nodiscard]] virtual Complex<double> z() const = 0;
  // z() and Z as FloatExp at once, for extended views (one rounding of each coordinate).
  [[nodiscard]] virtual Complex<double> z_and_extended(Complex<FloatExp>& extended) const = 0;
  [[nodiscard]] virtual Complex<DoubleDoubleExp> z_wide() = 0;
};

enum class FixedKernel {
  fastest,  // IFMA where the CPU has it, else mpn
  mpn,
};

// The orbit from Z = z, for c, at least as fine as MPFR's at
// precision_bits; null where a coordinate of z or c is 4 or more (MPFR's
// loop serves them).
std::unique_ptr<FixedPointOrbit> start_fixed_point_orbit(mpfr_srcptr z_re, mpfr_srcptr z_im, mpfr_srcptr c_re,
                                                         mpfr_srcptr c_im, long precision_bits,
                                                         FixedKernel kernel = FixedKernel::fastest);

class FixedOrbit final : public FixedPointOrbit {
 public:
  static constexpr int integer_bits = 4;
  // Limbs for an orbit as fine as MPFR's at precision_bits: the least n
  // with 32 n 2^-F <= 2^-(p+10).
  static std::size_t limbs_for(long precision_bits);

  // The orbit from Z = z, for c, each rounded toward zero to F bits; none
  // where a coordinate of z or c is 4 or more (MPFR's loop serves them).
  static std::optional<FixedOrbit> start(mpfr_srcptr z_re, mpfr_srcptr z_im, mpfr_srcptr c_re, mpfr_srcptr c_im,
                                         long precision_bits);

  void step() override;
  [[nodiscard]] Complex<double> z() const override;
  [[nodiscard]] Complex<double> z_and_extended(Complex<FloatExp>& extended) const override;
  [[nodiscard]] Complex<DoubleDoubleExp> z_wide() override;
  [[nodiscard]] std::size_t limbs() const { return limbs_; }
  [[nodiscard]] long fraction_bits() const { return fraction_bits_; }

 private:
  // A value: its magnitude's limbs at `at` in storage_, and its sign.
  struct Value {
    std::size_t at = 0;
    bool negative = false;
  };
  explicit FixedOrbit(std::size_t limbs);
  mp_limb_t* limbs_of(const Value& v) { return storage_.data() + v.at; }
  [[nodiscard]] const mp_limb_t* limbs_of(const Value& v) const { return storage_.data() + v.at; }
  [[nodiscard]] FixedMagnitude magnitude(const Value& v) const;
  // r = a + b (b negated where negate_b); r may be a or b.
  void add(Value& r, const Value& a, const Value& b, bool negate_b);
  // r = x^2 2^-F, truncated (see square's comment).
  void square(mp_limb_t* r, const mp_limb_t* x);

  std::size_t limbs_ = 0;
  long fraction_bits_ = 0;
  std::vector<mp_limb_t> storage_;  // every Value's limbs, then the squaring's product and cross term
  Value re_, im_, c_re_, c_im_, sum_, re2_, im2_, sum2_;
  std::size_t product_at_ = 0, cross_at_ = 0;
};

}  // namespace glint::escape::detail
