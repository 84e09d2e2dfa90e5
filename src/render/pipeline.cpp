#include <glint/render/pipeline.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <sys/mman.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <glint/core/parallel.h>
#include <glint/render/lighting.h>

#include "span_kernels.h"
#include "triangle_filter.h"
#include "vertex_kernels.h"

namespace glint::render {
namespace {

using geometry::Mesh;
using geometry::Primitive;

// Per-vertex results of transform and lighting.
struct ShadedVertex {
  glm::vec4 clip;
  glm::vec3 eye;
  glm::vec3 normal;
  glm::vec4 front;  // colour for front faces (lit, or the unlit colour)
  glm::vec4 back;   // colour for back faces under two-sided lighting
  glm::vec4 color;  // the vertex's own (unlit) colour, for per-pixel colour material
  glm::vec2 tex;
};

// A vertex after clipping, in window coordinates: pos = (x, y, z, 1 / w_clip).
struct WindowVertex {
  glm::vec4 pos;
  glm::vec4 front, back, color;
  glm::vec3 eye, normal;
  glm::vec2 tex;
};

enum class Kind : std::uint8_t { point, line };  // triangles have their own TriangleSetup

struct ScreenPrimitive {
  Kind kind;
  bool back_facing = false;
  bool flat = false;
  glm::vec4 flat_front{0}, flat_back{0};
  std::array<WindowVertex, 3> v;
};

glm::vec3 safe_normalize(const glm::vec3& n) {
  const float length = glm::length(n);
  return length > 0 ? n / length : n;
}

template <class V>
V lerp_vertex(const V& a, const V& b, float t);

template <>
ShadedVertex lerp_vertex(const ShadedVertex& a, const ShadedVertex& b, float t) {
  ShadedVertex r;
  r.clip = a.clip + t * (b.clip - a.clip);
  r.eye = a.eye + t * (b.eye - a.eye);
  r.normal = a.normal + t * (b.normal - a.normal);
  r.front = a.front + t * (b.front - a.front);
  r.back = a.back + t * (b.back - a.back);
  r.color = a.color + t * (b.color - a.color);
  r.tex = a.tex + t * (b.tex - a.tex);
  return r;
}

// Signed distance to the clip planes -w <= x, y, z <= w (inside when >= 0).
float plane_distance(const glm::vec4& c, int plane) {
  switch (plane) {
    case 0: return c.w + c.x;
    case 1: return c.w - c.x;
    case 2: return c.w + c.y;
    case 3: return c.w - c.y;
    case 4: return c.w + c.z;
    default: return c.w - c.z;
  }
}

// Sutherland-Hodgman against all six planes; the polygon is replaced by its clipped version.
void clip_polygon(std::vector<ShadedVertex>& polygon, std::vector<ShadedVertex>& scratch) {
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
bool clip_segment(ShadedVertex& a, ShadedVertex& b) {
  float t0 = 0, t1 = 1;
  for (int plane = 0; plane < 6; ++plane) {
    const float da = plane_distance(a.clip, plane);
    const float db = plane_distance(b.clip, plane);
    if (da < 0 && db < 0) return false;
    if (da < 0) t0 = std::max(t0, da / (da - db));
    else if (db < 0) t1 = std::min(t1, da / (da - db));
  }
  if (t0 > t1) return false;
  const ShadedVertex original_a = a;
  if (t0 > 0) a = lerp_vertex(original_a, b, t0);
  if (t1 < 1) b = lerp_vertex(original_a, b, t1);
  return true;
}

struct Viewing {
  float x, y, half_width, half_height, depth_scale, depth_offset;
};

// Window coordinates (x, y, z, 1 / w_clip) of a vertex inside the clip volume.
glm::vec4 window_position(const glm::vec4& clip, const Viewing& view) {
  const float inv_w = 1.0f / clip.w;
  const glm::vec3 ndc = glm::vec3(clip) * inv_w;
  return {(ndc.x + 1) * view.half_width + view.x, (ndc.y + 1) * view.half_height + view.y,
          ndc.z * view.depth_scale + view.depth_offset, inv_w};
}

WindowVertex to_window(const ShadedVertex& v, const Viewing& view) {
  WindowVertex w;
  w.pos = window_position(v.clip, view);
  w.front = v.front;
  w.back = v.back;
  w.color = v.color;
  w.eye = v.eye;
  w.normal = v.normal;
  w.tex = v.tex;
  return w;
}

// Triangles of one range in GL's decomposition, each with its provoking
// vertex, and the polygon it belongs to (for centroid flat shading; a count
// of 0 means the triangle is its own polygon). The
// orders follow Mesa's draw module with the last-vertex convention, so that
// smooth shading of quads interpolates across the same diagonal.
struct AssembledTriangle {
  std::uint32_t a, b, c;   // positions in the range
  std::uint32_t provoking;
  std::uint32_t polygon_first, polygon_count;
  std::uint8_t boundary = 7;  // bits: edges a-b, b-c, c-a that are the polygon's own edges
};

// How far the assembly loop of a polygonal type advances per step (see
// assemble_triangles): a range can be split at any multiple of it.
std::uint32_t assembly_step(Primitive type) {
  switch (type) {
    case Primitive::triangles: return 3;
    case Primitive::quads: return 4;
    case Primitive::quad_strip: return 2;
    default: return 1;
  }
}

// Emits the triangles of loop positions i in [begin, end) (begin a multiple
// of assembly_step) of a range of n vertices; [0, n) is the whole range.
template <class Emit>
void assemble_triangles(Primitive type, std::uint32_t n, std::uint32_t begin, std::uint32_t end, Emit&& emit) {
  end = std::min(end, n);
  switch (type) {
    case Primitive::triangles:
      for (std::uint32_t i = begin; i < end && i + 2 < n; i += 3) emit({i, i + 1, i + 2, i + 2, 0, 0});
      break;
    case Primitive::triangle_strip:
      for (std::uint32_t i = begin; i < end && i + 2 < n; ++i) {
        if (i % 2 == 0) emit({i, i + 1, i + 2, i + 2, 0, 0});
        else emit({i + 1, i, i + 2, i + 2, 0, 0});
      }
      break;
    case Primitive::triangle_fan:
      for (std::uint32_t i = begin; i < end && i + 2 < n; ++i) emit({0, i + 1, i + 2, i + 2, 0, 0});
      break;
    case Primitive::quads:
      for (std::uint32_t i = begin; i < end && i + 3 < n; i += 4) {
        // Mesa (llvmpipe, through GLX and OSMesa alike) splits a quad along
        // its 0-2 diagonal; the provoking vertex stays the fourth (GL's rule).
        emit({i, i + 1, i + 2, i + 3, i, 4, 0b011});
        emit({i, i + 2, i + 3, i + 3, i, 4, 0b110});
      }
      break;
    case Primitive::quad_strip:
      for (std::uint32_t i = begin; i < end && i + 3 < n; i += 2) {
        emit({i + 2, i, i + 3, i + 3, i, 4, 0b100});
        emit({i, i + 1, i + 3, i + 3, i, 4, 0b011});
      }
      break;
    case Primitive::polygon:
      for (std::uint32_t i = begin; i < end && i + 2 < n; ++i) {
        const std::uint8_t closing = i + 3 == n ? 0b010 : 0;  // edge n-1 -> 0
        const std::uint8_t opening = i == 0 ? 0b100 : 0;      // edge 0 -> 1
        emit({i + 1, i + 2, 0, 0, 0, n, std::uint8_t(0b001 | closing | opening)});
      }
      break;
    default: break;
  }
}

// Replaces the material property that GL_COLOR_MATERIAL tracks with `color`.
void apply_color_material(const DrawState& state, bool back, const glm::vec4& color, Material& material) {
  const bool applies = state.color_material_face == Face::front_and_back ||
                       (state.color_material_face == Face::back) == back;
  if (!applies) return;
  switch (state.color_material_mode) {
    case ColorMaterialMode::emission: material.emission = color; break;
    case ColorMaterialMode::ambient: material.ambient = color; break;
    case ColorMaterialMode::diffuse: material.diffuse = color; break;
    case ColorMaterialMode::specular: material.specular = color; break;
    case ColorMaterialMode::ambient_and_diffuse: material.ambient = material.diffuse = color; break;
  }
}

// A triangle ready to rasterize: fixed-point edge functions, and planes
// f(px, py) = f0 + fx px + fy py giving window z, q = 1/w and each attribute
// times q at the centre of pixel (px, py), so that attributes interpolate
// perspective-correctly as plane / q.
struct Plane {
  float f0 = 0, fx = 0, fy = 0;
  // The row's part first, so that a run of pixels on one row evaluates
  // row_base + fx x with the very same arithmetic (see span_kernels.h).
  [[nodiscard]] float at(float x, float y) const { return (f0 + fy * y) + fx * x; }
  [[nodiscard]] float row_base(float y) const { return f0 + fy * y; }
};

constexpr int subpixel_bits = 8;
constexpr std::int64_t subpixel_one = std::int64_t{1} << subpixel_bits;

// Kept small (96 bytes): a draw of millions of small triangles streams
// them through memory twice, once written by set-up, once read by the tiles.
struct TriangleSetup {
  // E_k(X, Y) = ea X + eb Y + ec at fixed-point pixel centres; a pixel is
  // inside edge k when E_k >= 0 (the fill rule's bias is folded into ec).
  // Set-up only gets here for triangles whose box meets the framebuffer, so
  // their vertices (clipped to the viewport, at most 16384 x 8 samples wide)
  // lie within 2^18 pixels of it and the coefficients fit 32 bits.
  std::int32_t ea[3], eb[3];
  std::int64_t ec[3];
  int x0, y0, x1, y1;                // inclusive pixel bounds, inside the framebuffer
  Plane z, q;
  std::uint32_t first_attribute;     // index into the draw's attribute planes
  bool back_facing;
};
static_assert(sizeof(TriangleSetup) == 96);

// What each triangle interpolates, fixed for a whole draw call.
struct AttributeLayout {
  int flat = -1;    // 2 planes: the flat colour's RGBA in their first 4 floats
  int color = -1;   // 4 planes: the colour to interpolate (lit or unlit)
  int eye = -1;     // 3 planes: eye-space position (Phong)
  int normal = -1;  // 3 planes: eye-space normal (Phong)
  int vertex_color = -1;  // 4 planes: vertex colour for per-pixel colour material
  int tex = -1;     // 2 planes: texture coordinates
  int count = 0;
};

// Per-pixel Phong shading by the SIMD span kernel, for draws it covers:
// directional lights without spotlights, no colour material, texture or
// blending. The material is folded into each light's terms once per draw.
struct PhongSide {
  std::vector<detail::PhongLight> lights;
  float base[3] = {0, 0, 0};
  std::uint8_t alpha = 255;
  float shininess = 0;
};

struct PhongTerms {
  bool enabled = false;
  bool local_viewer = false, reflection = false, two_sided = false;
  PhongSide front, back;
};

PhongSide phong_side(const Lighting& lighting, const Material& m) {
  PhongSide side;
  glm::vec3 base = glm::vec3(m.emission) + glm::vec3(m.ambient) * glm::vec3(lighting.model.ambient);
  for (const Light& light : lighting.lights) {
    base += glm::vec3(m.ambient) * glm::vec3(light.ambient);
    detail::PhongLight terms;
    const glm::vec3 to_light = glm::normalize(glm::vec3(light.position));
    const glm::vec3 halfway = glm::normalize(to_light + glm::vec3(0, 0, 1));
    const glm::vec3 diffuse = glm::vec3(m.diffuse) * glm::vec3(light.diffuse);
    const glm::vec3 specular = glm::vec3(m.specular) * glm::vec3(light.specular);
    for (int k = 0; k < 3; ++k) {
      terms.to_light[k] = to_light[k];
      terms.halfway[k] = halfway[k];
      terms.diffuse[k] = diffuse[k];
      terms.specular[k] = specular[k];
    }
    side.lights.push_back(terms);
  }
  for (int k = 0; k < 3; ++k) side.base[k] = base[k];
  side.alpha = to_unorm8(std::clamp(m.diffuse.a, 0.0f, 1.0f));
  side.shininess = m.shininess;
  return side;
}

PhongTerms phong_terms(const DrawState& state, const AttributeLayout& layout) {
  PhongTerms terms;
  if (layout.eye < 0 || layout.vertex_color >= 0 || state.texture != nullptr || state.blend.enabled) return terms;
  for (const Light& light : state.lighting.lights)
    if (light.position.w != 0 || light.spot_cutoff != 180) return terms;
  terms.enabled = true;
  terms.local_viewer = state.lighting.model.local_viewer;
  terms.reflection = state.lighting.model.specular == SpecularModel::reflection;
  terms.two_sided = state.lighting.model.two_sided;
  terms.front = phong_side(state.lighting, state.front_material);
  if (terms.two_sided) terms.back = phong_side(state.lighting, state.back_material);
  return terms;
}

// GL's lighting of one vertex for the common case of directional lights
// without spotlights and an infinite viewer with the halfway vector: the
// arithmetic of render::illuminate, in the same order (so the same bits),
// with the directions that do not depend on the vertex computed once per
// draw and the specular term left out where a zero factor makes it zero.
class DirectionalLighting {
 public:
  static bool applies(const Lighting& lighting) {
    if (lighting.model.local_viewer || lighting.model.specular != SpecularModel::halfway) return false;
    for (const Light& light : lighting.lights)
      if (light.position.w != 0 || light.spot_cutoff != 180) return false;
    return true;
  }

  explicit DirectionalLighting(const Lighting& lighting) : lighting_(lighting) {
    for (const Light& light : lighting.lights) {
      const glm::vec3 to_light = glm::normalize(glm::vec3(light.position));
      to_light_.push_back(to_light);
      halfway_.push_back(glm::normalize(to_light + glm::vec3(0, 0, 1)));
    }
  }

  // A zero specular colour makes every specular term zero: they are skipped.
  static bool has_specular(const Material& material) {
    return material.specular.r != 0 || material.specular.g != 0 || material.specular.b != 0;
  }

  // Light i's direction in eye space, normalised.
  [[nodiscard]] const glm::vec3& to_light(std::size_t i) const { return to_light_[i]; }

  [[nodiscard]] glm::vec4 illuminate(const Material& material, const glm::vec3& normal) const {
    glm::vec3 color = glm::vec3(material.emission) + glm::vec3(material.ambient) * glm::vec3(lighting_.model.ambient);
    const bool specular = has_specular(material);
    for (std::size_t i = 0; i < lighting_.lights.size(); ++i) {
      const Light& light = lighting_.lights[i];
      glm::vec3 contribution = glm::vec3(material.ambient) * glm::vec3(light.ambient);
      const float n_dot_l = glm::dot(normal, to_light_[i]);
      if (n_dot_l > 0) {
        contribution += n_dot_l * glm::vec3(material.diffuse) * glm::vec3(light.diffuse);
        const float highlight = specular ? glm::dot(normal, halfway_[i]) : 0.0f;
        if (highlight > 0) {
          contribution += std::pow(highlight, material.shininess) * glm::vec3(material.specular) *
                          glm::vec3(light.specular);
        }
      }
      color += contribution;  // illuminate's attenuation x spot is 1 x 1 here
    }
    return {std::clamp(color.r, 0.0f, 1.0f), std::clamp(color.g, 0.0f, 1.0f), std::clamp(color.b, 0.0f, 1.0f),
            std::clamp(material.diffuse.a, 0.0f, 1.0f)};
  }

 private:
  const Lighting& lighting_;
  std::vector<glm::vec3> to_light_, halfway_;
};

// Integer division rounding down (floor_div) or up (ceil_div), for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

using detail::to_fixed;
static_assert(subpixel_one == 256, "detail::to_fixed works in 1/256 pixels");

// The primitives of one chunk of a draw call, in submission order, and
// which tiles each touches. Chunks are set up in parallel; a tile draws the
// chunks in order, so the result is the same as one chunk of everything.
// Each on its own cache lines: threads filling neighbouring chunks would
// otherwise write the same line at every push_back.
// A pixel of a small triangle resolved at set-up: its window depth and
// packed colour, waiting for the depth test in its tile.
struct Fragment {
  std::int32_t x, y;
  float depth;
  std::uint32_t color;
};

struct alignas(64) ScreenWork {
  std::vector<TriangleSetup> triangles;
  std::vector<Fragment> fragments;      // pixels of small triangles shaded at set-up
  std::vector<float> planes;            // AttributeLayout::count Plane triples per triangle
  std::vector<ScreenPrimitive> linear;  // lines and points
  std::vector<std::vector<std::uint32_t>> bins;
  int tiles_x = 0, tiles_y = 0;
};

constexpr int tile_size = 128;
constexpr std::uint32_t linear_flag = 0x80000000u;
constexpr std::uint32_t fragment_flag = 0x40000000u;

// The pixels of the tile of tile_size pixels at (tile_x, tile_y) that a draw
// may write: within the framebuffer and, with the scissor test, its box.
PixelBox writable_box(const DrawState& state, const Framebuffer& fb, int tile_x, int tile_y) {
  PixelBox box{tile_x * tile_size, tile_y * tile_size, std::min(fb.width(), (tile_x + 1) * tile_size),
               std::min(fb.height(), (tile_y + 1) * tile_size)};
  return state.scissor_test ? pixels_within(state.scissor, fb.samples_per_side(), box) : box;
}

class Rasterizer {
 public:
  Rasterizer(Framebuffer& fb, const DrawState& state, const AttributeLayout& layout, const PhongTerms& phong,
             float line_width, float point_size)
      : fb_(fb), state_(state), layout_(layout), phong_(phong), line_width_(line_width), point_size_(point_size) {}

  void draw_tile(std::span<const ScreenWork> chunks, int tile_x, int tile_y) {
    const PixelBox box = writable_box(state_, fb_, tile_x, tile_y);
    x_begin_ = box.x0;
    y_begin_ = box.y0;
    x_end_ = box.x1;
    y_end_ = box.y1;
    if (x_begin_ >= x_end_ || y_begin_ >= y_end_) return;
    for (const ScreenWork& work : chunks) {
      planes_ = reinterpret_cast<const Plane*>(work.planes.data());
      const std::vector<std::uint32_t>& bin = work.bins[std::size_t(tile_y * work.tiles_x + tile_x)];
      for (std::size_t i = 0; i < bin.size(); ++i) {
        const std::uint32_t entry = bin[i];
        // The depth and colour of a fragment a few entries on, fetched ahead
        // (a fine mesh's fragments land in scattered order over the tile).
        constexpr std::size_t ahead = 8;
        if (i + ahead < bin.size() && (bin[i + ahead] & (linear_flag | fragment_flag)) == fragment_flag) {
          const Fragment& next = work.fragments[bin[i + ahead] & ~fragment_flag];
          __builtin_prefetch(fb_.depth_row(next.y) + next.x);
          __builtin_prefetch(fb_.color_row(next.y) + next.x);
        }
        if (entry & linear_flag) {
          const ScreenPrimitive& p = work.linear[entry & ~linear_flag];
          if (p.kind == Kind::line) line(p);
          else point(p);
        } else if (entry & fragment_flag) {
          fragment(work.fragments[entry & ~fragment_flag]);
        } else {
          triangle(work.triangles[entry]);
        }
      }
    }
  }

 private:
  // Colour of a line or point fragment from perspective-correct weights of its vertices.
  glm::vec4 shade(const ScreenPrimitive& p, const float* weights, int count) const {
    glm::vec4 color = untextured(p, weights, count);
    if (state_.texture == nullptr) return color;
    glm::vec2 st(0);
    for (int i = 0; i < count; ++i) st += weights[i] * p.v[i].tex;
    return apply_texture_env(state_.texture_env, color, state_.texture->sample(st, 0), state_.texture_env_color);
  }

  glm::vec4 untextured(const ScreenPrimitive& p, const float* weights, int count) const {
    if (p.flat) return p.back_facing ? p.flat_back : p.flat_front;
    if (state_.shading == Shading::phong && state_.lighting.enabled) {
      glm::vec3 eye(0);
      glm::vec3 normals[3];
      glm::vec4 vertex_color(0);
      for (int i = 0; i < count; ++i) {
        eye += weights[i] * p.v[i].eye;
        normals[i] = p.v[i].normal;
        vertex_color += weights[i] * p.v[i].color;
      }
      return phong(p.back_facing, eye, interpolate_normal(normals, weights, count), vertex_color);
    }
    glm::vec4 color(0);
    for (int i = 0; i < count; ++i) color += weights[i] * (p.back_facing ? p.v[i].back : p.v[i].front);
    return color;
  }

  glm::vec4 phong(bool back_facing, const glm::vec3& eye, const glm::vec3& normal, const glm::vec4& color) const {
    const bool back = back_facing && state_.lighting.model.two_sided;
    Material material = back ? state_.back_material : state_.front_material;
    if (state_.color_material) apply_color_material(state_, back, color, material);
    return illuminate(state_.lighting, material, eye, back ? -normal : normal);
  }

  // log2 of the texels a pixel step covers (GL's lambda, from the scale factor rho).
  float level_of_detail(glm::vec2 dx, glm::vec2 dy) const {
    const Image8& base = state_.texture->levels[0];
    const glm::vec2 size(float(base.width), float(base.height));
    const float rho = std::max(glm::length(dx * size), glm::length(dy * size)) / float(fb_.samples_per_side());
    return rho > 0 ? std::log2(rho) : -1.0f;
  }

  void write(int x, int y, float depth, const glm::vec4& color) {
    if (!alpha_passes(color.a)) return;
    float& stored = fb_.depth_row(y)[x];
    if (state_.depth_test && !(depth < stored)) return;
    if (state_.depth_test && state_.depth_write) stored = depth;
    std::uint32_t& pixel = fb_.color_row(y)[x];
    store(pixel, pack_rgba8(state_.blend.enabled ? blend(color, unpack_rgba8(pixel)) : color));
  }

  // The alpha test; a fragment that fails it changes neither buffer.
  bool alpha_passes(float alpha) const {
    return !state_.alpha_test || compare(state_.alpha_func, alpha, state_.alpha_reference);
  }

  // Writes a packed pixel, keeping the bits glColorMask protects.
  void store(std::uint32_t& pixel, std::uint32_t value) const {
    const std::uint32_t write = state_.color_write_mask;
    pixel = write == 0xffffffffu ? value : write_masked(pixel, value, write);
  }

  glm::vec4 blend(const glm::vec4& source, const glm::vec4& destination) const {
    auto factor = [&](BlendFactor f) -> glm::vec4 {
      switch (f) {
        case BlendFactor::zero: return glm::vec4(0);
        case BlendFactor::one: return glm::vec4(1);
        case BlendFactor::src_color: return source;
        case BlendFactor::one_minus_src_color: return glm::vec4(1) - source;
        case BlendFactor::dst_color: return destination;
        case BlendFactor::one_minus_dst_color: return glm::vec4(1) - destination;
        case BlendFactor::src_alpha: return glm::vec4(source.a);
        case BlendFactor::one_minus_src_alpha: return glm::vec4(1 - source.a);
        case BlendFactor::dst_alpha: return glm::vec4(destination.a);
        case BlendFactor::one_minus_dst_alpha: return glm::vec4(1 - destination.a);
      }
      return glm::vec4(0);
    };
    return source * factor(state_.blend.source) + destination * factor(state_.blend.destination);
  }

  glm::vec4 flat_color(const Plane* planes) const {
    const Plane* c = planes + layout_.flat;
    return {c[0].f0, c[0].fx, c[0].fy, c[1].f0};
  }

  // The fragment colour of a triangle at pixel (x, y) whose q plane value is q.
  glm::vec4 triangle_color(const TriangleSetup& t, const Plane* planes, float x, float y, float q) const {
    glm::vec4 color;
    const float inv_q = 1.0f / q;
    auto value = [&](int plane) { return planes[plane].at(x, y) * inv_q; };
    if (layout_.eye >= 0) {
      const glm::vec3 eye(value(layout_.eye), value(layout_.eye + 1), value(layout_.eye + 2));
      const glm::vec3 normal(value(layout_.normal), value(layout_.normal + 1), value(layout_.normal + 2));
      glm::vec4 vertex_color(0);
      if (layout_.vertex_color >= 0) {
        for (int c = 0; c < 4; ++c) vertex_color[c] = value(layout_.vertex_color + c);
      }
      color = phong(t.back_facing, eye, safe_normalize(normal), vertex_color);
    } else if (layout_.color >= 0) {
      color = {value(layout_.color), value(layout_.color + 1), value(layout_.color + 2), value(layout_.color + 3)};
    } else {
      color = flat_color(planes);
    }
    if (state_.texture != nullptr) {
      const Plane& ps = planes[layout_.tex];
      const Plane& pt = planes[layout_.tex + 1];
      const glm::vec2 st(ps.at(x, y) * inv_q, pt.at(x, y) * inv_q);
      // d(S/Q)/dx = (S_x - s Q_x) / Q, and likewise in y.
      const glm::vec2 dx((ps.fx - st.x * t.q.fx) * inv_q, (pt.fx - st.y * t.q.fx) * inv_q);
      const glm::vec2 dy((ps.fy - st.x * t.q.fy) * inv_q, (pt.fy - st.y * t.q.fy) * inv_q);
      color = apply_texture_env(state_.texture_env, color, state_.texture->sample(st, level_of_detail(dx, dy)),
                                state_.texture_env_color);
    }
    return color;
  }

  // What the scalar loop of triangle() does with one pixel, the colour computed at set-up.
  void fragment(const Fragment& f) {
    if (f.x < x_begin_ || f.x >= x_end_ || f.y < y_begin_ || f.y >= y_end_) return;  // outside the scissor box
    if (state_.depth_test) {
      float& stored = fb_.depth_row(f.y)[f.x];
      if (!(f.depth < stored)) return;
      if (state_.depth_write) stored = f.depth;
    }
    store(fb_.color_row(f.y)[f.x], f.color);
  }

  void triangle(const TriangleSetup& t) {
    const int px0 = std::max(t.x0, x_begin_), px1 = std::min(t.x1, x_end_ - 1);
    const int py0 = std::max(t.y0, y_begin_), py1 = std::min(t.y1, y_end_ - 1);
    if (px0 > px1 || py0 > py1) return;
    const Plane* planes = planes_ + t.first_attribute;
    const bool plain = state_.texture == nullptr && !state_.blend.enabled && !state_.alpha_test;
    const bool simple_flat = layout_.flat >= 0 && plain;
    const bool simple_smooth = plain && layout_.color >= 0;
    const std::uint32_t flat_packed = simple_flat ? pack_rgba8(flat_color(planes)) : 0;
    const std::int64_t cx0 = std::int64_t(px0) * subpixel_one + subpixel_one / 2;
    const std::int64_t step[3] = {t.ea[0] * subpixel_one, t.ea[1] * subpixel_one, t.ea[2] * subpixel_one};
    // Edges that every pixel of this tile's part of the box is inside (E is
    // linear, so its least value is at a corner) need no test: in a tile
    // wholly inside the triangle every row is the full width.
    // The others are walked row by row without dividing: each keeps the
    // first (or last) inside pixel of the row and the remainder of the
    // division that defines it, E(px0 + i) = E(px0) + i * step >= 0.
    struct EdgeWalk {
      int kind;               // 0: bounds the run from below, 1: from above, 2: horizontal
      std::int64_t bound;     // the run's first (kind 0) or last (kind 1) pixel, from px0
      std::int64_t rest;      // kind 0: bound * step + E >= 0, less than step; kind 1: E - bound * |step|
      std::int64_t divisor;   // |step|
      std::int64_t row_bound, row_rest;  // what one row up adds (kind 2: E itself and its change)
    };
    EdgeWalk walks[3];
    int walk_count = 0;
    {
      const std::int64_t cy0 = std::int64_t(py0) * subpixel_one + subpixel_one / 2;
      for (int k = 0; k < 3; ++k) {
        const std::int64_t e = t.ea[k] * cx0 + t.eb[k] * cy0 + t.ec[k];
        const std::int64_t row_step = std::int64_t(t.eb[k]) * subpixel_one;
        const std::int64_t least = e + std::min<std::int64_t>(0, step[k] * (px1 - px0)) +
                                   std::min<std::int64_t>(0, row_step * (py1 - py0));
        if (least >= 0) continue;
        EdgeWalk& w = walks[walk_count++];
        if (step[k] > 0) {
          // First inside pixel: ceil(-E / step); one row up E grows by row_step.
          w.kind = 0;
          w.divisor = step[k];
          w.bound = ceil_div(-e, w.divisor);
          w.rest = w.bound * w.divisor + e;
          w.row_bound = floor_div(-row_step, w.divisor);
          w.row_rest = -row_step - w.row_bound * w.divisor;
        } else if (step[k] < 0) {
          // Last inside pixel: floor(E / -step).
          w.kind = 1;
          w.divisor = -step[k];
          w.bound = floor_div(e, w.divisor);
          w.rest = e - w.bound * w.divisor;
          w.row_bound = floor_div(row_step, w.divisor);
          w.row_rest = row_step - w.row_bound * w.divisor;
        } else {
          w.kind = 2;
          w.bound = e;
          w.row_bound = row_step;
        }
      }
    }
    for (int py = py0; py <= py1; ++py) {
      std::int64_t lo = 0, hi = px1 - px0;
      for (int j = 0; j < walk_count; ++j) {
        EdgeWalk& w = walks[j];
        switch (w.kind) {
          case 0: {
            lo = std::max(lo, w.bound);
            // -E one row up is (bound + row_bound) * divisor - (rest - row_rest).
            // The carry without a branch (a slanted edge carries every other row
            // or so, which a branch predicts badly): all ones when rest < 0.
            w.bound += w.row_bound;
            w.rest -= w.row_rest;
            const std::int64_t carry = w.rest >> 63;
            w.rest += w.divisor & carry;
            w.bound -= carry;
            break;
          }
          case 1: {
            hi = std::min(hi, w.bound);
            w.bound += w.row_bound;
            w.rest += w.row_rest;
            const std::int64_t carry = ~((w.rest - w.divisor) >> 63);  // all ones when rest >= divisor
            w.rest -= w.divisor & carry;
            w.bound -= carry;
            break;
          }
          default:
            if (w.bound < 0) hi = -1;
            w.bound += w.row_bound;
            break;
        }
      }
      if (lo > hi) continue;
      const int first = int(lo), last = int(hi);
      float* depth_row = fb_.depth_row(py);
      std::uint32_t* color_row = fb_.color_row(py);
      const float fy = float(py);
      if (phong_.enabled) {
        // Every run, however short, so that each pixel takes the kernel's arithmetic.
        const bool back = t.back_facing && phong_.two_sided;
        const PhongSide& side = back ? phong_.back : phong_.front;
        if (!alpha_passes(float(side.alpha) / 255.0f)) continue;  // one alpha for the whole run
        detail::PhongSpan span;
        span.x_first = px0 + first;
        span.count = last - first + 1;
        span.z = {t.z.row_base(fy), t.z.fx};
        span.q = {t.q.row_base(fy), t.q.fx};
        for (int k = 0; k < 3; ++k) {
          const Plane& n = planes[layout_.normal + k];
          span.normal[k] = {n.row_base(fy), n.fx};
          const Plane& e = planes[layout_.eye + k];
          span.eye[k] = {e.row_base(fy), e.fx};
          span.base[k] = side.base[k];
        }
        span.negate_normal = back;
        span.local_viewer = phong_.local_viewer;
        span.reflection = phong_.reflection;
        span.alpha = side.alpha;
        span.shininess = side.shininess;
        span.lights = side.lights.data();
        span.light_count = int(side.lights.size());
        span.depth_test = state_.depth_test;
        span.depth_write = state_.depth_write;
        span.color_write_mask = state_.color_write_mask;
        span.depth_row = depth_row;
        span.color_row = color_row;
        detail::shade_phong_span(span);
        continue;
      }
      // Short runs (small triangles) stay scalar: the same arithmetic, without the call.
      constexpr int shortest_simd_run = 8;
      if ((simple_flat || simple_smooth) && last - first + 1 >= shortest_simd_run) {
        detail::Span span;
        span.x_first = px0 + first;
        span.count = last - first + 1;
        span.z = {t.z.row_base(fy), t.z.fx};
        span.q = {t.q.row_base(fy), t.q.fx};
        span.constant_q = t.q.fx == 0;
        span.depth_test = state_.depth_test;
        span.depth_write = state_.depth_write;
        span.color_write_mask = state_.color_write_mask;
        span.depth_row = depth_row;
        span.color_row = color_row;
        if (simple_flat) {
          span.flat_color = flat_packed;
          detail::shade_flat_span(span);
        } else {
          for (int c = 0; c < 4; ++c) {
            const Plane& p = planes[layout_.color + c];
            span.color[c] = {p.row_base(fy), p.fx};
          }
          detail::shade_smooth_span(span);
        }
        continue;
      }
      for (int px = px0 + first; px <= px0 + last; ++px) {
        const float fx = float(px);
        const float depth = t.z.at(fx, fy);
        if (state_.depth_test && !(depth < depth_row[px])) continue;
        if (!simple_flat && !simple_smooth) {  // the alpha test comes before the depth write
          const glm::vec4 color = triangle_color(t, planes, fx, fy, t.q.at(fx, fy));
          if (!alpha_passes(color.a)) continue;
          if (state_.depth_test && state_.depth_write) depth_row[px] = depth;
          store(color_row[px], pack_rgba8(state_.blend.enabled ? blend(color, unpack_rgba8(color_row[px])) : color));
          continue;
        }
        if (state_.depth_test && state_.depth_write) depth_row[px] = depth;
        if (simple_flat) {
          store(color_row[px], flat_packed);
        } else if (simple_smooth) {
          const float inv_q = 1.0f / t.q.at(fx, fy);
          const Plane* c = planes + layout_.color;
          store(color_row[px], pack_rgba8({c[0].at(fx, fy) * inv_q, c[1].at(fx, fy) * inv_q,
                                           c[2].at(fx, fy) * inv_q, c[3].at(fx, fy) * inv_q}));
        }
      }
    }
  }

  void line(const ScreenPrimitive& p) {
    const WindowVertex& a = p.v[0];
    const WindowVertex& b = p.v[1];
    const float dx = b.pos.x - a.pos.x, dy = b.pos.y - a.pos.y;
    if (dx == 0 && dy == 0) return;
    const bool x_major = std::fabs(dx) >= std::fabs(dy);
    const float major_a = x_major ? a.pos.x : a.pos.y;
    const float major_b = x_major ? b.pos.x : b.pos.y;
    const float minor_a = x_major ? a.pos.y : a.pos.x;
    const float minor_b = x_major ? b.pos.y : b.pos.x;
    const float delta = major_b - major_a;
    // Diamond exit: fragments at the major-axis pixel centres the segment
    // crosses, half-open so that the last endpoint's pixel belongs to the next segment.
    int first, last;
    if (delta > 0) {
      first = int(std::ceil(major_a - 0.5f));
      last = int(std::ceil(major_b - 0.5f)) - 1;
    } else {
      first = int(std::floor(major_b - 0.5f)) + 1;
      last = int(std::floor(major_a - 0.5f));
    }
    first = std::max(first, x_major ? x_begin_ : y_begin_);
    last = std::min(last, (x_major ? x_end_ : y_end_) - 1);
    const int width = std::max(1, int(std::lround(line_width_)));
    for (int m = first; m <= last; ++m) {
      const float t = (float(m) + 0.5f - major_a) / delta;
      const float minor = minor_a + t * (minor_b - minor_a);
      // A minor coordinate exactly between two pixel centres goes to the lower pixel, as in Mesa.
      const int minor_first = int(std::ceil(minor - float(width - 1) / 2.0f)) - 1;
      const float depth = a.pos.z + t * (b.pos.z - a.pos.z);
      float w[2] = {(1 - t) * a.pos.w, t * b.pos.w};
      const float sum = w[0] + w[1];
      float weights[3] = {w[0] / sum, w[1] / sum, 0};
      std::optional<glm::vec4> color;
      for (int k = 0; k < width; ++k) {
        const int x = x_major ? m : minor_first + k;
        const int y = x_major ? minor_first + k : m;
        if (x < x_begin_ || x >= x_end_ || y < y_begin_ || y >= y_end_) continue;
        if (!color) color = shade(p, weights, 2);
        write(x, y, depth, *color);
      }
    }
  }

  void point(const ScreenPrimitive& p) {
    const WindowVertex& v = p.v[0];
    const int size = std::max(1, int(std::lround(point_size_)));
    const int x0 = int(std::floor(v.pos.x - float(size - 1) / 2.0f));
    const int y0 = int(std::floor(v.pos.y - float(size - 1) / 2.0f));
    float weights[3] = {1, 0, 0};
    const glm::vec4 color = shade(p, weights, 1);
    for (int y = std::max(y0, y_begin_); y < std::min(y0 + size, y_end_); ++y)
      for (int x = std::max(x0, x_begin_); x < std::min(x0 + size, x_end_); ++x) write(x, y, v.pos.z, color);
  }

  Framebuffer& fb_;
  const DrawState& state_;
  const AttributeLayout& layout_;
  const PhongTerms& phong_;
  const Plane* planes_ = nullptr;  // the attribute planes of the chunk being drawn
  float line_width_, point_size_;
  int x_begin_ = 0, y_begin_ = 0, x_end_ = 0, y_end_ = 0;
};

// The first and last pixels whose centres (i + 1/2) lie in [p, ...] and [..., p].
int first_pixel(std::int64_t p) { return int((p - subpixel_one / 2 + subpixel_one - 1) >> subpixel_bits); }
int last_pixel(std::int64_t p) { return int((p - subpixel_one / 2) >> subpixel_bits); }

// Window x and y in 1/256 pixels (to_fixed), kept per vertex so that the
// triangles sharing it do not convert it again. Only vertices inside the
// clip volume have one: those lie in the viewport (at most 2^18 pixels
// wide), so 32 bits hold it.
struct FixedPosition {
  std::int32_t x, y;
};

// What set-up reads of a vertex, in one cache line: a fine mesh's triangles
// reach their vertices in scattered order, so each separate array read
// per corner would cost a cache miss of its own.
struct alignas(64) ScreenVertex {
  glm::vec4 pos;          // window (x, y, z, 1 / w); only for vertices inside the clip volume
  FixedPosition fixed;    // pos.x and pos.y in fixed point (likewise)
  glm::vec4 color;        // the colour interpolated on either face (unless lighting is two-sided)
  std::uint32_t outcode;  // the clip planes the vertex is outside (bit per plane)
};
static_assert(sizeof(ScreenVertex) == 64, "triangles_that_may_draw reads 16 words per vertex");

// The SIMD vertex stage's inputs for a draw that keeps only its window-space
// records (`screen`), lit by `lighting`'s directional lights; `lights`
// holds the per-light data the batch points to.
detail::VertexBatch vertex_batch(const DrawState& state, const MeshView& mesh, const glm::mat4& mvp,
                                 const glm::mat3& to_eye_normal, const DirectionalLighting& lighting,
                                 const Viewing& view, std::vector<ScreenVertex>& screen,
                                 std::vector<detail::VertexLight>& lights) {
  detail::VertexBatch b;
  b.positions = &mesh.positions.data()->x;
  b.normal_per_vertex = !mesh.normals.empty();
  b.normals = b.normal_per_vertex ? &mesh.normals.data()->x : &state.current_normal.x;
  b.color_per_vertex = !mesh.colors.empty();
  b.colors = b.color_per_vertex ? &mesh.colors.data()->x : &state.current_color.x;
  std::copy_n(&mvp[0][0], 16, b.mvp);
  std::copy_n(&to_eye_normal[0][0], 9, b.normal_matrix);
  const Material& m = state.front_material;
  for (int k = 0; k < 4; ++k) {
    b.emission[k] = m.emission[k];
    b.ambient[k] = m.ambient[k];
    b.diffuse[k] = m.diffuse[k];
  }
  if (state.color_material && state.color_material_face != Face::back) {
    const ColorMaterialMode mode = state.color_material_mode;
    b.tracks_emission = mode == ColorMaterialMode::emission;
    b.tracks_ambient = mode == ColorMaterialMode::ambient || mode == ColorMaterialMode::ambient_and_diffuse;
    b.tracks_diffuse = mode == ColorMaterialMode::diffuse || mode == ColorMaterialMode::ambient_and_diffuse;
  }
  for (int k = 0; k < 3; ++k) b.model_ambient[k] = state.lighting.model.ambient[k];
  for (std::size_t i = 0; i < state.lighting.lights.size(); ++i) {
    const Light& light = state.lighting.lights[i];
    detail::VertexLight& l = lights.emplace_back();
    for (int k = 0; k < 3; ++k) {
      l.to_light[k] = lighting.to_light(i)[k];
      l.ambient[k] = light.ambient[k];
      l.diffuse[k] = light.diffuse[k];
    }
  }
  b.lights = lights.data();
  b.light_count = int(lights.size());
  b.view_x = view.x;
  b.view_y = view.y;
  b.half_width = view.half_width;
  b.half_height = view.half_height;
  b.depth_scale = view.depth_scale;
  b.depth_offset = view.depth_offset;
  b.records = reinterpret_cast<std::uint32_t*>(screen.data());
  b.pos = int(offsetof(ScreenVertex, pos) / 4);
  b.fixed = int(offsetof(ScreenVertex, fixed) / 4);
  b.color = int(offsetof(ScreenVertex, color) / 4);
  b.outcode = int(offsetof(ScreenVertex, outcode) / 4);
  return b;
}

// A triangle's corner: its window position and its shaded attributes (the
// shaded vertex is only read where the layout needs more than the colour).
struct Corner {
  const glm::vec4* pos;
  const ShadedVertex* v;
  const FixedPosition* fixed = nullptr;  // none for vertices made by clipping
  const glm::vec4* color = nullptr;      // the colour for both faces, where there is one
};

// The colour a corner gives a triangle facing the given way.
const glm::vec4& corner_color(const Corner& c, bool back_facing) {
  return c.color != nullptr ? *c.color : back_facing ? c.v->back : c.v->front;
}

// Sets up one window-space triangle (any winding) and bins it, or its
// fragments when it is small (shade_small); nothing if it covers no pixel centre.
void add_triangle(ScreenWork& work, const Framebuffer& fb, const AttributeLayout& layout, bool shade_small,
                  const DrawState& state, Corner a, Corner b, Corner c, bool back_facing, const glm::vec4& flat_color) {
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
  if (t.x0 > t.x1 || t.y0 > t.y1) return;

  // Edge k is opposite vertex k; E_k > 0 inside the counter-clockwise triangle.
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const std::int64_t dx = fx[j] - fx[i], dy = fy[j] - fy[i];
    t.ea[k] = std::int32_t(-dy);
    t.eb[k] = std::int32_t(dx);
    // In GL's y-up window space a counter-clockwise triangle's left edges run
    // downwards and its top edge runs right to left: those own their pixels
    // (E >= 0); the others need E >= 1.
    const std::int64_t bias = (dy < 0 || (dy == 0 && dx < 0)) ? 0 : 1;
    t.ec[k] = -(-dy * fx[i] + dx * fy[i]) - bias;
  }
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
  auto plane = [&](float v0, float v1, float v2) {
    Plane p;
    p.fx = ((v1 - v0) * y20 - (v2 - v0) * y10) * inv_det;
    p.fy = ((v2 - v0) * x10 - (v1 - v0) * x20) * inv_det;
    p.f0 = v0 - p.fx * (X[0] - 0.5f) - p.fy * (Y[0] - 0.5f);
    return p;
  };
  t.z = plane(v[0]->pos->z, v[1]->pos->z, v[2]->pos->z);
  if (state.polygon_offset_fill) {
    constexpr float depth_resolution = 0x1p-24f;
    t.z.f0 += state.offset_factor * std::max(std::fabs(t.z.fx), std::fabs(t.z.fy)) +
              state.offset_units * depth_resolution;
  }
  const float q[3] = {v[0]->pos->w, v[1]->pos->w, v[2]->pos->w};
  t.q = plane(q[0], q[1], q[2]);
  if (small && shade_small && covered_count <= most_small_fragments) {
    // The arithmetic of Rasterizer::triangle's scalar loop, pixel by pixel.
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
      const auto index = std::uint32_t(work.fragments.size()) | fragment_flag;
      work.fragments.push_back(f);
      work.bins[std::size_t((py / tile_size) * work.tiles_x + px / tile_size)].push_back(index);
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
  if (layout.tex >= 0) add_planes([](const ShadedVertex& w, int k) { return w.tex[k]; }, 2);

  const auto index = std::uint32_t(work.triangles.size());
  work.triangles.push_back(t);
  for (int ty = t.y0 / tile_size; ty <= t.y1 / tile_size; ++ty)
    for (int tx = t.x0 / tile_size; tx <= t.x1 / tile_size; ++tx)
      work.bins[std::size_t(ty * work.tiles_x + tx)].push_back(index);
}

// Empties a chunk's buffers, keeping their capacity, so that many small
// draw calls (and every frame of an animation) do not allocate every time.
void reset_work(ScreenWork& work, int tiles_x, int tiles_y) {
  work.triangles.clear();
  work.fragments.clear();
  work.planes.clear();
  work.linear.clear();
  work.tiles_x = tiles_x;
  work.tiles_y = tiles_y;
  work.bins.resize(std::size_t(tiles_x) * std::size_t(tiles_y));
  for (auto& bin : work.bins) bin.clear();
}

// Makes room for n elements without keeping the old contents, asking for
// transparent huge pages where the system offers them: the first frame of a
// big draw otherwise takes one page fault per 4 KiB it touches.
template <class T>
void reserve_fresh(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  v = std::vector<T>();
  v.reserve(n);
  constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(v.data()) + huge_page - 1) & ~(huge_page - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(v.data() + n) & ~(huge_page - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // only a hint
}

// A run of one range's assembly loop positions [begin, end) (see
// assemble_triangles); chunks of consecutive pieces are set up in parallel.
struct Piece {
  std::uint32_t range, begin, end;
};

// Bins a line or point by its bounding box (widened by its width or size).
void add_linear(ScreenWork& work, const Framebuffer& fb, const ScreenPrimitive& p, float extent) {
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
  if (x0 > x1 || y0 > y1) return;
  const auto index = std::uint32_t(work.linear.size()) | linear_flag;
  work.linear.push_back(p);
  for (int ty = y0 / tile_size; ty <= y1 / tile_size; ++ty)
    for (int tx = x0 / tile_size; tx <= x1 / tile_size; ++tx)
      work.bins[std::size_t(ty * work.tiles_x + tx)].push_back(index);
}

}  // namespace

glm::vec3 interpolate_normal(const glm::vec3* normals, const float* weights, int count) {
  glm::vec3 sum(0);
  for (int i = 0; i < count; ++i) sum += weights[i] * normals[i];
  return safe_normalize(sum);
}

glm::mat3 normal_matrix(const glm::mat4& modelview) { return glm::transpose(glm::inverse(glm::mat3(modelview))); }

void draw(Framebuffer& fb, const DrawState& state, const Mesh& mesh, unsigned threads) {
  draw(fb, state, mesh, threads, mesh.ranges);
}

void draw(Framebuffer& fb, const DrawState& state, const Mesh& mesh, unsigned threads,
          std::span<const geometry::PrimitiveRange> ranges) {
  draw(fb, state, MeshView{mesh.positions, mesh.normals, mesh.texcoords, mesh.colors, mesh.indices}, threads, ranges);
}

void draw(Framebuffer& fb, const DrawState& state, const MeshView& mesh, unsigned threads,
          std::span<const geometry::PrimitiveRange> ranges) {
  const int samples = fb.samples_per_side();
  const Viewing view{float(state.viewport.x * samples), float(state.viewport.y * samples),
                     float(state.viewport.width * samples) / 2, float(state.viewport.height * samples) / 2,
                     (state.depth_far - state.depth_near) / 2, (state.depth_near + state.depth_far) / 2};
  const bool lit = state.lighting.enabled;
  const bool per_vertex_colors = !(lit && state.shading == Shading::phong);
  const bool two_sided = lit && state.lighting.model.two_sided;
  const bool textured = state.texture != nullptr && state.texture_matrix != glm::mat4(1.0f);

  // Vertex stage: transform and light every vertex, in parallel chunks.
  const glm::mat4 mvp = state.projection * state.modelview;
  const glm::mat3 to_eye_normal = normal_matrix(state.modelview);
  const std::size_t vertex_count = mesh.positions.size();
  // Buffers kept per calling thread between draw calls (their capacity, not
  // their contents). References, so that worker threads use the caller's.
  thread_local std::vector<ShadedVertex> shaded_buffer;
  thread_local std::vector<ScreenVertex> screen_buffer;
  std::vector<ShadedVertex>& shaded = shaded_buffer;
  std::vector<ScreenVertex>& screen = screen_buffer;
  // Filled Gouraud triangles without texture or two-sided lighting read
  // nothing of a vertex but its ScreenVertex, except where clipping makes
  // new vertices: then the vertex stage keeps only that (64 bytes, not 160
  // per vertex) and clipping shades its corners again.
  bool all_polygonal = true;
  for (const geometry::PrimitiveRange& range : ranges)
    all_polygonal = all_polygonal && geometry::is_polygonal(range.type);
  const bool screen_only = all_polygonal && state.shading == Shading::gouraud && !two_sided &&
                           state.texture == nullptr && state.polygon_front == PolygonMode::fill &&
                           state.polygon_back == PolygonMode::fill;
  if (!screen_only) {
    reserve_fresh(shaded, vertex_count);
    shaded.resize(vertex_count);
  }
  reserve_fresh(screen, vertex_count);
  screen.resize(vertex_count);
  std::optional<DirectionalLighting> directional;
  if (lit && DirectionalLighting::applies(state.lighting)) directional.emplace(state.lighting);
  // Transform and lighting of vertex i (the same bits whenever it is called).
  auto shade_vertex = [&](std::size_t i, ShadedVertex& v) {
    const glm::vec4 object(mesh.positions[i], 1.0f);
    v.clip = mvp * object;
    v.eye = glm::vec3(state.modelview * object);
    v.normal = safe_normalize(to_eye_normal * (mesh.normals.empty() ? state.current_normal : mesh.normals[i]));
    const glm::vec2 st = mesh.texcoords.empty() ? glm::vec2(0) : mesh.texcoords[i];
    if (textured) {
      const glm::vec4 t = state.texture_matrix * glm::vec4(st, 0, 1);
      v.tex = glm::vec2(t) / t.w;
    } else {
      v.tex = st;
    }
    v.color = mesh.colors.empty() ? state.current_color : mesh.colors[i];
    if (!lit) {
      v.front = v.back = v.color;
    } else if (per_vertex_colors) {
      // The materials are copied only where the vertex colour changes them.
      Material tracked;
      const Material* front = &state.front_material;
      if (state.color_material) {
        tracked = state.front_material;
        apply_color_material(state, false, v.color, tracked);
        front = &tracked;
      }
      v.front = directional ? directional->illuminate(*front, v.normal)
                            : illuminate(state.lighting, *front, v.eye, v.normal);
      if (two_sided) {
        Material back = state.back_material;
        if (state.color_material) apply_color_material(state, true, v.color, back);
        v.back = directional ? directional->illuminate(back, -v.normal)
                             : illuminate(state.lighting, back, v.eye, -v.normal);
      } else {
        v.back = v.front;
      }
    }
  };
  // The SIMD vertex stage (vertex_kernels.h) where it applies: only the
  // window-space records are kept, the lights are directional and the
  // lit colour has no specular term.
  std::optional<detail::VertexBatch> batch;
  std::vector<detail::VertexLight> batch_lights;
  const bool color_material_front = state.color_material && state.color_material_face != Face::back;
  const bool tracks_specular = color_material_front && state.color_material_mode == ColorMaterialMode::specular;
  if (screen_only && directional && !tracks_specular && !DirectionalLighting::has_specular(state.front_material)) {
    batch = vertex_batch(state, mesh, mvp, to_eye_normal, *directional, view, screen, batch_lights);
  }
  constexpr std::size_t vertex_chunk = 4096;
  parallel_for((vertex_count + vertex_chunk - 1) / vertex_chunk, threads, [&](std::size_t c) {
    const std::size_t end = std::min(vertex_count, (c + 1) * vertex_chunk);
    if (batch) {
      detail::shade_vertices(*batch, c * vertex_chunk, end - c * vertex_chunk);
      return;
    }
    ShadedVertex local;
    for (std::size_t i = c * vertex_chunk; i < end; ++i) {
      ShadedVertex& v = screen_only ? local : shaded[i];
      shade_vertex(i, v);
      // Which clip planes the vertex is outside; vertices inside them all go
      // to window coordinates once here, and their triangles skip clipping.
      std::uint8_t code = 0;
      for (int plane = 0; plane < 6; ++plane)
        if (plane_distance(v.clip, plane) < 0) code = std::uint8_t(code | (1u << plane));
      ScreenVertex& sv = screen[i];
      sv.outcode = code;
      sv.color = per_vertex_colors ? v.front : glm::vec4(0);
      if (code == 0) {
        sv.pos = window_position(v.clip, view);
        sv.fixed = {std::int32_t(to_fixed(sv.pos.x)), std::int32_t(to_fixed(sv.pos.y))};
      }
    }
  });

  // Primitive assembly and clipping, in submission order.
  const bool flat = state.shading == Shading::flat;
  AttributeLayout layout;
  if (flat) {
    layout.flat = layout.count;
    layout.count += 2;
  } else {
    if (lit && state.shading == Shading::phong) {
      layout.eye = layout.count;
      layout.normal = layout.count + 3;
      layout.count += 6;
      if (state.color_material) {
        layout.vertex_color = layout.count;
        layout.count += 4;
      }
    } else {
      layout.color = layout.count;
      layout.count += 4;
    }
  }
  if (state.texture != nullptr) {
    layout.tex = layout.count;
    layout.count += 2;
  }
  const int tiles_x = (fb.width() + tile_size - 1) / tile_size;
  const int tiles_y = (fb.height() + tile_size - 1) / tile_size;

  // Pieces of ranges, grouped into chunks of about chunk_triangles
  // triangles (lines and points count one each) in submission order.
  constexpr std::size_t chunk_triangles = 16384;
  thread_local std::vector<Piece> piece_buffer;
  thread_local std::vector<std::size_t> chunk_buffer;  // first piece of each chunk, then the end
  std::vector<Piece>& pieces = piece_buffer;
  std::vector<std::size_t>& chunk_first = chunk_buffer;
  pieces.clear();
  chunk_first.assign(1, 0);
  std::size_t chunk_size = 0;
  for (std::uint32_t r = 0; r < ranges.size(); ++r) {
    const geometry::PrimitiveRange& range = ranges[r];
    if (!geometry::is_polygonal(range.type)) {
      pieces.push_back({r, 0, range.count});
      chunk_size += range.count;
    } else {
      const std::uint32_t step = assembly_step(range.type);
      const std::uint32_t per_step = range.type == Primitive::quads || range.type == Primitive::quad_strip ? 2 : 1;
      for (std::uint32_t i = 0; i < range.count;) {
        const std::size_t room = (chunk_triangles - std::min(chunk_size, chunk_triangles - 1)) / per_step;
        const std::uint32_t end = std::uint32_t(std::min<std::size_t>(range.count, i + std::max<std::size_t>(room, 1) * step));
        pieces.push_back({r, i, end});
        chunk_size += std::size_t(end - i) / step * per_step;
        i = end;
        if (chunk_size >= chunk_triangles) {
          chunk_first.push_back(pieces.size());
          chunk_size = 0;
        }
      }
      continue;
    }
    if (chunk_size >= chunk_triangles) {
      chunk_first.push_back(pieces.size());
      chunk_size = 0;
    }
  }
  if (chunk_first.back() != pieces.size()) chunk_first.push_back(pieces.size());
  const std::size_t chunk_count = chunk_first.size() - 1;
  thread_local std::vector<ScreenWork> work_buffer;
  std::vector<ScreenWork>& chunks = work_buffer;
  if (chunks.size() < chunk_count) chunks.resize(chunk_count);

  const float line_width = state.line_width * float(samples);
  const float point_size = state.point_size * float(samples);

  const bool fill_only = state.polygon_front == PolygonMode::fill && state.polygon_back == PolygonMode::fill;
  // Small triangles of the plain flat and Gouraud cases are shaded at set-up (see add_triangle).
  const bool shade_small = state.texture == nullptr && !state.blend.enabled && !state.alpha_test &&
                           (layout.flat >= 0 || layout.color >= 0) && layout.eye < 0;

  // Filled triangles are first filtered in SIMD (triangle_filter.h), which
  // reads the vertex records as 32-bit words and their indices as below 2^27.
  // It pays where triangles are small: only for draws of at least one
  // triangle per 8 pixels (any draw gives the same picture either way).
  std::size_t listed_triangles = 0;
  for (const geometry::PrimitiveRange& range : ranges)
    if (range.type == Primitive::triangles) listed_triangles += range.count / 3;
  const bool filter_triangles = fill_only && !state.polygon_offset_fill && vertex_count < (std::size_t{1} << 27) &&
                                listed_triangles * 8 >= std::size_t(fb.width()) * std::size_t(fb.height());
  // It also shades the small Gouraud triangles add_triangle would shade at
  // set-up where every vertex has one colour for both faces and nothing is culled.
  const detail::FilterVertices filter_vertices{
      reinterpret_cast<const std::int32_t*>(screen.data()), int(offsetof(ScreenVertex, fixed.x) / 4),
      int(offsetof(ScreenVertex, fixed.y) / 4), int(offsetof(ScreenVertex, outcode) / 4),
      shade_small && layout.color >= 0 && !two_sided && !state.cull, int(offsetof(ScreenVertex, pos) / 4),
      int(offsetof(ScreenVertex, color) / 4)};

  // Primitive assembly, clipping, set-up and binning: chunks in parallel.
  parallel_for(chunk_count, threads, [&](std::size_t chunk) {
    ScreenWork& work = chunks[chunk];
    reset_work(work, tiles_x, tiles_y);
    // Room for the chunk's triangles as they come (clipping may add a few more).
    std::size_t expected = 0;
    for (std::size_t piece = chunk_first[chunk]; piece < chunk_first[chunk + 1]; ++piece) {
      const Primitive type = ranges[pieces[piece].range].type;
      if (!geometry::is_polygonal(type)) continue;
      const std::size_t per_step = type == Primitive::quads || type == Primitive::quad_strip ? 2 : 1;
      expected += (pieces[piece].end - pieces[piece].begin) / assembly_step(type) * per_step;
    }
    reserve_fresh(work.triangles, expected);
    reserve_fresh(work.planes, expected * std::size_t(layout.count) * 3);
    // The one colour of a flat-shaded polygon whose vertices are `corners`
    // (mesh vertex indices), the provoking vertex's being `provoking`.
    std::vector<std::uint32_t> corners;
    auto light_both_sides = [&](const glm::vec3& eye, const glm::vec3& normal, const glm::vec4& color,
                                glm::vec4& front, glm::vec4& back) {
      Material front_material = state.front_material, back_material = state.back_material;
      if (state.color_material) {
        apply_color_material(state, false, color, front_material);
        apply_color_material(state, true, color, back_material);
      }
      front = illuminate(state.lighting, front_material, eye, normal);
      back = two_sided ? illuminate(state.lighting, back_material, eye, -normal) : front;
    };
    auto polygon_flat_colors = [&](std::uint32_t provoking, glm::vec4& front, glm::vec4& back) {
      if (state.flat_point == FlatPoint::provoking || !lit) {
        const ShadedVertex& v = shaded[provoking];
        if (per_vertex_colors) {
          front = v.front;
          back = v.back;
        } else {
          light_both_sides(v.eye, v.normal, v.color, front, back);
        }
        return;
      }
      glm::vec3 centre(0), normal(0);
      glm::vec4 color(0);
      for (std::uint32_t corner : corners) {
        centre += shaded[corner].eye;
        normal += shaded[corner].normal;
        color += shaded[corner].color;
      }
      centre /= float(corners.size());
      color /= float(corners.size());
      light_both_sides(centre, safe_normalize(normal), color, front, back);
    };
    auto add_segment = [&](ShadedVertex a, ShadedVertex b, const ScreenPrimitive& style) {
      if (!clip_segment(a, b)) return;
      ScreenPrimitive p = style;
      p.kind = Kind::line;
      p.v[0] = to_window(a, view);
      p.v[1] = to_window(b, view);
      add_linear(work, fb, p, line_width);
    };
    auto add_point = [&](const ShadedVertex& v, const ScreenPrimitive& style) {
      for (int plane = 0; plane < 6; ++plane)
        if (plane_distance(v.clip, plane) < 0) return;
      ScreenPrimitive p = style;
      p.kind = Kind::point;
      p.v[0] = to_window(v, view);
      add_linear(work, fb, p, point_size);
    };

    std::vector<ShadedVertex> polygon, scratch;
    thread_local detail::FilterBlock filtered;
    Corner window[9];
    glm::vec4 clipped_positions[9];
    for (std::size_t piece = chunk_first[chunk]; piece < chunk_first[chunk + 1]; ++piece) {
      const geometry::PrimitiveRange& range = ranges[pieces[piece].range];
      const std::uint32_t* idx = mesh.indices.data() + range.first;
      const std::uint32_t n = range.count;
      if (geometry::is_polygonal(range.type)) {
        // Vertices a dozen triangles on are fetched while these are set up
        // (a fine mesh reaches its vertices in scattered order).
        const std::uint32_t ahead = range.type == Primitive::triangles ? 36 : 12;
        auto assemble = [&](const AssembledTriangle& t) {
          if (t.c + ahead < n) {
            __builtin_prefetch(&screen[idx[t.a + ahead]]);
            __builtin_prefetch(&screen[idx[t.b + ahead]]);
            __builtin_prefetch(&screen[idx[t.c + ahead]]);
          }
          const std::uint32_t corner[3] = {idx[t.a], idx[t.b], idx[t.c]};
          const ScreenVertex* sv[3] = {&screen[corner[0]], &screen[corner[1]], &screen[corner[2]]};
          const std::uint32_t codes[3] = {sv[0]->outcode, sv[1]->outcode, sv[2]->outcode};
          if (codes[0] & codes[1] & codes[2]) return;  // wholly outside one plane
          std::size_t count = 3;
          if ((codes[0] | codes[1] | codes[2]) == 0) {
            // Filled, a triangle whose box holds no pixel centre of the
            // framebuffer draws nothing, whichever way it faces: most of a
            // fine mesh's triangles stop here, before facing and set-up.
            if (fill_only) {
              const FixedPosition &p0 = sv[0]->fixed, &p1 = sv[1]->fixed, &p2 = sv[2]->fixed;
              const int x0 = std::max(0, first_pixel(std::min({p0.x, p1.x, p2.x})));
              const int x1 = std::min(fb.width() - 1, last_pixel(std::max({p0.x, p1.x, p2.x})));
              const int y0 = std::max(0, first_pixel(std::min({p0.y, p1.y, p2.y})));
              const int y1 = std::min(fb.height() - 1, last_pixel(std::max({p0.y, p1.y, p2.y})));
              if (x0 > x1 || y0 > y1) return;
            }
            for (int k = 0; k < 3; ++k)
              window[k] = {&sv[k]->pos, screen_only ? nullptr : &shaded[corner[k]], &sv[k]->fixed,
                           two_sided ? nullptr : &sv[k]->color};
          } else {
            polygon.resize(3);
            for (int k = 0; k < 3; ++k) {
              if (screen_only) shade_vertex(corner[k], polygon[std::size_t(k)]);
              else polygon[std::size_t(k)] = shaded[corner[k]];
            }
            clip_polygon(polygon, scratch);
            // Six planes add at most six vertices to a triangle.
            count = std::min<std::size_t>(polygon.size(), 9);
            if (count < 3) return;
            for (std::size_t k = 0; k < count; ++k) {
              clipped_positions[k] = window_position(polygon[k].clip, view);
              window[k] = {&clipped_positions[k], &polygon[k]};
            }
          }
          float area = 0;
          for (std::size_t k = 0; k < count; ++k) {
            const glm::vec4& a = *window[k].pos;
            const glm::vec4& b = *window[k + 1 == count ? 0 : k + 1].pos;
            area += a.x * b.y - b.x * a.y;
          }
          if (area == 0) return;
          const bool front_facing = (state.front_face == Winding::ccw) == (area > 0);
          if (state.cull) {
            if (state.cull_face == Face::front_and_back) return;
            if ((state.cull_face == Face::back) != front_facing) return;
          }
          glm::vec4 flat_front(0), flat_back(0);
          if (flat) {
            if (t.polygon_count == 0) {
              corners.assign(corner, corner + 3);
            } else {
              corners.assign(idx + t.polygon_first, idx + t.polygon_first + t.polygon_count);
            }
            polygon_flat_colors(idx[t.provoking], flat_front, flat_back);
          }
          const PolygonMode mode = front_facing ? state.polygon_front : state.polygon_back;
          if (mode == PolygonMode::fill) {
            const glm::vec4& flat_color = front_facing ? flat_front : flat_back;
            for (std::size_t k = 1; k + 1 < count; ++k)
              add_triangle(work, fb, layout, shade_small, state, window[0], window[k], window[k + 1],
                           !front_facing, flat_color);
            return;
          }
          // Only lines and points carry their vertices (a ScreenPrimitive is 320 bytes).
          ScreenPrimitive p{};
          p.flat = flat;
          p.back_facing = !front_facing;
          p.flat_front = flat_front;
          p.flat_back = flat_back;
          // glPolygonMode: the polygon's own edges (not the diagonals that split
          // it into triangles) or its vertices, with the face's colours.
          for (int k = 0; k < 3; ++k) {
            if ((t.boundary >> k & 1) == 0) continue;
            if (mode == PolygonMode::line) add_segment(shaded[corner[k]], shaded[corner[(k + 1) % 3]], p);
            else add_point(shaded[corner[k]], p);
          }
        };
        if (range.type == Primitive::triangles && filter_triangles) {
          // Filled triangles that surely draw nothing are passed over a vector at a time.
          const std::uint32_t end = std::min(pieces[piece].end, n - n % 3);
          constexpr std::uint32_t block = 64;
          for (std::uint32_t i = pieces[piece].begin; i < end; i += 3 * block) {
            const int count = int(std::min(block, (end - i) / 3));
            // The vertex records of the next block, fetched while this one is filtered.
            const std::uint32_t next = i + 3 * block, next_end = std::min(end, next + 3 * block);
            for (std::uint32_t k = next; k < next_end; ++k) __builtin_prefetch(&screen[idx[k]]);
            detail::filter_triangles(idx + i, count, filter_vertices, fb.width(), fb.height(), filtered);
            for (std::uint64_t keep = filtered.may_draw; keep != 0; keep &= keep - 1) {
              const int t = __builtin_ctzll(keep);
              if ((filtered.shaded >> t & 1) == 0) {
                const std::uint32_t first = i + 3 * std::uint32_t(t);
                assemble({first, first + 1, first + 2, first + 2, 0, 0});
                continue;
              }
              // Shaded by the filter, as add_triangle would have: its fragments, row by row.
              const int slot = filtered.slot[t];
              for (unsigned cover = filtered.coverage[slot]; cover != 0; cover &= cover - 1) {
                const int at = __builtin_ctz(cover);
                const Fragment f{filtered.x0[slot] + at % 4, filtered.y0[slot] + at / 4, filtered.depth[at][slot],
                                 filtered.color[at][slot]};
                const auto index = std::uint32_t(work.fragments.size()) | fragment_flag;
                work.fragments.push_back(f);
                work.bins[std::size_t((f.y / tile_size) * work.tiles_x + f.x / tile_size)].push_back(index);
              }
            }
          }
        } else {
          assemble_triangles(range.type, n, pieces[piece].begin, pieces[piece].end, assemble);
        }
      } else if (range.type == Primitive::points) {
        for (std::uint32_t i = 0; i < n; ++i) {
          ScreenPrimitive p{};
          p.flat = flat;
          if (flat) {
            corners = {idx[i]};
            polygon_flat_colors(idx[i], p.flat_front, p.flat_back);
          }
          add_point(shaded[idx[i]], p);
        }
      } else {
        // Lines: each segment's provoking vertex is its second.
        auto segment = [&](std::uint32_t i, std::uint32_t j) {
          ScreenPrimitive p{};
          p.flat = flat;
          if (flat) {
            corners = {idx[i], idx[j]};
            polygon_flat_colors(idx[j], p.flat_front, p.flat_back);
          }
          add_segment(shaded[idx[i]], shaded[idx[j]], p);
        };
        if (range.type == Primitive::lines) {
          for (std::uint32_t i = 0; i + 1 < n; i += 2) segment(i, i + 1);
        } else {
          for (std::uint32_t i = 0; i + 1 < n; ++i) segment(i, i + 1);
          if (range.type == Primitive::line_loop && n >= 2) segment(n - 1, 0);
        }
      }
    }
  });

  // Rasterization: tiles in parallel, each drawing the chunks' primitives in submission order.
  const PhongTerms phong = phong_terms(state, layout);
  const std::span<const ScreenWork> work(chunks.data(), chunk_count);
  const std::uint32_t clear_packed = pack_rgba8(state.clear_color);
  parallel_for(std::size_t(tiles_x) * std::size_t(tiles_y), threads, [&](std::size_t task) {
    // Tasks go down the columns of tiles: threads then shade tiles one above
    // the other, whose rows lie apart in memory, instead of side by side,
    // where a core's prefetching into the next tile's lines takes them from
    // the core shading it.
    const std::size_t tile = task % std::size_t(tiles_y) * std::size_t(tiles_x) + task / std::size_t(tiles_y);
    if (state.clear_first) {
      const PixelBox box = writable_box(state, fb, int(tile % std::size_t(tiles_x)), int(tile / std::size_t(tiles_x)));
      for (int y = box.y0; y < box.y1 && box.x0 < box.x1; ++y) {
        std::fill_n(fb.color_row(y) + box.x0, box.x1 - box.x0, clear_packed);
        std::fill_n(fb.depth_row(y) + box.x0, box.x1 - box.x0, state.clear_depth);
      }
    }
    bool empty = true;
    for (const ScreenWork& w : work) empty = empty && w.bins[tile].empty();
    if (empty) return;
    Rasterizer rasterizer(fb, state, layout, phong, line_width, point_size);
    rasterizer.draw_tile(work, int(tile % std::size_t(tiles_x)), int(tile / std::size_t(tiles_x)));
  });
}

}  // namespace glint::render
