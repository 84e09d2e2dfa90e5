// The batch fBm kernels, vectorised with Highway in float32 lanes (16 per
// AVX-512 vector) and compiled once per instruction set (foreach_target),
// dispatched at run time to the best one the CPU has.
//
// Each function below mirrors its scalar twin in noise.cpp operation for
// operation, in the same order, its fused multiply-adds where the scalar's
// std::fma are (-ffp-contract=off: no others), so every lane gives the
// scalar's bits. Gradients come from the hash's top bits: 2D through sign
// flips and selects, 3D from tables in registers on AVX-512 and AVX2.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "noise_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "noise_internal.h"

HWY_BEFORE_NAMESPACE();
namespace glint::terrain::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VU = hn::Vec<DU>;
using MF = hn::Mask<DF>;

constexpr std::size_t max_lanes = HWY_MAX_BYTES / sizeof(float);

#if HWY_NATIVE_FMA
HWY_INLINE VF FusedMulAdd(VF mul, VF x, VF add) { return hn::MulAdd(mul, x, add); }
HWY_INLINE VF FusedNegMulAdd(VF mul, VF x, VF add) { return hn::NegMulAdd(mul, x, add); }
#else
// No fused multiply-add instruction: each lane through std::fma, which rounds
// once as the instruction does (slow, but the same bits).
HWY_INLINE VF FusedMulAdd(VF mul, VF x, VF add) {
  const DF df;
  HWY_ALIGN float m[max_lanes], v[max_lanes], a[max_lanes];
  hn::Store(mul, df, m);
  hn::Store(x, df, v);
  hn::Store(add, df, a);
  for (std::size_t i = 0; i < hn::Lanes(df); ++i) a[i] = std::fma(m[i], v[i], a[i]);
  return hn::Load(df, a);
}
HWY_INLINE VF FusedNegMulAdd(VF mul, VF x, VF add) { return FusedMulAdd(hn::Neg(mul), x, add); }
#endif

// r0^2 - d^2 (noise.cpp: falloff).
HWY_INLINE VF Falloff2(VF dx, VF dy) {
  const DF df;
  return FusedNegMulAdd(dy, dy, FusedNegMulAdd(dx, dx, hn::Set(df, kernel_radius_squared)));
}

HWY_INLINE VF Falloff3(VF dx, VF dy, VF dz) {
  const DF df;
  return FusedNegMulAdd(dz, dz, FusedNegMulAdd(dy, dy, FusedNegMulAdd(dx, dx, hn::Set(df, kernel_radius_squared))));
}

HWY_INLINE VF KernelWeight(VF falloff) {
  const DF df;
  const VF t = hn::Max(falloff, hn::Zero(df));  // never NaN or -0, so this is the scalar's t > 0 ? t : 0
  const VF t2 = hn::Mul(t, t);
  return hn::Mul(t2, t2);
}

constexpr std::uint32_t sign_bit = 0x80000000u;

// v with its sign flipped where `bits` has bit 31 set (in the integer domain,
// where the compiler fuses the and and the xor into one ternary-logic op).
HWY_INLINE VF FlipSign(VF v, VU bits) {
  const DF df;
  const DU du;
  return hn::BitCast(df, hn::Xor(hn::BitCast(du, v), hn::And(bits, hn::Set(du, sign_bit))));
}

// noise.cpp: gradient_dot_2d.
HWY_INLINE VF GradientDot2(VU hash, VF dx, VF dy) {
  const DF df;
  const DU du;
  const MF swap = hn::RebindMask(df, hn::TestBit(hash, hn::Set(du, 0x20000000u)));
  const VF major = hn::IfThenElse(swap, dy, dx);
  const VF minor = hn::IfThenElse(swap, dx, dy);
  return FusedMulAdd(FlipSign(hn::Set(df, gradient_2d_minor), hn::ShiftLeft<1>(hash)), minor, FlipSign(major, hash));
}

// The reflected 3D gradient's components for each lane's top four hash bits
// (noise_internal.h), from tables held in registers where a vector has room.
struct Gradient3 {
  VF x, y, z;
};

