#pragma once
// Stage 5, the per-fragment operations, in the order of the OpenGL 1.5
// specification's chapters 3.10 and 4.1: fog (applied to the fragment's
// colour by the rasterizer, before any test), the pixel ownership and
// scissor tests (the tile's writable box, raster_stage.cpp), the alpha test,
// a multisample draw's alpha to coverage and alpha to one, the stencil
// test, the depth test, blending or the logic op, and the colour mask. The
// accumulation buffer works on whole planes beside them
// (Framebuffer::accumulate). Each switch is a field of DrawState whose plan
// (DrawPlan) sends the draws that use it to the general kernel, so that the
// fast kernels of plain draws never test it.
//
// Every operation is inline: the rasterizer calls them once per pixel.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/vec4.hpp>

#include <glint/render/framebuffer.h>
#include <glint/render/state.h>

#include "stages.h"

namespace glint::render::detail {

class FragmentOps {
 public:
  explicit FragmentOps(const DrawState& state) : state_(state) {
    // Mesa's STATE_FOG_PARAMS_OPTIMIZED: linear fog as one multiply-add,
    // f = z (-1 / (end - start)) + end / (end - start), where end == start
    // gives a scale of 1 and a bias of -end (its quirk, kept); exp and exp2
    // as powers of 2 of density / ln 2 and density / sqrt(ln 2).
    const Fog& fog = state.fog;
    fog_scale_ = fog.end == fog.start ? 1.0f : -1.0f / (fog.end - fog.start);
    fog_bias_ = fog.end * -fog_scale_;
    fog_density_ = fog.mode == FogMode::exp ? fog.density * 1.44269504f : fog.density * 1.20112241f;
  }

  // Fog at fog coordinate z (Mesa's st_nir_lower_fog): the RGB mixed with
  // the fog colour by the factor f, clamped to [0, 1]; alpha kept.
  [[nodiscard]] glm::vec4 fog(const glm::vec4& color, float z) const {
    float f;
    switch (state_.fog.mode) {
      case FogMode::linear: f = z * fog_scale_ + fog_bias_; break;
      case FogMode::exp: f = std::exp2(-(z * fog_density_)); break;
      default: {
        const float t = z * fog_density_;
        f = std::exp2(-(t * t));
        break;
      }
    }
    f = std::clamp(f, 0.0f, 1.0f);
    const glm::vec4& c = state_.fog.color;
    return {color.r * f + c.r * (1 - f), color.g * f + c.g * (1 - f), color.b * f + c.b * (1 - f), color.a};
  }

  // The alpha test, then alpha to coverage; a fragment that fails either changes neither buffer.
  [[nodiscard]] bool alpha_passes(float alpha) const {
    return (!state_.alpha_test || compare(state_.alpha_func, alpha, state_.alpha_reference)) &&
           (!state_.alpha_to_coverage || alpha > state_.coverage_alpha_above);
  }

  // The depth test (glDepthFunc); `stored` is read only with the test enabled.
  [[nodiscard]] bool depth_passes(float depth, const float& stored) const {
    if (!state_.depth_test) return true;
    return state_.depth_func == CompareFunc::less ? depth < stored : compare(state_.depth_func, depth, stored);
  }

  // The depth write of a fragment that passed its tests (glDepthMask).
  void write_depth(float depth, float& stored) const {
    if (state_.depth_test && state_.depth_write) stored = depth;
  }

  // The stencil test: reference and stored value compared under the value mask.
  [[nodiscard]] bool stencil_passes(std::uint8_t stored) const {
    const Stencil& s = state_.stencil;
    return compare(s.func, float(s.reference & s.value_mask), float(stored & s.value_mask));
  }

  // A stencil action on the stored value, through the write mask.
  void update_stencil(StencilOp op, std::uint8_t& stored) const {
    const Stencil& s = state_.stencil;
    int value = stored;
    switch (op) {
      case StencilOp::keep: return;
      case StencilOp::zero: value = 0; break;
      case StencilOp::replace: value = s.reference; break;
      case StencilOp::increment: value = std::min(value + 1, 255); break;
      case StencilOp::decrement: value = std::max(value - 1, 0); break;
      case StencilOp::invert: value = ~value & 0xff; break;
      case StencilOp::increment_wrap: value = (value + 1) & 0xff; break;
      case StencilOp::decrement_wrap: value = (value - 1) & 0xff; break;
    }
    stored = std::uint8_t((stored & ~s.write_mask) | (value & s.write_mask));
  }

