#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "span_kernels.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <type_traits>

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

// The lanes of `mask` loaded from p, the others zero; nothing outside them is read.
template <class D, typename T>
HWY_INLINE hn::Vec<D> LoadLanes(D d, hn::Mask<D> mask, const T* p) {
#if HWY_TARGET <= HWY_AVX2
  return hn::MaskedLoad(mask, d, p);
#else
  // Not MaskedLoad: Highway 1.0 loads the whole vector from an aligned
  // address there on SSE4 and older, and a run starts anywhere.
  HWY_ALIGN T lanes[HWY_MAX_BYTES / sizeof(T)] = {};
  HWY_ALIGN T inside[HWY_MAX_BYTES / sizeof(T)];
  hn::Store(hn::VecFromMask(d, mask), d, inside);
  for (std::size_t i = 0; i < hn::Lanes(d); ++i) {
    if (inside[i] != 0) lanes[i] = p[i];
  }
  return hn::Load(d, lanes);
#endif
}

// Stores the packed pixels of the lanes in mask; bits glColorMask protects
// keep the framebuffer's (read only then, and only in those lanes).
template <class S>
HWY_INLINE void StoreColor(const S& s, hn::Vec<DU> packed, hn::Mask<DF> mask, int px) {
  const DU du;
  const auto lanes = hn::RebindMask(du, mask);
  if (s.color_write_mask != 0xffffffffu) {
    const auto write = hn::Set(du, s.color_write_mask);
    packed = hn::Or(hn::And(packed, write), hn::AndNot(write, LoadLanes(du, lanes, s.color_row + px)));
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

// The lanes of `mask` (within the first `remaining` of the run at
// depth_row) whose depth z passes the depth test; writes their depth.
template <class S>
HWY_INLINE hn::Mask<DF> DepthPasses(const S& s, hn::Vec<DF> z, hn::Mask<DF> mask, float* depth_row,
                                    std::size_t remaining) {
  const DF d;
  if (!s.depth_test) return mask;
  // A whole vector where the run fills it (the lanes past the mask are the run's).
  const auto stored = remaining >= hn::Lanes(d) ? hn::LoadU(d, depth_row) : LoadLanes(d, mask, depth_row);
  mask = hn::And(mask, hn::Lt(z, stored));
  if (s.depth_write) hn::BlendedStore(z, mask, d, depth_row);
  return mask;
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
    const int px = s.x_first + offset;
    const auto x = hn::Add(hn::Set(d, float(px)), iota);
    const auto mask =
        DepthPasses(s, s.depth_test ? Evaluate(d, s.z, x) : x, hn::FirstN(d, remaining), s.depth_row + px, remaining);
    if (hn::AllFalse(d, mask)) continue;
    body(x, mask, px);
  }
}

// The packed colour of the smooth planes at x, each channel plane / q.
HWY_INLINE hn::Vec<DU> SmoothColor(const SpanPlane (&color)[4], const SpanPlane& q, bool constant_q, hn::Vec<DF> x) {
  const DF d;
  const DU du;
  const auto inv_q = constant_q ? hn::Set(d, 1.0f / q.base) : hn::Div(hn::Set(d, 1.0f), Evaluate(d, q, x));
  hn::Vec<DU> packed = hn::Zero(du);
  for (int c = 0; c < 4; ++c) {
    const auto channel = ToUnorm8(d, hn::Mul(Evaluate(d, color[c], x), inv_q));
    packed = hn::Or(packed, hn::ShiftLeftSame(channel, 8 * c));
  }
  return packed;
}

void ShadeSmoothSpan(const Span& s) {
  ForEachVisible(s, [&](hn::Vec<DF> x, hn::Mask<DF> mask, int px) {
    StoreColor(s, SmoothColor(s.color, s.q, s.constant_q, x), mask, px);
  });
}

void ShadeFlatSpan(const Span& s) {
  const DU du;
  const auto color = hn::Set(du, s.flat_color);
  ForEachVisible(s, [&](hn::Vec<DF>, hn::Mask<DF> mask, int px) { StoreColor(s, color, mask, px); });
}

// The covered lanes are those where no edge function is negative: their
// bitwise or keeps the sign bit clear.
template <class D>
HWY_INLINE hn::Mask<D> Covered(D d, const hn::Vec<hn::RebindToSigned<D>> (&edges)[3]) {
  const hn::RebindToSigned<D> di;
  return hn::RebindMask(d, hn::Gt(hn::Or(hn::Or(edges[0], edges[1]), edges[2]), hn::Set(di, -1)));
}

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
// Sixteen lanes as kRows rows of 16 / kRows pixels, for boxes at most that
// wide: two rows of 8 or four rows of 4 (a quarter of the lit sphere's
// boxes are at most 4 wide, which two rows a vector would leave half the
// lanes of). The lanes of each row are the pixels of a plain span's vector,
// each with the same arithmetic ((f0 + fy y) + fx x, as Plane::at), so
// every pixel and depth is the same whatever the rows a vector.
template <int kRows>
void ShadeTriangleRows(const TriangleBlock& b) {
  static_assert(kRows == 2 || kRows == 4);
  constexpr int columns = 16 / kRows, column_bits = kRows == 2 ? 3 : 2;
  const DF d;
  const DI di;
  const DU du;
  const hn::Half<DF> dh;
  const hn::Half<DU> duh;
  using DRowU = std::conditional_t<kRows == 2, hn::Half<DU>, hn::Half<hn::Half<DU>>>;
  using DRowF = std::conditional_t<kRows == 2, hn::Half<DF>, hn::Half<hn::Half<DF>>>;
  const DRowU dru;
  const DRowF drf;
  const auto lane = hn::Iota(di, 0);
  const auto column = hn::And(lane, hn::Set(di, columns - 1));
  const auto row_of_lane = hn::ShiftRight<column_bits>(lane);
  const auto x = hn::Add(hn::Set(d, float(b.x_first)), hn::ConvertTo(d, column));
  const auto row_offset = hn::ConvertTo(d, row_of_lane);
  const auto in_box = hn::Lt(column, hn::Set(di, b.width));
  hn::Vec<DI> edge_lanes[3];
  for (int k = 0; k < 3; ++k)
    edge_lanes[k] =
        hn::Add(hn::Mul(column, hn::Set(di, b.edge_dx[k])), hn::Mul(row_of_lane, hn::Set(di, b.edge_dy[k])));
  auto at = [&](const Plane& p, hn::Vec<DF> y) {
    return hn::Add(hn::Add(hn::Set(d, p.f0), hn::Mul(hn::Set(d, p.fy), y)), hn::Mul(hn::Set(d, p.fx), x));
  };
  // Row r's lanes of a vector and of a mask, for its loads and stores.
  auto row_of = [&](hn::Vec<DU> v, int r) {
    if constexpr (kRows == 2) {
      return r == 0 ? hn::LowerHalf(duh, v) : hn::UpperHalf(duh, v);
    } else {
      const auto half = r < 2 ? hn::LowerHalf(duh, v) : hn::UpperHalf(duh, v);
      return r % 2 == 0 ? hn::LowerHalf(dru, half) : hn::UpperHalf(dru, half);
    }
  };
  auto mask_of = [&](hn::Mask<DF> m, int r) {
    return hn::MaskFromVec(row_of(hn::VecFromMask(du, hn::RebindMask(du, m)), r));
  };
  std::int32_t edge_row[3] = {b.edge[0], b.edge[1], b.edge[2]};
  for (int j = 0; j < b.height; j += kRows) {
    const int py = b.y_first + j;
    hn::Vec<DI> edges[3];
    for (int k = 0; k < 3; ++k) {
      edges[k] = hn::Add(hn::Set(di, edge_row[k]), edge_lanes[k]);
      edge_row[k] += kRows * b.edge_dy[k];
    }
    const auto rows = hn::RebindMask(d, hn::And(in_box, hn::Lt(row_of_lane, hn::Set(di, b.height - j))));
    auto mask = hn::And(rows, Covered(d, edges));
    if (hn::AllFalse(d, mask)) continue;
    const auto y = hn::Add(hn::Set(d, float(py)), row_offset);
    std::ptrdiff_t offsets[kRows];  // each row's first pixel; no row past the box
    for (int r = 0; r < kRows; ++r) offsets[r] = std::ptrdiff_t(py + (j + r < b.height ? r : 0)) * b.stride + b.x_first;
    if (b.depth_test) {
      const auto z = at(b.z, y);
      float* depth = b.depth_pixels;
      hn::Vec<DRowF> stored[kRows];
      for (int r = 0; r < kRows; ++r)
        stored[r] = hn::MaskedLoad(hn::RebindMask(drf, mask_of(mask, r)), drf, depth + offsets[r]);
      hn::Vec<DF> stored_rows;
      if constexpr (kRows == 2) {
        stored_rows = hn::Combine(d, stored[1], stored[0]);
      } else {
        stored_rows = hn::Combine(d, hn::Combine(dh, stored[3], stored[2]), hn::Combine(dh, stored[1], stored[0]));
      }
      mask = hn::And(mask, hn::Lt(z, stored_rows));
      if (hn::AllFalse(d, mask)) continue;
      if (b.depth_write) {
        const auto z_bits = hn::BitCast(du, z);
        for (int r = 0; r < kRows; ++r)
          hn::BlendedStore(hn::BitCast(drf, row_of(z_bits, r)), hn::RebindMask(drf, mask_of(mask, r)), drf,
                           depth + offsets[r]);
      }
    }
    hn::Vec<DU> packed = hn::Set(du, b.flat_color);
    if (b.smooth) {
      const auto q = at(b.q, y);
      const auto inv_q = b.constant_q
                             ? hn::Div(hn::Set(d, 1.0f), hn::Add(hn::Set(d, b.q.f0), hn::Mul(hn::Set(d, b.q.fy), y)))
                             : hn::Div(hn::Set(d, 1.0f), q);
      packed = hn::Zero(du);
      for (int c = 0; c < 4; ++c) {
        const auto channel = ToUnorm8(d, hn::Mul(at(b.color[c], y), inv_q));
        packed = hn::Or(packed, hn::ShiftLeftSame(channel, 8 * c));
      }
    }
    std::uint32_t* color = b.color_pixels;
    for (int r = 0; r < kRows; ++r) {
      const auto row_mask = mask_of(mask, r);
      auto row = row_of(packed, r);
      if (b.color_write_mask != 0xffffffffu) {
        const auto write = hn::Set(dru, b.color_write_mask);
        row = hn::Or(hn::And(row, write), hn::AndNot(write, hn::MaskedLoad(row_mask, dru, color + offsets[r])));
      }
      hn::BlendedStore(row, row_mask, dru, color + offsets[r]);
    }
  }
}
#endif

// Row by row, a vector at a time (on 16 lanes four or two rows a vector when the box is narrow).
void ShadeTriangleBlock(const TriangleBlock& b) {
  const DF d;
  const DI di;
  const DU du;
  const int lanes = int(hn::Lanes(d));
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
  if (lanes == 16 && b.width <= 4 && b.height > 2) {
    ShadeTriangleRows<4>(b);
    return;
  }
  if (lanes == 16 && b.width <= 8) {
    ShadeTriangleRows<2>(b);
    return;
  }
#endif
  const auto iota = hn::Iota(d, 0.0f);
  hn::Vec<DI> edge_lanes[3];
  for (int k = 0; k < 3; ++k) edge_lanes[k] = hn::Mul(hn::Iota(di, 0), hn::Set(di, b.edge_dx[k]));
  const auto flat = hn::Set(du, b.flat_color);
  struct RowTarget {  // what StoreColor and DepthPasses read of a span
    bool depth_test, depth_write;
    std::uint32_t color_write_mask;
    std::uint32_t* color_row;
  } row{b.depth_test, b.depth_write, b.color_write_mask, nullptr};
  std::int32_t edge_row[3] = {b.edge[0], b.edge[1], b.edge[2]};
  for (int j = 0; j < b.height; ++j) {
    const int py = b.y_first + j;
    const float fy = float(py);
    const SpanPlane z{b.z.row_base(fy), b.z.fx}, q{b.q.row_base(fy), b.q.fx};
    SpanPlane color[4] = {};
    if (b.smooth) {
      for (int c = 0; c < 4; ++c) color[c] = {b.color[c].row_base(fy), b.color[c].fx};
    }
    float* depth_row = b.depth_pixels + std::ptrdiff_t(py) * b.stride;
    row.color_row = b.color_pixels + std::ptrdiff_t(py) * b.stride;
    for (int offset = 0; offset < b.width; offset += lanes) {
      hn::Vec<DI> edges[3];
      for (int k = 0; k < 3; ++k) edges[k] = hn::Add(hn::Set(di, edge_row[k] + offset * b.edge_dx[k]), edge_lanes[k]);
      const std::size_t remaining = std::size_t(b.width - offset);
      auto mask = hn::And(hn::FirstN(d, remaining), Covered(d, edges));
      if (hn::AllFalse(d, mask)) continue;
      const int px = b.x_first + offset;
      const auto x = hn::Add(hn::Set(d, float(px)), iota);
      mask = DepthPasses(row, Evaluate(d, z, x), mask, depth_row + px, remaining);
      if (hn::AllFalse(d, mask)) continue;
      StoreColor(row, b.smooth ? SmoothColor(color, q, b.constant_q, x) : flat, mask, px);
    }
    for (int k = 0; k < 3; ++k) edge_row[k] += b.edge_dy[k];
  }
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
HWY_EXPORT(ShadeTriangleBlock);
HWY_EXPORT(KernelTarget);
HWY_EXPORT(ShadePhongSpan);
HWY_EXPORT(PhongPower);

void shade_smooth_span(const Span& span) { HWY_DYNAMIC_DISPATCH(ShadeSmoothSpan)(span); }
void shade_flat_span(const Span& span) { HWY_DYNAMIC_DISPATCH(ShadeFlatSpan)(span); }
void shade_triangle_block(const TriangleBlock& block) { HWY_DYNAMIC_DISPATCH(ShadeTriangleBlock)(block); }
void shade_phong_span(const PhongSpan& span) { HWY_DYNAMIC_DISPATCH(ShadePhongSpan)(span); }
float phong_power(float x, float y) { return HWY_DYNAMIC_DISPATCH(PhongPower)(x, y); }
const char* span_kernel_target() { return HWY_DYNAMIC_DISPATCH(KernelTarget)(); }

}  // namespace glint::render::detail
#endif
