#include "ifma_orbit.h"

#include <immintrin.h>

#include <algorithm>
#include <array>
#include <bit>
#include <span>
#include <tuple>

// Only the kernels carry the target: the rest of this file, and every
// template it instantiates from elsewhere, stays plain x86-64 for CPUs
// without AVX-512 (start() never reaches a kernel on them).
#define GLINT_IFMA_TARGET __attribute__((target("avx512f,avx512ifma,avx512vl,avx512dq,avx512bw")))

// GCC 12's AVX-512 header makes the "undefined" register some intrinsics
// start from by initialising it with itself, which -Wuninitialized reports
// wherever they are inlined.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace glint::escape::detail {
namespace {

constexpr std::uint64_t limb_mask = (std::uint64_t{1} << IfmaOrbit::limb_bits) - 1;
// The register of limbs t - r for t = 8 w .. 8 w + 7, from x's registers
// w (current) and w - 1 (below).
GLINT_IFMA_TARGET inline __m512i shifted_up(__m512i current, __m512i below, int r) {
  switch (r) {
    case 1: return _mm512_alignr_epi64(current, below, 7);
    case 2: return _mm512_alignr_epi64(current, below, 6);
    case 3: return _mm512_alignr_epi64(current, below, 5);
    case 4: return _mm512_alignr_epi64(current, below, 4);
    case 5: return _mm512_alignr_epi64(current, below, 3);
    case 6: return _mm512_alignr_epi64(current, below, 2);
    case 7: return _mm512_alignr_epi64(current, below, 1);
    default: return current;
  }
}

// Which lanes of column block a (columns 8a .. 8a + 7) row j of the
// square's upper triangle fills, x_i x_j for i < j, and from which of x's
// shifted copies: lane k is i = 8a + k - j, so the copy shifted up by
// r = j mod 8, register w = a - j / 8, and i < j is k < 2j - 8a.
struct Row {
  unsigned lanes = 0;
  int shift = 0;
  int w = 0;
};

constexpr Row row_of(int a, int j, int vectors) {
  const int q = j / 8;
  const int r = j % 8;
  const int w = a - q;
  const int full = q + r / 4;  // registers below it lie wholly under the diagonal
  const int part = (2 * r) % 8;
  Row row;
  row.shift = r;
  row.w = std::min(w, vectors);
  if (w < full)
    row.lanes = 0xFF;
  else if (w == full)
    row.lanes = (1u << part) - 1;
  return row;
}

// The first row that reaches column block a (rows before it lie wholly above it).
constexpr int first_row(int a) { return std::max(0, 8 * ((a - 1) / 2)); }

template <int V>
using Shifted = __m512i[8][V + 1];

// Row j's products in block a added into low and high; every index and
// mask a constant, so a row is a broadcast and two multiply-adds.
template <int V, int A, int J>
GLINT_IFMA_TARGET __attribute__((always_inline)) inline void add_row(const std::uint64_t* x, const Shifted<V>& shifted,
                                                                     __m512i& low, __m512i& high) {
  constexpr Row row = row_of(A, J, V);
  if constexpr (row.lanes != 0) {
    const __m512i b = _mm512_set1_epi64(static_cast<long long>(x[J]));
    const __m512i y = shifted[row.shift][row.w];
    if constexpr (row.lanes == 0xFF) {
      low = _mm512_madd52lo_epu64(low, y, b);
      high = _mm512_madd52hi_epu64(high, y, b);
    } else {
      low = _mm512_mask_madd52lo_epu64(low, static_cast<__mmask8>(row.lanes), y, b);
      high = _mm512_mask_madd52hi_epu64(high, static_cast<__mmask8>(row.lanes), y, b);
    }
  }
}

// Block a's column sums, not yet doubled: the upper triangle's low halves
// in `low`, its high halves (which belong one column up) in `high`. Two
// chains each (alternate rows), so that one row's multiply-adds need not
// wait for the row before.
template <int V, int A, std::size_t... I>
GLINT_IFMA_TARGET __attribute__((always_inline)) inline void add_rows(const std::uint64_t* x, const Shifted<V>& shifted,
                                                                      __m512i& low, __m512i& high,
                                                                      std::index_sequence<I...>) {
  const __m512i zero = _mm512_setzero_si512();
  __m512i low0 = zero, low1 = zero, high0 = zero, high1 = zero;
  (add_row<V, A, first_row(A) + static_cast<int>(I)>(x, shifted, I % 2 == 0 ? low0 : low1, I % 2 == 0 ? high0 : high1),
   ...);
  low = _mm512_add_epi64(low0, low1);
  high = _mm512_add_epi64(high0, high1);
}

template <int V, int A>
GLINT_IFMA_TARGET __attribute__((always_inline)) inline void block_sums(const std::uint64_t* x,
                                                                        const Shifted<V>& shifted, __m512i& low,
                                                                        __m512i& high) {
  constexpr int last = std::min(8 * V - 1, 8 * A + 7);
  add_rows<V, A>(x, shifted, low, high, std::make_index_sequence<static_cast<std::size_t>(last - first_row(A) + 1)>{});
}

// Columns N .. 2N of x^2 (x: V registers of carried limbs, N = 8 V - 1),
// not carried: result[v] lane k is column N + 8 v + k, the sum of the
// halves of every x_i x_j with i + j there (the low half) or one below
// (the high half). The upper triangle is summed and doubled, the diagonal
// added; blocks below V - 1 hold only columns under N - 1 and are skipped.
template <int V, std::size_t... B>
GLINT_IFMA_TARGET __attribute__((always_inline)) inline void square_blocks(const std::uint64_t* x, __m512i* result,
                                                                           std::index_sequence<B...>) {
  const __m512i zero = _mm512_setzero_si512();
  __m512i registers[V];
  for (int w = 0; w < V; ++w) registers[w] = _mm512_load_si512(x + 8 * w);
  Shifted<V> shifted;
  for (int r = 0; r < 8; ++r)
    for (int w = 0; w <= V; ++w)
      shifted[r][w] = shifted_up(w < V ? registers[w] : zero, w > 0 ? registers[w - 1] : zero, r);
  __m512i low[V + 1], high[V + 1];  // blocks V - 1 .. 2V - 1
  (block_sums<V, V - 1 + static_cast<int>(B)>(x, shifted, low[B], high[B]), ...);
  alignas(64) static constexpr std::int64_t interleave[2][8] = {{0, 8, 1, 9, 2, 10, 3, 11},
                                                                {4, 12, 5, 13, 6, 14, 7, 15}};
  __m512i columns[V + 1];
  for (int b = 0; b <= V; ++b) {
    const int a = V - 1 + b;
    // Each high half belongs one column up: lane k takes lane k - 1's.
    const __m512i off_diagonal = _mm512_add_epi64(low[b], _mm512_alignr_epi64(high[b], b > 0 ? high[b - 1] : zero, 7));
    // x_i^2 for i = 4a .. 4a + 3: its low half in column 2i, its high in 2i + 1.
    const __m512i limbs = registers[a / 2];
    const __m512i square_low = _mm512_madd52lo_epu64(zero, limbs, limbs);
    const __m512i square_high = _mm512_madd52hi_epu64(zero, limbs, limbs);
    const __m512i diagonal = _mm512_permutex2var_epi64(square_low, _mm512_load_si512(interleave[a % 2]), square_high);
    columns[b] = _mm512_add_epi64(_mm512_add_epi64(off_diagonal, off_diagonal), diagonal);
  }
  for (int v = 0; v < V; ++v) result[v] = _mm512_alignr_epi64(columns[v + 1], columns[v], 7);
}

template <int V>
GLINT_IFMA_TARGET void square(const std::uint64_t* x, __m512i* result) {
  square_blocks<V>(x, result, std::make_index_sequence<V + 1>{});
}

// Whether a limb below the top is outside [0, 2^52): -1 and 2^52 (the
// only ones carry's two passes leave) read as unsigned are both above 2^52 - 1.
template <int V>
GLINT_IFMA_TARGET __attribute__((always_inline)) inline bool any_limb_outside(const __m512i* v) {
  const __m512i mask = _mm512_set1_epi64(static_cast<long long>(limb_mask));
  __mmask8 outside = 0;
  for (int w = 0; w < V; ++w) outside |= _mm512_mask_cmpgt_epu64_mask(w == V - 1 ? 0x7F : 0xFF, v[w], mask);
  return outside != 0;
}

// The last carries of a value whose limbs below the top are in [-1, 2^52]:
// a carry or borrow may ripple through any run of all-ones or zero limbs,
// so they go one limb at a time, in order. Rare (a limb of exactly -1 or
// 2^52 left after carry's passes), so out of line.
template <int V>
GLINT_IFMA_TARGET __attribute__((noinline)) void carry_through_runs(__m512i* v) {
  alignas(64) std::int64_t limbs[8 * V];
  for (int w = 0; w < V; ++w) _mm512_store_si512(limbs + 8 * w, v[w]);
  for (int k = 0; k + 1 < 8 * V; ++k) {
    limbs[k + 1] += limbs[k] >> IfmaOrbit::limb_bits;  // -1, 0 or 1
    limbs[k] &= static_cast<std::int64_t>(limb_mask);
  }
  for (int w = 0; w < V; ++w) v[w] = _mm512_load_si512(limbs + 8 * w);
}

// Carries v (V registers of signed lanes below 2^63 in magnitude, the
// value sum v_k 2^(52 (k - N))) until every limb but the top is in
// [0, 2^52); the top limb, the integer part, keeps its sign.
template <int V>
GLINT_IFMA_TARGET __attribute__((always_inline)) inline void carry(__m512i* v) {
  const __m512i zero = _mm512_setzero_si512();
  const __m512i mask = _mm512_set1_epi64(static_cast<long long>(limb_mask));
  // Two passes leave each limb in [-1, 2^52]: the first carries below 2^11, the second 0 or +-1.
  for (int pass = 0; pass < 2; ++pass) {
    __m512i carry_below = zero;
    for (int w = 0; w < V; ++w) {
      const __m512i carries = _mm512_srai_epi64(v[w], IfmaOrbit::limb_bits);
      __m512i low = _mm512_and_si512(v[w], mask);
      if (w == V - 1) low = _mm512_mask_mov_epi64(low, 0x80, v[w]);
      v[w] = _mm512_add_epi64(low, _mm512_alignr_epi64(carries, carry_below, 7));
      carry_below = carries;
    }
  }
  if (__builtin_expect(any_limb_outside<V>(v), 0)) carry_through_runs<V>(v);
}

// Stores |v| (v carried) at out; whether v is negative. -v is v's limbs
// complemented (2^52 - 1 - l, the top -1 - t) plus one.
template <int V>
GLINT_IFMA_TARGET __attribute__((always_inline)) inline bool store_magnitude(__m512i* v, std::uint64_t* out) {
  const bool negative = _mm512_mask_cmplt_epi64_mask(0x80, v[V - 1], _mm512_setzero_si512()) != 0;
  if (negative) {
    const __m512i mask = _mm512_set1_epi64(static_cast<long long>(limb_mask));
    for (int w = 0; w < V; ++w) v[w] = _mm512_sub_epi64(mask, v[w]);
    v[V - 1] =
        _mm512_mask_sub_epi64(v[V - 1], 0x80, v[V - 1], _mm512_set1_epi64(static_cast<long long>(limb_mask + 1)));
    v[0] = _mm512_mask_add_epi64(v[0], 0x01, v[0], _mm512_set1_epi64(1));
    if (__builtin_expect(any_limb_outside<V>(v), 0)) carry_through_runs<V>(v);
  }
  for (int w = 0; w < V; ++w) _mm512_store_si512(out + 8 * w, v[w]);
  return negative;
}

template <int V>
GLINT_IFMA_TARGET void step_kernel(IfmaOrbit::State& s) {
  __m512i re2[V], im2[V], sum2[V];
  square<V>(s.re, re2);
  square<V>(s.im, im2);
  square<V>(s.sum, sum2);
  __m512i re[V], im[V], sum[V];
  for (int w = 0; w < V; ++w) {
    // re = x^2 - y^2 + c_re, im = (x + y)^2 - x^2 - y^2 + c_im = 2xy + c_im
    re[w] = _mm512_add_epi64(_mm512_sub_epi64(re2[w], im2[w]), _mm512_load_si512(s.c_re + 8 * w));
    im[w] = _mm512_add_epi64(_mm512_sub_epi64(sum2[w], _mm512_add_epi64(re2[w], im2[w])),
                             _mm512_load_si512(s.c_im + 8 * w));
    sum[w] = _mm512_add_epi64(re[w], im[w]);
  }
  carry<V>(re);
  carry<V>(im);
  carry<V>(sum);
  s.re_negative = store_magnitude<V>(re, s.re);
  s.im_negative = store_magnitude<V>(im, s.im);
  store_magnitude<V>(sum, s.sum);
}

// re + im of the state's signed values, for the first step.
template <int V>
GLINT_IFMA_TARGET void sum_kernel(IfmaOrbit::State& s) {
  __m512i sum[V];
  for (int w = 0; w < V; ++w) {
    __m512i re = _mm512_load_si512(s.re + 8 * w);
    __m512i im = _mm512_load_si512(s.im + 8 * w);
    if (s.re_negative) re = _mm512_sub_epi64(_mm512_setzero_si512(), re);
    if (s.im_negative) im = _mm512_sub_epi64(_mm512_setzero_si512(), im);
    sum[w] = _mm512_add_epi64(re, im);
  }
  carry<V>(sum);
  store_magnitude<V>(sum, s.sum);
}

struct Kernels {
  void (*step)(IfmaOrbit::State&);
  void (*sum)(IfmaOrbit::State&);
};

template <std::size_t... I>
constexpr std::array<Kernels, sizeof...(I)> kernel_table(std::index_sequence<I...>) {
  return {Kernels{&step_kernel<static_cast<int>(I) + 1>, &sum_kernel<static_cast<int>(I) + 1>}...};
}

constexpr auto kernels = kernel_table(std::make_index_sequence<IfmaOrbit::max_vectors>{});

// |x| 2^F rounded toward zero in 52-bit limbs at out (limbs of them, the
// value below 2^(52 limbs)); whether x is negative.
bool load_fixed(mpfr_srcptr x, long fraction_bits, std::uint64_t* out, int limbs) {
  mpfr_t scaled;
  mpz_t integer;
  mpfr_init2(scaled, mpfr_get_prec(x));
  mpz_init(integer);
  mpfr_mul_2si(scaled, x, fraction_bits, MPFR_RNDN);  // exact: a power of two
  mpfr_get_z(integer, scaled, MPFR_RNDZ);
  const bool negative = mpz_sgn(integer) < 0;
  mpz_abs(integer, integer);
  for (int k = 0; k < limbs; ++k) {
    std::uint64_t limb = 0;
    for (int b = 0; b < IfmaOrbit::limb_bits; ++b)
      if (mpz_tstbit(integer, static_cast<mp_bitcnt_t>(k * IfmaOrbit::limb_bits + b)) != 0)
        limb |= std::uint64_t{1} << b;
    out[k] = limb;
  }
  mpz_clear(integer);
  mpfr_clear(scaled);
  return negative;
}

}  // namespace