#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
HWY_INLINE Gradient3 LookUpGradient3(VU hash) {
  const DF df;
  const DI di;
  const auto index = hn::IndicesFromVec(df, hn::BitCast(di, hn::ShiftRight<28>(hash)));
  const GradientTable3& g = reflected_gradients_3d;
  return {hn::TableLookupLanes(hn::Load(df, g.x), index), hn::TableLookupLanes(hn::Load(df, g.y), index),
          hn::TableLookupLanes(hn::Load(df, g.z), index)};
}
#elif HWY_TARGET == HWY_AVX2
// Eight lanes: the two halves of each table, chosen by the top bit.
HWY_INLINE Gradient3 LookUpGradient3(VU hash) {
  const DF df;
  const DI di;
  const DU du;
  const auto index = hn::IndicesFromVec(df, hn::BitCast(di, hn::And(hn::ShiftRight<28>(hash), hn::Set(du, 7u))));
  const VF top_bit = hn::BitCast(df, hash);
  auto look_up = [&](const float* table) {
    return hn::IfNegativeThenElse(top_bit, hn::TableLookupLanes(hn::Load(df, table + 8), index),
                                  hn::TableLookupLanes(hn::Load(df, table), index));
  };
  const GradientTable3& g = reflected_gradients_3d;
  return {look_up(g.x), look_up(g.y), look_up(g.z)};
}
#else
HWY_INLINE Gradient3 LookUpGradient3(VU hash) {
  const DF df;
  const DU du;
  HWY_ALIGN std::uint32_t h[max_lanes];
  HWY_ALIGN float gx[max_lanes], gy[max_lanes], gz[max_lanes];
  hn::Store(hash, du, h);
  const GradientTable3& g = reflected_gradients_3d;
  for (std::size_t i = 0; i < hn::Lanes(df); ++i) {
    const std::uint32_t top = h[i] >> 28;
    gx[i] = g.x[top];
    gy[i] = g.y[top];
    gz[i] = g.z[top];
  }
  return {hn::Load(df, gx), hn::Load(df, gy), hn::Load(df, gz)};
}
#endif

// noise.cpp: gradient_dot_3d.
HWY_INLINE VF GradientDot3(VU hash, VF dx, VF dy, VF dz) {
  const Gradient3 g = LookUpGradient3(hash);
  return FusedMulAdd(g.z, dz, FusedMulAdd(g.y, dy, hn::Mul(g.x, dx)));
}

// The integral cell (|cell| < 2^22) as an integer, times the axis's prime:
// one truncating conversion where Highway's ConvertTo adds a guard for lanes
// out of the int32 range, which these never are.
HWY_INLINE VU Primed(VF cell, std::uint32_t prime) {
  const DU du;
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
  const hn::Vec512<std::int32_t> integer{_mm512_cvttps_epi32(cell.raw)};
#elif HWY_TARGET == HWY_AVX2
  const hn::Vec256<std::int32_t> integer{_mm256_cvttps_epi32(cell.raw)};
#elif HWY_TARGET == HWY_SSE4 || HWY_TARGET == HWY_SSSE3
  const hn::Vec128<std::int32_t> integer{_mm_cvttps_epi32(cell.raw)};
#else
  const auto integer = hn::ConvertTo(DI(), cell);
#endif
  return hn::Mul(hn::BitCast(du, integer), hn::Set(du, prime));
}

HWY_INLINE VU Hash(VU seed, VU a, VU b) {
  const DU du;
  return hn::Mul(hn::Xor(hn::Xor(seed, a), b), hn::Set(du, hash_multiplier));
}

