#pragma once
// Part of stage 2: clipping in homogeneous clip space against the six
// frustum planes, and the viewport mapping of what is left (the vertex
// stage maps the vertices inside them all).

#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/vec4.hpp>

#include "stages.h"

namespace glint::render::detail {

// Signed distance to the clip planes -w <= x, y, z <= w (inside when >= 0).
inline float plane_distance(const glm::vec4& c, int plane) {
  switch (plane) {
    case 0: return c.w + c.x;
    case 1: return c.w - c.x;
    case 2: return c.w + c.y;
    case 3: return c.w - c.y;
    case 4: return c.w + c.z;
    default: return c.w - c.z;
  }
}

// Window coordinates (x, y, z, 1 / w_clip) of a vertex inside the clip volume.
inline glm::vec4 window_position(const glm::vec4& clip, const Viewing& view) {
  const float inv_w = 1.0f / clip.w;
  const glm::vec3 ndc = glm::vec3(clip) * inv_w;
  return {(ndc.x + 1) * view.half_width + view.x, (ndc.y + 1) * view.half_height + view.y,
          ndc.z * view.depth_scale + view.depth_offset, inv_w};
}

inline WindowVertex to_window(const ShadedVertex& v, const Viewing& view) {
  WindowVertex w;
  w.pos = window_position(v.clip, view);
  w.front = v.front;
  w.back = v.back;
  w.color = v.color;
  w.eye = v.eye;
  w.normal = v.normal;
  w.tex = v.tex;
  w.fog = v.fog;
  return w;
}

// The vertex a fraction t of the way from a to b, every attribute linearly (in clip space).
inline ShadedVertex lerp_vertex(const ShadedVertex& a, const ShadedVertex& b, float t) {
  ShadedVertex r;
  r.clip = a.clip + t * (b.clip - a.clip);
  r.eye = a.eye + t * (b.eye - a.eye);
  r.normal = a.normal + t * (b.normal - a.normal);
  r.front = a.front + t * (b.front - a.front);
  r.back = a.back + t * (b.back - a.back);
  r.color = a.color + t * (b.color - a.color);
  r.tex = a.tex + t * (b.tex - a.tex);
  r.fog = a.fog + t * (b.fog - a.fog);
  return r;
}

// Sutherland-Hodgman against all six planes; the polygon is replaced by its clipped version.
inline void clip_polygon(std::vector<ShadedVertex>& polygon, std::vector<ShadedVertex>& scratch) {
  for (int plane = 0; plane < 6 && !polygon.empty(); ++plane) {
    bool all_inside = true;
    for (const auto& v : polygon) all_inside = all_inside && plane_distance(v.clip, plane) >= 0;
    if (all_inside) continue;
    scratch.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const ShadedVertex& a = polygon[i];
      const ShadedVertex& b = polygon[(i + 1) % polygon.size()];
      const float da = plane_distance(a.clip, plane);
      const float db = plane_distance(b.clip, plane);
      if (da >= 0) scratch.push_back(a);
      if ((da >= 0) != (db >= 0)) scratch.push_back(lerp_vertex(a, b, da / (da - db)));
    }
    polygon.swap(scratch);
  }
}

// Liang-Barsky on a segment in clip space; false if nothing is left.
inline bool clip_segment(ShadedVertex& a, ShadedVertex& b) {
  float t0 = 0, t1 = 1;
  for (int plane = 0; plane < 6; ++plane) {
    const float da = plane_distance(a.clip, plane);
    const float db = plane_distance(b.clip, plane);
    if (da < 0 && db < 0) return false;
    if (da < 0)
      t0 = std::max(t0, da / (da - db));
    else if (db < 0)
      t1 = std::min(t1, da / (da - db));
  }
  if (t0 > t1) return false;
  const ShadedVertex original_a = a;
  if (t0 > 0) a = lerp_vertex(original_a, b, t0);
  if (t1 < 1) b = lerp_vertex(original_a, b, t1);
  return true;
}

}  // namespace glint::render::detail
