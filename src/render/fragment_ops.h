#pragma once
// Stage 5, the per-fragment operations, in the order of the OpenGL 1.5
// specification's chapter 4.1: the pixel ownership and scissor tests (the
// tile's writable box, raster_stage.cpp), the alpha test, the depth test,
// blending and the colour mask. A new operation (fog before them, the stencil
// test between alpha and depth, the logic op after blending, the
// accumulation buffer beside them) is a member here, called where GL puts it
// in write(), and its switch a field of DrawPlan.
//
// Every operation is inline: the rasterizer calls them once per pixel.

#include <cstdint>

#include <glm/vec4.hpp>

#include <glint/render/framebuffer.h>
#include <glint/render/state.h>

#include "stages.h"

namespace glint::render::detail {

class FragmentOps {
 public:
  explicit FragmentOps(const DrawState& state) : state_(state) {}

  // The alpha test; a fragment that fails it changes neither buffer.
  [[nodiscard]] bool alpha_passes(float alpha) const {
    return !state_.alpha_test || compare(state_.alpha_func, alpha, state_.alpha_reference);
  }

  // The depth test (GL_LESS); `stored` is read only with the test enabled.
  [[nodiscard]] bool depth_passes(float depth, const float& stored) const {
    return !state_.depth_test || depth < stored;
  }

  // The depth write of a fragment that passed its tests (glDepthMask).
  void write_depth(float depth, float& stored) const {
    if (state_.depth_test && state_.depth_write) stored = depth;
  }

  // The colour to store over `pixel`: `color` blended with it where blending is enabled.
  [[nodiscard]] std::uint32_t blend(const glm::vec4& color, std::uint32_t pixel) const {
    return pack_rgba8(state_.blend.enabled ? blend_colors(color, unpack_rgba8(pixel)) : color);
  }

  // Writes a packed pixel, keeping the bits glColorMask protects.
  void store(std::uint32_t& pixel, std::uint32_t value) const {
    const std::uint32_t write = state_.color_write_mask;
    pixel = write == 0xffffffffu ? value : write_masked(pixel, value, write);
  }

  // Every operation in turn, for a fragment of a line or point at (x, y).
  void write(Framebuffer& fb, int x, int y, float depth, const glm::vec4& color) const {
    if (!alpha_passes(color.a)) return;
    float& stored = fb.depth_row(y)[x];
    if (!depth_passes(depth, stored)) return;
    write_depth(depth, stored);
    std::uint32_t& pixel = fb.color_row(y)[x];
    store(pixel, blend(color, pixel));
  }

  // A fragment shaded at set-up, which only plain draws make (no alpha
  // test, no blending): the depth test, then its packed colour.
  void write_shaded(Framebuffer& fb, const Fragment& f) const {
    if (state_.depth_test) {
      float& stored = fb.depth_row(f.y)[f.x];
      if (!(f.depth < stored)) return;
      if (state_.depth_write) stored = f.depth;
    }
    store(fb.color_row(f.y)[f.x], f.color);
  }

 private:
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
      }
      return glm::vec4(0);
    };
    return source * factor(state_.blend.source) + destination * factor(state_.blend.destination);
  }

  const DrawState& state_;
};

}  // namespace glint::render::detail
