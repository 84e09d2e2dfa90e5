#pragma once
// Textures as OpenGL 1.x-1.4 samples them: 1D, 2D and 3D images and cube
// maps of RGBA8 mipmap levels, repeat or clamp wrapping, nearest or linear
// filtering within and between levels, depth textures compared with r
// (ARB_shadow), and the texture environment of each texture unit
// (GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE).

#include <array>
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glint/core/image.h>

namespace glint::render {

// Texture units (GL_MAX_TEXTURE_UNITS). Mesa's llvmpipe has 8; the
// Programming Guide's programs use 2, and every unit costs each textured
// vertex 16 bytes, so glint keeps 4.
inline constexpr int max_texture_units = 4;

// A comparison (state.h defines its values, GL_NEVER .. GL_ALWAYS).
enum class CompareFunc;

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
// (the texel, the constant colour, the primary colour, the previous unit's
// result, which for the first unit is the primary colour, or another unit's
// texel: GL 1.4's crossbar) taken as its colour, alpha, or one minus either;
// then scaled by 1, 2 or 4 and clamped.
enum class CombineFunction { replace, modulate, add, add_signed, interpolate, subtract, dot3_rgb, dot3_rgba };
// unit_texture + n: unit n's texel (GL_TEXTUREn of ARB_texture_env_crossbar), n < max_texture_units.
enum class CombineSource { texture, constant, primary_color, previous, unit_texture };
enum class CombineOperand { src_color, one_minus_src_color, src_alpha, one_minus_src_alpha };

inline constexpr CombineSource unit_texture_source(int unit) {
  return static_cast<CombineSource>(int(CombineSource::unit_texture) + unit);
}

struct Combine {
  CombineFunction rgb = CombineFunction::modulate, alpha = CombineFunction::modulate;
  std::array<CombineSource, 3> rgb_source{CombineSource::texture, CombineSource::previous, CombineSource::constant};
  std::array<CombineSource, 3> alpha_source{CombineSource::texture, CombineSource::previous, CombineSource::constant};
  std::array<CombineOperand, 3> rgb_operand{CombineOperand::src_color, CombineOperand::src_color,
                                            CombineOperand::src_alpha};
  std::array<CombineOperand, 3> alpha_operand{CombineOperand::src_alpha, CombineOperand::src_alpha,
                                              CombineOperand::src_alpha};
  float rgb_scale = 1, alpha_scale = 1;
  // Whether a source is another unit's texel.
  [[nodiscard]] bool reads_other_units() const {
    for (std::size_t k = 0; k < 3; ++k)
      if (rgb_source[k] >= CombineSource::unit_texture || alpha_source[k] >= CombineSource::unit_texture) return true;
    return false;
  }
};

// Each unit's texel at one fragment, for the crossbar; (0, 0, 0, 0) for a
// unit not in use, as Mesa's fixed-function shader reads one (its dummy_tex).
using UnitTexels = std::array<glm::vec4, max_texture_units>;

// glTexEnv's state for the texture unit.
struct TextureEnv {
  TextureEnvMode mode = TextureEnvMode::modulate;
  glm::vec4 color{0, 0, 0, 0};  // GL_TEXTURE_ENV_COLOR, in [0, 1]
  Combine combine;              // for TextureEnvMode::combine
};

// What a texture's images are: a 1D texture is a 2D one of height 1.
enum class TextureTarget { two_d, three_d, cube_map };

// The six faces of a cube map in GL's order (GL_TEXTURE_CUBE_MAP_POSITIVE_X ..
// _NEGATIVE_Z); Texture::levels holds the first, Texture::faces the others.
inline constexpr int cube_faces = 6;

struct Texture {
  // RGBA8 images, level 0 first; each level halves the size. A 3D level
  // keeps its slices one above the other: `depths[i]` slices of
  // levels[i].height / depths[i] rows each.
  std::vector<Image8> levels;
  TextureTarget target = TextureTarget::two_d;
  std::vector<int> depths;                                // 3D textures: each level's slices
  std::array<std::vector<Image8>, cube_faces - 1> faces;  // cube maps: -X, +Y, -Y, +Z, -Z, each as `levels`
  Wrap wrap_s = Wrap::repeat, wrap_t = Wrap::repeat, wrap_r = Wrap::repeat;
  Filter min_filter = Filter::nearest_mipmap_linear;  // OpenGL's default
  Filter mag_filter = Filter::linear;
  glm::vec4 border{0, 0, 0, 0};
  TextureBase base = TextureBase::rgba;  // level 0's (a depth texture's: as GL_DEPTH_TEXTURE_MODE says)
  // A depth texture (GL_DEPTH_COMPONENT) keeps each level's depths, rows
  // as `levels`; with `compare` (GL_COMPARE_R_TO_TEXTURE) a texel is 1
  // where r compares with the depth as compare_func says and 0 where not,
  // filtered after the comparison, as llvmpipe does.
  std::vector<std::vector<float>> depth_levels;
  bool compare = false;
  CompareFunc compare_func{};

  // Whether the levels a filter needs are all present (GL's texture
  // completeness; a cube map's faces all square, of one size).
  [[nodiscard]] bool complete() const;
  // Adds levels 1.. down to 1x1 by 2x2 box filtering level 0 (as gluBuild2DMipmaps).
  void generate_mipmaps();
  // The filtered colour at texture coordinates str (r: a 3D texture's
  // third, a cube map's direction's z, a depth comparison's reference),
  // with `lod` the level of detail (log2 of texels per pixel; <= 0 magnifies).
  [[nodiscard]] glm::vec4 sample(const glm::vec3& str, float lod) const;
  [[nodiscard]] glm::vec4 sample(glm::vec2 st, float lod) const { return sample(glm::vec3(st, 0), lod); }
  // How many texture coordinates sampling reads: s and t, or s, t and r.
  [[nodiscard]] int coordinates() const { return target != TextureTarget::two_d || compare ? 3 : 2; }
};

// A cube map's face for the direction str and the face's own (s, t) in
// [0, 1] (GL 1.3 table 3.19: the major axis picks the face; ties go to z,
// then y, as Mesa's llvmpipe breaks them).
struct CubeCoordinates {
  int face;
  glm::vec2 st;
};
CubeCoordinates cube_coordinates(const glm::vec3& str);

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

// Combines the previous unit's result (for the first unit, the fragment's
// colour) with a texel of a texture of `base` format as glTexEnv says;
// GL_COMBINE's GL_PRIMARY_COLOR is `primary`, the fragment's own colour, and
// its other units' texels are `units` (needed where env.combine.reads_other_units()).
glm::vec4 apply_texture_env(const TextureEnv& env, TextureBase base, const glm::vec4& previous, const glm::vec4& texel,
                            const glm::vec4& primary, const UnitTexels* units = nullptr);
// The same for the first unit, whose previous result is the primary colour.
inline glm::vec4 apply_texture_env(const TextureEnv& env, TextureBase base, const glm::vec4& fragment,
                                   const glm::vec4& texel) {
  return apply_texture_env(env, base, fragment, texel, fragment);
}
// The same for an RGBA texture.
glm::vec4 apply_texture_env(TextureEnvMode mode, const glm::vec4& fragment, const glm::vec4& texel,
                            const glm::vec4& env_color);

}  // namespace glint::render
