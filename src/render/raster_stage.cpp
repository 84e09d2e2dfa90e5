// Stage 4, rasterization: tiles in parallel, each drawing every chunk's
// binned triangles, lines, points and set-up fragments in submission order,
// with GL's rules (pixel centres at half-integers, Mesa's bottom-left fill rule,
// perspective-correct attributes, diamond-exit lines); each pixel's colour,
// texture included, then goes through the fragment operations (fragment_ops.h).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <span>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <glint/core/parallel.h>
#include <glint/render/lighting.h>

#include "fragment_ops.h"
#include "smooth_primitives.h"
#include "span_kernels.h"
#include "stages.h"

namespace glint::render::detail {
namespace {

// Integer division rounding down (floor_div) or up (ceil_div), for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// The pixels of the tile of tile_size pixels at (tile_x, tile_y) that a draw
// may write: within the framebuffer and, with the scissor test, its box.
PixelBox writable_box(const DrawState& state, const Framebuffer& fb, int tile_x, int tile_y) {
  PixelBox box{tile_x * tile_size, tile_y * tile_size, std::min(fb.width(), (tile_x + 1) * tile_size),
               std::min(fb.height(), (tile_y + 1) * tile_size)};
  return state.scissor_test ? pixels_within(state.scissor, fb.samples_per_side(), box) : box;
}

class Rasterizer {
 public:
  Rasterizer(Framebuffer& fb, const DrawState& state, const DrawPlan& plan)
      : fb_(fb),
        state_(state),
        plan_(plan),
        layout_(plan.layout),
        phong_(plan.phong),
        ops_(state),
        line_width_(plan.line_width),
        point_size_(plan.point_size) {}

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
        // Likewise a triangle's set-up, and a few entries later (its set-up
        // arrived by then) its planes: set-up wrote them long before, and a
        // fine mesh's no longer fit the caches.
        if (i + ahead < bin.size() && (bin[i + ahead] & (linear_flag | fragment_flag | small_flag)) == small_flag) {
          const char* next = reinterpret_cast<const char*>(&work.small[bin[i + ahead] & ~small_flag]);
          __builtin_prefetch(next);
          __builtin_prefetch(next + sizeof(SmallSetup) - 1);
        }
        if (i + ahead < bin.size() && (bin[i + ahead] & (linear_flag | fragment_flag | small_flag)) == 0) {
          const char* next = reinterpret_cast<const char*>(&work.triangles[bin[i + ahead]]);
          __builtin_prefetch(next);
          __builtin_prefetch(next + sizeof(TriangleSetup) - 1);
        }
        constexpr std::size_t planes_ahead = ahead / 2;
        if (i + planes_ahead < bin.size() && (bin[i + planes_ahead] & (linear_flag | fragment_flag | small_flag)) == 0 &&
            layout_.count > 0) {
          const Plane* next = planes_ + work.triangles[bin[i + planes_ahead]].first_attribute;
          __builtin_prefetch(next);
          __builtin_prefetch(next + layout_.count - 1);
        }
        if (entry & linear_flag) {
          const ScreenPrimitive& p = work.linear[entry & ~linear_flag];
          if (p.kind == Kind::line)
            state_.line_smooth ? smooth_line(p) : state_.rectangular_lines ? rectangular_line(p) : line(p);
          else
            state_.point_smooth ? smooth_point(p) : point(p);
        } else if (entry & fragment_flag) {
          fragment(work.fragments[entry & ~fragment_flag]);
        } else if (entry & small_flag) {
          small_setup(work.small[entry & ~small_flag]);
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
    const glm::vec4 primary = color;
    auto texel = [&](const TextureStage& stage) {
      glm::vec4 strq(0);
      for (int i = 0; i < count; ++i) strq += weights[i] * p.v[i].tex[std::size_t(stage.unit)];
      const glm::vec3 str = stage.projective ? glm::vec3(strq) / strq.w : glm::vec3(strq);
      return stage.texture->sample(str, 0);
    };
    if (layout_.crossbar) {
      color = combine_units(texel, color);
    } else {
      for (int k = 0; k < layout_.texture_count; ++k) {
        const TextureStage& stage = layout_.textures[std::size_t(k)];
        color = apply_texture_env(*stage.env, stage.texture->base, color, texel(stage), primary);
      }
    }
    if (layout_.secondary >= 0) {
      glm::vec3 secondary(0);
      if (p.flat) {
        secondary = p.back_facing ? p.flat_back_secondary : p.flat_front_secondary;
      } else {
        for (int i = 0; i < count; ++i)
          secondary += weights[i] * (p.back_facing ? p.v[i].back_secondary : p.v[i].front_secondary);
      }
      color = with_secondary(color, secondary);
    }
    if (state_.fog.enabled) {
      float z = 0;
      for (int i = 0; i < count; ++i) z += weights[i] * p.v[i].fog;
      color = ops_.fog(color, z);
    }
    return layout_.secondary >= 0 ? clamped_color(color) : color;
  }

