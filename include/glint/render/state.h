#pragma once
// The fixed-function state one draw call uses: what glLight, glLightModel,
// glMaterial, glShadeModel, glCullFace, glFrontFace and the matrix stacks set
// in OpenGL 1.x. Every default is OpenGL's own.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glint/render/texture.h>

namespace glint::render {

// GL_LIGHTi. The position and spot direction are in EYE coordinates, as GL
// stores them after transforming by the modelview matrix in force at glLight.
struct Light {
  glm::vec4 ambient{0, 0, 0, 1};
  glm::vec4 diffuse{1, 1, 1, 1};  // GL's default for GL_LIGHT0 (others: 0); scenes default to 1
  glm::vec4 specular{1, 1, 1, 1};
  glm::vec4 position{0, 0, 1, 0};  // w = 0: directional
  glm::vec3 spot_direction{0, 0, -1};
  float spot_exponent = 0;
  float spot_cutoff = 180;  // degrees; 180 = not a spotlight
  float constant_attenuation = 1;
  float linear_attenuation = 0;
  float quadratic_attenuation = 0;
};

// glMaterial for one side.
struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
  glm::vec4 specular{0, 0, 0, 1};
  glm::vec4 emission{0, 0, 0, 1};
  float shininess = 0;
};

// The two sides' materials of a vertex that has its own (glMaterial
// between glBegin and glEnd).
struct FaceMaterials {
  Material front;
  Material back;
};

enum class SpecularModel {
  halfway,     // N.H with H = normalise(L + V): OpenGL's (Blinn's) model
  reflection,  // R.V with R = 2(N.L)N - L: Phong's original
};

// glLightModel, plus the choice of specular model.
struct LightModel {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  bool local_viewer = false;
  bool two_sided = false;
  // GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR: the specular
  // terms are a secondary colour, added after texturing (render::illuminate_separate).
  bool separate_specular = false;
  SpecularModel specular = SpecularModel::halfway;
};

struct Lighting {
  bool enabled = false;
  LightModel model;
  std::vector<Light> lights;  // every entry is an enabled light
};

enum class Shading {
  flat,     // one colour per polygon (GL_FLAT)
  gouraud,  // colours computed at vertices, interpolated (GL_SMOOTH)
  phong,    // normals interpolated, illumination at every pixel
};

enum class FlatPoint {
  provoking,  // illumination of GL's provoking vertex (matches GL_FLAT)
  centroid,   // illumination at the polygon's centre with its averaged normal
};

enum class Face { front, back, front_and_back };

// glColorMaterial: which material property follows the current colour.
enum class ColorMaterialMode { emission, ambient, diffuse, specular, ambient_and_diffuse };

// glPolygonMode.
enum class PolygonMode { point, line, fill };

// A comparison of the fragment's value with a reference (GL_NEVER ..
// GL_ALWAYS, in GL's order).
enum class CompareFunc { never, less, equal, less_or_equal, greater, not_equal, greater_or_equal, always };

inline bool compare(CompareFunc func, float value, float reference) {
  switch (func) {
    case CompareFunc::never: return false;
    case CompareFunc::less: return value < reference;
    case CompareFunc::equal: return value == reference;
    case CompareFunc::less_or_equal: return value <= reference;
    case CompareFunc::greater: return value > reference;
    case CompareFunc::not_equal: return value != reference;
    case CompareFunc::greater_or_equal: return value >= reference;
    case CompareFunc::always: return true;
  }
  return true;
}
enum class Winding { ccw, cw };

// glBlendFunc's factors.
enum class BlendFactor {
  zero,
  one,
  src_color,
  one_minus_src_color,
  dst_color,
  one_minus_dst_color,
  src_alpha,
  one_minus_src_alpha,
  dst_alpha,
  one_minus_dst_alpha,
  src_alpha_saturate,  // (f, f, f, 1) with f = min(source alpha, 1 - destination alpha); source only
};

struct Blend {
  bool enabled = false;  // GL_BLEND
  BlendFactor source = BlendFactor::one;
  BlendFactor destination = BlendFactor::zero;
};

struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

// glFog: the fog factor f of a fragment at fog coordinate z mixes its RGB
// with the fog colour, f colour + (1 - f) fog colour, before the alpha test.
enum class FogMode { linear, exp, exp2 };

struct Fog {
  bool enabled = false;  // GL_FOG
  FogMode mode = FogMode::exp;
  float density = 1, start = 0, end = 1;
  glm::vec4 color{0, 0, 0, 0};  // in [0, 1]
  // The fog coordinate: the eye-space |z| of each vertex (GL_FRAGMENT_DEPTH)
  // or the vertex's own glFogCoord (GL_FOG_COORDINATE).
  bool from_depth = true;
};

