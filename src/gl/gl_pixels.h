#pragma once
// The pixel transfer machinery of OpenGL 1.1's sections 3.6 and 4.3 (Mesa's
// pack.c, pixeltransfer.c and pixel.c): where an image lies in client memory
// under glPixelStore, its formats and types (the 1.2 packed types and BGR
// orders included), and the transfer operations of glPixelTransfer and
// glPixelMap. gl_pixels.cpp's glDrawPixels, glReadPixels, glCopyPixels and
// glBitmap are built on it.

#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "gl_context.h"

namespace glint::gl {

// GL_NO_ERROR when `format` and `type` make a valid client image for
// glDrawPixels (`reading` false) or glReadPixels, else the error GL raises:
// GL_INVALID_ENUM for an unknown name or GL_BITMAP with a format other than
// an index, GL_INVALID_OPERATION for a packed type whose component count
// differs from the format's.
GLenum check_pixel_format(GLenum format, GLenum type, bool reading);

// The bytes of client memory an image of width x height occupies under
// `storage`, from the pointer given to GL to its last byte used.
std::size_t client_image_bytes(GLsizei width, GLsizei height, GLenum format, GLenum type,
                               const PixelStorage& storage);

// The groups of a client image, rows bottom-up, after unpacking and the
// pixel transfer operations of `mode` and `maps`. Colour formats (and
// GL_COLOR_INDEX, through the index-to-RGBA maps) give RGBA in [0, 1];
// GL_DEPTH_COMPONENT depths in [0, 1]; GL_STENCIL_INDEX indices.
struct PixelGroups {
  std::vector<glm::vec4> colors;
  std::vector<float> depths;
  std::vector<std::uint32_t> indices;
};
PixelGroups unpack_groups(GLsizei width, GLsizei height, GLenum format, GLenum type, const PixelStorage& storage,
                          const void* pixels, const PixelModeState& mode, const PixelMaps& maps);

// Scale, bias and the colour maps on RGBA colours, then the clamp to [0, 1],
// as drawing applies them (glDrawPixels, glCopyPixels).
void transfer_colors(std::span<glm::vec4> colors, const PixelModeState& mode, const PixelMaps& maps);

// The values glGet reports of the pixel state (glPixelStore, glPixelTransfer,
// glPixelZoom, the map sizes); false for a name that is none of them.
bool query_pixel_state(const Context& ctx, GLenum pname, std::vector<double>& out);

}  // namespace glint::gl
