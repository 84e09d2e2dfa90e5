// Pixel rectangles' fragments (<glint/render/pixel_rect.h>) through the
// per-fragment operations of fragment_ops.h, as glDrawPixels, glCopyPixels
// and glBitmap make them in GL's chapter 3.6-3.7.
#include <glint/render/pixel_rect.h>

#include <algorithm>

#include <glm/vec2.hpp>

#include <glint/render/texture.h>

#include "fragment_ops.h"

namespace glint::render {

void write_fragments(Framebuffer& fb, const DrawState& state, const FragmentRow& row) {
  const PixelBox whole{0, 0, fb.width(), fb.height()};
  const PixelBox box = state.scissor_test ? pixels_within(state.scissor, 1, whole) : whole;
  if (row.y < box.y0 || row.y >= box.y1) return;
  const auto count = int(row.colors.size());
  const int first = std::max(row.x, box.x0) - row.x;
  const int last = std::min(row.x + count, box.x1) - row.x;
  // Every fragment has the same texture coordinates, so one texel, sampled
  // as a magnified texture is (Mesa textures pixel rectangles likewise);
  // the raster position keeps the first unit's coordinates, so the first unit textures them.
  const TextureUnit& unit = state.texture_units[0];
  glm::vec4 texel(0);
  if (unit.texture != nullptr) {
    const glm::vec4& t = row.texcoord;  // already through the texture matrix (glRasterPos)
    texel = unit.texture->sample(glm::vec3(t) / (t.w != 0.0f ? t.w : 1.0f), -1.0f);
  }
  const detail::FragmentOps ops(state);
  for (int i = first; i < last; ++i) {
    if (!row.coverage.empty() && row.coverage[std::size_t(i)] == 0) continue;
    const float depth = row.depths.empty() ? row.depth : row.depths[std::size_t(i)];
    const glm::vec4& color = row.colors[std::size_t(i)];
    const glm::vec4 textured =
        unit.texture != nullptr ? apply_texture_env(unit.env, unit.texture->base, color, texel) : color;
    ops.write(fb, row.x + i, row.y, depth, state.fog.enabled ? ops.fog(textured, row.fog_coordinate) : textured);
  }
}

bool stores_fragments_unchanged(const DrawState& state) {
  // Every switch FragmentOps reads: a new operation there joins this list.
  return state.texture_units[0].texture == nullptr && !state.alpha_test && !state.depth_test && !state.blend.enabled &&
         state.color_write_mask == 0xffffffffu && !state.fog.enabled && !state.stencil.enabled &&
         !state.logic_op_enabled && !state.alpha_to_coverage && !state.alpha_to_one;
}

}  // namespace glint::render
