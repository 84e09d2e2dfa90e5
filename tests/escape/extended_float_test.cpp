// FloatExp roots far outside double's range: exact for powers of two, and
// within a few units in the last place of the double result elsewhere.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <glint/escape/extended_float.h>

namespace glint::escape {
namespace {

TEST(FloatExp, RootsOfPowersOfTwoAreExact) {
  for (std::int64_t k = -4000; k <= 4000; k += 7) {
    const FloatExp cube = FloatExp(1.0).times_pow2(3 * k);
    EXPECT_EQ(cube.cbrt(), FloatExp(1.0).times_pow2(k)) << k;
    const FloatExp square = FloatExp(1.0).times_pow2(2 * k);
    EXPECT_EQ(square.sqrt(), FloatExp(1.0).times_pow2(k)) << k;
  }
  EXPECT_TRUE(FloatExp(0.0).cbrt().is_zero());
}

TEST(FloatExp, CubeRootCubedGivesTheValueBack) {
  // Every residue of the exponent modulo 3, negative exponents included.
  for (std::int64_t e = -3001; e <= 3001; e += 11) {
    for (const double mantissa : {1.0, 1.3, 1.999, 1.5e-3 * 1024}) {
      const FloatExp x = FloatExp(mantissa).times_pow2(e);
      const FloatExp root = x.cbrt();
      const FloatExp back = root * root * root;
      const double ratio = (back / x).to_double();
      EXPECT_NEAR(ratio, 1.0, 8 * 0x1p-52) << mantissa << " 2^" << e;
      // The root's exponent is about e / 3.
      EXPECT_LE(std::abs(static_cast<double>(root.exponent()) - static_cast<double>(e) / 3.0), 2.0) << e;
    }
  }
}

TEST(FloatExp, CubeRootMatchesDoublesInTheirRange) {
  for (const double x : {1e-300, 3.7e-200, 0.001, 0.5, 2.0, 27.0, 8.1e150, 1e300}) {
    EXPECT_NEAR(FloatExp(x).cbrt().to_double() / std::cbrt(x), 1.0, 4 * 0x1p-52) << x;
  }
}

}  // namespace
}  // namespace glint::escape
