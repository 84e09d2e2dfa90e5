#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "vertex_kernels.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <cmath>
#include <cstring>

#include <hwy/highway.h>

#include "vertex_kernels.h"

HWY_BEFORE_NAMESPACE();
namespace glint::render::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;

// std::clamp(v, 0, 1), NaN passing through as it does there.
HWY_INLINE VF Clamp01(DF d, VF v) {
  const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  return hn::IfThenElse(hn::Lt(v, zero), zero, hn::IfThenElse(hn::Lt(one, v), one, v));
}

// to_fixed for window coordinates (under 2^17 in magnitude): v 256 is exact
// in float, and rounding it half away from zero is its truncation plus the
// sign where the (exact) fraction reaches one half, which is what adding
// +-0.5 in double and truncating gives.
HWY_INLINE hn::Vec<DI> ToFixed(DF d, VF v) {
  const DI di;
  const VF scaled = hn::Mul(v, hn::Set(d, 256.0f));
  const auto whole = hn::ConvertTo(di, scaled);
  const VF fraction = hn::Sub(scaled, hn::ConvertTo(d, whole));
  const auto up = hn::RebindMask(di, hn::Ge(fraction, hn::Set(d, 0.5f)));
  const auto down = hn::RebindMask(di, hn::Le(fraction, hn::Set(d, -0.5f)));
  return hn::Sub(hn::Add(whole, hn::IfThenElseZero(up, hn::Set(di, 1))), hn::IfThenElseZero(down, hn::Set(di, 1)));
}

