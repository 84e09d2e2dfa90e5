// GL_POINT_SMOOTH and GL_LINE_SMOOTH as Mesa 22.3's llvmpipe draws them: its
// draw module's aapoint and aaline stages (draw_pipe_aapoint.c,
// draw_pipe_aaline.c, with the fragment code of nir_draw_helpers.c) turn each
// point or line into a quad of two triangles, rasterized with the triangles'
// rules (corners snapped to 1/256 pixel, left and bottom edges in), and
// multiply each fragment's alpha by a coverage computed from a varying that
// runs across the quad. Every fragment of the quad is drawn, coverage 0
// included (without blending it writes its colour all the same).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <glm/vec2.hpp>

#include <glint/render/state.h>

#include "stages.h"
#include "vertex_kernels.h"

namespace glint::render::detail {

// One fragment of a smooth point or line: its alpha is multiplied by
// `coverage`, and its attributes weigh the line's two vertices by `weights`
// (perspective-correct; a point's are {1, 0}).
struct SmoothFragment {
  int x = 0, y = 0;
  float coverage = 1;
  float depth = 0;
  float weights[2] = {1, 0};
};

// The edge functions of a quad whose fixed-point corners go clockwise (y up):
// edge k, from corner k to k + 1, holds pixel (X, Y) (its centre, in 1/256
// pixels) where c + dcdy Y - dcdx X > 0, the fill rule (left and bottom edges
// in) folded into c.
struct QuadEdges {
  std::array<std::int64_t, 4> c, dcdx, dcdy;
};

inline QuadEdges quad_edges(const std::int64_t (&x)[4], const std::int64_t (&y)[4]) {
  QuadEdges e;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t next = (k + 1) % 4;
    e.dcdy[k] = x[k] - x[next];
    e.dcdx[k] = y[k] - y[next];
    e.c[k] = e.dcdx[k] * x[k] - e.dcdy[k] * y[k];
    if (e.dcdx[k] < 0 || (e.dcdx[k] == 0 && e.dcdy[k] > 0)) ++e.c[k];
  }
  return e;
}

// Calls visit(x, y) for each pixel of `box` whose centre the convex quad
// with fixed-point corners (x, y) (in 1/256 pixels from the centre of pixel
// (0, 0), in order around it, either way) covers, with the triangles' fill rule.
template <class Visit>
void for_each_fixed_quad_pixel(std::int64_t (&x)[4], std::int64_t (&y)[4], const PixelBox& box, Visit&& visit) {
  std::int64_t twice_area = 0;
  for (int k = 0; k < 4; ++k) twice_area += x[k] * y[(k + 1) % 4] - x[(k + 1) % 4] * y[k];
  if (twice_area == 0) return;
  if (twice_area > 0) {  // the edge functions below are for corners clockwise (y up)
    std::swap(x[1], x[3]);
    std::swap(y[1], y[3]);
  }
  const auto [c, dcdx, dcdy] = quad_edges(x, y);
  auto first = [](std::int64_t v) { return int((v + subpixel_one - 1) >> subpixel_bits); };
  const int x0 = std::max(first(std::min({x[0], x[1], x[2], x[3]})), box.x0);
  const int x1 = std::min(first(std::max({x[0], x[1], x[2], x[3]})) - 1, box.x1 - 1);
  const int y0 = std::max(first(std::min({y[0], y[1], y[2], y[3]})), box.y0);
  const int y1 = std::min(first(std::max({y[0], y[1], y[2], y[3]})) - 1, box.y1 - 1);
  for (int py = y0; py <= y1; ++py) {
    for (int px = x0; px <= x1; ++px) {
      bool inside = true;
      for (int k = 0; k < 4 && inside; ++k)
        inside =
            c[k] + dcdy[k] * (std::int64_t(py) << subpixel_bits) - dcdx[k] * (std::int64_t(px) << subpixel_bits) > 0;
      if (inside) visit(px, py);
    }
  }
}

// The same for a quad with corners in window coordinates, each snapped to 1/256 pixel.
template <class Visit>
void for_each_quad_pixel(const std::array<glm::vec2, 4>& corners, const PixelBox& box, Visit&& visit) {
  std::int64_t x[4], y[4];
  for (int k = 0; k < 4; ++k) {
    x[k] = to_fixed(corners[std::size_t(k)].x - 0.5f);
    y[k] = to_fixed(corners[std::size_t(k)].y - 0.5f);
  }
  for_each_fixed_quad_pixel(x, y, box, visit);
}