// glStencilOp's actions, in the order of GL_KEEP .. GL_DECR_WRAP as stencil_op_from_gl maps them.
enum class StencilOp { keep, zero, replace, increment, decrement, invert, increment_wrap, decrement_wrap };

// The stencil test (glStencilFunc, glStencilOp, glStencilMask): only on a
// framebuffer with a stencil plane (Framebuffer::has_stencil).
struct Stencil {
  bool enabled = false;  // GL_STENCIL_TEST
  CompareFunc func = CompareFunc::always;
  std::uint8_t reference = 0;  // clamped to the 8 bits of the plane
  std::uint8_t value_mask = 0xff, write_mask = 0xff;
  StencilOp fail = StencilOp::keep, depth_fail = StencilOp::keep, depth_pass = StencilOp::keep;
};

// glLogicOp's operations on the packed source s and destination d, in GL's
// order (GL_CLEAR .. GL_SET).
enum class LogicOp {
  clear,          // 0
  and_,           // s & d
  and_reverse,    // s & ~d
  copy,           // s
  and_inverted,   // ~s & d
  noop,           // d
  xor_,           // s ^ d
  or_,            // s | d
  nor,            // ~(s | d)
  equiv,          // ~(s ^ d)
  invert,         // ~d
  or_reverse,     // s | ~d
  copy_inverted,  // ~s
  or_inverted,    // ~s | d
  nand,           // ~(s & d)
  set,            // all ones
};

// Pixels [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// The pixels of `box` (in output pixels, samples per side each) within
// `limits`: what a scissor box leaves of a framebuffer or a tile of it.
inline PixelBox pixels_within(const Viewport& box, int samples, const PixelBox& limits) {
  auto within = [](std::int64_t v, int low, int high) { return int(v < low ? low : v > high ? high : v); };
  return {within(std::int64_t(box.x) * samples, limits.x0, limits.x1),
          within(std::int64_t(box.y) * samples, limits.y0, limits.y1),
          within((std::int64_t(box.x) + box.width) * samples, limits.x0, limits.x1),
          within((std::int64_t(box.y) + box.height) * samples, limits.y0, limits.y1)};
}

// One texture unit: its bound, enabled texture (nullptr: the unit is off),
// environment, coordinate generation and texture matrix.
struct TextureUnit {
  const Texture* texture = nullptr;
  TextureEnv env;
  glm::mat4 matrix{1.0f};
  TexGen texgen;  // applied before the matrix
  // The coordinates of vertices for which the mesh has none (glMultiTexCoord's current ones).
  glm::vec4 current{0, 0, 0, 1};
};

// Everything a draw call reads. Matrices map object -> eye -> clip space.
struct DrawState {
  glm::mat4 modelview{1.0f};
  glm::mat4 projection{1.0f};
  Viewport viewport;
  float depth_near = 0, depth_far = 1;  // glDepthRange

  Lighting lighting;
  Material front_material;
  Material back_material;
  Shading shading = Shading::gouraud;
  FlatPoint flat_point = FlatPoint::provoking;

  bool cull = false;
  Face cull_face = Face::back;
  Winding front_face = Winding::ccw;
  bool depth_test = true;
  bool depth_write = true;  // glDepthMask
  CompareFunc depth_func = CompareFunc::less;  // glDepthFunc
  Stencil stencil;
  Fog fog;
  // GL_COLOR_LOGIC_OP: the colour written is logic_op of the fragment's and
  // the pixel's packed values, in place of blending.
  bool logic_op_enabled = false;
  LogicOp logic_op = LogicOp::copy;
  // glColorMask: the bits of each packed RGBA8 pixel that drawing writes
  // (0xff for red, 0xff00 green, 0xff0000 blue, 0xff000000 alpha).
  std::uint32_t color_write_mask = 0xffffffffu;
  // The alpha test (glAlphaFunc): a fragment is drawn only where its alpha,
  // before blending, compares with alpha_reference as alpha_func says.
  bool alpha_test = false;
  CompareFunc alpha_func = CompareFunc::always;
  float alpha_reference = 0;
  // glPolygonOffset for filled polygons (GL_POLYGON_OFFSET_FILL): their
  // window depth moves by factor times its largest slope plus units times
  // the depth buffer's resolution (2^-24, a 24-bit buffer's). With
  // GL_POLYGON_OFFSET_LINE and _POINT the same offset moves the edges and
  // vertices of polygons drawn in those modes (glPolygonMode).
  bool polygon_offset_fill = false;
  bool polygon_offset_line = false, polygon_offset_point = false;
  float offset_factor = 0, offset_units = 0;
  Blend blend;
  // glScissor with GL_SCISSOR_TEST: only pixels inside the box are drawn
  // (and cleared by clear_first); in output pixels, as the viewport.
  bool scissor_test = false;
  Viewport scissor;