void ShadeVertices(const VertexBatch& b, std::size_t first, std::size_t count) {
  const DF d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  auto set = [&](float v) { return hn::Set(d, v); };
  HWY_ALIGN float out[11][HWY_MAX_BYTES / sizeof(float)];
  for (std::size_t start = first; start < first + count; start += lanes) {
    const std::size_t n = std::min(lanes, first + count - start);
    // Lanes past the end repeat the last vertex (and are not stored).
    const auto lane = hn::Min(hn::Iota(di, 0), hn::Set(di, int(n) - 1));
    auto attribute = [&](const float* base, bool per_vertex, int stride, int k) {
      if (!per_vertex) return set(base[k]);
      const auto index = hn::Add(hn::Mul(lane, hn::Set(di, stride)), hn::Set(di, k));
      return hn::GatherIndex(d, base + start * std::size_t(stride), index);
    };
    const VF px = attribute(b.positions, true, 3, 0), py = attribute(b.positions, true, 3, 1),
             pz = attribute(b.positions, true, 3, 2);
    // glm's mat4 x vec4: (m0 x + m1 y) + (m2 z + m3 w), w = 1.
    VF clip[4];
    for (int r = 0; r < 4; ++r) {
      const VF a = hn::Add(hn::Mul(set(b.mvp[r]), px), hn::Mul(set(b.mvp[4 + r]), py));
      const VF c = hn::Add(hn::Mul(set(b.mvp[8 + r]), pz), hn::Mul(set(b.mvp[12 + r]), one));
      clip[r] = hn::Add(a, c);
    }
    // glm's mat3 x vec3, left to right; then eye_normal (stages.h).
    const VF nx0 = attribute(b.normals, b.normal_per_vertex, 3, 0),
             ny0 = attribute(b.normals, b.normal_per_vertex, 3, 1),
             nz0 = attribute(b.normals, b.normal_per_vertex, 3, 2);
    VF normal[3];
    for (int r = 0; r < 3; ++r) {
      normal[r] = hn::Add(hn::Add(hn::Mul(set(b.normal_matrix[r]), nx0), hn::Mul(set(b.normal_matrix[3 + r]), ny0)),
                          hn::Mul(set(b.normal_matrix[6 + r]), nz0));
    }
    if (b.normalize_normals) {
      const VF length = hn::Sqrt(hn::Add(hn::Add(hn::Mul(normal[0], normal[0]), hn::Mul(normal[1], normal[1])),
                                         hn::Mul(normal[2], normal[2])));
      const auto positive = hn::Gt(length, zero);
      for (VF& c : normal) c = hn::IfThenElse(positive, hn::Div(c, length), c);
    } else {
      for (VF& c : normal) c = hn::Mul(c, set(b.normal_scale));
    }
    VF vertex_color[4];
    for (int k = 0; k < 4; ++k) vertex_color[k] = attribute(b.colors, b.color_per_vertex, 4, k);
    auto material = [&](bool tracks, const float* value, int k) { return tracks ? vertex_color[k] : set(value[k]); };
    // DirectionalLighting::illuminate; powf lane by lane, so that each
    // specular term is the scalar stage's bits.
    VF color[3];
    for (int k = 0; k < 3; ++k)
      color[k] = hn::Add(material(b.tracks_emission, b.emission, k),
                         hn::Mul(material(b.tracks_ambient, b.ambient, k), set(b.model_ambient[k])));
    for (int l = 0; l < b.light_count; ++l) {
      const VertexLight& light = b.lights[l];
      const VF n_dot_l =
          hn::Add(hn::Add(hn::Mul(normal[0], set(light.to_light[0])), hn::Mul(normal[1], set(light.to_light[1]))),
                  hn::Mul(normal[2], set(light.to_light[2])));
      const auto lit = hn::Gt(n_dot_l, zero);
      auto highlighted = hn::FirstN(d, 0);
      VF power = zero;
      if (b.specular) {
        const VF highlight =
            hn::Add(hn::Add(hn::Mul(normal[0], set(light.halfway[0])), hn::Mul(normal[1], set(light.halfway[1]))),
                    hn::Mul(normal[2], set(light.halfway[2])));
        highlighted = hn::And(lit, hn::Gt(highlight, zero));
        if (!hn::AllFalse(d, highlighted)) {
          HWY_ALIGN float lane_power[HWY_MAX_BYTES / sizeof(float)];
          hn::Store(highlight, d, lane_power);
          for (std::size_t i = 0; i < lanes; ++i)
            lane_power[i] = lane_power[i] > 0 ? std::pow(lane_power[i], b.shininess) : 0.0f;
          power = hn::Load(d, lane_power);
        }
      }
      for (int k = 0; k < 3; ++k) {
        const VF contribution = hn::Mul(material(b.tracks_ambient, b.ambient, k), set(light.ambient[k]));
        const VF diffuse = hn::Mul(hn::Mul(n_dot_l, material(b.tracks_diffuse, b.diffuse, k)), set(light.diffuse[k]));
        VF lit_contribution = hn::Add(contribution, diffuse);
        const VF specular = hn::Mul(hn::Mul(power, set(b.specular_color[k])), set(light.specular[k]));
        lit_contribution = hn::IfThenElse(highlighted, hn::Add(lit_contribution, specular), lit_contribution);
        color[k] = hn::Add(color[k], hn::IfThenElse(lit, lit_contribution, contribution));
      }
    }
    for (int k = 0; k < 3; ++k) hn::Store(Clamp01(d, color[k]), d, out[6 + k]);
    hn::Store(Clamp01(d, material(b.tracks_diffuse, b.diffuse, 3)), d, out[9]);
    // Outcodes (plane_distance < 0), then window_position inside the clip volume.
    const VF w = clip[3];
    auto outside = [&](VF distance, int bit) {
      return hn::IfThenElseZero(hn::RebindMask(di, hn::Lt(distance, zero)), hn::Set(di, 1 << bit));
    };
    auto code = hn::Or(hn::Or(outside(hn::Add(w, clip[0]), 0), outside(hn::Sub(w, clip[0]), 1)),
                       hn::Or(outside(hn::Add(w, clip[1]), 2), outside(hn::Sub(w, clip[1]), 3)));
    code = hn::Or(code, hn::Or(outside(hn::Add(w, clip[2]), 4), outside(hn::Sub(w, clip[2]), 5)));
    hn::Store(hn::BitCast(d, code), d, out[10]);
    const auto inside = hn::RebindMask(d, hn::Eq(code, hn::Zero(di)));
    const VF inv_w = hn::Div(one, w);
    const VF wx = hn::Add(hn::Mul(hn::Add(hn::Mul(clip[0], inv_w), one), set(b.half_width)), set(b.view_x));
    const VF wy = hn::Add(hn::Mul(hn::Add(hn::Mul(clip[1], inv_w), one), set(b.half_height)), set(b.view_y));
    const VF wz = hn::Add(hn::Mul(hn::Mul(clip[2], inv_w), set(b.depth_scale)), set(b.depth_offset));
    const VF inside_x = hn::IfThenElseZero(inside, wx), inside_y = hn::IfThenElseZero(inside, wy);
    hn::Store(inside_x, d, out[0]);
    hn::Store(inside_y, d, out[1]);
    hn::Store(hn::BitCast(d, ToFixed(d, inside_x)), d, out[4]);
    hn::Store(hn::BitCast(d, ToFixed(d, inside_y)), d, out[5]);
    hn::Store(hn::IfThenElseZero(inside, wz), d, out[2]);
    hn::Store(hn::IfThenElseZero(inside, inv_w), d, out[3]);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t* record = b.records + (start + i) * 16;
      for (int k = 0; k < 4; ++k) std::memcpy(record + b.pos + k, &out[k][i], 4);
      std::memcpy(record + b.fixed, &out[4][i], 4);
      std::memcpy(record + b.fixed + 1, &out[5][i], 4);
      for (int k = 0; k < 4; ++k) std::memcpy(record + b.color + k, &out[6 + k][i], 4);
      std::memcpy(record + b.outcode, &out[10][i], 4);
    }
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace glint::render::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace glint::render::detail {

HWY_EXPORT(ShadeVertices);

void shade_vertices(const VertexBatch& batch, std::size_t first, std::size_t count) {
  HWY_DYNAMIC_DISPATCH(ShadeVertices)(batch, first, count);
}

}  // namespace glint::render::detail
#endif
