// The batch fBm kernels, vectorised with Highway in float32 lanes (16 per
// AVX-512 vector) and compiled once per instruction set (foreach_target),
// dispatched at run time to the best one the CPU has.
//
// Each function below mirrors its scalar twin in noise.cpp operation for
// operation, in the same order; with -ffp-contract=off (no fused multiply-add)
// every lane gives the scalar's bits. Gradients come from the hash's top bits,
// through in-register permutes on AVX-512 and sign flips and selects
// elsewhere: no gathers from memory.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "noise_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include <algorithm>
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

HWY_INLINE VF Kernel2(VF dx, VF dy, VF dot) {
  const DF df;
  VF t = hn::Sub(hn::Sub(hn::Set(df, kernel_radius_squared), hn::Mul(dx, dx)), hn::Mul(dy, dy));
  t = hn::Max(t, hn::Zero(df));  // t is never NaN or -0, so this is the scalar's t > 0 ? t : 0
  const VF t2 = hn::Mul(t, t);
  return hn::Mul(hn::Mul(t2, t2), dot);
}

HWY_INLINE VF Kernel3(VF dx, VF dy, VF dz, VF dot) {
  const DF df;
  VF t =
      hn::Sub(hn::Sub(hn::Sub(hn::Set(df, kernel_radius_squared), hn::Mul(dx, dx)), hn::Mul(dy, dy)), hn::Mul(dz, dz));
  t = hn::Max(t, hn::Zero(df));  // t is never NaN or -0, so this is the scalar's t > 0 ? t : 0
  const VF t2 = hn::Mul(t, t);
  return hn::Mul(hn::Mul(t2, t2), dot);
}

#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
// With 16 lanes, the gradient's components come from 16-entry tables held in
// registers (one permute each), indexed by the hash's top four bits. Their
// entries are the gradients the select-and-flip code below picks, so the
// products are the same numbers and the sums the same bits: a component that
// is 1 multiplies exactly, one that is 0 adds a zero, which changes no sum.
struct GradientTables {
  alignas(64) float x2[16], y2[16], x3[16], y3[16], z3[16];
};

constexpr GradientTables MakeGradientTables() {
  GradientTables t{};
  for (int top = 0; top < 16; ++top) {
    // 2D: bit 3 is the sign of the major component, bit 2 of the minor one, bit 1 swaps.
    const float major = (top & 8) ? -1.0f : 1.0f;
    const float minor = (top & 4) ? -gradient_2d_minor : gradient_2d_minor;
    t.x2[top] = (top & 2) ? minor : major;
    t.y2[top] = (top & 2) ? major : minor;
    // 3D: Perlin's u, v choice, with the signs from bits 0 and 1.
    const float su = (top & 1) ? -1.0f : 1.0f;
    const float sv = (top & 2) ? -1.0f : 1.0f;
    float g[3] = {0.0f, 0.0f, 0.0f};
    g[top < 8 ? 0 : 1] = su;
    g[top < 4 ? 1 : ((top | 2) == 14 ? 0 : 2)] = sv;
    t.x3[top] = g[0];
    t.y3[top] = g[1];
    t.z3[top] = g[2];
  }
  return t;
}

constexpr GradientTables gradient_tables = MakeGradientTables();

HWY_INLINE hn::Indices512<float> TopFourBits(VU hash) {
  const DF df;
  const DI di;
  return hn::IndicesFromVec(df, hn::BitCast(di, hn::ShiftRight<28>(hash)));
}

HWY_INLINE VF GradientDot2(VU hash, VF dx, VF dy) {
  const DF df;
  const auto index = TopFourBits(hash);
  const VF gx = hn::TableLookupLanes(hn::Load(df, gradient_tables.x2), index);
  const VF gy = hn::TableLookupLanes(hn::Load(df, gradient_tables.y2), index);
  return hn::Add(hn::Mul(gx, dx), hn::Mul(gy, dy));
}

HWY_INLINE VF GradientDot3(VU hash, VF dx, VF dy, VF dz) {
  const DF df;
  const auto index = TopFourBits(hash);
  const VF gx = hn::TableLookupLanes(hn::Load(df, gradient_tables.x3), index);
  const VF gy = hn::TableLookupLanes(hn::Load(df, gradient_tables.y3), index);
  const VF gz = hn::TableLookupLanes(hn::Load(df, gradient_tables.z3), index);
  return hn::Add(hn::Add(hn::Mul(gx, dx), hn::Mul(gy, dy)), hn::Mul(gz, dz));
}