// Unscaled simplex noise at a skewed point (noise.cpp: simplex_2d).
HWY_INLINE VF Simplex2(VF u, VF v, VU seed) {
  const DF df;
  const DU du;
  const VF cell_x = hn::Floor(u);
  const VF cell_y = hn::Floor(v);
  const VF a = hn::Sub(u, cell_x);
  const VF b = hn::Sub(v, cell_y);
  const VF t = hn::Mul(hn::Add(a, b), hn::Set(df, unskew_2d));
  const VF x0 = hn::Sub(a, t);
  const VF y0 = hn::Sub(b, t);
  const MF lower = hn::Gt(a, b);
  const VF g = hn::Set(df, unskew_2d);
  const VF g_minus_one = hn::Set(df, unskew_2d_minus_one);
  const VF x1 = hn::Add(x0, hn::IfThenElse(lower, g_minus_one, g));
  const VF y1 = hn::Add(y0, hn::IfThenElse(lower, g, g_minus_one));
  const VF x2 = hn::Add(x0, hn::Set(df, two_unskew_2d_minus_one));
  const VF y2 = hn::Add(y0, hn::Set(df, two_unskew_2d_minus_one));

  const VU px = Primed(cell_x, prime_x);
  const VU py = Primed(cell_y, prime_y);
  const VU px1 = hn::Add(px, hn::Set(du, prime_x));
  const VU py1 = hn::Add(py, hn::Set(du, prime_y));
  const auto lower_u = hn::RebindMask(du, lower);
  const VU h0 = Hash(seed, px, py);
  const VU h1 = Hash(seed, hn::IfThenElse(lower_u, px1, px), hn::IfThenElse(lower_u, py, py1));
  const VU h2 = Hash(seed, px1, py1);

  const VF n = hn::Mul(KernelWeight(Falloff2(x0, y0)), GradientDot2(h0, x0, y0));
  const VF n01 = FusedMulAdd(KernelWeight(Falloff2(x1, y1)), GradientDot2(h1, x1, y1), n);
  return FusedMulAdd(KernelWeight(Falloff2(x2, y2)), GradientDot2(h2, x2, y2), n01);
}