bool IfmaOrbit::available() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512ifma") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
}

int IfmaOrbit::vectors_for(long precision_bits) {
  for (int v = 1; v <= max_vectors; ++v) {
    const long fraction_limbs = 8L * v - 1;
    if (limb_bits * fraction_limbs >=
        precision_bits + 10 + static_cast<long>(std::bit_width(static_cast<unsigned long>(2 * fraction_limbs))))
      return v;
  }
  return 0;
}

IfmaOrbit::IfmaOrbit(int vectors)
    : vectors_(vectors),
      fraction_bits_(static_cast<long>(limb_bits) * (8L * vectors - 1)),
      step_(kernels[static_cast<std::size_t>(vectors - 1)].step) {}

std::unique_ptr<IfmaOrbit> IfmaOrbit::start(mpfr_srcptr z_re, mpfr_srcptr z_im, mpfr_srcptr c_re, mpfr_srcptr c_im,
                                            long precision_bits) {
  for (mpfr_srcptr x : {z_re, z_im, c_re, c_im})
    if (!mpfr_number_p(x) || mpfr_cmpabs_ui(x, 4) >= 0) return nullptr;
  const int vectors = vectors_for(precision_bits);
  if (vectors == 0 || !available()) return nullptr;
  std::unique_ptr<IfmaOrbit> orbit(new IfmaOrbit(vectors));
  State& s = orbit->state_;
  const int limbs = 8 * vectors;
  s.re_negative = load_fixed(z_re, orbit->fraction_bits_, s.re, limbs);
  s.im_negative = load_fixed(z_im, orbit->fraction_bits_, s.im, limbs);
  for (auto [x, out] : {std::pair{c_re, s.c_re}, std::pair{c_im, s.c_im}}) {
    std::uint64_t magnitude[8 * max_vectors];
    const bool negative = load_fixed(x, orbit->fraction_bits_, magnitude, limbs);
    for (int k = 0; k < limbs; ++k)
      out[k] = negative ? -static_cast<std::int64_t>(magnitude[k]) : static_cast<std::int64_t>(magnitude[k]);
  }
  kernels[static_cast<std::size_t>(vectors - 1)].sum(s);
  return orbit;
}