#else
// Fewer lanes than table entries: select and flip, exactly as the scalar code.
constexpr std::uint32_t sign_bit = 0x80000000u;

// v with its sign flipped where `bits` has bit 31 set (in the integer domain,
// where the compiler fuses the and and the xor into one ternary-logic op).
HWY_INLINE VF FlipSign(VF v, VU bits) {
  const DF df;
  const DU du;
  return hn::BitCast(df, hn::Xor(hn::BitCast(du, v), hn::And(bits, hn::Set(du, sign_bit))));
}

HWY_INLINE VF GradientDot2(VU hash, VF dx, VF dy) {
  const DF df;
  const DU du;
  const MF swap = hn::RebindMask(df, hn::TestBit(hash, hn::Set(du, 0x20000000u)));
  const VF major = hn::IfThenElse(swap, dy, dx);
  const VF minor = hn::IfThenElse(swap, dx, dy);
  return hn::Add(FlipSign(major, hash),
                 FlipSign(hn::Mul(minor, hn::Set(df, gradient_2d_minor)), hn::ShiftLeft<1>(hash)));
}

HWY_INLINE VF GradientDot3(VU hash, VF dx, VF dy, VF dz) {
  const DF df;
  const DU du;
  // top = hash >> 28; top < 8, top < 4 and (top | 2) == 14 read off the top bits.
  const MF top_at_least_8 = hn::RebindMask(df, hn::TestBit(hash, hn::Set(du, 0x80000000u)));
  const MF top_below_4 = hn::RebindMask(df, hn::Eq(hn::And(hash, hn::Set(du, 0xC0000000u)), hn::Zero(du)));
  const MF top_12_or_14 = hn::RebindMask(df, hn::Eq(hn::And(hash, hn::Set(du, 0xD0000000u)), hn::Set(du, 0xC0000000u)));
  const VF u = hn::IfThenElse(top_at_least_8, dy, dx);
  const VF v = hn::IfThenElse(top_below_4, dy, hn::IfThenElse(top_12_or_14, dx, dz));
  return hn::Add(FlipSign(u, hn::ShiftLeft<3>(hash)), FlipSign(v, hn::ShiftLeft<2>(hash)));
}
#endif

HWY_INLINE VU Primed(VF cell, std::uint32_t prime) {
  const DF df;
  const DU du;
  return hn::Mul(hn::BitCast(du, hn::Add(cell, hn::Set(df, lattice_magic))), hn::Set(du, prime));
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

  const VF n0 = Kernel2(x0, y0, GradientDot2(h0, x0, y0));
  const VF n1 = Kernel2(x1, y1, GradientDot2(h1, x1, y1));
  const VF n2 = Kernel2(x2, y2, GradientDot2(h2, x2, y2));
  return hn::Add(hn::Add(n0, n1), n2);
}