// Unscaled simplex noise at a skewed point, in reflected offsets (noise.cpp: simplex_3d).
HWY_INLINE VF Simplex3(VF u, VF v, VF w, VU seed) {
  const DF df;
  const DU du;
  const VF cell_x = hn::Floor(u);
  const VF cell_y = hn::Floor(v);
  const VF cell_z = hn::Floor(w);
  const VF a = hn::Sub(u, cell_x);
  const VF b = hn::Sub(v, cell_y);
  const VF c = hn::Sub(w, cell_z);
  const VF sum = hn::Add(hn::Add(a, b), c);
  const VF unskew = hn::Set(df, reflected_unskew_3d);
  const VF x0 = FusedMulAdd(sum, unskew, a);
  const VF y0 = FusedMulAdd(sum, unskew, b);
  const VF z0 = FusedMulAdd(sum, unskew, c);
  const MF x_ge_y = hn::Ge(a, b);
  const MF y_ge_z = hn::Ge(b, c);
  const MF x_ge_z = hn::Ge(a, c);
  // The scalar's i1, j1, i2 and the complements of k1, j2, k2 (one mask
  // operation each).
  const MF i1 = hn::And(x_ge_y, x_ge_z);
  const MF j1 = hn::AndNot(x_ge_y, y_ge_z);
  const MF not_k1 = hn::Or(x_ge_z, y_ge_z);
  const MF i2 = hn::Or(x_ge_y, x_ge_z);
  const MF not_j2 = hn::AndNot(y_ge_z, x_ge_y);
  const MF not_k2 = hn::And(x_ge_z, y_ge_z);
  const VF half = hn::Set(df, reflected_last_corner);
  const VF one = hn::Set(df, 1.0f);
  const VF x3 = hn::Add(x0, half);
  const VF y3 = hn::Add(y0, half);
  const VF z3 = hn::Add(z0, half);
  const VF x1 = hn::IfThenElse(i1, hn::Sub(x3, one), x3);
  const VF y1 = hn::IfThenElse(j1, hn::Sub(y3, one), y3);
  const VF z1 = hn::IfThenElse(not_k1, z3, hn::Sub(z3, one));
  const VF x2 = hn::IfThenElse(i2, x0, hn::Add(x0, one));
  const VF y2 = hn::IfThenElse(not_j2, hn::Add(y0, one), y0);
  const VF z2 = hn::IfThenElse(not_k2, hn::Add(z0, one), z0);

  const VU px = Primed(cell_x, prime_x);
  const VU py = Primed(cell_y, prime_y);
  const VU pz = Primed(cell_z, prime_z);
  // The corner hashes' inputs, as the scalar's seed ^ x ^ y ^ z with each of
  // x, y, z stepped or not: the second corner steps along exactly one axis
  // and the third along all but one, so each is one select away from the
  // first or the last (the same integers, found with fewer instructions).
  const VU step_x = hn::Xor(px, hn::Add(px, hn::Set(du, prime_x)));
  const VU step_y = hn::Xor(py, hn::Add(py, hn::Set(du, prime_y)));
  const VU step_z = hn::Xor(pz, hn::Add(pz, hn::Set(du, prime_z)));
  const VU in0 = hn::Xor(hn::Xor(seed, px), hn::Xor(py, pz));
  const VU in3 = hn::Xor(hn::Xor(in0, step_x), hn::Xor(step_y, step_z));
  const VU in1 = hn::Xor(
      in0, hn::IfThenElse(hn::RebindMask(du, i1), step_x, hn::IfThenElse(hn::RebindMask(du, j1), step_y, step_z)));
  const VU in2 = hn::Xor(
      in3, hn::IfThenElse(hn::RebindMask(du, i2), hn::IfThenElse(hn::RebindMask(du, not_j2), step_y, step_z), step_x));
  const VU multiplier = hn::Set(du, hash_multiplier);
  const VU h0 = hn::Mul(in0, multiplier);
  const VU h1 = hn::Mul(in1, multiplier);
  const VU h2 = hn::Mul(in2, multiplier);
  const VU h3 = hn::Mul(in3, multiplier);

  const VF falloff0 = Falloff3(x0, y0, z0);
  const VF falloff3 = hn::Sub(falloff0, FusedMulAdd(sum, unskew, hn::Set(df, reflected_last_corner_distance)));
  const VF n = hn::Mul(KernelWeight(falloff0), GradientDot3(h0, x0, y0, z0));
  const VF n01 = FusedMulAdd(KernelWeight(Falloff3(x1, y1, z1)), GradientDot3(h1, x1, y1, z1), n);
  const VF n012 = FusedMulAdd(KernelWeight(Falloff3(x2, y2, z2)), GradientDot3(h2, x2, y2, z2), n01);
  return FusedMulAdd(KernelWeight(falloff3), GradientDot3(h3, x3, y3, z3), n012);
}

HWY_INLINE MF WithinLimit(VF v, VF highest_frequency) {
  const DF df;
  return hn::Lt(hn::Abs(hn::Mul(v, highest_frequency)), hn::Set(df, coordinate_limit));
}