  // GL_SEPARATE_SPECULAR_COLOR's colour sum, after texturing and before fog,
  // as Mesa's fixed-function fragment shader adds it (unclamped: the sum is
  // clamped as the shader's output, after fog).
  static glm::vec4 with_secondary(const glm::vec4& color, const glm::vec3& secondary) {
    return {color.r + secondary.r, color.g + secondary.g, color.b + secondary.b, color.a};
  }
  static glm::vec4 clamped_color(const glm::vec4& color) { return glm::clamp(color, glm::vec4(0.0f), glm::vec4(1.0f)); }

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
    if (state_.color_material)
      apply_color_material(state_.color_material_face, state_.color_material_mode, back, color, material);
    return illuminate(state_.lighting, material, eye, back ? -normal : normal);
  }

  // log2 of the texels a pixel step covers (GL's lambda, from the scale
  // factor rho), for the coordinates str and their steps dx and dy in x and y.
  float level_of_detail(const Texture& texture, const glm::vec3& str, glm::vec3 dx, glm::vec3 dy) const {
    const Image8& base = texture.levels[0];
    glm::vec3 size(float(base.width), float(base.height), 0);
    if (texture.target == TextureTarget::three_d) {
      size.y = float(base.height / texture.depths[0]);
      size.z = float(texture.depths[0]);
    } else if (texture.target == TextureTarget::cube_map) {
      // A face's coordinates are the direction's over twice its major axis.
      const float major = std::max({std::fabs(str.x), std::fabs(str.y), std::fabs(str.z)});
      size = glm::vec3(major > 0 ? float(base.width) / (2 * major) : 0.0f);
    }
    const float rho = std::max(glm::length(dx * size), glm::length(dy * size)) / float(fb_.samples_per_side());
    return rho > 0 ? std::log2(rho) : -1.0f;
  }

  // The texture units in use on a fragment of colour `color` whose units
  // sample as texel(stage) says, through the crossbar: every unit samples
  // first, so that each combine can read any unit's texel.
  template <class Sample>
  glm::vec4 combine_units(const Sample& texel, glm::vec4 color) const {
    const glm::vec4 primary = color;
    UnitTexels texels{};
    for (int k = 0; k < layout_.texture_count; ++k) {
      const TextureStage& stage = layout_.textures[std::size_t(k)];
      texels[std::size_t(stage.unit)] = texel(stage);
    }
    for (int k = 0; k < layout_.texture_count; ++k) {
      const TextureStage& stage = layout_.textures[std::size_t(k)];
      color =
          apply_texture_env(*stage.env, stage.texture->base, color, texels[std::size_t(stage.unit)], primary, &texels);
    }
    return color;
  }