  // The colour to store over `pixel`: with GL_COLOR_LOGIC_OP the logic op of
  // the packed values (which replaces blending in RGBA mode), else `color`
  // blended with it where blending is enabled.
  // GL_SAMPLE_ALPHA_TO_ONE gives the fragment an alpha of 1 first.
  [[nodiscard]] std::uint32_t blend(const glm::vec4& fragment, std::uint32_t pixel) const {
    const glm::vec4 color = state_.alpha_to_one ? glm::vec4(fragment.r, fragment.g, fragment.b, 1) : fragment;
    if (state_.logic_op_enabled) return logic_op(pack_rgba8(color), pixel);
    return pack_rgba8(state_.blend.enabled ? blend_colors(color, unpack_rgba8(pixel)) : color);
  }

  // Writes a packed pixel, keeping the bits glColorMask protects.
  void store(std::uint32_t& pixel, std::uint32_t value) const {
    const std::uint32_t write = state_.color_write_mask;
    pixel = write == 0xffffffffu ? value : write_masked(pixel, value, write);
  }

  // Every operation in turn, for a fragment at (x, y) whose colour has had its fog.
  void write(Framebuffer& fb, int x, int y, float depth, const glm::vec4& color) const {
    if (!alpha_passes(color.a)) return;
    float& stored = fb.depth_row(y)[x];
    if (state_.stencil.enabled) {
      std::uint8_t& stencil = fb.stencil_row(y)[x];
      if (!stencil_passes(stencil)) return update_stencil(state_.stencil.fail, stencil);
      if (!depth_passes(depth, stored)) return update_stencil(state_.stencil.depth_fail, stencil);
      update_stencil(state_.stencil.depth_pass, stencil);
    } else if (!depth_passes(depth, stored)) {
      return;
    }
    write_depth(depth, stored);
    std::uint32_t& pixel = fb.color_row(y)[x];
    store(pixel, blend(color, pixel));
  }

  // A fragment shaded at set-up, which only plain draws make (no alpha
  // test, blending or other fragment operation): the GL_LESS depth test,
  // then its packed colour.
  void write_shaded(Framebuffer& fb, const Fragment& f) const {
    if (state_.depth_test) {
      float& stored = fb.depth_row(f.y)[f.x];
      if (!(f.depth < stored)) return;
      if (state_.depth_write) stored = f.depth;
    }
    store(fb.color_row(f.y)[f.x], f.color);
  }

 private:
  [[nodiscard]] std::uint32_t logic_op(std::uint32_t s, std::uint32_t d) const {
    switch (state_.logic_op) {
      case LogicOp::clear: return 0;
      case LogicOp::and_: return s & d;
      case LogicOp::and_reverse: return s & ~d;
      case LogicOp::copy: return s;
      case LogicOp::and_inverted: return ~s & d;
      case LogicOp::noop: return d;
      case LogicOp::xor_: return s ^ d;
      case LogicOp::or_: return s | d;
      case LogicOp::nor: return ~(s | d);
      case LogicOp::equiv: return ~(s ^ d);
      case LogicOp::invert: return ~d;
      case LogicOp::or_reverse: return s | ~d;
      case LogicOp::copy_inverted: return ~s;
      case LogicOp::or_inverted: return ~s | d;
      case LogicOp::nand: return ~(s & d);
      case LogicOp::set: return 0xffffffffu;
    }
    return s;
  }

  [[nodiscard]] glm::vec4 blend_colors(const glm::vec4& source, const glm::vec4& destination) const {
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
        case BlendFactor::src_alpha_saturate: {
          const float f_rgb = std::min(source.a, 1 - destination.a);
          return glm::vec4(f_rgb, f_rgb, f_rgb, 1);
        }
      }
      return glm::vec4(0);
    };
    return source * factor(state_.blend.source) + destination * factor(state_.blend.destination);
  }

  const DrawState& state_;
  float fog_scale_ = 1, fog_bias_ = 0, fog_density_ = 1;
};

}  // namespace glint::render::detail
