#include "gl_texture_formats.h"

#include <cmath>

namespace glint::gl {

std::optional<TextureFormat> texture_format(GLint internal) {
  switch (internal) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8: return TextureFormat{GL_ALPHA, 0, 0, 0, 8};
    case GL_ALPHA12:
    case GL_ALPHA16: return TextureFormat{GL_ALPHA, 0, 0, 0, 16};
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8: return TextureFormat{GL_LUMINANCE, 0, 0, 0, 0, 8};
    case GL_LUMINANCE12:
    case GL_LUMINANCE16: return TextureFormat{GL_LUMINANCE, 0, 0, 0, 0, 16};
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8: return TextureFormat{GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8};
    case GL_LUMINANCE4_ALPHA4: return TextureFormat{GL_LUMINANCE_ALPHA, 0, 0, 0, 4, 4};
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16: return TextureFormat{GL_LUMINANCE_ALPHA, 0, 0, 0, 16, 16};
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8: return TextureFormat{GL_INTENSITY, 0, 0, 0, 0, 0, 8};
    case GL_INTENSITY12:
    case GL_INTENSITY16: return TextureFormat{GL_INTENSITY, 0, 0, 0, 0, 0, 16};
    case 3:
    case GL_RGB:
    case GL_RGB8: return TextureFormat{GL_RGB, 8, 8, 8};
    case GL_R3_G3_B2: return TextureFormat{GL_RGB, 3, 3, 2};
    case GL_RGB4: return TextureFormat{GL_RGB, 4, 4, 4};
    case GL_RGB5: return TextureFormat{GL_RGB, 5, 5, 5};
    case GL_RGB10: return TextureFormat{GL_RGB, 10, 10, 10};
    case GL_RGB12:
    case GL_RGB16: return TextureFormat{GL_RGB, 16, 16, 16};
    case 4:
    case GL_RGBA:
    case GL_RGBA8: return TextureFormat{GL_RGBA, 8, 8, 8, 8};
    case GL_RGBA2:
    case GL_RGBA4: return TextureFormat{GL_RGBA, 4, 4, 4, 4};
    case GL_RGB5_A1: return TextureFormat{GL_RGBA, 5, 5, 5, 1};
    case GL_RGB10_A2: return TextureFormat{GL_RGBA, 10, 10, 10, 2};
    case GL_RGBA12:
    case GL_RGBA16: return TextureFormat{GL_RGBA, 16, 16, 16, 16};
    // ARB_depth_texture: llvmpipe keeps GL_DEPTH_COMPONENT as Z24 (st_format.c's default depth formats).
    case GL_DEPTH_COMPONENT:
    case GL_DEPTH_COMPONENT24: return TextureFormat{GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, 24};
    case GL_DEPTH_COMPONENT16: return TextureFormat{GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, 16};
    case GL_DEPTH_COMPONENT32: return TextureFormat{GL_DEPTH_COMPONENT, 0, 0, 0, 0, 0, 0, 32};
    default: return std::nullopt;
  }
}

namespace {

// An 8-bit value kept in `bits` bits and widened back (formats of 8 bits or
// more keep what an 8-bit source gives them).
float keep_bits(float value, int bits) {
  if (bits >= 8) return value;
  const unsigned most = (1u << bits) - 1;
  const auto v8 = unsigned(std::lround(value * 255.0f));
  const unsigned kept = (v8 * most + 127) / 255;
  return float(kept) / float(most);
}

}  // namespace

glm::vec4 store_texel(const TextureFormat& f, glm::vec4 c) {
  switch (f.base) {
    case GL_ALPHA: return {0, 0, 0, keep_bits(c.a, f.alpha)};
    case GL_LUMINANCE: {
      const float l = keep_bits(c.r, f.luminance);
      return {l, l, l, 1};
    }
    case GL_LUMINANCE_ALPHA: {
      const float l = keep_bits(c.r, f.luminance);
      return {l, l, l, keep_bits(c.a, f.alpha)};
    }
    case GL_INTENSITY: {
      const float i = keep_bits(c.r, f.intensity);
      return {i, i, i, i};
    }
    case GL_RGB: return {keep_bits(c.r, f.red), keep_bits(c.g, f.green), keep_bits(c.b, f.blue), 1};
    case GL_DEPTH_COMPONENT: return {c.r, c.r, c.r, 1};
    default:
      return {keep_bits(c.r, f.red), keep_bits(c.g, f.green), keep_bits(c.b, f.blue), keep_bits(c.a, f.alpha)};
  }
}

glm::vec4 texel_for_reading(GLenum base, const glm::vec4& t) {
  switch (base) {
    case GL_ALPHA: return {0, 0, 0, t.a};
    case GL_LUMINANCE:
    case GL_INTENSITY:
    case GL_DEPTH_COMPONENT: return {t.r, 0, 0, 1};
    case GL_LUMINANCE_ALPHA: return {t.r, 0, 0, t.a};
    case GL_RGB: return {t.r, t.g, t.b, 1};
    default: return t;
  }
}

render::TextureBase render_base(GLenum base) {
  switch (base) {
    case GL_ALPHA: return render::TextureBase::alpha;
    case GL_LUMINANCE: return render::TextureBase::luminance;
    case GL_LUMINANCE_ALPHA: return render::TextureBase::luminance_alpha;
    case GL_INTENSITY: return render::TextureBase::intensity;
    case GL_RGB: return render::TextureBase::rgb;
    default: return render::TextureBase::rgba;
  }
}

}  // namespace glint::gl