// fBm of N vectors of points (noise.cpp: fbm_2d_point), skewed once and then
// scaled per octave. Lanes outside the limit are evaluated at the origin and
// then zeroed. Several vectors per call give the core independent chains of
// dependent instructions to interleave.
template <int N, bool kDoubling>
HWY_INLINE void Fbm2Octaves(const OctavePlan& plan, const VF (&x)[N], const VF (&y)[N], VF (&out)[N]) {
  const DF df;
  const DU du;
  const VF highest = hn::Set(df, plan.highest_frequency);
  MF valid[N];
  VF u[N], v[N], sum[N];
  for (int k = 0; k < N; ++k) {
    valid[k] = hn::And(WithinLimit(x[k], highest), WithinLimit(y[k], highest));
    const VF xk = hn::IfThenElseZero(valid[k], x[k]);
    const VF yk = hn::IfThenElseZero(valid[k], y[k]);
    const VF s = hn::Mul(hn::Add(xk, yk), hn::Set(df, skew_2d));
    u[k] = hn::Add(xk, s);
    v[k] = hn::Add(yk, s);
    sum[k] = hn::Zero(df);
  }
  VF su[N], sv[N];  // the octave's point (noise.cpp: fbm_2d_point)
  for (int k = 0; k < N; ++k) {
    su[k] = hn::Mul(u[k], hn::Set(df, plan.frequency[0]));
    sv[k] = hn::Mul(v[k], hn::Set(df, plan.frequency[0]));
  }
  for (int octave = 0; octave < plan.count; ++octave) {
    const VF f = hn::Set(df, plan.frequency[octave]);
    const VU seed = hn::Set(du, plan.seed[octave]);
    const VF weight = hn::Set(df, plan.weight[octave]);
    // Unrolled, so that the blocks' vectors interleave (a loop kept the sums in memory).
#pragma GCC unroll 4
    for (int k = 0; k < N; ++k) {
      if constexpr (!kDoubling) {
        su[k] = hn::Mul(u[k], f);
        sv[k] = hn::Mul(v[k], f);
      }
      sum[k] = FusedMulAdd(weight, Simplex2(su[k], sv[k], seed), sum[k]);
      if constexpr (kDoubling) {
        su[k] = hn::Add(su[k], su[k]);
        sv[k] = hn::Add(sv[k], sv[k]);
      }
    }
  }
  for (int k = 0; k < N; ++k) out[k] = hn::IfThenElseZero(valid[k], sum[k]);
}

template <int N>
HWY_INLINE void Fbm2(const OctavePlan& plan, const VF (&x)[N], const VF (&y)[N], VF (&out)[N]) {
  if (plan.frequencies_double)
    Fbm2Octaves<N, true>(plan, x, y, out);
  else
    Fbm2Octaves<N, false>(plan, x, y, out);
}

template <int N, bool kDoubling>
HWY_INLINE void Fbm3Octaves(const OctavePlan& plan, const VF (&x)[N], const VF (&y)[N], const VF (&z)[N],
                            VF (&out)[N]) {
  const DF df;
  const DU du;
  const VF highest = hn::Set(df, plan.highest_frequency);
  MF valid[N];
  VF u[N], v[N], w[N], sum[N];
  for (int k = 0; k < N; ++k) {
    valid[k] = hn::And(hn::And(WithinLimit(x[k], highest), WithinLimit(y[k], highest)), WithinLimit(z[k], highest));
    const VF xk = hn::IfThenElseZero(valid[k], x[k]);
    const VF yk = hn::IfThenElseZero(valid[k], y[k]);
    const VF zk = hn::IfThenElseZero(valid[k], z[k]);
    const VF s = hn::Mul(hn::Add(hn::Add(xk, yk), zk), hn::Set(df, skew_3d));
    u[k] = hn::Add(xk, s);
    v[k] = hn::Add(yk, s);
    w[k] = hn::Add(zk, s);
    sum[k] = hn::Zero(df);
  }
  VF su[N], sv[N], sw[N];  // the octave's point (noise.cpp: fbm_3d_point)
  for (int k = 0; k < N; ++k) {
    su[k] = hn::Mul(u[k], hn::Set(df, plan.frequency[0]));
    sv[k] = hn::Mul(v[k], hn::Set(df, plan.frequency[0]));
    sw[k] = hn::Mul(w[k], hn::Set(df, plan.frequency[0]));
  }
  for (int octave = 0; octave < plan.count; ++octave) {
    const VF f = hn::Set(df, plan.frequency[octave]);
    const VU seed = hn::Set(du, plan.seed[octave]);
    const VF weight = hn::Set(df, plan.weight[octave]);
    // Unrolled, so that the blocks' vectors interleave (a loop kept the sums in memory).
#pragma GCC unroll 4
    for (int k = 0; k < N; ++k) {
      if constexpr (!kDoubling) {
        su[k] = hn::Mul(u[k], f);
        sv[k] = hn::Mul(v[k], f);
        sw[k] = hn::Mul(w[k], f);
      }
      sum[k] = FusedMulAdd(weight, Simplex3(su[k], sv[k], sw[k], seed), sum[k]);
      if constexpr (kDoubling) {
        su[k] = hn::Add(su[k], su[k]);
        sv[k] = hn::Add(sv[k], sv[k]);
        sw[k] = hn::Add(sw[k], sw[k]);
      }
    }
  }
  for (int k = 0; k < N; ++k) out[k] = hn::IfThenElseZero(valid[k], sum[k]);
}