// Unscaled simplex noise at a skewed point (noise.cpp: simplex_3d).
HWY_INLINE VF Simplex3(VF u, VF v, VF w, VU seed) {
  const DF df;
  const DU du;
  const VF cell_x = hn::Floor(u);
  const VF cell_y = hn::Floor(v);
  const VF cell_z = hn::Floor(w);
  const VF a = hn::Sub(u, cell_x);
  const VF b = hn::Sub(v, cell_y);
  const VF c = hn::Sub(w, cell_z);
  const VF t = hn::Mul(hn::Add(hn::Add(a, b), c), hn::Set(df, unskew_3d));
  const VF x0 = hn::Sub(a, t);
  const VF y0 = hn::Sub(b, t);
  const VF z0 = hn::Sub(c, t);
  const MF x_ge_y = hn::Ge(a, b);
  const MF y_ge_z = hn::Ge(b, c);
  const MF x_ge_z = hn::Ge(a, c);
  const MF i1 = hn::And(x_ge_y, x_ge_z);
  const MF j1 = hn::AndNot(x_ge_y, y_ge_z);
  const MF k1 = hn::Not(hn::Or(x_ge_z, y_ge_z));
  const MF i2 = hn::Or(x_ge_y, x_ge_z);
  const MF j2 = hn::Or(hn::Not(x_ge_y), y_ge_z);
  const MF k2 = hn::Not(hn::And(x_ge_z, y_ge_z));
  const VF g = hn::Set(df, unskew_3d);
  const VF g_minus_one = hn::Set(df, unskew_3d_minus_one);
  const VF g2 = hn::Set(df, two_unskew_3d);
  const VF g2_minus_one = hn::Set(df, two_unskew_3d_minus_one);
  const VF x1 = hn::Add(x0, hn::IfThenElse(i1, g_minus_one, g));
  const VF y1 = hn::Add(y0, hn::IfThenElse(j1, g_minus_one, g));
  const VF z1 = hn::Add(z0, hn::IfThenElse(k1, g_minus_one, g));
  const VF x2 = hn::Add(x0, hn::IfThenElse(i2, g2_minus_one, g2));
  const VF y2 = hn::Add(y0, hn::IfThenElse(j2, g2_minus_one, g2));
  const VF z2 = hn::Add(z0, hn::IfThenElse(k2, g2_minus_one, g2));
  const VF x3 = hn::Add(x0, hn::Set(df, three_unskew_3d_minus_one));
  const VF y3 = hn::Add(y0, hn::Set(df, three_unskew_3d_minus_one));
  const VF z3 = hn::Add(z0, hn::Set(df, three_unskew_3d_minus_one));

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
      in3, hn::IfThenElse(hn::RebindMask(du, i2), hn::IfThenElse(hn::RebindMask(du, j2), step_z, step_y), step_x));
  const VU multiplier = hn::Set(du, hash_multiplier);
  const VU h0 = hn::Mul(in0, multiplier);
  const VU h1 = hn::Mul(in1, multiplier);
  const VU h2 = hn::Mul(in2, multiplier);
  const VU h3 = hn::Mul(in3, multiplier);

  const VF n0 = Kernel3(x0, y0, z0, GradientDot3(h0, x0, y0, z0));
  const VF n1 = Kernel3(x1, y1, z1, GradientDot3(h1, x1, y1, z1));
  const VF n2 = Kernel3(x2, y2, z2, GradientDot3(h2, x2, y2, z2));
  const VF n3 = Kernel3(x3, y3, z3, GradientDot3(h3, x3, y3, z3));
  return hn::Add(hn::Add(hn::Add(n0, n1), n2), n3);
}

HWY_INLINE MF WithinLimit(VF v, VF highest_frequency) {
  const DF df;
  return hn::Lt(hn::Abs(hn::Mul(v, highest_frequency)), hn::Set(df, coordinate_limit));
}

// fBm of N vectors of points (noise.cpp: fbm_2d_point), skewed once and then
// scaled per octave. Lanes outside the limit are evaluated at the origin and
// then zeroed. Several vectors per call give the core independent chains of
// dependent instructions to interleave.
template <int N>
HWY_INLINE void Fbm2(const OctavePlan& plan, const VF (&x)[N], const VF (&y)[N], VF (&out)[N]) {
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
  for (int octave = 0; octave < plan.count; ++octave) {
    const VF f = hn::Set(df, plan.frequency[octave]);
    const VU seed = hn::Set(du, plan.seed[octave]);
    const VF weight = hn::Set(df, plan.weight[octave]);
    // Unrolled, so that the blocks' vectors interleave (a loop kept the sums in memory).
#pragma GCC unroll 4
    for (int k = 0; k < N; ++k)
      sum[k] = hn::Add(sum[k], hn::Mul(weight, Simplex2(hn::Mul(u[k], f), hn::Mul(v[k], f), seed)));
  }
  for (int k = 0; k < N; ++k) out[k] = hn::IfThenElseZero(valid[k], sum[k]);
}

template <int N>
HWY_INLINE void Fbm3(const OctavePlan& plan, const VF (&x)[N], const VF (&y)[N], const VF (&z)[N], VF (&out)[N]) {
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
  for (int octave = 0; octave < plan.count; ++octave) {
    const VF f = hn::Set(df, plan.frequency[octave]);
    const VU seed = hn::Set(du, plan.seed[octave]);
    const VF weight = hn::Set(df, plan.weight[octave]);
    // Unrolled, so that the blocks' vectors interleave (a loop kept the sums in memory).
#pragma GCC unroll 4
    for (int k = 0; k < N; ++k)
      sum[k] = hn::Add(sum[k], hn::Mul(weight, Simplex3(hn::Mul(u[k], f), hn::Mul(v[k], f), hn::Mul(w[k], f), seed)));
  }
  for (int k = 0; k < N; ++k) out[k] = hn::IfThenElseZero(valid[k], sum[k]);
}

constexpr std::size_t max_lanes = HWY_MAX_BYTES / sizeof(float);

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