  // The colour of a triangle's fragment at (x, y) through every texture unit in use.
  glm::vec4 textured(const TriangleSetup& t, const Plane* planes, float x, float y, float inv_q,
                     glm::vec4 color) const {
    auto texel = [&](const TextureStage& stage) {
      const Plane* p = planes + stage.plane;
      const int n = stage.coordinates;
      // The coordinates are plane / Q where Q is the plane of 1/w or, projective, of q/w.
      Plane q_plane = t.q;
      float inv = inv_q;
      if (stage.projective) {
        q_plane = p[n];
        inv = 1.0f / q_plane.at(x, y);
      }
      glm::vec3 str(0), dx(0), dy(0);
      for (int c = 0; c < n; ++c) {
        str[c] = p[c].at(x, y) * inv;
        // d(S/Q)/dx = (S_x - s Q_x) / Q, and likewise in y.
        dx[c] = (p[c].fx - str[c] * q_plane.fx) * inv;
        dy[c] = (p[c].fy - str[c] * q_plane.fy) * inv;
      }
      const Texture& texture = *stage.texture;
      return texture.sample(str, level_of_detail(texture, str, dx, dy));
    };
    if (layout_.crossbar) return combine_units(texel, color);
    const glm::vec4 primary = color;
    for (int k = 0; k < layout_.texture_count; ++k) {
      const TextureStage& stage = layout_.textures[std::size_t(k)];
      color = apply_texture_env(*stage.env, stage.texture->base, color, texel(stage), primary);
    }
    return color;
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
    if (layout_.texture_count > 0) color = textured(t, planes, x, y, inv_q, color);
    if (layout_.secondary >= 0) {
      const Plane* s = planes + layout_.secondary;
      // Flat shaded, the planes hold the provoking vertex's colour as it is.
      const glm::vec3 secondary = layout_.flat >= 0 ? glm::vec3(s[0].f0, s[1].f0, s[2].f0)
                                                    : glm::vec3(value(layout_.secondary), value(layout_.secondary + 1),
                                                                value(layout_.secondary + 2));
      color = with_secondary(color, secondary);
    }
    if (layout_.fog >= 0) color = ops_.fog(color, value(layout_.fog));
    return layout_.secondary >= 0 ? clamped_color(color) : color;
  }

  // glPolygonStipple's bit for framebuffer pixel (x, y): the pattern is
  // aligned to the window's pixels (not samples) and repeats every 32.
  bool stipple_passes(int x, int y) const {
    const int samples = fb_.samples_per_side();
    const std::uint32_t row = state_.polygon_stipple_rows[std::size_t(y / samples % 32)];
    return (row >> (31 - x / samples % 32) & 1u) != 0;
  }

  // What the plain span kernels do with one pixel, the colour computed at set-up.
  void fragment(const Fragment& f) {
    if (f.x < x_begin_ || f.x >= x_end_ || f.y < y_begin_ || f.y >= y_end_) return;  // outside the scissor box
    ops_.write_shaded(fb_, f);
  }