template <int N>
HWY_INLINE void Fbm3(const OctavePlan& plan, const VF (&x)[N], const VF (&y)[N], const VF (&z)[N], VF (&out)[N]) {
  if (plan.frequencies_double)
    Fbm3Octaves<N, true>(plan, x, y, z, out);
  else
    Fbm3Octaves<N, false>(plan, x, y, z, out);
}

// Points (x[i], y[i]), or (x[i], y_row) where y is null (a grid row). Blocks
// of vectors, then single vectors, then the last partial vector through a
// padded copy (padding lanes are 0).
void Fbm2Points(const OctavePlan& plan, const float* HWY_RESTRICT x, const float* HWY_RESTRICT y, float y_row,
                float* HWY_RESTRICT out, std::size_t count) {
  const DF df;
  const std::size_t lanes = hn::Lanes(df);
  const VF row = hn::Set(df, y_row);
  auto load_y = [&](std::size_t i) { return y != nullptr ? hn::LoadU(df, y + i) : row; };
  std::size_t i = 0;
  constexpr int block = 4;  // measured 2% faster than 2 on Zen 5; 3D keeps 2 (more would spill)
  for (; i + block * lanes <= count; i += block * lanes) {
    VF vx[block], vy[block], result[block];
    for (int k = 0; k < block; ++k) {
      vx[k] = hn::LoadU(df, x + i + k * lanes);
      vy[k] = load_y(i + k * lanes);
    }
    Fbm2<block>(plan, vx, vy, result);
    for (int k = 0; k < block; ++k) hn::StoreU(result[k], df, out + i + k * lanes);
  }
  for (; i + lanes <= count; i += lanes) {
    const VF vx[1] = {hn::LoadU(df, x + i)};
    const VF vy[1] = {load_y(i)};
    VF result[1];
    Fbm2<1>(plan, vx, vy, result);
    hn::StoreU(result[0], df, out + i);
  }
  if (i == count) return;
  HWY_ALIGN float px[max_lanes] = {};
  HWY_ALIGN float py[max_lanes] = {};
  HWY_ALIGN float pout[max_lanes];
  std::copy(x + i, x + count, px);
  if (y != nullptr) std::copy(y + i, y + count, py);
  const VF vx[1] = {hn::Load(df, px)};
  const VF vy[1] = {y != nullptr ? hn::Load(df, py) : row};
  VF result[1];
  Fbm2<1>(plan, vx, vy, result);
  hn::Store(result[0], df, pout);
  std::copy(pout, pout + (count - i), out + i);
}

void Fbm2Batch(const OctavePlan& plan, const float* HWY_RESTRICT x, const float* HWY_RESTRICT y,
               float* HWY_RESTRICT out, std::size_t count) {
  Fbm2Points(plan, x, y, 0.0f, out, count);
}

void Fbm2Row(const OctavePlan& plan, const float* HWY_RESTRICT x, float y, float* HWY_RESTRICT out, std::size_t count) {
  Fbm2Points(plan, x, nullptr, y, out, count);
}

