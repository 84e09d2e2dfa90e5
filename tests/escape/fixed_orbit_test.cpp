// The reference orbit of z^2 + c in fixed point (src/escape/fixed_orbit.h)
// against MPFR: its conversions bit for bit with mpfr_get_d and the MPFR
// path's extended_of and wide_of, on values at the rounding's edges (ties,
// sticky bits far below, subnormals, values below double's range); whole
// orbits at the deep shared locations value for value with MPFR's loop at
// the view's precision (the 106-bit copy closer to a finer orbit than
// MPFR's); and at 5e227, whose 1,152,063 values MPFR at the view's 847 bits
// gets wrong in its last 8 (measured), every double as a 2,048-bit orbit
// has it.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gmp.h>
#include <mpfr.h>

#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>

#include "../../src/escape/escape_internal.h"
#include "../../src/escape/fixed_orbit.h"
#include "../../src/escape/reference.h"
#include "support/image_compare.h"

namespace glint::escape::detail {
namespace {

// The fixed-point value +-M 2^-fraction_bits exactly in MPFR.
void set_exact(mpfr_ptr out, const std::vector<mp_limb_t>& m, long fraction_bits, bool negative) {
  mpz_t integer;
  mpz_init(integer);
  mpz_import(integer, m.size(), -1, sizeof(mp_limb_t), 0, 0, m.data());
  mpfr_set_z(out, integer, MPFR_RNDN);  // exact: out has 64 bits a limb
  mpfr_div_2si(out, out, fraction_bits, MPFR_RNDN);
  if (negative) mpfr_neg(out, out, MPFR_RNDN);
  mpz_clear(integer);
}

bool same_bits(const FloatExp& a, const FloatExp& b) {
  return std::bit_cast<std::uint64_t>(a.mantissa()) == std::bit_cast<std::uint64_t>(b.mantissa()) &&
         a.exponent() == b.exponent();
}
bool same_bits(const DoubleDoubleExp& a, const DoubleDoubleExp& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Sets bit `position` of M.
void set_bit(std::vector<mp_limb_t>& m, long position) {
  m[static_cast<std::size_t>(position / 64)] |= mp_limb_t{1} << (position % 64);
}

// A magnitude of `limbs` limbs whose highest bit is `top`: random bits
// below it, or (edge cases) a random 53-bit mantissa followed by exactly
// half a unit, with or without a sticky bit further down.
std::vector<mp_limb_t> random_magnitude(std::mt19937_64& random, std::size_t limbs, long top, int shape) {
  std::vector<mp_limb_t> m(limbs, 0);
  set_bit(m, top);
  if (shape == 0) {
    for (long b = 0; b < top; ++b)
      if ((random() & 1) != 0) set_bit(m, b);
    return m;
  }
  for (long b = std::max(0L, top - 52); b < top; ++b)
    if ((random() & 1) != 0) set_bit(m, b);
  if (top - 53 >= 0) set_bit(m, top - 53);  // the tie
  if (shape == 2 && top - 54 > 0) set_bit(m, static_cast<long>(random() % static_cast<std::uint64_t>(top - 54)));
  return m;
}

TEST(FixedOrbit, ConversionsAreMpfrsBitForBit) {
  std::mt19937_64 random(21);
  int checked = 0;
  for (const std::size_t limbs : {3u, 8u, 30u}) {
    const long bits = static_cast<long>(limbs) * 64;
    Mpfr exact(bits), remainder(bits);
    std::vector<mp_limb_t> scratch(limbs);
    // The orbit's own point position, and ones that put values in and below
    // double's subnormal range.
    for (const long fraction_bits : {bits - 4, 1074L + bits / 2, 1074L + bits - 30, 1124L + bits}) {
      for (int trial = 0; trial < 400; ++trial) {
        const long top = static_cast<long>(random() % static_cast<std::uint64_t>(bits - 4));
        const int shape = trial % 3;
        const bool negative = (trial & 4) != 0;
        const auto m = random_magnitude(random, limbs, top, shape);
        set_exact(exact.v, m, fraction_bits, negative);
        const FixedMagnitude x{m, fraction_bits};
        SCOPED_TRACE("limbs " + std::to_string(limbs) + ", F " + std::to_string(fraction_bits) + ", top bit " +
                     std::to_string(top) + ", shape " + std::to_string(shape));
        EXPECT_TRUE(same_bits(fixed_to_double(x, negative), mpfr_get_d(exact.v, MPFR_RNDN)));
        EXPECT_TRUE(same_bits(fixed_to_extended(x, negative), extended_of(exact.v)));
        EXPECT_TRUE(same_bits(fixed_to_wide(x, negative, scratch), wide_of(exact.v, remainder.v)));
        double as_double = 0.0;
        FloatExp as_extended;
        fixed_to_double_and_extended(x, negative, as_double, as_extended);
        EXPECT_TRUE(same_bits(as_double, mpfr_get_d(exact.v, MPFR_RNDN)));
        EXPECT_TRUE(same_bits(as_extended, extended_of(exact.v)));
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 3 * 4 * 400);
}

TEST(FixedOrbit, ZeroConvertsToZero) {
  const std::vector<mp_limb_t> zero(4, 0);
  std::vector<mp_limb_t> scratch(4);
  EXPECT_TRUE(same_bits(fixed_to_double({zero, 252}, false), 0.0));
  EXPECT_TRUE(fixed_to_extended({zero, 252}, false).is_zero());
  double as_double = 1.0;
  FloatExp as_extended(1.0);
  fixed_to_double_and_extended({zero, 252}, false, as_double, as_extended);
  EXPECT_TRUE(same_bits(as_double, 0.0));
  EXPECT_TRUE(as_extended.is_zero());
  EXPECT_TRUE(fixed_to_wide({zero, 252}, false, scratch).is_zero());
}

TEST(FixedOrbit, LeavesCoordinatesOfFourAndMoreToMpfr) {
  Mpfr small(200), large(200);
  mpfr_set_d(small.v, -3.99, MPFR_RNDN);
  mpfr_set_d(large.v, -4.0, MPFR_RNDN);
  EXPECT_TRUE(FixedOrbit::start(small.v, small.v, small.v, small.v, 200).has_value());
  EXPECT_FALSE(FixedOrbit::start(large.v, small.v, small.v, small.v, 200).has_value());
  EXPECT_FALSE(FixedOrbit::start(small.v, small.v, small.v, large.v, 200).has_value());
}

TEST(FixedOrbit, LimbsAreFinerThanThePrecision) {
  for (const long precision : {64L, 469L, 847L, 1864L, 3699L}) {
    const std::size_t limbs = FixedOrbit::limbs_for(precision);
    const long fraction_bits = static_cast<long>(limbs) * 64 - FixedOrbit::integer_bits;
    EXPECT_GE(fraction_bits, precision + 10 + static_cast<long>(std::bit_width(32 * limbs))) << precision;
    EXPECT_LT(fraction_bits - 64, precision + 10 + static_cast<long>(std::bit_width(32 * (limbs - 1)))) << precision;
  }
}

struct MpfrOrbit {
  std::vector<Complex<double>> z;
  std::vector<Complex<FloatExp>> z_ext;
  std::vector<Complex<DoubleDoubleExp>> z_wide;
};

// z^2 + c from 0 as compute_reference's MPFR loop computes it, at
// `precision`, with c rounded to `c_precision` bits as the view's orbit
// rounds it; with the FloatExp and 106-bit copies where `copies`.
MpfrOrbit mpfr_orbit(const EscapeParams& params, long c_precision, long precision, bool copies) {
  Mpfr cr(c_precision), ci(c_precision), zr(precision), zi(precision), t1(precision), t2(precision),
      t3(precision), remainder(precision);
  mpfr_set_str(cr.v, params.view.re.c_str(), 10, MPFR_RNDN);
  mpfr_set_str(ci.v, params.view.im.c_str(), 10, MPFR_RNDN);
  mpfr_set_zero(zr.v, 1);
  mpfr_set_zero(zi.v, 1);
  MpfrOrbit out;
  for (std::uint32_t n = 0;; ++n) {
    const Complex<double> value{mpfr_get_d(zr.v, MPFR_RNDN), mpfr_get_d(zi.v, MPFR_RNDN)};
    out.z.push_back(value);
    if (copies) {
      out.z_ext.push_back({extended_of(zr.v), extended_of(zi.v)});
      out.z_wide.push_back({wide_of(zr.v, remainder.v), wide_of(zi.v, remainder.v)});
    }
    if (n == params.max_iterations || norm(value) > 4.0) return out;
    mpfr_add(t1.v, zr.v, zi.v, MPFR_RNDN);
    mpfr_sub(t2.v, zr.v, zi.v, MPFR_RNDN);
    mpfr_mul(t3.v, zr.v, zi.v, MPFR_RNDN);
    mpfr_mul(zr.v, t1.v, t2.v, MPFR_RNDN);
    mpfr_add(zr.v, zr.v, cr.v, MPFR_RNDN);
    mpfr_mul_2ui(zi.v, t3.v, 1, MPFR_RNDN);
    mpfr_add(zi.v, zi.v, ci.v, MPFR_RNDN);
  }
}

EscapeParams view_at(const std::string& name) {
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/" + name);
  EXPECT_TRUE(location.ok()) << name;
  EscapeParams params;
  if (!location.ok()) return params;
  params.view = location->view;
  params.max_iterations = location->iterations;
  params.width = 512;
  params.height = 384;
  return params;
}

// Values of two copies that differ in any bit (the copies of equal length).
template <class A, class B>
std::size_t mismatches(const A& a, const B& b) {
  EXPECT_EQ(a.size(), b.size());
  std::size_t count = 0;
  for (std::size_t n = 0; n < std::min(a.size(), b.size()); ++n)
    count += !same_bits(a[n].re, b[n].re) || !same_bits(a[n].im, b[n].im);
  return count;
}

// The orbit compute_reference computes for `params`, with every copy.
Reference computed_orbit(const EscapeParams& params) {
  auto geometry = decode_view(params);
  EXPECT_TRUE(geometry.ok());
  Reference ref;
  if (geometry.ok()) {
    EXPECT_TRUE(compute_reference(params, *geometry, true, true, {}, ref).ok());
  }
  return ref;
}

// Against MPFR's loop at the view's precision: the doubles and FloatExp
// values equal, value for value. The 106-bit copy reaches below the
// orbit's rounding, so it is judged against MPFR at 512 bits more: MPFR at
// the view's precision misses it at 157-1,496 values of these orbits
// (measured), the fixed point at none, or at the flake (whose orbit comes
// near -2, where it doubles its errors) at fewer.
void expect_mpfrs_orbit(const std::string& name, std::uint32_t iterations, bool wide_exact) {
  EscapeParams params = view_at(name);
  params.max_iterations = std::min(params.max_iterations, iterations);
  auto geometry = decode_view(params);
  ASSERT_TRUE(geometry.ok());
  const long precision = geometry->precision_bits;
  const Reference ref = computed_orbit(params);
  const MpfrOrbit mpfr = mpfr_orbit(params, precision, precision, true);
  const MpfrOrbit finer = mpfr_orbit(params, precision, precision + 512, true);
  ASSERT_EQ(ref.length + 1, mpfr.z.size()) << name;
  EXPECT_EQ(mismatches(ref.z, mpfr.z), 0u) << name;
  EXPECT_EQ(mismatches(ref.z_ext, mpfr.z_ext), 0u) << name;
  const std::size_t fixed_misses = mismatches(ref.z_wide, finer.z_wide);
  const std::size_t mpfr_misses = mismatches(mpfr.z_wide, finer.z_wide);
  EXPECT_GT(mpfr_misses, 0u) << name;
  EXPECT_LT(fixed_misses, mpfr_misses) << name;
  if (wide_exact) {
    EXPECT_EQ(fixed_misses, 0u) << name;
  }
}

TEST(FixedOrbit, IsMpfrsOrbitAtTheLocation5e113) { expect_mpfrs_orbit("5e113.txt", 35494, true); }
TEST(FixedOrbit, IsMpfrsOrbitAtTheFlakeLocation) { expect_mpfrs_orbit("flake.txt", 60000, false); }
TEST(FixedOrbit, IsMpfrsOrbitAtTheLocation4e533) { expect_mpfrs_orbit("4e533.txt", 120000, true); }
// The first 200,000 of its 538,503 values (MPFR's first miss in the 106-bit copy is at 179,301).
TEST(FixedOrbit, IsMpfrsOrbitAtTheLocation1e1086) { expect_mpfrs_orbit("1e1086.txt", 200000, true); }

TEST(FixedOrbit, IsAWideOrbitsAtTheLocation5e227) {
  const EscapeParams params = view_at("5e227.txt");
  auto geometry = decode_view(params);
  ASSERT_TRUE(geometry.ok());
  ASSERT_EQ(geometry->precision_bits, 847);
  const MpfrOrbit wide = mpfr_orbit(params, geometry->precision_bits, 2048, false);
  ASSERT_EQ(wide.z.size(), 1152063u);
  Reference ref;
  ASSERT_TRUE(compute_reference(params, *geometry, false, false, {}, ref).ok());
  EXPECT_EQ(mismatches(ref.z, wide.z), 0u);
}

}  // namespace
}  // namespace glint::escape::detail
