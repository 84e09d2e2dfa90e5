// The probe of pixel_probe.h: the triangle at a pixel found in clip space
// (so that triangles crossing the eye's plane need no clipping), and its
// shading through the same lighting calls as the vertex, primitive and
// raster stages make.
#include <glint/render/pixel_probe.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "assembly.h"
#include "clipping.h"

namespace glint::render {
namespace {

glm::vec3 normalized_or_zero(const glm::vec3& n) {
  const float length = glm::length(n);
  return length > 0 ? n / length : n;
}

// The weights (sum 1) of the clip-space point of triangle `c` that projects
// to NDC (x, y): solving sum l_i (x_i - x w_i) = sum l_i (y_i - y w_i) = 0,
// sum l_i = 1. Weights in clip space are perspective-correct in the window.
std::optional<glm::dvec3> clip_weights(const glm::dvec4 (&c)[3], double x, double y) {
  const glm::dvec3 a(c[0].x - x * c[0].w, c[1].x - x * c[1].w, c[2].x - x * c[2].w);
  const glm::dvec3 b(c[0].y - y * c[0].w, c[1].y - y * c[1].w, c[2].y - y * c[2].w);
  const glm::dvec3 l = glm::cross(a, b);
  const double sum = l.x + l.y + l.z;
  if (sum == 0 || !std::isfinite(sum)) return std::nullopt;
  return l / sum;
}

// Whether the rasterizer fills pixel (px, py) of a triangle at window
// positions `p`: its edge functions on the 1/256-pixel grid, with the same
// rule for pixel centres on an edge (setup.h's add_triangle).
bool fills_pixel(const glm::vec4 (&p)[3], int px, int py) {
  std::int64_t fx[3], fy[3];
  for (int i = 0; i < 3; ++i) {
    fx[i] = detail::to_fixed(p[i].x);
    fy[i] = detail::to_fixed(p[i].y);
  }
  const std::int64_t area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
  if (area == 0) return false;
  if (area < 0) {
    std::swap(fx[1], fx[2]);
    std::swap(fy[1], fy[2]);
  }
  const std::int64_t cx = std::int64_t(px) * detail::subpixel_one + detail::subpixel_one / 2;
  const std::int64_t cy = std::int64_t(py) * detail::subpixel_one + detail::subpixel_one / 2;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const std::int64_t dx = fx[j] - fx[i], dy = fy[j] - fy[i];
    const std::int64_t bias = (dy < 0 || (dy == 0 && dx > 0)) ? 0 : 1;
    if (-dy * (cx - fx[i]) + dx * (cy - fy[i]) - bias < 0) return false;
  }
  return true;
}

}  // namespace

std::optional<TriangleAtPixel> triangle_at_pixel(const DrawState& state, const MeshView& mesh,
                                                 std::span<const geometry::PrimitiveRange> ranges, float x, float y,
                                                 float nearer_than) {
  const Viewport& vp = state.viewport;
  if (vp.width <= 0 || vp.height <= 0) return std::nullopt;
  const double ndc_x = (double(x) - vp.x) / (0.5 * vp.width) - 1;
  const double ndc_y = (double(y) - vp.y) / (0.5 * vp.height) - 1;
  const int pixel_x = int(std::floor(x)), pixel_y = int(std::floor(y));
  // The vertex stage's clip and window coordinates, in its float arithmetic.
  const glm::mat4 mvp = state.projection * state.modelview;
  const detail::Viewing view{float(vp.x),
                             float(vp.y),
                             0.5f * float(vp.width),
                             0.5f * float(vp.height),
                             0.5f * (state.depth_far - state.depth_near),
                             0.5f * (state.depth_far + state.depth_near)};
  const double depth_scale = 0.5 * (double(state.depth_far) - state.depth_near);
  const double depth_offset = 0.5 * (double(state.depth_far) + state.depth_near);

  std::optional<TriangleAtPixel> best;
  for (std::size_t r = 0; r < ranges.size(); ++r) {
    const geometry::PrimitiveRange& range = ranges[r];
    if (!geometry::is_polygonal(range.type)) continue;
    const std::uint32_t* idx = mesh.indices.data() + range.first;
    std::uint32_t number = 0;
    detail::assemble_triangles(range.type, range.count, 0, range.count, [&](const detail::AssembledTriangle& t) {
      const std::uint32_t triangle = number++;
      const std::uint32_t corner[3] = {idx[t.a], idx[t.b], idx[t.c]};
      glm::vec4 clip[3];
      glm::dvec4 exact[3];
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        clip[k] = mvp * glm::vec4(mesh.positions[corner[k]], 1.0f);
        exact[k] = glm::dvec4(clip[k]);
        for (int plane = 0; plane < detail::frustum_planes; ++plane)
          inside = inside && detail::plane_distance(clip[k], plane) >= 0;
      }
      const auto weights = clip_weights(exact, ndc_x, ndc_y);
      if (!weights) return;
      const glm::dvec4 point = weights->x * exact[0] + weights->y * exact[1] + weights->z * exact[2];
      bool front_facing;
      if (inside) {
        // Unclipped, as the primitive stage and set-up see it: facing from
        // the float window area, coverage on the fixed-point grid.
        glm::vec4 window[3];
        for (int k = 0; k < 3; ++k) window[k] = detail::window_position(clip[k], view);
        float area = 0;
        for (int k = 0; k < 3; ++k) {
          const glm::vec4& a = window[k];
          const glm::vec4& b = window[(k + 1) % 3];
          area += a.x * b.y - b.x * a.y;
        }
        if (area == 0 || !fills_pixel(window, pixel_x, pixel_y)) return;
        front_facing = (state.front_face == Winding::ccw) == (area > 0);
      } else {
        // Crossing the view volume's planes: the clipped polygon keeps the
        // triangle's orientation, the sign of det(x, y, w) of its corners.
        if (weights->x < 0 || weights->y < 0 || weights->z < 0) return;
        if (!(point.w > 0) || point.z < -point.w || point.z > point.w) return;
        const double orientation = glm::dot(glm::dvec3(exact[0].x, exact[1].x, exact[2].x),
                                            glm::cross(glm::dvec3(exact[0].y, exact[1].y, exact[2].y),
                                                       glm::dvec3(exact[0].w, exact[1].w, exact[2].w)));
        if (orientation == 0) return;
        front_facing = (state.front_face == Winding::ccw) == (orientation > 0);
      }
      if (state.cull && (state.cull_face == Face::front_and_back || (state.cull_face == Face::back) != front_facing))
        return;
      if ((front_facing ? state.polygon_front : state.polygon_back) != PolygonMode::fill) return;
      const auto depth = float(point.z / point.w * depth_scale + depth_offset);
      if (state.depth_test && !(depth < (best ? best->depth : nearer_than))) return;
      TriangleAtPixel hit;
      hit.range = r;
      hit.triangle = triangle;
      hit.vertices = {corner[0], corner[1], corner[2]};
      hit.provoking = idx[t.provoking];
      if (t.polygon_count == 0)
        hit.polygon.assign(corner, corner + 3);
      else
        hit.polygon.assign(idx + t.polygon_first, idx + t.polygon_first + t.polygon_count);
      hit.weights = {float(weights->x), float(weights->y), float(weights->z)};
      hit.depth = depth;
      hit.back_facing = !front_facing;
      best = std::move(hit);
    });
  }
  return best;
}

