#pragma once
// Stage 3, set-up and binning: a window-space triangle becomes fixed-point
// edge functions and attribute planes (a small one, its shaded fragments),
// and every primitive is listed in the bins of the tiles it may touch.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include <glint/render/framebuffer.h>
#include <glint/render/state.h>

#include "stages.h"

namespace glint::render::detail {

// A triangle's corner: its window position and its shaded attributes (the
// shaded vertex is only read where the layout needs more than the colour).
struct Corner {
  const glm::vec4* pos;
  const ShadedVertex* v;
  const FixedPosition* fixed = nullptr;  // none for vertices made by clipping
  const glm::vec4* color = nullptr;      // the colour for both faces, where there is one
};

// The colour a corner gives a triangle facing the given way.
inline const glm::vec4& corner_color(const Corner& c, bool back_facing) {
  return c.color != nullptr ? *c.color : back_facing ? c.v->back : c.v->front;
}

// Lists a fragment shaded before rasterization in its tile's bin.
inline void bin_fragment(ScreenWork& work, const Fragment& f) {
  if (!in_rows(work.row_mask, f.y / tile_size)) return;
  const auto index = std::uint32_t(work.fragments.size()) | fragment_flag;
  work.fragments.push_back(f);
  work.bins[std::size_t((f.y / tile_size) * work.tiles_x + f.x / tile_size)].push_back(index);
}

// The edge functions of the counter-clockwise triangle with fixed-point
// corners (fx[k], fy[k]): edge k is opposite corner k, E_k > 0 inside.
inline void set_edges(TriangleSetup& t, const std::int64_t fx[3], const std::int64_t fy[3]) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const std::int64_t dx = fx[j] - fx[i], dy = fy[j] - fy[i];
    t.ea[k] = std::int32_t(-dy);
    t.eb[k] = std::int32_t(dx);
    // In GL's y-up window space a counter-clockwise triangle's left edges run
    // downwards and its bottom edge runs left to right: those own their
    // pixels (E >= 0); the others need E >= 1. Mesa's llvmpipe keeps the
    // bottom edge and drops the top one (its top-left rule applies to the
    // y-down surface GL's window is flipped onto).
    const std::int64_t bias = (dy < 0 || (dy == 0 && dx > 0)) ? 0 : 1;
    t.ec[k] = -(-dy * fx[i] + dx * fy[i]) - bias;
  }
}

// Lists primitive `index` in the bins of the tiles (of work.row_mask's rows)
// that the pixel box x0..x1, y0..y1 meets.
inline void bin_box(ScreenWork& work, int x0, int y0, int x1, int y1, std::uint32_t index) {
  for (int ty = y0 / tile_size; ty <= y1 / tile_size; ++ty) {
    if (!in_rows(work.row_mask, ty)) continue;
    for (int tx = x0 / tile_size; tx <= x1 / tile_size; ++tx)
      work.bins[std::size_t(ty * work.tiles_x + tx)].push_back(index);
  }
}

// Stores a set-up triangle (its planes already stored) and lists it in the bins of the tiles its box meets.
inline void bin_triangle(ScreenWork& work, const TriangleSetup& t) {
  const auto index = std::uint32_t(work.triangles.size());
  work.triangles.push_back(t);
  bin_box(work, t.x0, t.y0, t.x1, t.y1, index);
}