  void triangle(const TriangleSetup& t) {
    const int px0 = std::max(t.x0, x_begin_), px1 = std::min(t.x1, x_end_ - 1);
    const int py0 = std::max(t.y0, y_begin_), py1 = std::min(t.y1, y_end_ - 1);
    if (px0 > px1 || py0 > py1) return;
    const Plane* planes = planes_ + t.first_attribute;
    const DrawPlan::TriangleKernel kernel = plan_.triangle_kernel;
    const bool simple_flat = kernel == DrawPlan::TriangleKernel::flat;
    const bool simple_smooth = kernel == DrawPlan::TriangleKernel::smooth;
    const bool stippled = plan_.polygon_stipple;  // then the kernel is the general one
    const std::uint32_t flat_packed = simple_flat ? pack_rgba8(flat_color(planes)) : 0;
    const std::int64_t cx0 = std::int64_t(px0) * subpixel_one + subpixel_one / 2;
    if ((simple_flat || simple_smooth) && short_edges(t)) {
      small_triangle(t, planes, simple_smooth, flat_packed, px0, px1, py0, py1);
      return;
    }
    const std::int64_t step[3] = {t.ea[0] * subpixel_one, t.ea[1] * subpixel_one, t.ea[2] * subpixel_one};
    // Edges that every pixel of this tile's part of the box is inside (E is
    // linear, so its least value is at a corner) need no test: in a tile
    // wholly inside the triangle every row is the full width.
    // The others are walked row by row without dividing: each keeps the
    // first (or last) inside pixel of the row and the remainder of the
    // division that defines it, E(px0 + i) = E(px0) + i * step >= 0.
    struct EdgeWalk {
      int kind;                          // 0: bounds the run from below, 1: from above, 2: horizontal
      std::int64_t bound;                // the run's first (kind 0) or last (kind 1) pixel, from px0
      std::int64_t rest;                 // kind 0: bound * step + E >= 0, less than step; kind 1: E - bound * |step|
      std::int64_t divisor;              // |step|
      std::int64_t row_bound, row_rest;  // what one row up adds (kind 2: E itself and its change)
    };
    EdgeWalk walks[3];
    int walk_count = 0;
    {
      const std::int64_t cy0 = std::int64_t(py0) * subpixel_one + subpixel_one / 2;
      for (int k = 0; k < 3; ++k) {
        const std::int64_t e = t.ea[k] * cx0 + t.eb[k] * cy0 + t.ec[k];
        const std::int64_t row_step = std::int64_t(t.eb[k]) * subpixel_one;
        const std::int64_t least =
            e + std::min<std::int64_t>(0, step[k] * (px1 - px0)) + std::min<std::int64_t>(0, row_step * (py1 - py0));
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
      if (kernel == DrawPlan::TriangleKernel::phong) {
        // Every run, however short, so that each pixel takes the kernel's arithmetic.
        const bool back = t.back_facing && phong_.two_sided;
        const PhongSide& side = back ? phong_.back : phong_.front;
        if (!ops_.alpha_passes(float(side.alpha) / 255.0f)) continue;  // one alpha for the whole run
        PhongSpan span;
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
        shade_phong_span(span);
        continue;
      }
      // Every run of the plain kernels, however short, takes the vector
      // kernels: a fine mesh's runs are mostly a few pixels, which one
      // masked vector still shades in fewer instructions than a scalar loop.
      if (simple_flat || simple_smooth) {
        Span span;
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
          shade_flat_span(span);
        } else {
          for (int c = 0; c < 4; ++c) {
            const Plane& p = planes[layout_.color + c];
            span.color[c] = {p.row_base(fy), p.fx};
          }
          shade_smooth_span(span);
        }
        continue;
      }
      for (int px = px0 + first; px <= px0 + last; ++px) {
        if (stippled && !stipple_passes(px, py)) continue;
        const float fx = float(px);
        const float depth = t.z.at(fx, fy);
        if (plan_.ordered_fragments) {
          ops_.write(fb_, px, py, depth, triangle_color(t, planes, fx, fy, t.q.at(fx, fy)));
          continue;
        }
        if (!ops_.depth_passes(depth, depth_row[px])) continue;
        const glm::vec4 color = triangle_color(t, planes, fx, fy, t.q.at(fx, fy));
        if (!ops_.alpha_passes(color.a)) continue;  // the alpha test comes before the depth write
        ops_.write_depth(depth, depth_row[px]);
        ops_.store(color_row[px], ops_.blend(color, color_row[px]));
      }
    }
  }

  // Whether every edge of t spans at most 16 pixels in x and in y. Then
  // its edge functions stay below 2^27 over its box and the vector's lanes
  // past it (edges of 2^12 in 1/256 pixels, times distances of at most 32
  // pixels, twice), so the block kernel's 32-bit lanes hold them.
  static bool short_edges(const TriangleSetup& t) {
    constexpr std::int32_t most = 16 * std::int32_t(subpixel_one);
    std::int32_t longest = 0;
    for (int k = 0; k < 3; ++k) longest = std::max({longest, std::abs(t.ea[k]), std::abs(t.eb[k])});
    return longest <= most;
  }

  // The block kernel over the framebuffer, under the draw's depth and colour write state.
  void shade_in_framebuffer(TriangleBlock& block) {
    block.depth_test = state_.depth_test;
    block.depth_write = state_.depth_write;
    block.color_write_mask = state_.color_write_mask;
    block.depth_pixels = fb_.depth_row(0);
    block.color_pixels = fb_.color_row(0);
    block.stride = fb_.width();
    shade_triangle_block(block);
  }

