// Pixel rectangles' fragments (<glint/render/pixel_rect.h>) through the
// per-fragment operations of fragment_ops.h, as glDrawPixels, glCopyPixels
// and glBitmap make them in GL's chapter 3.6-3.7.
#include <glint/render/pixel_rect.h>

#include <algorithm>

#include "fragment_ops.h"

namespace glint::render {

void write_fragments(Framebuffer& fb, const DrawState& state, const FragmentRow& row) {
  const PixelBox whole{0, 0, fb.width(), fb.height()};
  const PixelBox box = state.scissor_test ? pixels_within(state.scissor, 1, whole) : whole;
  if (row.y < box.y0 || row.y >= box.y1) return;
  const auto count = int(row.colors.size());
  const int first = std::max(row.x, box.x0) - row.x;
  const int last = std::min(row.x + count, box.x1) - row.x;
  const detail::FragmentOps ops(state);
  for (int i = first; i < last; ++i) {
    if (!row.coverage.empty() && row.coverage[std::size_t(i)] == 0) continue;
    const float depth = row.depths.empty() ? row.depth : row.depths[std::size_t(i)];
    ops.write(fb, row.x + i, row.y, depth, row.colors[std::size_t(i)]);
  }
}

bool stores_fragments_unchanged(const DrawState& state) {
  // Every switch FragmentOps reads: a new operation there joins this list.
  return !state.alpha_test && !state.depth_test && !state.blend.enabled && state.color_write_mask == 0xffffffffu;
}

}  // namespace glint::render