void IfmaOrbit::step() { step_(state_); }

void IfmaOrbit::exact_z(mpfr_ptr re, mpfr_ptr im) const {
  mpz_t integer;
  mpz_init(integer);
  for (auto [magnitude, negative, out] :
       {std::tuple{state_.re, state_.re_negative, re}, std::tuple{state_.im, state_.im_negative, im}}) {
    mpz_set_ui(integer, 0);
    for (int k = 8 * vectors_; k-- > 0;) {
      mpz_mul_2exp(integer, integer, limb_bits);
      mpz_add_ui(integer, integer, magnitude[k]);
    }
    mpfr_set_z(out, integer, MPFR_RNDN);
    mpfr_div_2si(out, out, fraction_bits_, MPFR_RNDN);
    if (negative) mpfr_neg(out, out, MPFR_RNDN);
  }
  mpz_clear(integer);
}

FixedMagnitude IfmaOrbit::window(const std::uint64_t* magnitude, mp_limb_t (&limbs)[4]) const {
  const int count = 8 * vectors_;
  int top = count - 1;
  while (top > 0 && magnitude[top] == 0) --top;
  const int base = std::max(0, top - 3);
  const std::uint64_t* l = magnitude + base;  // base + 3 < count: count >= 8
  limbs[0] = l[0] | l[1] << 52;
  limbs[1] = l[1] >> 12 | l[2] << 40;
  limbs[2] = l[2] >> 24 | l[3] << 28;
  limbs[3] = l[3] >> 36;
  // A bit below the window's 157 or more bits from its leading one stands
  // for the limbs under it: each rounding (to 53 bits, and the 106-bit
  // split's second 53) is decided above it.
  if (std::any_of(magnitude, magnitude + base, [](std::uint64_t limb) { return limb != 0; })) limbs[0] |= 1;
  return {std::span<const mp_limb_t>(limbs, 4), fraction_bits_ - static_cast<long>(limb_bits) * base};
}

Complex<double> IfmaOrbit::z() const {
  mp_limb_t re[4], im[4];
  return {fixed_to_double(window(state_.re, re), state_.re_negative),
          fixed_to_double(window(state_.im, im), state_.im_negative)};
}

Complex<double> IfmaOrbit::z_and_extended(Complex<FloatExp>& extended) const {
  mp_limb_t re[4], im[4];
  Complex<double> z;
  fixed_to_double_and_extended(window(state_.re, re), state_.re_negative, z.re, extended.re);
  fixed_to_double_and_extended(window(state_.im, im), state_.im_negative, z.im, extended.im);
  return z;
}

Complex<DoubleDoubleExp> IfmaOrbit::z_wide() {
  mp_limb_t re[4], im[4], scratch[4];
  return {fixed_to_wide(window(state_.re, re), state_.re_negative, scratch),
          fixed_to_wide(window(state_.im, im), state_.im_negative, scratch)};
}

}  // namespace glint::escape::detail

#undef GLINT_IFMA_TARGET
