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
enum class TextureEnvMode { modulate, replace, decal, blend, add, combine };

// The components a texture's internal format has (its base format), which
// decide how each environment mode uses the texel (GL 1.3 tables 3.22-3.23).
// Texels are kept as GL converts them to RGBA: alpha (0, 0, 0, A),
// luminance (L, L, L, 1), luminance-alpha (L, L, L, A), intensity (I, I, I, I).
enum class TextureBase { alpha, luminance, luminance_alpha, intensity, rgb, rgba };

// GL_COMBINE (GL 1.3, ARB_texture_env_combine and _dot3): each of the RGB
// and alpha results is a function of up to three arguments, each a source
// (the texel, the constant colour, the primary colour or the previous unit's
// result, which for the only unit is the primary colour) taken as its
// colour, alpha, or one minus either; then scaled by 1, 2 or 4 and clamped.
enum class CombineFunction { replace, modulate, add, add_signed, interpolate, subtract, dot3_rgb, dot3_rgba };
enum class CombineSource { texture, constant, primary_color, previous };
enum class CombineOperand { src_color, one_minus_src_color, src_alpha, one_minus_src_alpha };

struct Combine {
  CombineFunction rgb = CombineFunction::modulate, alpha = CombineFunction::modulate;
  std::array<CombineSource, 3> rgb_source{CombineSource::texture, CombineSource::previous, CombineSource::constant};
  std::array<CombineSource, 3> alpha_source{CombineSource::texture, CombineSource::previous, CombineSource::constant};
  std::array<CombineOperand, 3> rgb_operand{CombineOperand::src_color, CombineOperand::src_color,
                                            CombineOperand::src_alpha};
  std::array<CombineOperand, 3> alpha_operand{CombineOperand::src_alpha, CombineOperand::src_alpha,
                                              CombineOperand::src_alpha};
  float rgb_scale = 1, alpha_scale = 1;
};

// glTexEnv's state for the texture unit.
struct TextureEnv {
  TextureEnvMode mode = TextureEnvMode::modulate;
  glm::vec4 color{0, 0, 0, 0};  // GL_TEXTURE_ENV_COLOR, in [0, 1]
  Combine combine;              // for TextureEnvMode::combine
};

struct Texture {
  std::vector<Image8> levels;  // RGBA8 images, level 0 first; each level halves the size
  Wrap wrap_s = Wrap::repeat, wrap_t = Wrap::repeat;
  Filter min_filter = Filter::nearest_mipmap_linear;  // OpenGL's default
  Filter mag_filter = Filter::linear;
  glm::vec4 border{0, 0, 0, 0};
  TextureBase base = TextureBase::rgba;  // level 0's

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

// Combines a fragment's colour with a texel of a texture of `base` format as
// glTexEnv says.
glm::vec4 apply_texture_env(const TextureEnv& env, TextureBase base, const glm::vec4& fragment,
                            const glm::vec4& texel);
// The same for an RGBA texture.
glm::vec4 apply_texture_env(TextureEnvMode mode, const glm::vec4& fragment, const glm::vec4& texel,
                            const glm::vec4& env_color);

}  // namespace glint::render
