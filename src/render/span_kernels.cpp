#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "span_kernels.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <algorithm>

#include <hwy/highway.h>

#include "span_kernels.h"

HWY_BEFORE_NAMESPACE();
namespace glint::render::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;

template <class V>
HWY_INLINE V Evaluate(DF d, const SpanPlane& p, V x) {
  return hn::Add(hn::Set(d, p.base), hn::Mul(hn::Set(d, p.fx), x));
}

// Stores the packed pixels of the lanes in mask; bits glColorMask protects
// keep the framebuffer's (read only then, and only in those lanes).
template <class S>
HWY_INLINE void StoreColor(const S& s, hn::Vec<DU> packed, hn::Mask<DF> mask, int px) {
  const DU du;
  const auto lanes = hn::RebindMask(du, mask);
  if (s.color_write_mask != 0xffffffffu) {
    const auto write = hn::Set(du, s.color_write_mask);
    packed = hn::Or(hn::And(packed, write), hn::AndNot(write, hn::MaskedLoad(lanes, du, s.color_row + px)));
  }
  hn::BlendedStore(packed, lanes, du, s.color_row + px);
}

// to_unorm8: clamp to [0, 1], then truncate value * 255 + 0.5.
template <class V>
HWY_INLINE hn::Vec<DU> ToUnorm8(DF d, V v) {
  const V clamped = hn::Min(hn::Max(v, hn::Zero(d)), hn::Set(d, 1.0f));
  const V scaled = hn::Add(hn::Mul(clamped, hn::Set(d, 255.0f)), hn::Set(d, 0.5f));
  return hn::BitCast(DU(), hn::ConvertTo(DI(), scaled));
}

// Runs `body(x, mask, offset)` over the span a vector at a time; `mask`
// marks the lanes inside the span that pass the depth test.
template <class S, class Body>
HWY_INLINE void ForEachVisible(const S& s, Body&& body) {
  const DF d;
  const std::size_t lanes = hn::Lanes(d);
  const auto iota = hn::Iota(d, 0.0f);
  for (int offset = 0; offset < s.count; offset += int(lanes)) {
    const std::size_t remaining = std::size_t(s.count - offset);
    const auto inside = hn::FirstN(d, remaining);
    const int px = s.x_first + offset;
    const auto x = hn::Add(hn::Set(d, float(px)), iota);
    auto mask = inside;
    if (s.depth_test) {
      const auto z = Evaluate(d, s.z, x);
#if HWY_TARGET <= HWY_AVX2
      const auto stored = hn::MaskedLoad(inside, d, s.depth_row + px);
#else
      // Not MaskedLoad: Highway 1.0 loads the whole vector from an aligned
      // address there on SSE4 and older, and a run starts anywhere.
      hn::Vec<DF> stored;
      if (remaining >= lanes) {
        stored = hn::LoadU(d, s.depth_row + px);
      } else {
        HWY_ALIGN float tail[HWY_MAX_BYTES / sizeof(float)] = {};
        std::copy_n(s.depth_row + px, remaining, tail);
        stored = hn::Load(d, tail);
      }
#endif
      mask = hn::And(inside, hn::Lt(z, stored));
      if (s.depth_write) hn::BlendedStore(z, mask, d, s.depth_row + px);
    }
    if (hn::AllFalse(d, mask)) continue;
    body(x, mask, px);
  }
}

void ShadeSmoothSpan(const Span& s) {
  const DF d;
  const DU du;
  // With a constant q, 1 / q is the same value at every pixel: compute it once.
  const auto constant_inv_q = hn::Set(d, 1.0f / s.q.base);
  ForEachVisible(s, [&](hn::Vec<DF> x, hn::Mask<DF> mask, int px) {
    const auto inv_q = s.constant_q ? constant_inv_q : hn::Div(hn::Set(d, 1.0f), Evaluate(d, s.q, x));
    hn::Vec<DU> packed = hn::Zero(du);
    for (int c = 0; c < 4; ++c) {
      const auto channel = ToUnorm8(d, hn::Mul(Evaluate(d, s.color[c], x), inv_q));
      packed = hn::Or(packed, hn::ShiftLeftSame(channel, 8 * c));
    }
    StoreColor(s, packed, mask, px);
  });
}

void ShadeFlatSpan(const Span& s) {
  const DU du;
  const auto color = hn::Set(du, s.flat_color);
  ForEachVisible(s, [&](hn::Vec<DF>, hn::Mask<DF> mask, int px) { StoreColor(s, color, mask, px); });
}