// Sets up one window-space triangle (any winding) and bins it, or its
// fragments when it is small (shade_small); nothing if it covers no pixel centre.
// `flat_secondary`: the flat-shaded secondary colour (where the layout has one).
inline void add_triangle(ScreenWork& work, const Framebuffer& fb, const AttributeLayout& layout, bool shade_small,
                         const DrawState& state, Corner a, Corner b, Corner c, bool back_facing,
                         const glm::vec4& flat_color, const glm::vec3& flat_secondary) {
  const Corner* v[3] = {&a, &b, &c};
  std::int64_t fx[3], fy[3];
  for (int i = 0; i < 3; ++i) {
    if (v[i]->fixed != nullptr) {
      fx[i] = v[i]->fixed->x;
      fy[i] = v[i]->fixed->y;
    } else {
      fx[i] = to_fixed(v[i]->pos->x);
      fy[i] = to_fixed(v[i]->pos->y);
    }
  }
  std::int64_t area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
  if (area == 0) return;
  if (area < 0) {
    std::swap(v[1], v[2]);
    std::swap(fx[1], fx[2]);
    std::swap(fy[1], fy[2]);
    area = -area;
  }
  const std::int64_t min_x = std::min({fx[0], fx[1], fx[2]}), max_x = std::max({fx[0], fx[1], fx[2]});
  const std::int64_t min_y = std::min({fy[0], fy[1], fy[2]}), max_y = std::max({fy[0], fy[1], fy[2]});
  // Pixels whose centres (i + 1/2) fall inside the bounding box.
  TriangleSetup t;
  t.x0 = std::max(0, first_pixel(min_x));
  t.x1 = std::min(fb.width() - 1, last_pixel(max_x));
  t.y0 = std::max(0, first_pixel(min_y));
  t.y1 = std::min(fb.height() - 1, last_pixel(max_y));
  if (t.x0 > t.x1 || t.y0 > t.y1 || !meets_rows(work.row_mask, t.y0 / tile_size, t.y1 / tile_size)) return;

  set_edges(t, fx, fy);
  // A small triangle's box may hold pixel centres that the triangle misses
  // (most of a fine mesh's triangles cover none): test them here, with the
  // rasterizer's own edge functions, rather than store and bin it for nothing.
  // Those it covers, when few, are shaded here (shade_small: the plain flat
  // and Gouraud cases, whose pixels need nothing but depth and colour) and
  // stored as fragments, 16 bytes each instead of the 96-byte set-up and
  // its planes.
  constexpr int small_box = 16, most_small_fragments = 8;
  int covered[small_box][2];
  int covered_count = 0;
  const int box_width = t.x1 - t.x0 + 1, box_height = t.y1 - t.y0 + 1;
  const bool small = box_width * box_height <= (shade_small ? small_box : 4);
  if (small) {
    const std::int64_t cx0 = std::int64_t(t.x0) * subpixel_one + subpixel_one / 2;
    const std::int64_t cy0 = std::int64_t(t.y0) * subpixel_one + subpixel_one / 2;
    std::int64_t row[3];
    for (int k = 0; k < 3; ++k) row[k] = t.ea[k] * cx0 + t.eb[k] * cy0 + t.ec[k];
    for (int py = t.y0; py <= t.y1; ++py) {
      std::int64_t e[3] = {row[0], row[1], row[2]};
      for (int px = t.x0; px <= t.x1; ++px) {
        if (e[0] >= 0 && e[1] >= 0 && e[2] >= 0) {
          covered[covered_count][0] = px;
          covered[covered_count][1] = py;
          ++covered_count;
        }
        for (int k = 0; k < 3; ++k) e[k] += std::int64_t(t.ea[k]) * subpixel_one;
      }
      for (int k = 0; k < 3; ++k) row[k] += std::int64_t(t.eb[k]) * subpixel_one;
    }
    if (covered_count == 0) return;
  }

  const float X[3] = {float(fx[0]) / subpixel_one, float(fx[1]) / subpixel_one, float(fx[2]) / subpixel_one};
  const float Y[3] = {float(fy[0]) / subpixel_one, float(fy[1]) / subpixel_one, float(fy[2]) / subpixel_one};
  const float inv_det = float(double(subpixel_one * subpixel_one) / double(area));
  const float x10 = X[1] - X[0], x20 = X[2] - X[0], y10 = Y[1] - Y[0], y20 = Y[2] - Y[0];
  // Where a pixel's planes are evaluated: its centre. Depth is evaluated
  // there too, which for one sample of a multisample draw (DrawState::sample_offset)
  // is the sample; the attributes, as llvmpipe's, stay at the pixel's own centre.
  glm::vec2 centre(0.5f);
  auto plane = [&](float v0, float v1, float v2) {
    Plane p;
    p.fx = ((v1 - v0) * y20 - (v2 - v0) * y10) * inv_det;
    p.fy = ((v2 - v0) * x10 - (v1 - v0) * x20) * inv_det;
    p.f0 = v0 - p.fx * (X[0] - centre.x) - p.fy * (Y[0] - centre.y);
    return p;
  };
  t.z = plane(v[0]->pos->z, v[1]->pos->z, v[2]->pos->z);
  centre += state.sample_offset;
  if (state.polygon_offset_fill) {
    constexpr float depth_resolution = 0x1p-24f;
    t.z.f0 +=
        state.offset_factor * std::max(std::fabs(t.z.fx), std::fabs(t.z.fy)) + state.offset_units * depth_resolution;
  }
  const float q[3] = {v[0]->pos->w, v[1]->pos->w, v[2]->pos->w};
  t.q = plane(q[0], q[1], q[2]);
  if (small && shade_small && covered_count <= most_small_fragments) {
    // The arithmetic of the plain span kernels (span_kernels.cpp), pixel by pixel.
    Plane color[4];
    if (layout.color >= 0) {
      for (int k = 0; k < 4; ++k) {
        auto channel = [&](const Corner* corner) { return corner_color(*corner, back_facing)[k]; };
        color[k] = plane(channel(v[0]) * q[0], channel(v[1]) * q[1], channel(v[2]) * q[2]);
      }
    }
    const std::uint32_t flat_packed = layout.color >= 0 ? 0 : pack_rgba8(flat_color);
    for (int i = 0; i < covered_count; ++i) {
      const int px = covered[i][0], py = covered[i][1];
      const float x = float(px), y = float(py);
      Fragment f{px, py, t.z.at(x, y), flat_packed};
      if (layout.color >= 0) {
        const float inv_q = 1.0f / t.q.at(x, y);
        f.color = pack_rgba8({color[0].at(x, y) * inv_q, color[1].at(x, y) * inv_q, color[2].at(x, y) * inv_q,
                              color[3].at(x, y) * inv_q});
      }
      bin_fragment(work, f);
    }
    return;
  }
  t.back_facing = back_facing;
  t.first_attribute = std::uint32_t(work.planes.size() / 3);
  auto add_planes = [&](auto get, int count) {
    for (int k = 0; k < count; ++k) {
      const Plane p = plane(get(*v[0]->v, k) * q[0], get(*v[1]->v, k) * q[1], get(*v[2]->v, k) * q[2]);
      work.planes.insert(work.planes.end(), {p.f0, p.fx, p.fy});
    }
  };
  if (layout.flat >= 0)
    work.planes.insert(work.planes.end(), {flat_color.r, flat_color.g, flat_color.b, flat_color.a, 0, 0});
  if (layout.color >= 0) {
    for (int k = 0; k < 4; ++k) {
      auto channel = [&](const Corner* corner) { return corner_color(*corner, back_facing)[k] * corner->pos->w; };
      const Plane p = plane(channel(v[0]), channel(v[1]), channel(v[2]));
      work.planes.insert(work.planes.end(), {p.f0, p.fx, p.fy});
    }
  }
  if (layout.eye >= 0) add_planes([](const ShadedVertex& w, int k) { return w.eye[k]; }, 3);
  if (layout.normal >= 0) add_planes([](const ShadedVertex& w, int k) { return w.normal[k]; }, 3);
  if (layout.vertex_color >= 0) add_planes([](const ShadedVertex& w, int k) { return w.color[k]; }, 4);
  if (layout.fog >= 0) add_planes([](const ShadedVertex& w, int) { return w.fog; }, 1);
  if (layout.secondary >= 0 && layout.flat >= 0) {
    for (int k = 0; k < 3; ++k) work.planes.insert(work.planes.end(), {flat_secondary[k], 0, 0});
  } else if (layout.secondary >= 0) {
    add_planes(
        [back_facing](const ShadedVertex& w, int k) { return (back_facing ? w.back_secondary : w.front_secondary)[k]; },
        3);
  }
  for (int i = 0; i < layout.texture_count; ++i) {
    const TextureStage& stage = layout.textures[std::size_t(i)];
    const auto unit = std::size_t(stage.unit);
    add_planes([unit](const ShadedVertex& w, int k) { return w.tex[unit][k]; }, stage.coordinates);
    if (stage.projective) add_planes([unit](const ShadedVertex& w, int) { return w.tex[unit].w; }, 1);
  }

  bin_triangle(work, t);
}