namespace {

// The material of one side with GL_COLOR_MATERIAL applied, as every stage applies it.
Material side_material(const DrawState& state, bool back, const glm::vec4& color) {
  Material material = back ? state.back_material : state.front_material;
  if (state.color_material)
    apply_color_material(state.color_material_face, state.color_material_mode, back, color, material);
  return material;
}

}  // namespace

PixelShade shade_at_pixel(const DrawState& state, const MeshView& mesh, const TriangleAtPixel& hit) {
  PixelShade shade;
  shade.shading = state.shading;
  shade.lit = state.lighting.enabled;
  const bool back = shade.lit && hit.back_facing && state.lighting.model.two_sided;
  shade.two_sided_back = back;
  const glm::mat3 to_eye_normal = normal_matrix(state.modelview);
  auto corner_of = [&](std::uint32_t i) {
    ShadedCorner c;
    c.vertex = i;
    const glm::vec4 eye = state.modelview * glm::vec4(mesh.positions[i], 1.0f);
    c.eye_position = glm::vec3(eye);
    c.normal = normalized_or_zero(to_eye_normal * (mesh.normals.empty() ? state.current_normal : mesh.normals[i]));
    c.vertex_color = mesh.colors.empty() ? state.current_color : mesh.colors[i];
    c.color = c.vertex_color;
    // Phong shading lights pixels, not vertices.
    if (shade.lit && state.shading != Shading::phong) {
      c.terms = illumination_terms(state.lighting, side_material(state, back, c.vertex_color), c.eye_position,
                                   back ? -c.normal : c.normal);
      c.color = c.terms->color;
    }
    return c;
  };
  for (int k = 0; k < 3; ++k) shade.corners[std::size_t(k)] = corner_of(hit.vertices[std::size_t(k)]);
  const float* w = hit.weights.data();

  if (state.shading == Shading::flat) {
    if (!shade.lit || state.flat_point == FlatPoint::provoking) {
      const ShadedCorner provoking = corner_of(hit.provoking);
      shade.terms = provoking.terms;
      shade.color = provoking.color;
      return shade;
    }
    // The primitive stage's centroid: the corners' mean position, colour and normal (renormalised).
    glm::vec3 centre(0), normal(0);
    glm::vec4 color(0);
    for (std::uint32_t i : hit.polygon) {
      const ShadedCorner c = corner_of(i);
      centre += c.eye_position;
      normal += c.normal;
      color += c.vertex_color;
    }
    centre /= float(hit.polygon.size());
    color /= float(hit.polygon.size());
    normal = normalized_or_zero(normal);
    shade.terms = illumination_terms(state.lighting, side_material(state, back, color), centre, back ? -normal : normal);
    shade.color = shade.terms->color;
    return shade;
  }
  if (state.shading == Shading::phong && shade.lit) {
    // The raster stage's: position and vertex colour interpolated, the normal by interpolate_normal.
    glm::vec3 eye(0);
    glm::vec3 normals[3];
    glm::vec4 vertex_color(0);
    for (int k = 0; k < 3; ++k) {
      eye += w[k] * shade.corners[std::size_t(k)].eye_position;
      normals[k] = shade.corners[std::size_t(k)].normal;
      vertex_color += w[k] * shade.corners[std::size_t(k)].vertex_color;
    }
    const glm::vec3 normal = interpolate_normal(normals, w, 3);
    shade.terms =
        illumination_terms(state.lighting, side_material(state, back, vertex_color), eye, back ? -normal : normal);
    shade.color = shade.terms->color;
    return shade;
  }
  for (int k = 0; k < 3; ++k) shade.color += w[k] * shade.corners[std::size_t(k)].color;
  return shade;
}

}  // namespace glint::render
