#pragma once
// Fragments that come from no primitive: the pixel rectangles of
// glDrawPixels and glCopyPixels and the bits of glBitmap. The GL layer turns
// the client's image into rows of coloured fragments (unpacking, pixel
// transfer, zoom); here they meet the same per-fragment operations as the
// fragments of triangles, lines and points (detail::FragmentOps), so every
// operation added there applies to them too.

#include <cstdint>
#include <span>

#include <glm/vec4.hpp>

#include <glint/render/framebuffer.h>
#include <glint/render/state.h>

namespace glint::render {

// One row of fragments from (x, y) rightwards, in framebuffer pixels.
struct FragmentRow {
  int x = 0, y = 0;
  std::span<const glm::vec4> colors;  // one per fragment, each channel in [0, 1]
  std::span<const float> depths;      // one per fragment, or empty: every fragment at `depth`
  float depth = 0;
  // glBitmap: a fragment only where the byte is nonzero (as many as the
  // colours); empty: every fragment is there.
  std::span<const std::uint8_t> coverage;
  // The raster position's texture coordinates (s, t, r, q): with texturing
  // on, every fragment takes the texel there through the texture environment.
  glm::vec4 texcoord{0, 0, 0, 1};
  // The raster position's fog coordinate (GL_CURRENT_RASTER_DISTANCE), for
  // every fragment of the row when fog is on.
  float fog_coordinate = 0;
};

// Puts the row's fragments inside the framebuffer and the state's scissor
// box, textured and fogged as the state says, through its per-fragment operations
// (alpha test, depth test, blending, colour mask, ...) into `framebuffer`.
void write_fragments(Framebuffer& framebuffer, const DrawState& state, const FragmentRow& row);

// Whether texturing and every per-fragment operation of `state` are off, so
// that a fragment's colour is stored as it is and nothing else is written:
// then a pixel rectangle may be copied into the colour buffer row by row.
bool stores_fragments_unchanged(const DrawState& state);

}  // namespace glint::render