// Bins a line or point by its bounding box (widened by its width or size).
inline void add_linear(ScreenWork& work, const Framebuffer& fb, const ScreenPrimitive& p, float extent) {
  const int count = p.kind == Kind::line ? 2 : 1;
  float min_x = p.v[0].pos.x, max_x = min_x, min_y = p.v[0].pos.y, max_y = min_y;
  for (int i = 1; i < count; ++i) {
    min_x = std::min(min_x, p.v[i].pos.x);
    max_x = std::max(max_x, p.v[i].pos.x);
    min_y = std::min(min_y, p.v[i].pos.y);
    max_y = std::max(max_y, p.v[i].pos.y);
  }
  const int x0 = std::max(0, int(std::floor(min_x - extent))), x1 = std::min(fb.width() - 1, int(max_x + extent));
  const int y0 = std::max(0, int(std::floor(min_y - extent))), y1 = std::min(fb.height() - 1, int(max_y + extent));
  if (x0 > x1 || y0 > y1 || !meets_rows(work.row_mask, y0 / tile_size, y1 / tile_size)) return;
  const auto index = std::uint32_t(work.linear.size()) | linear_flag;
  work.linear.push_back(p);
  bin_box(work, x0, y0, x1, y1, index);
}

// Empties a chunk's buffers, keeping their capacity, so that many small
// draw calls (and every frame of an animation) do not allocate every time.
inline void reset_work(ScreenWork& work, int tiles_x, int tiles_y) {
  work.triangles.clear();
  work.fragments.clear();
  work.small.clear();
  work.planes.clear();
  work.linear.clear();
  work.tiles_x = tiles_x;
  work.tiles_y = tiles_y;
  work.row_mask = ~0u;
  work.bins.resize(std::size_t(tiles_x) * std::size_t(tiles_y));
  for (auto& bin : work.bins) bin.clear();
}

}  // namespace glint::render::detail