// log2 of x > 0: x = m 2^e with m in [sqrt(1/2), sqrt(2)), and
// log2 m = 2/ln 2 atanh(t), t = (m - 1) / (m + 1), |t| <= 0.1716, by its
// series to t^9 (the next term is below 4e-10).
template <class V>
HWY_INLINE V Log2(DF d, V x) {
  const DI di;
  const auto bits = hn::BitCast(di, x);
  auto exponent = hn::Sub(hn::ShiftRight<23>(bits), hn::Set(di, 127));
  auto mantissa = hn::BitCast(d, hn::Or(hn::And(bits, hn::Set(di, 0x7FFFFF)), hn::Set(di, 0x3F800000)));
  const auto large = hn::Gt(mantissa, hn::Set(d, 1.41421356f));
  mantissa = hn::IfThenElse(large, hn::Mul(mantissa, hn::Set(d, 0.5f)), mantissa);
  exponent = hn::IfThenElse(hn::RebindMask(di, large), hn::Add(exponent, hn::Set(di, 1)), exponent);
  const auto t = hn::Div(hn::Sub(mantissa, hn::Set(d, 1.0f)), hn::Add(mantissa, hn::Set(d, 1.0f)));
  const auto t2 = hn::Mul(t, t);
  auto series = hn::Set(d, 1.0f / 9);
  series = hn::Add(hn::Mul(series, t2), hn::Set(d, 1.0f / 7));
  series = hn::Add(hn::Mul(series, t2), hn::Set(d, 1.0f / 5));
  series = hn::Add(hn::Mul(series, t2), hn::Set(d, 1.0f / 3));
  series = hn::Add(hn::Mul(series, t2), hn::Set(d, 1.0f));
  const auto log2_m = hn::Mul(hn::Mul(series, t), hn::Set(d, 2.88539008f));  // 2 / ln 2
  return hn::Add(hn::ConvertTo(d, exponent), log2_m);
}

// 2^y for y <= 0 (clamped at -126): 2^round(y) from the exponent bits times
// e^(f ln 2), |f| <= 1/2, by its Taylor series to the 7th power (relative error below 2e-9).
template <class V>
HWY_INLINE V Exp2(DF d, V y) {
  const DI di;
  y = hn::Max(y, hn::Set(d, -126.0f));
  const auto whole = hn::Round(y);
  const auto r = hn::Mul(hn::Sub(y, whole), hn::Set(d, 0.693147181f));
  auto series = hn::Set(d, 1.0f / 5040);
  series = hn::Add(hn::Mul(series, r), hn::Set(d, 1.0f / 720));
  series = hn::Add(hn::Mul(series, r), hn::Set(d, 1.0f / 120));
  series = hn::Add(hn::Mul(series, r), hn::Set(d, 1.0f / 24));
  series = hn::Add(hn::Mul(series, r), hn::Set(d, 1.0f / 6));
  series = hn::Add(hn::Mul(series, r), hn::Set(d, 0.5f));
  series = hn::Add(hn::Mul(series, r), hn::Set(d, 1.0f));
  series = hn::Add(hn::Mul(series, r), hn::Set(d, 1.0f));
  const auto scale = hn::BitCast(d, hn::ShiftLeft<23>(hn::Add(hn::ConvertTo(di, whole), hn::Set(di, 127))));
  return hn::Mul(series, scale);
}

template <class V>
HWY_INLINE V Power(DF d, V x, V y) {
  return Exp2(d, hn::Mul(y, Log2(d, x)));
}

float PhongPower(float x, float y) {
  const DF d;
  return hn::GetLane(Power(d, hn::Set(d, x), hn::Set(d, y)));
}

template <class V>
HWY_INLINE V Dot(V ax, V ay, V az, V bx, V by, V bz) {
  return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
}