  // What triangle() does with a SmallSetup (the smooth kernel, short edges):
  // the same block, its edge functions moved from the box's first pixel to
  // the first of its part of the tile.
  void small_setup(const SmallSetup& t) {
    const int px0 = std::max(t.x0, x_begin_), px1 = std::min(t.x0 + t.width - 1, x_end_ - 1);
    const int py0 = std::max(t.y0, y_begin_), py1 = std::min(t.y0 + t.height - 1, y_end_ - 1);
    if (px0 > px1 || py0 > py1) return;
    TriangleBlock block;
    block.x_first = px0;
    block.y_first = py0;
    block.width = px1 - px0 + 1;
    block.height = py1 - py0 + 1;
    const auto dx = std::int32_t(px0 - t.x0), dy = std::int32_t(py0 - t.y0);
    for (int k = 0; k < 3; ++k) {
      block.edge_dx[k] = std::int32_t(t.ea[k]) * std::int32_t(subpixel_one);
      block.edge_dy[k] = std::int32_t(t.eb[k]) * std::int32_t(subpixel_one);
      block.edge[k] = t.edge[k] + block.edge_dx[k] * dx + block.edge_dy[k] * dy;
    }
    block.z = t.z;
    block.q = t.q;
    block.constant_q = t.q.fx == 0;
    block.smooth = true;
    for (int c = 0; c < 4; ++c) block.color[c] = t.color[c];
    shade_in_framebuffer(block);
  }

  // A triangle with short edges: its part of the tile in one call of the block kernel.
  void small_triangle(const TriangleSetup& t, const Plane* planes, bool smooth, std::uint32_t flat_packed, int px0,
                      int px1, int py0, int py1) {
    TriangleBlock block;
    block.x_first = px0;
    block.y_first = py0;
    block.width = px1 - px0 + 1;
    block.height = py1 - py0 + 1;
    const std::int64_t cx0 = std::int64_t(px0) * subpixel_one + subpixel_one / 2;
    const std::int64_t cy0 = std::int64_t(py0) * subpixel_one + subpixel_one / 2;
    for (int k = 0; k < 3; ++k) {
      block.edge[k] = std::int32_t(t.ea[k] * cx0 + t.eb[k] * cy0 + t.ec[k]);
      block.edge_dx[k] = std::int32_t(t.ea[k] * subpixel_one);
      block.edge_dy[k] = std::int32_t(t.eb[k] * subpixel_one);
    }
    block.z = t.z;
    block.q = t.q;
    block.constant_q = t.q.fx == 0;
    block.smooth = smooth;
    if (smooth) {
      for (int c = 0; c < 4; ++c) block.color[c] = planes[layout_.color + c];
    }
    block.flat_color = flat_packed;
    shade_in_framebuffer(block);
  }

