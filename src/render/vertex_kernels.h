#pragma once
// The vertex stage of lit Gouraud draws in SIMD, a vector of vertices at a
// time, for the common case: directional lights without spotlights, an
// infinite viewer, the halfway vector's specular term, one-sided lighting.
// Each lane does the scalar stage's arithmetic in the same order (glm's
// matrix products, GL's lighting equation as DirectionalLighting evaluates
// it, powf itself, the viewport mapping), without fused multiply-adds, so
// the records are the same bits on every instruction set and the same as
// the scalar stage's.

#include <cstddef>
#include <cstdint>

namespace glint::render::detail {

// Window x or y in 1/256 pixels, rounded half away from zero.
inline std::int64_t to_fixed(float v) {
  const double scaled = double(v) * 256.0;
  return static_cast<std::int64_t>(scaled + (scaled >= 0 ? 0.5 : -0.5));
}

struct VertexLight {
  float to_light[3];  // unit direction
  float halfway[3];   // normalize(to_light + (0, 0, 1)), for the specular term
  float ambient[3], diffuse[3], specular[3];
};

struct VertexBatch {
  const float* positions = nullptr;  // 3 floats per vertex
  const float* normals = nullptr;    // 3 floats per vertex, or one normal for all
  bool normal_per_vertex = true;
  const float* colors = nullptr;  // 4 floats per vertex, or one colour for all
  bool color_per_vertex = true;
  float mvp[16];           // column-major, as glm stores it
  float normal_matrix[9];  // column-major
  // The transformed normal renormalised, or multiplied by normal_scale (DrawState's fields).
  bool normalize_normals = true;
  float normal_scale = 1;
  // The front material; the members GL_COLOR_MATERIAL tracks take the vertex colour.
  float emission[4], ambient[4], diffuse[4];
  bool tracks_emission = false, tracks_ambient = false, tracks_diffuse = false;
  // The specular term, where the material has one (its colour is never tracked here).
  bool specular = false;
  float specular_color[3], shininess = 0;
  float model_ambient[3];
  const VertexLight* lights = nullptr;
  int light_count = 0;
  float view_x, view_y, half_width, half_height, depth_scale, depth_offset;
  // Output records of 16 32-bit words per vertex; word offsets of the
  // window position (x, y, z, 1 / w: 4 floats), the fixed-point x and y
  // (2 int32), the lit colour (4 floats) and the outcode (uint32). Position
  // and fixed point are zero for vertices outside the clip volume.
  std::uint32_t* records = nullptr;
  int pos = 0, fixed = 0, color = 0, outcode = 0;
};

// Transforms and lights vertices [first, first + count).
void shade_vertices(const VertexBatch& batch, std::size_t first, std::size_t count);

}  // namespace glint::render::detail
