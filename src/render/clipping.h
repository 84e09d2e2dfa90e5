#pragma once
// Part of stage 2: clipping in homogeneous clip space against the six
// frustum planes and the user clip planes, and the viewport mapping of
// what is left (the vertex stage maps the vertices inside them all).

#include <algorithm>
#include <cstddef>
#include <cstdint>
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

// Signed distance to plane `plane` of `planes`: the view volume's first,
// then the user clip planes, all in clip space.
inline float clip_distance(const ClipPlanes& planes, const glm::vec4& c, int plane) {
  if (plane < frustum_planes) return plane_distance(c, plane);
  const glm::vec4& p = planes.user[std::size_t(plane - frustum_planes)];
  return p.x * c.x + p.y * c.y + p.z * c.z + p.w * c.w;
}

// The planes a clip-space position is outside, a bit per plane.
inline std::uint32_t outcode(const ClipPlanes& planes, const glm::vec4& c) {
  std::uint32_t code = 0;
  for (int plane = 0; plane < frustum_planes; ++plane)
    if (plane_distance(c, plane) < 0) code |= 1u << plane;
  for (int plane = frustum_planes; plane < planes.count; ++plane)
    if (clip_distance(planes, c, plane) < 0) code |= 1u << plane;
  return code;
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
  w.front_secondary = v.front_secondary;
  w.back_secondary = v.back_secondary;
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
  r.front_secondary = a.front_secondary + t * (b.front_secondary - a.front_secondary);
  r.back_secondary = a.back_secondary + t * (b.back_secondary - a.back_secondary);
  for (std::size_t u = 0; u < r.tex.size(); ++u) r.tex[u] = a.tex[u] + t * (b.tex[u] - a.tex[u]);
  r.fog = a.fog + t * (b.fog - a.fog);
  return r;
}

// The window-space vertex a fraction t of the way from a to b, every
// attribute linearly (a stippled line's pieces, as Mesa's draw module cuts them).
inline WindowVertex lerp_window(const WindowVertex& a, const WindowVertex& b, float t) {
  WindowVertex r;
  r.pos = a.pos + t * (b.pos - a.pos);
  r.front = a.front + t * (b.front - a.front);
  r.back = a.back + t * (b.back - a.back);
  r.color = a.color + t * (b.color - a.color);
  r.eye = a.eye + t * (b.eye - a.eye);
  r.normal = a.normal + t * (b.normal - a.normal);
  r.front_secondary = a.front_secondary + t * (b.front_secondary - a.front_secondary);
  r.back_secondary = a.back_secondary + t * (b.back_secondary - a.back_secondary);
  for (std::size_t u = 0; u < r.tex.size(); ++u) r.tex[u] = a.tex[u] + t * (b.tex[u] - a.tex[u]);
  r.fog = a.fog + t * (b.fog - a.fog);
  return r;
}

// Sutherland-Hodgman against every plane; the polygon is replaced by its clipped version.
inline void clip_polygon(std::vector<ShadedVertex>& polygon, std::vector<ShadedVertex>& scratch,
                         const ClipPlanes& planes) {
  for (int plane = 0; plane < planes.count && !polygon.empty(); ++plane) {
    bool all_inside = true;
    for (const auto& v : polygon) all_inside = all_inside && clip_distance(planes, v.clip, plane) >= 0;
    if (all_inside) continue;
    scratch.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const ShadedVertex& a = polygon[i];
      const ShadedVertex& b = polygon[(i + 1) % polygon.size()];
      const float da = clip_distance(planes, a.clip, plane);
      const float db = clip_distance(planes, b.clip, plane);
      if (da >= 0) scratch.push_back(a);
      if ((da >= 0) != (db >= 0)) scratch.push_back(lerp_vertex(a, b, da / (da - db)));
    }
    polygon.swap(scratch);
  }
}

// Liang-Barsky on a segment in clip space; false if nothing is left.
inline bool clip_segment(ShadedVertex& a, ShadedVertex& b, const ClipPlanes& planes) {
  float t0 = 0, t1 = 1;
  for (int plane = 0; plane < planes.count; ++plane) {
    const float da = clip_distance(planes, a.clip, plane);
    const float db = clip_distance(planes, b.clip, plane);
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
