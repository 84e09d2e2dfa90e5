// DoubleDoubleExp (the 106-bit mantissa of the wide perturbation path)
// against MPFR at 300 bits: products and sums to about 2^-104, over
// exponents far outside double's range, and through cancellation.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <mpfr.h>

#include "../../src/escape/double_double.h"

namespace glint::escape::detail {
namespace {

struct Exact {
  mpfr_t v;
  Exact() { mpfr_init2(v, 300); }
  ~Exact() { mpfr_clear(v); }
  Exact(const Exact&) = delete;
  Exact& operator=(const Exact&) = delete;
};

// A random value of 106 bits (hi + lo) times 2^exponent, also exactly in MPFR.
DoubleDoubleExp random_value(std::mt19937_64& random, std::int64_t exponent, Exact& exact) {
  std::uniform_real_distribution<double> unit(1.0, 2.0);
  const double hi = (random() & 1) != 0 ? unit(random) : -unit(random);
  const double lo = std::ldexp(unit(random) - 1.5, -54);
  mpfr_set_d(exact.v, hi, MPFR_RNDN);
  mpfr_add_d(exact.v, exact.v, lo, MPFR_RNDN);
  mpfr_mul_2si(exact.v, exact.v, exponent, MPFR_RNDN);
  return DoubleDoubleExp::from_parts(hi, lo, exponent);
}

// log2 of |got - want| / |want|.
double log2_relative_error(const DoubleDoubleExp& got, const Exact& want) {
  Exact value, difference;
  const FloatExp high = got.to_extended();
  mpfr_set_d(value.v, high.mantissa(), MPFR_RNDN);
  mpfr_mul_2si(value.v, value.v, high.exponent(), MPFR_RNDN);
  mpfr_sub(difference.v, want.v, value.v, MPFR_RNDN);
  // The low part: got - high, exactly representable as a DoubleDoubleExp.
  const FloatExp low = (got - DoubleDoubleExp(high)).to_extended();
  if (!low.is_zero()) {
    mpfr_set_d(value.v, low.mantissa(), MPFR_RNDN);
    mpfr_mul_2si(value.v, value.v, low.exponent(), MPFR_RNDN);
    mpfr_sub(difference.v, difference.v, value.v, MPFR_RNDN);
  }
  if (mpfr_zero_p(difference.v)) return -HUGE_VAL;
  mpfr_div(difference.v, difference.v, want.v, MPFR_RNDN);
  mpfr_abs(difference.v, difference.v, MPFR_RNDN);
  long e = 0;
  const double m = mpfr_get_d_2exp(&e, difference.v, MPFR_RNDN);
  return std::log2(m) + static_cast<double>(e);
}

TEST(DoubleDoubleExp, ProductsAndSumsKeep104Bits) {
  std::mt19937_64 random(20261220);
  std::uniform_int_distribution<std::int64_t> exponent(-5000, 5000), near(-60, 60);
  for (int k = 0; k < 2000; ++k) {
    Exact a, b, want;
    const std::int64_t ea = exponent(random);
    const DoubleDoubleExp x = random_value(random, ea, a);
    const DoubleDoubleExp y = random_value(random, k % 2 == 0 ? exponent(random) : ea + near(random), b);
    mpfr_mul(want.v, a.v, b.v, MPFR_RNDN);
    EXPECT_LT(log2_relative_error(x * y, want), -104) << k;
    mpfr_add(want.v, a.v, b.v, MPFR_RNDN);
    if (!mpfr_zero_p(want.v)) {
      EXPECT_LT(log2_relative_error(x + y, want), -104) << k;
    }
  }
}

TEST(DoubleDoubleExp, CancellationLeavesTheLowBits) {
  // (1 + 2^-80) - 1 = 2^-80 exactly, far below a double's 2^-53.
  const DoubleDoubleExp one_and_a_bit = DoubleDoubleExp::from_parts(1.0, 0x1p-80, -3000);
  const DoubleDoubleExp difference = one_and_a_bit - DoubleDoubleExp::from_parts(1.0, 0.0, -3000);
  EXPECT_EQ(difference.to_extended().mantissa(), 1.0);
  EXPECT_EQ(difference.to_extended().exponent(), -3080);
  EXPECT_TRUE((one_and_a_bit - one_and_a_bit).is_zero());
  EXPECT_EQ((DoubleDoubleExp(3.0) * DoubleDoubleExp(0.0)).to_double(), 0.0);
  EXPECT_EQ((DoubleDoubleExp(0.0) + DoubleDoubleExp(-2.5)).to_double(), -2.5);
}

}  // namespace
}  // namespace glint::escape::detail