// Points (x[i], y[i], z[i]), or (x[i], y_row, z_row) where y and z are null
// (a grid row), as Fbm2Points.
void Fbm3Points(const OctavePlan& plan, const float* HWY_RESTRICT x, const float* HWY_RESTRICT y,
                const float* HWY_RESTRICT z, float y_row, float z_row, float* HWY_RESTRICT out, std::size_t count) {
  const DF df;
  const std::size_t lanes = hn::Lanes(df);
  const VF row_y = hn::Set(df, y_row);
  const VF row_z = hn::Set(df, z_row);
  auto load_y = [&](std::size_t i) { return y != nullptr ? hn::LoadU(df, y + i) : row_y; };
  auto load_z = [&](std::size_t i) { return z != nullptr ? hn::LoadU(df, z + i) : row_z; };
  std::size_t i = 0;
  for (; i + 2 * lanes <= count; i += 2 * lanes) {
    const VF vx[2] = {hn::LoadU(df, x + i), hn::LoadU(df, x + i + lanes)};
    const VF vy[2] = {load_y(i), load_y(i + lanes)};
    const VF vz[2] = {load_z(i), load_z(i + lanes)};
    VF result[2];
    Fbm3<2>(plan, vx, vy, vz, result);
    hn::StoreU(result[0], df, out + i);
    hn::StoreU(result[1], df, out + i + lanes);
  }
  for (; i + lanes <= count; i += lanes) {
    const VF vx[1] = {hn::LoadU(df, x + i)};
    const VF vy[1] = {load_y(i)};
    const VF vz[1] = {load_z(i)};
    VF result[1];
    Fbm3<1>(plan, vx, vy, vz, result);
    hn::StoreU(result[0], df, out + i);
  }
  if (i == count) return;
  HWY_ALIGN float px[max_lanes] = {};
  HWY_ALIGN float py[max_lanes] = {};
  HWY_ALIGN float pz[max_lanes] = {};
  HWY_ALIGN float pout[max_lanes];
  std::copy(x + i, x + count, px);
  if (y != nullptr) std::copy(y + i, y + count, py);
  if (z != nullptr) std::copy(z + i, z + count, pz);
  const VF vx[1] = {hn::Load(df, px)};
  const VF vy[1] = {y != nullptr ? hn::Load(df, py) : row_y};
  const VF vz[1] = {z != nullptr ? hn::Load(df, pz) : row_z};
  VF result[1];
  Fbm3<1>(plan, vx, vy, vz, result);
  hn::Store(result[0], df, pout);
  std::copy(pout, pout + (count - i), out + i);
}

void Fbm3Batch(const OctavePlan& plan, const float* HWY_RESTRICT x, const float* HWY_RESTRICT y,
               const float* HWY_RESTRICT z, float* HWY_RESTRICT out, std::size_t count) {
  Fbm3Points(plan, x, y, z, 0.0f, 0.0f, out, count);
}

void Fbm3Row(const OctavePlan& plan, const float* HWY_RESTRICT x, float y, float z, float* HWY_RESTRICT out,
             std::size_t count) {
  Fbm3Points(plan, x, nullptr, nullptr, y, z, out, count);
}

const char* NoiseKernelTarget() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace glint::terrain::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace glint::terrain::detail {

HWY_EXPORT(Fbm2Batch);
HWY_EXPORT(Fbm3Batch);
HWY_EXPORT(Fbm2Row);
HWY_EXPORT(Fbm3Row);
HWY_EXPORT(NoiseKernelTarget);

void fbm_2d_batch(const OctavePlan& plan, const float* x, const float* y, float* out, std::size_t count) {
  HWY_DYNAMIC_DISPATCH(Fbm2Batch)(plan, x, y, out, count);
}

void fbm_3d_batch(const OctavePlan& plan, const float* x, const float* y, const float* z, float* out,
                  std::size_t count) {
  HWY_DYNAMIC_DISPATCH(Fbm3Batch)(plan, x, y, z, out, count);
}

void fbm_2d_row(const OctavePlan& plan, const float* x, float y, float* out, std::size_t count) {
  HWY_DYNAMIC_DISPATCH(Fbm2Row)(plan, x, y, out, count);
}

void fbm_3d_row(const OctavePlan& plan, const float* x, float y, float z, float* out, std::size_t count) {
  HWY_DYNAMIC_DISPATCH(Fbm3Row)(plan, x, y, z, out, count);
}

const char* noise_kernel_target() { return HWY_DYNAMIC_DISPATCH(NoiseKernelTarget)(); }

}  // namespace glint::terrain::detail
#endif