  // llvmpipe's lines (lp_setup_line.c), reproduced on purpose: the diamond-exit rule
  // decides whether each end's pixel is drawn, moving the end by up to a
  // pixel along the major axis; the line becomes a parallelogram of the
  // line width across the minor axis (corners snapped to 1/256 pixel,
  // pixel centres at the half-integers), filled with the triangles' fill rule.
  void line(const ScreenPrimitive& p) {
    const WindowVertex& a = p.v[0];
    const WindowVertex& b = p.v[1];
    float v1[2] = {a.pos.x, a.pos.y}, v2[2] = {b.pos.x, b.pos.y};
    float dx = v1[0] - v2[0], dy = v1[1] - v2[1];
    if (dx * dx + dy * dy == 0) return;
    auto sign = [](float v) { return v >= 0; };
    auto frac = [](float v) { return v - std::floor(v); };
    const float x1diff = v1[0] - std::floor(v1[0]) - 0.5f, y1diff = v1[1] - std::floor(v1[1]) - 0.5f;
    float x2diff = v2[0] - std::floor(v2[0]) - 0.5f, y2diff = v2[1] - std::floor(v2[1]) - 0.5f;
    const bool x_major = std::fabs(dx) >= std::fabs(dy);
    const std::int64_t fixed_width = std::max<std::int64_t>(1, std::lround(line_width_)) * subpixel_one;
    float x_offset = 0, y_offset = 0, x_offset_end = 0, y_offset_end = 0;
    bool draw_start, draw_end, will_draw_start, will_draw_end;
    if (x_major) {
      const float dydx = dy / dx;
      if (y2diff == -0.5f && dy < 0) y2diff = 0.5f;
      if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f)
        draw_start = true;
      else if (sign(x1diff) == sign(-dx))
        draw_start = false;
      else if (sign(-y1diff) != sign(dy))
        draw_start = true;
      else {
        const float y_intersect = frac(v1[1]) + x1diff * dydx;
        draw_start = y_intersect < 1 && y_intersect > 0;
      }
      if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f)
        draw_end = false;
      else if (sign(x2diff) != sign(-dx))
        draw_end = false;
      else if (sign(-y2diff) == sign(dy))
        draw_end = true;
      else {
        const float y_intersect = frac(v2[1]) + x2diff * dydx;
        draw_end = y_intersect < 1 && y_intersect > 0;
      }
      will_draw_start = sign(-x1diff) != sign(dx);
      will_draw_end = sign(x2diff) == sign(-dx) || x2diff == 0;
      if (dx < 0) {
        std::swap(v1, v2);
        if (will_draw_start != draw_start) {
          x_offset_end = -x1diff - 0.5f;
          y_offset_end = x_offset_end * dydx;
        }
        if (will_draw_end != draw_end) {
          x_offset = -x2diff - 0.5f;
          y_offset = x_offset * dydx;
        }
      } else {
        if (will_draw_start != draw_start) {
          x_offset = -x1diff + 0.5f;
          y_offset = x_offset * dydx;
        }
        if (will_draw_end != draw_end) {
          x_offset_end = -x2diff + 0.5f;
          y_offset_end = x_offset_end * dydx;
        }
      }
    } else {
      const float dxdy = dx / dy;
      if (x2diff == -0.5f && dx < 0) x2diff = 0.5f;
      if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f)
        draw_start = true;
      else if (sign(-y1diff) == sign(dy))
        draw_start = false;
      else if (sign(x1diff) != sign(-dx))
        draw_start = true;
      else {
        const float x_intersect = frac(v1[0]) + y1diff * dxdy;
        draw_start = x_intersect < 1 && x_intersect > 0;
      }
      if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f)
        draw_end = false;
      else if (sign(-y2diff) != sign(dy))
        draw_end = false;
      else if (sign(x2diff) == sign(-dx))
        draw_end = true;
      else {
        const float x_intersect = frac(v2[0]) + y2diff * dxdy;
        draw_end = x_intersect < 1 && x_intersect >= 0;
      }
      will_draw_start = sign(y1diff) == sign(dy);
      will_draw_end = sign(-y2diff) == sign(dy) || y2diff == 0;
      if (dy > 0) {
        std::swap(v1, v2);
        if (will_draw_start != draw_start) {
          y_offset_end = -y1diff + 0.5f;
          x_offset_end = y_offset_end * dxdy;
        }
        if (will_draw_end != draw_end) {
          y_offset = -y2diff + 0.5f;
          x_offset = y_offset * dxdy;
        }
      } else {
        if (will_draw_start != draw_start) {
          y_offset = -y1diff - 0.5f;
          x_offset = y_offset * dxdy;
        }
        if (will_draw_end != draw_end) {
          y_offset_end = -y2diff - 0.5f;
          x_offset_end = y_offset_end * dxdy;
        }
      }
    }
    // The parallelogram's corners, the pixel centre offset taken off.
    const std::int64_t sx1 = to_fixed(v1[0] + x_offset - 0.5f), sy1 = to_fixed(v1[1] + y_offset - 0.5f);
    const std::int64_t sx2 = to_fixed(v2[0] + x_offset_end - 0.5f), sy2 = to_fixed(v2[1] + y_offset_end - 0.5f);
    const std::int64_t half = fixed_width / 2;
    std::int64_t x[4], y[4];
    if (x_major) {
      x[0] = x[3] = sx1;
      x[1] = x[2] = sx2;
      y[0] = sy1 - half;
      y[1] = sy2 - half;
      y[2] = sy2 + half;
      y[3] = sy1 + half;
    } else {
      x[0] = sx1 - half;
      x[1] = sx2 - half;
      x[2] = sx2 + half;
      x[3] = sx1 + half;
      y[0] = y[3] = sy1;
      y[1] = y[2] = sy2;
    }
    const auto [c, dcdx, dcdy] = quad_edges(x, y);
    const int x0 = int((std::min({x[0], x[1], x[2], x[3]}) + subpixel_one - 1) >> subpixel_bits);
    const int x1 = int((std::max({x[0], x[1], x[2], x[3]}) + subpixel_one - 1) >> subpixel_bits) - 1;
    const int y0 = int((std::min({y[0], y[1], y[2], y[3]}) + subpixel_one - 1) >> subpixel_bits);
    const int y1 = int((std::max({y[0], y[1], y[2], y[3]}) + subpixel_one - 1) >> subpixel_bits) - 1;
    // Columns (x-major) or rows (y-major) along the line, and across it the
    // few pixels the parallelogram can reach there.
    const int major_first = x_major ? std::max(x0, x_begin_) : std::max(y0, y_begin_);
    const int major_last = x_major ? std::min(x1, x_end_ - 1) : std::min(y1, y_end_ - 1);
    const float major_a = x_major ? a.pos.x : a.pos.y, delta = x_major ? b.pos.x - a.pos.x : b.pos.y - a.pos.y;
    const int reach = int(fixed_width >> subpixel_bits) / 2 + 2;
    for (int m = major_first; m <= major_last; ++m) {
      // Where the line crosses this column or row.
      const float centre_m = float(m) + 0.5f;
      const float along = x_major ? (centre_m - float(v1[0])) / (v2[0] - v1[0]) : (centre_m - v1[1]) / (v2[1] - v1[1]);
      const float across = x_major ? v1[1] + along * (v2[1] - v1[1]) : v1[0] + along * (v2[0] - v1[0]);
      const int n_first = int(std::floor(across)) - reach, n_last = int(std::floor(across)) + reach;
      // Attributes at the pixel centre's position along the line.
      const float t = std::clamp((centre_m - major_a) / delta, 0.0f, 1.0f);
      const float depth = a.pos.z + t * (b.pos.z - a.pos.z);
      float w[2] = {(1 - t) * a.pos.w, t * b.pos.w};
      const float sum = w[0] + w[1];
      float weights[3] = {w[0] / sum, w[1] / sum, 0};
      std::optional<glm::vec4> color;
      for (int n = n_first; n <= n_last; ++n) {
        const std::int64_t px = x_major ? m : n, py = x_major ? n : m;
        bool inside = true;
        for (int k = 0; k < 4 && inside; ++k)
          inside = c[k] + dcdy[k] * (py << subpixel_bits) - dcdx[k] * (px << subpixel_bits) > 0;
        if (!inside) continue;
        if (px < x_begin_ || px >= x_end_ || py < y_begin_ || py >= y_end_) continue;
        if (!color) color = shade(p, weights, 2);
        ops_.write(fb_, int(px), int(py), depth, *color);
      }
    }
  }

  // GL's square points on Mesa's grid (llvmpipe's legacy points): an odd
  // size centres on the pixel holding the snapped position, an even one on
  // the pixel corner nearest it.
  void point(const ScreenPrimitive& p) {
    const WindowVertex& v = p.v[0];
    const int size = std::max(1, int(std::lround(point_size_)));
    auto first_pixel_of = [&](float coordinate) {
      const std::int64_t fixed = to_fixed(coordinate);
      return size % 2 == 1 ? int(fixed >> subpixel_bits) - (size - 1) / 2
                           : int((fixed + subpixel_one / 2) >> subpixel_bits) - size / 2;
    };
    const int x0 = first_pixel_of(v.pos.x), y0 = first_pixel_of(v.pos.y);
    float weights[3] = {1, 0, 0};
    const glm::vec4 color = shade(p, weights, 1);
    for (int y = std::max(y0, y_begin_); y < std::min(y0 + size, y_end_); ++y)
      for (int x = std::max(x0, x_begin_); x < std::min(x0 + size, x_end_); ++x) ops_.write(fb_, x, y, v.pos.z, color);
  }

  // GL_LINE_SMOOTH and GL_POINT_SMOOTH (smooth_primitives.h): the fragments'
  // alpha times their coverage, clamped as llvmpipe clamps the colour.
  void smooth_line(const ScreenPrimitive& p) {
    const PixelBox box{x_begin_, y_begin_, x_end_, y_end_};
    smooth_line_fragments(p.v[0].pos, p.v[1].pos, line_width_, box, [&](const SmoothFragment& f) {
      glm::vec4 color = shade(p, f.weights, 2);
      color.a = std::clamp(color.a * f.coverage, 0.0f, 1.0f);
      ops_.write(fb_, f.x, f.y, f.depth, color);
    });
  }

  void rectangular_line(const ScreenPrimitive& p) {
    const PixelBox box{x_begin_, y_begin_, x_end_, y_end_};
    const glm::vec2 attribute_centre = glm::vec2(0.5f) + state_.sample_offset;
    rectangular_line_fragments(
        p.v[0].pos, p.v[1].pos, line_width_, attribute_centre, box,
        [&](const SmoothFragment& f) { ops_.write(fb_, f.x, f.y, f.depth, shade(p, f.weights, 2)); });
  }

  void smooth_point(const ScreenPrimitive& p) {
    const WindowVertex& v = p.v[0];
    float weights[3] = {1, 0, 0};
    const glm::vec4 color = shade(p, weights, 1);
    const PixelBox box{x_begin_, y_begin_, x_end_, y_end_};
    smooth_point_fragments({v.pos.x, v.pos.y}, v.pos.z, point_size_, state_.point_size_per_vertex, box,
                           [&](const SmoothFragment& f) {
                             glm::vec4 covered = color;
                             covered.a = std::clamp(color.a * f.coverage, 0.0f, 1.0f);
                             ops_.write(fb_, f.x, f.y, f.depth, covered);
                           });
  }

  Framebuffer& fb_;
  const DrawState& state_;
  const DrawPlan& plan_;
  const AttributeLayout& layout_;
  const PhongTerms& phong_;
  const FragmentOps ops_;
  const Plane* planes_ = nullptr;  // the attribute planes of the chunk being drawn
  float line_width_, point_size_;
  int x_begin_ = 0, y_begin_ = 0, x_end_ = 0, y_end_ = 0;
};

