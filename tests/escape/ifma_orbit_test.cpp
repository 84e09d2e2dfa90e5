// The reference orbit on AVX-512 IFMA (src/escape/ifma_orbit.h), where
// this CPU has it (elsewhere these tests skip, saying so): steps against
// the exact z^2 + c of the kernel's own state, within the squarings'
// bound, on random values and on values whose carries run through long
// runs of zero and all-ones limbs or cross zero, at every register count
// the shared locations use and the largest; the registers chosen for a
// precision; and whole orbits at the shared locations value for value the
// mpn kernel's (which fixed_orbit_test.cpp holds to MPFR's).

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include <gmp.h>
#include <mpfr.h>

#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>

#include "../../src/escape/escape_internal.h"
#include "../../src/escape/fixed_orbit.h"
#include "../../src/escape/ifma_orbit.h"
#include "support/image_compare.h"

namespace glint::escape::detail {
namespace {

#define SKIP_WITHOUT_IFMA()                                                   \
  if (!IfmaOrbit::available()) {                                              \
    GTEST_SKIP() << "this CPU has no AVX-512 IFMA: the mpn kernel serves it"; \
  }

// A precision whose orbit takes `vectors` registers.
long precision_for(int vectors) {
  long p = 64;
  while (IfmaOrbit::vectors_for(p) < vectors) p += 8;
  return p;
}

// out = M 2^-F for a magnitude M of the shape's 52-bit limbs (limbs of
// them, the top one the integer part), its sign random: random limbs with
// |value| < 1.4; 1 - 2^-F (every fraction limb all ones); a tiny value
// (random limbs in the lowest third); an integer (every fraction limb zero).
void fixed_value(mpfr_ptr out, std::mt19937_64& random, long fraction_bits, int limbs, int shape) {
  mpz_t m;
  mpz_init(m);
  const std::uint64_t ones = (std::uint64_t{1} << 52) - 1;
  for (int k = limbs; k-- > 0;) {
    std::uint64_t limb = 0;
    const bool top = k == limbs - 1;
    switch (shape) {
      case 0: limb = top ? 0 : random() & ones; break;
      case 1: limb = top ? 0 : ones; break;
      case 2: limb = k < limbs / 3 ? random() & ones : 0; break;
      default: limb = top ? 1 : 0; break;
    }
    mpz_mul_2exp(m, m, 52);
    mpz_add_ui(m, m, limb);
  }
  mpfr_set_z(out, m, MPFR_RNDN);
  mpfr_div_2si(out, out, fraction_bits, MPFR_RNDN);
  if (shape == 0 && mpfr_cmp_d(out, 1.4) > 0) mpfr_set_d(out, 0.7, MPFR_RNDN);
  if ((random() & 1) != 0) mpfr_neg(out, out, MPFR_RNDN);
  mpz_clear(m);
}

// |a - b| in units of 2^-F.
double units_apart(mpfr_srcptr a, mpfr_srcptr b, long fraction_bits, long precision) {
  Mpfr d(precision);
  mpfr_sub(d.v, a, b, MPFR_RNDN);
  mpfr_mul_2si(d.v, d.v, fraction_bits, MPFR_RNDN);
  return std::abs(mpfr_get_d(d.v, MPFR_RNDN));
}

// Two steps from z, for c, each against z^2 + c of the state it starts
// from, computed exactly: re within 2 squarings' drop (2N units of 2^-F
// each), im within 3 (2xy = (x + y)^2 - x^2 - y^2, so the second step also
// checks the sum x + y the first one carried).
void expect_steps_within_bound(mpfr_srcptr z_re, mpfr_srcptr z_im, mpfr_srcptr c_re, mpfr_srcptr c_im, long precision,
                               const std::string& what) {
  auto orbit = IfmaOrbit::start(z_re, z_im, c_re, c_im, precision);
  ASSERT_NE(orbit, nullptr) << what;
  const long f = orbit->fraction_bits();
  const long exact_bits = 2 * f + 64;
  const double drop = 2.0 * (8 * orbit->vectors() - 1);
  Mpfr x(exact_bits), y(exact_bits), re(exact_bits), im(exact_bits), t(exact_bits), got_re(f + 8), got_im(f + 8);
  mpfr_set(x.v, z_re, MPFR_RNDN);
  mpfr_set(y.v, z_im, MPFR_RNDN);
  for (int step = 1; step <= 2; ++step) {
    mpfr_sqr(re.v, x.v, MPFR_RNDN);  // every operation exact at 2F + 64 bits
    mpfr_sqr(t.v, y.v, MPFR_RNDN);
    mpfr_sub(re.v, re.v, t.v, MPFR_RNDN);
    mpfr_add(re.v, re.v, c_re, MPFR_RNDN);
    mpfr_mul(im.v, x.v, y.v, MPFR_RNDN);
    mpfr_mul_2ui(im.v, im.v, 1, MPFR_RNDN);
    mpfr_add(im.v, im.v, c_im, MPFR_RNDN);
    if (mpfr_cmp_d(re.v, 2.0) >= 0 || mpfr_cmp_d(re.v, -2.0) <= 0 || mpfr_cmp_d(im.v, 2.0) >= 0 ||
        mpfr_cmp_d(im.v, -2.0) <= 0)
      return;  // past |Z|^2 <= 4, where step may not be called
    orbit->step();
    orbit->exact_z(got_re.v, got_im.v);
    EXPECT_LT(units_apart(got_re.v, re.v, f, exact_bits), 2 * drop) << what << ", step " << step;
    EXPECT_LT(units_apart(got_im.v, im.v, f, exact_bits), 3 * drop) << what << ", step " << step;
    mpfr_set(x.v, got_re.v, MPFR_RNDN);
    mpfr_set(y.v, got_im.v, MPFR_RNDN);
  }
}

TEST(IfmaOrbit, StepsAreTheExactSquareWithinTheDroppedColumns) {
  SKIP_WITHOUT_IFMA();
  std::mt19937_64 random(20261225);
  for (const int vectors : {1, 2, 3, 5, 10, IfmaOrbit::max_vectors}) {
    const long precision = precision_for(vectors);
    ASSERT_EQ(IfmaOrbit::vectors_for(precision), vectors);
    const long f = 52L * (8 * vectors - 1);
    const int limbs = 8 * vectors;
    Mpfr zr(f + 8), zi(f + 8), cr(f + 8), ci(f + 8);
    for (int trial = 0; trial < 60; ++trial) {
      const int z_shape = trial % 4, c_shape = (trial / 4) % 4;
      fixed_value(zr.v, random, f, limbs, z_shape);
      fixed_value(zi.v, random, f, limbs, (z_shape + trial / 16) % 4);
      fixed_value(cr.v, random, f, limbs, c_shape);
      fixed_value(ci.v, random, f, limbs, (c_shape + 1) % 4);
      expect_steps_within_bound(zr.v, zi.v, cr.v, ci.v, precision,
                                std::to_string(vectors) + " registers, trial " + std::to_string(trial));
    }
    // c cancelling z^2 but for its last bits: results near zero, crossing
    // it, whose carries and borrows run through every limb.
    for (const double last_bits : {0.0, 1.0, -1.0, 3.0, -3.0}) {
      fixed_value(zr.v, random, f, limbs, 0);
      mpfr_set_zero(zi.v, 1);
      mpfr_sqr(cr.v, zr.v, MPFR_RNDZ);  // z^2 to F bits toward zero
      mpfr_mul_2si(cr.v, cr.v, f, MPFR_RNDN);
      mpfr_trunc(cr.v, cr.v);
      mpfr_add_d(cr.v, cr.v, last_bits, MPFR_RNDN);
      mpfr_div_2si(cr.v, cr.v, f, MPFR_RNDN);
      mpfr_neg(cr.v, cr.v, MPFR_RNDN);
      mpfr_set_zero(ci.v, 1);
      expect_steps_within_bound(
          zr.v, zi.v, cr.v, ci.v, precision,
          std::to_string(vectors) + " registers, z^2 cancelled but for " + std::to_string(last_bits));
    }
  }
}

TEST(IfmaOrbit, RegistersAreFinerThanThePrecision) {
  for (const long precision : {64L, 257L, 469L, 847L, 1864L, 3699L}) {
    const int vectors = IfmaOrbit::vectors_for(precision);
    ASSERT_GT(vectors, 0) << precision;
    auto fine_enough = [precision](int v) {
      const long n = 8L * v - 1;
      return 52 * n >= precision + 10 + static_cast<long>(std::bit_width(static_cast<unsigned long>(2 * n)));
    };
    EXPECT_TRUE(fine_enough(vectors)) << precision;
    if (vectors > 1) {
      EXPECT_FALSE(fine_enough(vectors - 1)) << precision;
    }
  }
  EXPECT_EQ(IfmaOrbit::vectors_for(52L * (8 * IfmaOrbit::max_vectors - 1)), 0);
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const FloatExp& a, const FloatExp& b) {
  return same_bits(a.mantissa(), b.mantissa()) && a.exponent() == b.exponent();
}
bool same_bits(const DoubleDoubleExp& a, const DoubleDoubleExp& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The orbit of the location's view from 0 by both kernels, value for value
// (doubles, FloatExp and the 106-bit copy), to its escape or `iterations`.
void expect_kernels_agree(const std::string& name, std::uint32_t iterations, int vectors) {
  SKIP_WITHOUT_IFMA();
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/" + name);
  ASSERT_TRUE(location.ok()) << name;
  EscapeParams params;
  params.view = location->view;
  params.width = 512;
  params.height = 384;
  auto geometry = decode_view(params);
  ASSERT_TRUE(geometry.ok());
  const long precision = geometry->precision_bits;
  ASSERT_EQ(IfmaOrbit::vectors_for(precision), vectors) << name;
  Mpfr zr(precision), zi(precision), cr(precision), ci(precision);
  mpfr_set_zero(zr.v, 1);
  mpfr_set_zero(zi.v, 1);
  mpfr_set_str(cr.v, params.view.re.c_str(), 10, MPFR_RNDN);
  mpfr_set_str(ci.v, params.view.im.c_str(), 10, MPFR_RNDN);
  auto ifma = start_fixed_point_orbit(zr.v, zi.v, cr.v, ci.v, precision, FixedKernel::fastest);
  auto mpn = start_fixed_point_orbit(zr.v, zi.v, cr.v, ci.v, precision, FixedKernel::mpn);
  ASSERT_NE(dynamic_cast<IfmaOrbit*>(ifma.get()), nullptr);
  ASSERT_NE(dynamic_cast<FixedOrbit*>(mpn.get()), nullptr);
  std::size_t differing = 0;
  std::uint32_t n = 0;
  for (;; ++n) {
    Complex<FloatExp> a_ext, b_ext;
    const Complex<double> a = ifma->z_and_extended(a_ext);
    const Complex<double> b = mpn->z_and_extended(b_ext);
    const Complex<DoubleDoubleExp> a_wide = ifma->z_wide(), b_wide = mpn->z_wide();
    differing += !same_bits(a.re, b.re) || !same_bits(a.im, b.im) || !same_bits(a_ext.re, b_ext.re) ||
                 !same_bits(a_ext.im, b_ext.im) || !same_bits(a_wide.re, b_wide.re) || !same_bits(a_wide.im, b_wide.im);
    if (n == iterations || norm(a) > 4.0) break;
    ifma->step();
    mpn->step();
  }
  EXPECT_EQ(differing, 0u) << name << ": of " << n + 1 << " values";
  EXPECT_GT(n, 10000u) << name;
}

TEST(IfmaOrbit, IsTheMpnOrbitAtTheLocation1e50) { expect_kernels_agree("1e50.txt", 263010, 1); }
TEST(IfmaOrbit, IsTheMpnOrbitAtTheLocation5e113) { expect_kernels_agree("5e113.txt", 35494, 2); }
TEST(IfmaOrbit, IsTheMpnOrbitAtTheLocation4e533) { expect_kernels_agree("4e533.txt", 120000, 5); }
TEST(IfmaOrbit, IsTheMpnOrbitAtTheLocation1e1086) { expect_kernels_agree("1e1086.txt", 200000, 10); }

}  // namespace
}  // namespace glint::escape::detail