  bool color_material = false;  // GL_COLOR_MATERIAL
  Face color_material_face = Face::front_and_back;
  ColorMaterialMode color_material_mode = ColorMaterialMode::ambient_and_diffuse;

  PolygonMode polygon_front = PolygonMode::fill;
  PolygonMode polygon_back = PolygonMode::fill;

  // The texture units, combined in order (GL_TEXTURE0 first) with the
  // fragment's colour; the first unit alone is drawn without multitexture.
  std::array<TextureUnit, max_texture_units> texture_units;
  [[nodiscard]] bool textured() const {
    for (const TextureUnit& unit : texture_units)
      if (unit.texture != nullptr) return true;
    return false;
  }

  glm::vec4 current_color{1, 1, 1, 1};  // glColor, used unlit when the mesh has no colours
  glm::vec3 current_normal{0, 0, 1};    // glNormal, used when the mesh has no normals
  // The eye-space normal (the normal times the inverse transpose of the
  // modelview's upper 3x3) is renormalised before lighting and texture
  // generation, or, without it, multiplied by normal_scale and used at the
  // length it has: GL's GL_NORMALIZE off (scale 1, so a scaling modelview
  // brightens or darkens the lighting) or GL_RESCALE_NORMAL (GL's factor).
  bool normalize_normals = true;
  float normal_scale = 1;
  float current_fog_coord = 0;          // glFogCoord, used when the mesh has no fog coordinates
  float line_width = 1;
  float point_size = 1;
  // GL_LINE_SMOOTH and GL_POINT_SMOOTH: antialiased as Mesa's llvmpipe draws
  // them; a point's size given per vertex (point attenuation) sets its
  // smooth radius to half the size even below 2, as in Mesa.
  bool line_smooth = false;
  bool point_smooth = false;
  bool point_size_per_vertex = false;
  // Drawing one sample of a multisample drawable (the GL layer draws each
  // sample in turn): window positions move by sample_offset, so that pixel
  // centres fall where the sample lies, and lines are rectangles of the
  // line's width and length (llvmpipe's line_rectangular) instead of diamond-exit lines.
  glm::vec2 sample_offset{0, 0};
  bool rectangular_lines = false;
  // The multisample fragment operations on that sample, after the alpha
  // test as llvmpipe orders them: GL_SAMPLE_ALPHA_TO_COVERAGE keeps a
  // fragment only where its alpha exceeds coverage_alpha_above (llvmpipe's
  // undithered mask: sample s of n needs alpha > s / n), and
  // GL_SAMPLE_ALPHA_TO_ONE then makes its alpha 1 before blending.
  bool alpha_to_coverage = false;
  float coverage_alpha_above = 0;
  bool alpha_to_one = false;

  // User clip planes (glClipPlane with GL_CLIP_PLANEi enabled), in eye
  // coordinates: a point is kept where dot(plane, eye position) >= 0.
  // Empty: none, and no stage pays for them.
  std::vector<glm::vec4> clip_planes;
  // glLineStipple with GL_LINE_STIPPLE: fragment k of a line is drawn where
  // bit (k / factor) % 16 of the pattern is set, k counting from each
  // segment of GL_LINES and from the start of a strip or loop.
  bool line_stipple = false;
  int line_stipple_factor = 1;
  std::uint16_t line_stipple_pattern = 0xffff;
  // glPolygonStipple with GL_POLYGON_STIPPLE: filled polygons draw only the
  // window pixels (x, y) whose bit (31 - x % 32) of row y % 32 is set (the
  // bottom row first, each row's leftmost pixel its most significant bit).
  bool polygon_stipple = false;
  std::array<std::uint32_t, 32> polygon_stipple_rows{};

  // A glClear of colour and depth to do first, tile by tile as the draw
  // reaches each tile (while the tile is in cache), instead of a pass of its own.
  bool clear_first = false;
  glm::vec4 clear_color{0, 0, 0, 0};  // in [0, 1]
  float clear_depth = 1;              // in [0, 1]
};

}  // namespace glint::render