// A line of a multisample draw, as llvmpipe draws lines with multisampling
// on (lp_setup_line.c, line_rectangular): the rectangle of the line's length
// and `width` around it, its end points and its half-width offset
// (perpendicular to the line) each snapped to 1/256 pixel. A fragment's
// depth and its weights run along the line (the part of the way from a to b
// that a point projects to, not clamped), the weights perspective-correct:
// the depth at the pixel's centre, the weights at `attribute_centre` within
// the pixel (its own centre where the window was moved to a sample).
template <class Emit>
void rectangular_line_fragments(glm::vec4 a, glm::vec4 b, float width, glm::vec2 attribute_centre, const PixelBox& box,
                                Emit&& emit) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float length_squared = dx * dx + dy * dy;
  if (length_squared == 0) return;
  const float scale = 0.5f * width / std::sqrt(length_squared);
  const std::int64_t tx = to_fixed(-dy * scale), ty = to_fixed(dx * scale);
  const std::int64_t ax = to_fixed(a.x - 0.5f), ay = to_fixed(a.y - 0.5f);
  const std::int64_t bx = to_fixed(b.x - 0.5f), by = to_fixed(b.y - 0.5f);
  std::int64_t x[4] = {ax - tx, bx - tx, bx + tx, ax + tx};
  std::int64_t y[4] = {ay - ty, by - ty, by + ty, ay + ty};
  for_each_fixed_quad_pixel(x, y, box, [&](int px, int py) {
    auto along = [&](glm::vec2 centre) {
      return ((float(px) + centre.x - a.x) * dx + (float(py) + centre.y - a.y) * dy) / length_squared;
    };
    SmoothFragment f;
    f.x = px;
    f.y = py;
    f.depth = a.z + along(glm::vec2(0.5f)) * (b.z - a.z);
    const float t = along(attribute_centre);
    const float wa = (1 - t) * a.w, wb = t * b.w;
    f.weights[1] = wa + wb != 0 ? wb / (wa + wb) : t;
    f.weights[0] = 1 - f.weights[1];
    emit(f);
  });
}

// A smooth point of diameter `size` at window position `centre`: a square of
// half side r (1 up to size 2, size / 2 beyond, and size / 2 whatever the
// size when it comes per vertex, as from point attenuation) whose varying
// (s, t) runs from -1 to 1. A fragment with d = s^2 + t^2 > 1 is dropped. A
// Mesa quirk reproduced on purpose: its NIR version of the coverage
// (nir_lower_aapoint_fs) has the comparison of the older TGSI code the wrong
// way round, so the ring k < d <= 1 (k = (1 - 1/r)^2) keeps the fragment's
// alpha, and the disc inside it multiplies it by (1 - d) / (1 - k) >= 1
// (clamped to 1 later with the colour): an opaque point has hard edges.
template <class Emit>
void smooth_point_fragments(glm::vec2 centre, float depth, float size, bool size_per_vertex, const PixelBox& box,
                            Emit&& emit) {
  const float r = size_per_vertex || size > 2 ? 0.5f * size : 1.0f;
  float k = 1.0f / r;
  k = 1.0f - 2.0f * k + k * k;
  const float inverse_ring = 1.0f / (1.0f - k);
  const std::array<glm::vec2, 4> corners{glm::vec2(centre.x - r, centre.y - r), glm::vec2(centre.x + r, centre.y - r),
                                         glm::vec2(centre.x + r, centre.y + r), glm::vec2(centre.x - r, centre.y + r)};
  for_each_quad_pixel(corners, box, [&](int px, int py) {
    const float s = (float(px) + 0.5f - centre.x) / r, t = (float(py) + 0.5f - centre.y) / r;
    const float d = s * s + t * t;
    if (d > 1) return;
    SmoothFragment f;
    f.x = px;
    f.y = py;
    f.depth = depth;
    f.coverage = k >= d ? (1 - d) * inverse_ring : 1.0f;
    emit(f);
  });
}