void ShadePhongSpan(const PhongSpan& s) {
  const DF d;
  const DU du;
  const auto zero = hn::Zero(d);
  const auto one = hn::Set(d, 1.0f);
  const auto shininess = hn::Set(d, s.shininess);
  const std::uint32_t alpha = std::uint32_t(s.alpha) << 24;
  auto normalize = [&](auto& x, auto& y, auto& z) {
    const auto length = hn::Sqrt(Dot(x, y, z, x, y, z));
    const auto positive = hn::Gt(length, zero);
    x = hn::IfThenElse(positive, hn::Div(x, length), x);
    y = hn::IfThenElse(positive, hn::Div(y, length), y);
    z = hn::IfThenElse(positive, hn::Div(z, length), z);
  };
  ForEachVisible(s, [&](hn::Vec<DF> x, hn::Mask<DF> mask, int px) {
    const auto inv_q = hn::Div(one, Evaluate(d, s.q, x));
    auto nx = hn::Mul(Evaluate(d, s.normal[0], x), inv_q);
    auto ny = hn::Mul(Evaluate(d, s.normal[1], x), inv_q);
    auto nz = hn::Mul(Evaluate(d, s.normal[2], x), inv_q);
    normalize(nx, ny, nz);
    if (s.negate_normal) {
      nx = hn::Neg(nx);
      ny = hn::Neg(ny);
      nz = hn::Neg(nz);
    }
    auto vx = zero, vy = zero, vz = one;
    if (s.local_viewer) {
      vx = hn::Neg(hn::Mul(Evaluate(d, s.eye[0], x), inv_q));
      vy = hn::Neg(hn::Mul(Evaluate(d, s.eye[1], x), inv_q));
      vz = hn::Neg(hn::Mul(Evaluate(d, s.eye[2], x), inv_q));
      normalize(vx, vy, vz);
    }
    auto r = hn::Set(d, s.base[0]), g = hn::Set(d, s.base[1]), b = hn::Set(d, s.base[2]);
    for (int i = 0; i < s.light_count; ++i) {
      const PhongLight& light = s.lights[i];
      const auto lx = hn::Set(d, light.to_light[0]), ly = hn::Set(d, light.to_light[1]),
                 lz = hn::Set(d, light.to_light[2]);
      const auto n_dot_l = Dot(nx, ny, nz, lx, ly, lz);
      const auto lit = hn::Gt(n_dot_l, zero);
      if (hn::AllFalse(d, hn::And(lit, mask))) continue;
      hn::Vec<DF> highlight;
      if (s.reflection) {
        const auto twice = hn::Add(n_dot_l, n_dot_l);
        highlight = Dot(hn::Sub(hn::Mul(twice, nx), lx), hn::Sub(hn::Mul(twice, ny), ly),
                        hn::Sub(hn::Mul(twice, nz), lz), vx, vy, vz);
      } else if (s.local_viewer) {
        auto hx = hn::Add(lx, vx), hy = hn::Add(ly, vy), hz = hn::Add(lz, vz);
        normalize(hx, hy, hz);
        highlight = Dot(nx, ny, nz, hx, hy, hz);
      } else {
        highlight =
            Dot(nx, ny, nz, hn::Set(d, light.halfway[0]), hn::Set(d, light.halfway[1]), hn::Set(d, light.halfway[2]));
      }
      const auto shiny = hn::And(lit, hn::Gt(highlight, zero));
      // Lanes without a highlight take the power of 1 (any value would do: it is masked off).
      const auto power = hn::IfThenElseZero(shiny, Power(d, hn::IfThenElse(shiny, highlight, one), shininess));
      const auto diffuse = hn::IfThenElseZero(lit, n_dot_l);
      r = hn::Add(
          r, hn::Add(hn::Mul(diffuse, hn::Set(d, light.diffuse[0])), hn::Mul(power, hn::Set(d, light.specular[0]))));
      g = hn::Add(
          g, hn::Add(hn::Mul(diffuse, hn::Set(d, light.diffuse[1])), hn::Mul(power, hn::Set(d, light.specular[1]))));
      b = hn::Add(
          b, hn::Add(hn::Mul(diffuse, hn::Set(d, light.diffuse[2])), hn::Mul(power, hn::Set(d, light.specular[2]))));
    }
    auto packed = hn::Or(ToUnorm8(d, r), hn::Set(du, alpha));
    packed = hn::Or(packed, hn::ShiftLeft<8>(ToUnorm8(d, g)));
    packed = hn::Or(packed, hn::ShiftLeft<16>(ToUnorm8(d, b)));
    StoreColor(s, packed, mask, px);
  });
}

const char* KernelTarget() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace glint::render::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace glint::render::detail {

HWY_EXPORT(ShadeSmoothSpan);
HWY_EXPORT(ShadeFlatSpan);
HWY_EXPORT(KernelTarget);
HWY_EXPORT(ShadePhongSpan);
HWY_EXPORT(PhongPower);

void shade_smooth_span(const Span& span) { HWY_DYNAMIC_DISPATCH(ShadeSmoothSpan)(span); }
void shade_flat_span(const Span& span) { HWY_DYNAMIC_DISPATCH(ShadeFlatSpan)(span); }
void shade_phong_span(const PhongSpan& span) { HWY_DYNAMIC_DISPATCH(ShadePhongSpan)(span); }
float phong_power(float x, float y) { return HWY_DYNAMIC_DISPATCH(PhongPower)(x, y); }
const char* span_kernel_target() { return HWY_DYNAMIC_DISPATCH(KernelTarget)(); }

}  // namespace glint::render::detail
#endif
