#pragma once
// 2D textures as OpenGL 1.x samples them: RGBA8 mipmap levels, repeat or
// clamp wrapping, nearest or linear filtering within and between levels,
// and the texture environment (GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND).

#include <array>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glint/core/image.h>

namespace glint::render {

enum class Wrap { repeat, clamp, clamp_to_edge };
enum class Filter {
  nearest,
  linear,
  nearest_mipmap_nearest,
  linear_mipmap_nearest,
  nearest_mipmap_linear,
  linear_mipmap_linear,
};
enum class TextureEnvMode { modulate, replace, decal, blend };

struct Texture {
  std::vector<Image8> levels;  // RGBA8 images, level 0 first; each level halves the size
  Wrap wrap_s = Wrap::repeat, wrap_t = Wrap::repeat;
  Filter min_filter = Filter::nearest_mipmap_linear;  // OpenGL's default
  Filter mag_filter = Filter::linear;
  glm::vec4 border{0, 0, 0, 0};

  // Whether the levels a filter needs are all present (GL's texture completeness).
  [[nodiscard]] bool complete() const;
  // Adds levels 1.. down to 1x1 by 2x2 box filtering level 0 (as gluBuild2DMipmaps).
  void generate_mipmaps();
  // The filtered colour at texture coordinate st, with `lod` the level of
  // detail (log2 of texels per pixel; <= 0 magnifies).
  [[nodiscard]] glm::vec4 sample(glm::vec2 st, float lod) const;
};

// glTexGen: each of s, t, r and q generated from the vertex, or taken from
// its texture coordinate. Planes are as GL keeps them: the eye plane already
// multiplied by the inverse of the modelview matrix in force at glTexGen.
enum class TexGenMode { object_linear, eye_linear, sphere_map, reflection_map, normal_map };

struct TexGenCoordinate {
  bool enabled = false;  // GL_TEXTURE_GEN_S ..
  TexGenMode mode = TexGenMode::eye_linear;
  glm::vec4 object_plane{0, 0, 0, 0};
  glm::vec4 eye_plane{0, 0, 0, 0};
};

struct TexGen {
  std::array<TexGenCoordinate, 4> coordinates;  // s, t, r, q

  [[nodiscard]] bool any() const {
    return coordinates[0].enabled || coordinates[1].enabled || coordinates[2].enabled || coordinates[3].enabled;
  }
  // (s, t, r, q) for a vertex at `object` (eye space: `eye`) with the eye-space
  // normal `normal`; coordinates not generated are taken from `given`.
  [[nodiscard]] glm::vec4 generate(const glm::vec4& object, const glm::vec4& eye, const glm::vec3& normal,
                                   const glm::vec4& given) const;
};

// Combines a fragment's colour with a texel as glTexEnv's mode says.
glm::vec4 apply_texture_env(TextureEnvMode mode, const glm::vec4& fragment, const glm::vec4& texel,
                            const glm::vec4& env_color);

}  // namespace glint::render