// A smooth line of width `width` between window positions a and b (their
// pos.w being 1 / clip w): a rectangle half a pixel longer than the line at
// each end and of half width hw = 1 (up to width 1) or width / 2 + 1/2, split
// into the triangles (v2, v1, v0) and (v3, v1, v2). Its varying holds the
// signed distance across, from -hw to hw, and along, from -hl to hl
// (hl = length / 2 + 1/2, or twice half the length under one pixel, Mesa's
// rule for short segments), interpolated with perspective; the coverage is
// clamp(hw - |across|) * clamp(hl - |along|), a ramp one pixel wide inside
// each edge. The vertex attributes stretch over the longer rectangle as in
// Mesa (its corners carry the end points' values).
//
// The quad is built from the end points in one order whichever way the line
// was given, so that an edge drawn twice (a wire shape's faces share their
// edges) gives the same fragments and depths, and the depth test (GL_LESS)
// keeps the second from blending over the first, as Mesa's 24-bit depth
// buffer does with its nearly equal depths.
template <class Emit>
void smooth_line_fragments(glm::vec4 a, glm::vec4 b, float width, const PixelBox& box, Emit&& emit) {
  const bool reversed = b.x < a.x || (b.x == a.x && b.y < a.y);
  if (reversed) std::swap(a, b);
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float angle = std::atan2(dy, dx);
  const float cos_a = std::cos(angle), sin_a = std::sin(angle);
  const float half_length = 0.5f * std::sqrt(dx * dx + dy * dy);
  const float hl = half_length < 0.5f ? 2.0f * half_length : half_length + 0.5f;
  const float hw = width <= 1 ? 1.0f : 0.5f * width + 0.5f;
  constexpr float tl = 0.5f;
  struct QuadVertex {
    glm::vec2 pos;
    float across, along, depth, inv_w;
    bool second;  // carries b's attributes
  };
  // Mesa builds the quad in its window coordinates, y down (the state
  // tracker flips the viewport), so its v0 lies on the right of the line
  // seen with y up; the diagonal between the triangles, which perspective
  // interpolation shows, follows from that.
  const QuadVertex v[4] = {
      {{a.x - tl * cos_a + hw * sin_a, a.y - tl * sin_a - hw * cos_a}, -hw, -hl, a.z, a.w, false},
      {{a.x - tl * cos_a - hw * sin_a, a.y - tl * sin_a + hw * cos_a}, hw, -hl, a.z, a.w, false},
      {{b.x + tl * cos_a + hw * sin_a, b.y + tl * sin_a - hw * cos_a}, -hw, hl, b.z, b.w, true},
      {{b.x + tl * cos_a - hw * sin_a, b.y + tl * sin_a + hw * cos_a}, hw, hl, b.z, b.w, true},
  };
  const int triangles[2][3] = {{2, 1, 0}, {3, 1, 2}};
  auto barycentric = [&](const int* tri, glm::vec2 p, float* out) {
    const glm::vec2 p0 = v[tri[0]].pos, p1 = v[tri[1]].pos, p2 = v[tri[2]].pos;
    const float area = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
    out[1] = ((p.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p.y - p0.y)) / area;
    out[2] = ((p1.x - p0.x) * (p.y - p0.y) - (p.x - p0.x) * (p1.y - p0.y)) / area;
    out[0] = 1 - out[1] - out[2];
  };
  const std::array<glm::vec2, 4> corners{v[0].pos, v[2].pos, v[3].pos, v[1].pos};
  for_each_quad_pixel(corners, box, [&](int px, int py) {
    const glm::vec2 centre(float(px) + 0.5f, float(py) + 0.5f);
    float bary[3];
    const int* tri = triangles[0];
    barycentric(tri, centre, bary);
    if (bary[0] < 0 || bary[1] < 0 || bary[2] < 0) {
      tri = triangles[1];
      barycentric(tri, centre, bary);
    }
    float across = 0, along = 0, depth = 0, sum = 0, second = 0;
    for (int i = 0; i < 3; ++i) {
      const QuadVertex& q = v[tri[i]];
      const float w = bary[i] * q.inv_w;
      across += w * q.across;
      along += w * q.along;
      sum += w;
      if (q.second) second += w;
      depth += bary[i] * q.depth;
    }
    across /= sum;
    along /= sum;
    SmoothFragment f;
    f.x = px;
    f.y = py;
    f.depth = depth;
    f.coverage = std::clamp(hw - std::fabs(across), 0.0f, 1.0f) * std::clamp(hl - std::fabs(along), 0.0f, 1.0f);
    f.weights[1] = second / sum;
    f.weights[0] = 1 - f.weights[1];
    if (reversed) std::swap(f.weights[0], f.weights[1]);
    emit(f);
  });
}

}  // namespace glint::render::detail