// One tile: clear_first's clear, then the chunks' primitives binned there.
void raster_tile(const DrawPlan& plan, const DrawState& state, std::span<const ScreenWork> work, Framebuffer& fb,
                 int tile_x, int tile_y) {
  if (state.clear_first) {
    const std::uint32_t clear_packed = pack_rgba8(state.clear_color);
    const PixelBox box = writable_box(state, fb, tile_x, tile_y);
    for (int y = box.y0; y < box.y1 && box.x0 < box.x1; ++y) {
      std::fill_n(fb.color_row(y) + box.x0, box.x1 - box.x0, clear_packed);
      std::fill_n(fb.depth_row(y) + box.x0, box.x1 - box.x0, state.clear_depth);
    }
  }
  const auto tile = std::size_t(tile_y) * std::size_t(plan.tiles_x) + std::size_t(tile_x);
  bool empty = true;
  for (const ScreenWork& w : work) empty = empty && w.bins[tile].empty();
  if (empty) return;
  Rasterizer rasterizer(fb, state, plan);
  rasterizer.draw_tile(work, tile_x, tile_y);
}

}  // namespace

void run_raster_stage(const DrawPlan& plan, const DrawState& state, std::span<const ScreenWork> work, Framebuffer& fb,
                      unsigned threads, const std::atomic<bool>* cancel) {
  const auto tiles_x = std::size_t(plan.tiles_x), tiles_y = std::size_t(plan.tiles_y);
  parallel_for(tiles_x * tiles_y, threads, [&](std::size_t task) {
    if (stopped(cancel)) return;
    // Tasks go down the columns of tiles: threads then shade tiles one above
    // the other, whose rows lie apart in memory, instead of side by side,
    // where a core's prefetching into the next tile's lines takes them from
    // the core shading it.
    raster_tile(plan, state, work, fb, int(task / tiles_y), int(task % tiles_y));
  });
}

void run_raster_rows(const DrawPlan& plan, const DrawState& state, const ScreenWork& work, Framebuffer& fb,
                     const std::atomic<bool>* cancel) {
  for (int tile_y = 0; tile_y < plan.tiles_y; ++tile_y) {
    if (!in_rows(work.row_mask, tile_y)) continue;
    for (int tile_x = 0; tile_x < plan.tiles_x; ++tile_x) {
      if (stopped(cancel)) return;
      raster_tile(plan, state, {&work, 1}, fb, tile_x, tile_y);
    }
  }
}

}  // namespace glint::render::detail
