#include "fixed_orbit.h"

#include "ifma_orbit.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

namespace glint::escape::detail {
namespace {

constexpr long limb_bits = 64;

// Bit length of M (0 for zero).
long bit_length(std::span<const mp_limb_t> m) {
  for (std::size_t i = m.size(); i-- > 0;)
    if (m[i] != 0) return static_cast<long>(i) * limb_bits + (limb_bits - std::countl_zero(m[i]));
  return 0;
}

bool bit_at(std::span<const mp_limb_t> m, long position) {
  if (position < 0 || position >= static_cast<long>(m.size()) * limb_bits) return false;
  return ((m[position / limb_bits] >> (position % limb_bits)) & 1) != 0;
}

// Whether any bit of M below `position` is set.
bool any_below(std::span<const mp_limb_t> m, long position) {
  if (position <= 0) return false;
  const auto whole = std::min<std::size_t>(position / limb_bits, m.size());
  if (std::any_of(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(whole), [](mp_limb_t l) { return l != 0; }))
    return true;
  const long rest = position % limb_bits;
  return whole < m.size() && rest != 0 && (m[whole] & ((mp_limb_t{1} << rest) - 1)) != 0;
}

// floor(M 2^-position), for a result below 2^64 (position may be negative).
std::uint64_t bits_from(std::span<const mp_limb_t> m, long position) {
  if (position < 0) return bits_from(m, 0) << -position;
  const auto limb = static_cast<std::size_t>(position / limb_bits);
  const long offset = position % limb_bits;
  const std::uint64_t low = limb < m.size() ? m[limb] >> offset : 0;
  const std::uint64_t high = offset != 0 && limb + 1 < m.size() ? m[limb + 1] << (limb_bits - offset) : 0;
  return low | high;
}

// M rounded to a multiple of 2^position, to nearest with ties to even:
// the multiple's count, below 2^64.
std::uint64_t rounded_at(std::span<const mp_limb_t> m, long position, bool& rounded_up) {
  const std::uint64_t kept = bits_from(m, position);
  rounded_up = bit_at(m, position - 1) && ((kept & 1) != 0 || any_below(m, position - 1));
  return kept + (rounded_up ? 1 : 0);
}

struct Rounded53 {
  std::uint64_t mantissa = 0;  // 2^52 <= mantissa < 2^53
  long exponent = 0;           // |value| ~ mantissa 2^exponent
  long position = 0;           // where M was rounded (exponent + fraction_bits)
  bool rounded_up = false;
};

// M 2^-F to 53 bits at any exponent (M not zero).
Rounded53 round53(const FixedMagnitude& x) {
  Rounded53 r;
  r.exponent = bit_length(x.limbs) - 53 - x.fraction_bits;
  r.position = r.exponent + x.fraction_bits;
  r.mantissa = rounded_at(x.limbs, r.position, r.rounded_up);
  if (r.mantissa == std::uint64_t{1} << 53) {
    r.mantissa >>= 1;
    ++r.exponent;
  }
  return r;
}

// 2^e for -1074 <= e <= 1023, from its bits (std::ldexp's checks were 2%
// of the orbit's time).
double power_of_two(long e) {
  if (e >= -1022) return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
  return std::bit_cast<double>(std::uint64_t{1} << (e + 1074));
}

}  // namespace

double fixed_to_double(const FixedMagnitude& x, bool negative) {
  const long length = bit_length(x.limbs);
  if (length == 0) return 0.0;
  // A double's quantum at this magnitude: 2^(e - 52), or 2^-1074 for subnormals.
  const long exponent = std::max(length - 53 - x.fraction_bits, -1074L);
  bool rounded_up = false;
  const std::uint64_t kept = rounded_at(x.limbs, exponent + x.fraction_bits, rounded_up);
  // kept <= 2^53 and kept 2^exponent a double: the product is exact.
  const double magnitude = static_cast<double>(kept) * power_of_two(exponent);
  return negative ? -magnitude : magnitude;
}

void fixed_to_double_and_extended(const FixedMagnitude& x, bool negative, double& as_double, FloatExp& as_extended) {
  if (bit_length(x.limbs) == 0) {
    as_double = 0.0;
    as_extended = FloatExp(0.0);
    return;
  }
  const Rounded53 r = round53(x);
  if (r.position - x.fraction_bits < -1074) {  // the double is subnormal, rounded at a coarser bit
    as_double = fixed_to_double(x, negative);
  } else {  // the double rounds at the same bit as the FloatExp
    const double magnitude = static_cast<double>(r.mantissa) * power_of_two(r.exponent);
    as_double = negative ? -magnitude : magnitude;
  }
  const double mantissa = static_cast<double>(r.mantissa) * 0x1p-53;
  as_extended = FloatExp::from_parts(negative ? -mantissa : mantissa, r.exponent + 53);
}

FloatExp fixed_to_extended(const FixedMagnitude& x, bool negative) {
  if (bit_length(x.limbs) == 0) return FloatExp(0.0);
  const Rounded53 r = round53(x);
  const double mantissa = static_cast<double>(r.mantissa) * 0x1p-53;  // in [0.5, 1), as mpfr_get_d_2exp's
  return FloatExp::from_parts(negative ? -mantissa : mantissa, r.exponent + 53);
}

DoubleDoubleExp fixed_to_wide(const FixedMagnitude& x, bool negative, std::span<mp_limb_t> scratch) {
  if (bit_length(x.limbs) == 0) return DoubleDoubleExp(0.0);
  const Rounded53 r = round53(x);
  const double hi = static_cast<double>(r.mantissa) * 0x1p-53;
  // The rest: M mod 2^position, or 2^position less it where M was rounded up.
  double lo = 0.0;
  if (r.position > 0) {
    const auto width = std::min<std::size_t>((r.position + limb_bits - 1) / limb_bits, x.limbs.size());
    const std::span<mp_limb_t> rest = scratch.first(width);
    std::copy_n(x.limbs.begin(), width, rest.begin());
    const long top_bits = r.position - static_cast<long>(width - 1) * limb_bits;
    if (top_bits < limb_bits) rest[width - 1] &= (mp_limb_t{1} << top_bits) - 1;
    if (r.rounded_up) {
      mpn_neg(rest.data(), rest.data(), static_cast<mp_size_t>(width));
      if (top_bits < limb_bits) rest[width - 1] &= (mp_limb_t{1} << top_bits) - 1;
    }
    // rest 2^-F 2^-(exponent + 53): the part below hi in hi's units (+0
    // where none is left, as MPFR's exact difference is).
    lo = fixed_to_double({rest, x.fraction_bits + r.exponent + 53}, negative != r.rounded_up);
  }
  return DoubleDoubleExp::from_parts(negative ? -hi : hi, lo, r.exponent + 53);
}

FloatExp extended_of(mpfr_srcptr x) {
  if (mpfr_zero_p(x)) return FloatExp(0.0);
  long exponent = 0;
  const double mantissa = mpfr_get_d_2exp(&exponent, x, MPFR_RNDN);
  return FloatExp::from_parts(mantissa, exponent);
}

// x to about 106 bits (x needs no more than MPFR's working range).
DoubleDoubleExp wide_of(mpfr_srcptr x, mpfr_ptr remainder) {
  if (mpfr_zero_p(x)) return DoubleDoubleExp(0.0);
  long exponent = 0;
  const double hi = mpfr_get_d_2exp(&exponent, x, MPFR_RNDN);  // x ~ hi 2^exponent
  mpfr_set_d(remainder, hi, MPFR_RNDN);
  mpfr_mul_2si(remainder, remainder, exponent, MPFR_RNDN);
  mpfr_sub(remainder, x, remainder, MPFR_RNDN);  // exact: remainder has x's precision
  mpfr_mul_2si(remainder, remainder, -exponent, MPFR_RNDN);
  return DoubleDoubleExp::from_parts(hi, mpfr_get_d(remainder, MPFR_RNDN), exponent);
}

std::size_t FixedOrbit::limbs_for(long precision_bits) {
  std::size_t n = 2;
  auto fraction_bits_of = [](std::size_t count) { return static_cast<long>(count) * limb_bits - integer_bits; };
  while (fraction_bits_of(n) < precision_bits + 10 + static_cast<long>(std::bit_width(32 * n))) ++n;
  return n;
}

FixedOrbit::FixedOrbit(std::size_t limb_count)
    : limbs_(limb_count), fraction_bits_(static_cast<long>(limb_count) * limb_bits - integer_bits) {
  std::size_t next = 0;
  for (Value* v : {&re_, &im_, &c_re_, &c_im_, &sum_, &re2_, &im2_, &sum2_}) {
    v->at = next;
    next += limb_count;
  }
  product_at_ = next;
  cross_at_ = product_at_ + 2 * limb_count;
  storage_.assign(cross_at_ + 2 * limb_count + 1, 0);
}

std::optional<FixedOrbit> FixedOrbit::start(mpfr_srcptr z_re, mpfr_srcptr z_im, mpfr_srcptr c_re, mpfr_srcptr c_im,
                                            long precision_bits) {
  for (mpfr_srcptr x : {z_re, z_im, c_re, c_im})
    if (!mpfr_number_p(x) || mpfr_cmpabs_ui(x, 4) >= 0) return std::nullopt;
  FixedOrbit orbit(limbs_for(precision_bits));
  mpfr_t scaled;
  mpz_t integer;
  mpfr_init2(scaled, std::max(mpfr_get_prec(z_re), std::max(mpfr_get_prec(z_im), std::max(mpfr_get_prec(c_re),
                                                                                          mpfr_get_prec(c_im)))));
  mpz_init(integer);
  auto load = [&](Value& v, mpfr_srcptr x) {
    mpfr_mul_2si(scaled, x, orbit.fraction_bits_, MPFR_RNDN);  // exact: a power of two
    mpfr_get_z(integer, scaled, MPFR_RNDZ);
    v.negative = mpz_sgn(integer) < 0;
    mp_limb_t* digits = orbit.limbs_of(v);
    std::fill_n(digits, orbit.limbs_, 0);
    const auto size = static_cast<std::size_t>(mpz_size(integer));
    assert(size <= orbit.limbs_);
    for (std::size_t i = 0; i < size; ++i) digits[i] = mpz_getlimbn(integer, static_cast<mp_size_t>(i));
  };
  load(orbit.re_, z_re);
  load(orbit.im_, z_im);
  load(orbit.c_re_, c_re);
  load(orbit.c_im_, c_im);
  mpz_clear(integer);
  mpfr_clear(scaled);
  return orbit;
}

FixedMagnitude FixedOrbit::magnitude(const Value& v) const {
  return {std::span<const mp_limb_t>(limbs_of(v), limbs_), fraction_bits_};
}

void FixedOrbit::add(Value& r, const Value& a, const Value& b, bool negate_b) {
  const auto n = static_cast<mp_size_t>(limbs_);
  const bool b_negative = b.negative != negate_b;
  mp_limb_t* out = limbs_of(r);
  const mp_limb_t* x = limbs_of(a);
  const mp_limb_t* y = limbs_of(b);
  if (a.negative == b_negative) {
    mpn_add_n(out, x, y, n);  // no carry: both below 16, the sum below 2^(F+4)
    r.negative = a.negative;
  } else if (mpn_cmp(x, y, n) >= 0) {
    mpn_sub_n(out, x, y, n);
    r.negative = a.negative;
  } else {
    mpn_sub_n(out, y, x, n);
    r.negative = b_negative;
  }
}

// A short squaring, as MPFR's mpfr_sqrhigh_n splits one: x = h B^l + t with
// t its low l limbs (B = 2^64) and x^2 ~ h^2 B^(2l) + 2 t h' B^k, h' the top
// l limbs (k = n - l). What is left out, t^2 (below B^(2l) <= B^(n-1)) and
// t times x's middle limbs (each term below B^n), sums to at most 2 l + 1
// units of B^n; the result is x^2 >> F, so with the truncation its error is
// below (32 l + 17) 2^-F <= 32 n 2^-F. l = n / 3 makes the two products
// cheapest (k^2 / 2 + l^2 limb products).
void FixedOrbit::square(mp_limb_t* r, const mp_limb_t* x) {
  const std::size_t n = limbs_;
  const std::size_t l = n / 3;
  const std::size_t k = n - l;
  mp_limb_t* product = storage_.data() + product_at_;
  mp_limb_t* cross = storage_.data() + cross_at_;
  mpn_sqr(product + 2 * l, x + l, static_cast<mp_size_t>(k));  // limbs 2l .. 2n; 2l <= n - 1
  if (l > 0) {
    std::fill(product + k, product + std::max(k, 2 * l), 0);  // below h^2, where the cross term lands
    mpn_mul_n(cross, x, x + k, static_cast<mp_size_t>(l));
    cross[2 * l] = mpn_lshift(cross, cross, static_cast<mp_size_t>(2 * l), 1);
    mpn_add(product + k, product + k, static_cast<mp_size_t>(2 * n - k), cross, static_cast<mp_size_t>(2 * l + 1));
  }
  // r = product >> (64 n - 4): limbs n .. 2n shifted up 4 bits, with limb n - 1's top 4.
  mpn_lshift(r, product + n, static_cast<mp_size_t>(n), integer_bits);
  r[0] |= product[n - 1] >> (limb_bits - integer_bits);
}

void FixedOrbit::step() {
  const auto n = static_cast<mp_size_t>(limbs_);
  add(sum_, re_, im_, false);
  square(limbs_of(re2_), limbs_of(re_));
  square(limbs_of(im2_), limbs_of(im_));
  square(limbs_of(sum2_), limbs_of(sum_));
  re2_.negative = im2_.negative = sum2_.negative = false;
  // im = (x + y)^2 - (x^2 + y^2) + c_im = 2xy + c_im
  mpn_add_n(limbs_of(sum_), limbs_of(re2_), limbs_of(im2_), n);
  sum_.negative = false;
  add(im_, sum2_, sum_, true);
  add(im_, im_, c_im_, false);
  // re = x^2 - y^2 + c_re
  add(re_, re2_, im2_, true);
  add(re_, re_, c_re_, false);
}

Complex<double> FixedOrbit::z() const {
  return {fixed_to_double(magnitude(re_), re_.negative), fixed_to_double(magnitude(im_), im_.negative)};
}

Complex<double> FixedOrbit::z_and_extended(Complex<FloatExp>& extended) const {
  Complex<double> z;
  fixed_to_double_and_extended(magnitude(re_), re_.negative, z.re, extended.re);
  fixed_to_double_and_extended(magnitude(im_), im_.negative, z.im, extended.im);
  return z;
}

Complex<DoubleDoubleExp> FixedOrbit::z_wide() {
  const std::span<mp_limb_t> scratch(storage_.data() + product_at_, limbs_);
  return {fixed_to_wide(magnitude(re_), re_.negative, scratch), fixed_to_wide(magnitude(im_), im_.negative, scratch)};
}

std::unique_ptr<FixedPointOrbit> start_fixed_point_orbit(mpfr_srcptr z_re, mpfr_srcptr z_im, mpfr_srcptr c_re,
                                                         mpfr_srcptr c_im, long precision_bits, FixedKernel kernel) {
  if (kernel == FixedKernel::fastest) {
    if (auto orbit = IfmaOrbit::start(z_re, z_im, c_re, c_im, precision_bits)) return orbit;
  }
  auto orbit = FixedOrbit::start(z_re, z_im, c_re, c_im, precision_bits);
  if (!orbit) return nullptr;
  return std::make_unique<FixedOrbit>(std::move(*orbit));
}

}  // namespace glint::escape::detail
