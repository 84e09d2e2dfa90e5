#pragma once
// The internal formats of OpenGL 1.1 textures, as Mesa's gallium state
// tracker stores them on llvmpipe (st_format.c's format_map: the first
// format llvmpipe samples from): each one's base format, and the bits it
// keeps of each component.

#include <GL/gl.h>

#include <optional>

#include <glm/vec4.hpp>

#include <glint/render/texture.h>

namespace glint::gl {

struct TextureFormat {
  // GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA or GL_DEPTH_COMPONENT
  GLenum base;
  int red = 0, green = 0, blue = 0, alpha = 0, luminance = 0, intensity = 0, depth = 0;  // bits stored
};

// The format an internal format names (1 to 4, every GL 1.1 base and
// sized name, and ARB_depth_texture's), or none for an invalid one.
std::optional<TextureFormat> texture_format(GLint internal);

// An RGBA colour as a texel of `format` holds it: the base format's
// components (luminance and intensity from red, GL 1.1 table 3.15), each
// rounded to the bits kept (as Mesa's _mesa_unorm_to_unorm from 8 bits)
// and widened back.
glm::vec4 store_texel(const TextureFormat& format, glm::vec4 c);

// A texel as glGetTexImage returns it before packing: luminance and
// intensity in red with green and blue 0 (Mesa's texgetimage.c), missing
// components 0 and alpha 1.
glm::vec4 texel_for_reading(GLenum base, const glm::vec4& texel);

// A base format as the render layer names it.
render::TextureBase render_base(GLenum base);

}  // namespace glint::gl
