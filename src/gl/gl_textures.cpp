// Texture objects and images (Mesa's texobj.c, teximage.c, texparam.c,
// texenv.c): glGenTextures, glBindTexture, glTexImage1D/2D, glTexSubImage2D,
// glTexParameter, glTexEnv, and the unpacking of client pixels.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "entry.h"
#include "gl_arrays.h"

namespace glint::gl {
namespace {

// Texture images: converted to RGBA8 rows, first row first (t = 0 at row 0, as GL stores them).
bool texel_components(GLenum format, int& components) {
  switch (format) {
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE: components = 1; return true;
    case GL_LUMINANCE_ALPHA: components = 2; return true;
    case GL_RGB:
    case GL_BGR: components = 3; return true;
    case GL_RGBA:
    case GL_BGRA: components = 4; return true;
    default: return false;
  }
}

glm::vec4 to_rgba(GLenum format, const float* v) {
  switch (format) {
    case GL_RED: return {v[0], 0, 0, 1};
    case GL_GREEN: return {0, v[0], 0, 1};
    case GL_BLUE: return {0, 0, v[0], 1};
    case GL_ALPHA: return {0, 0, 0, v[0]};
    case GL_LUMINANCE: return {v[0], v[0], v[0], 1};
    case GL_LUMINANCE_ALPHA: return {v[0], v[0], v[0], v[1]};
    case GL_RGB: return {v[0], v[1], v[2], 1};
    case GL_BGR: return {v[2], v[1], v[0], 1};
    case GL_RGBA: return {v[0], v[1], v[2], v[3]};
    default: return {v[2], v[1], v[0], v[3]};
  }
}

// The internal format's base: which texel components survive (GL 1.1 table 3.15).
glm::vec4 apply_internal_format(GLint internal, glm::vec4 c) {
  switch (internal) {
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE8: c = {c.r, c.r, c.r, 1}; break;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE8_ALPHA8: c = {c.r, c.r, c.r, c.a}; break;
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8: c = {0, 0, 0, c.a}; break;
    case GL_INTENSITY:
    case GL_INTENSITY8: c = {c.r, c.r, c.r, c.r}; break;
    case 3:
    case GL_RGB:
    case GL_RGB5:
    case GL_RGB8: c.a = 1; break;
    default: break;
  }
  return c;
}

bool valid_internal_format(GLint internal) {
  switch (internal) {
    case 1:
    case 2:
    case 3:
    case 4:
    case GL_LUMINANCE:
    case GL_LUMINANCE8:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE8_ALPHA8:
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_INTENSITY:
    case GL_INTENSITY8:
    case GL_RGB:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGBA:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8: return true;
    default: return false;
  }
}

void rebuild_levels(TextureObject& object) {
  render::Texture& t = object.texture;
  t.levels.clear();
  for (std::size_t i = 0; i < object.requested.size(); ++i) {
    const Image8& level = object.requested[i];
    if (level.width == 0) break;
    if (i > 0) {
      const Image8& previous = t.levels.back();
      if (level.width != std::max(1, previous.width / 2) || level.height != std::max(1, previous.height / 2)) break;
    }
    t.levels.push_back(level);
  }
}

// With GL_GENERATE_MIPMAP, a new level 0 replaces the levels below it by its
// 2x2 (for 1D, 2x1) box-filtered reductions down to 1 x 1.
void generate_levels(TextureObject& object) {
  if (!object.generate_mipmap || object.requested.empty() || object.requested[0].width == 0) return;
  render::Texture reduced;
  reduced.levels.push_back(object.requested[0]);
  reduced.generate_mipmaps();
  object.requested = std::move(reduced.levels);
  object.internal_formats.resize(object.requested.size(), object.internal_formats.front());
}

void tex_image(GLenum target, GLint level, GLint internal, std::shared_ptr<Image8> image) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, tex_image(target, level, internal, image));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  TextureObject* object = ctx->bound_texture(target);
  if (object->requested.size() <= std::size_t(level)) {
    object->requested.resize(std::size_t(level) + 1);
    object->internal_formats.resize(std::size_t(level) + 1, GL_RGBA);
  }
  object->requested[std::size_t(level)] = *image;
  object->internal_formats[std::size_t(level)] = internal;
  if (level == 0) generate_levels(*object);
  rebuild_levels(*object);
}

void tex_sub_image(GLint level, GLint x, GLint y, std::shared_ptr<Image8> image) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, tex_sub_image(level, x, y, image));
  GLINT_OUTSIDE_BEGIN(ctx);
  TextureObject* object = ctx->bound_texture(GL_TEXTURE_2D);
  if (std::size_t(level) >= object->requested.size() || object->requested[std::size_t(level)].width == 0) {
    return ctx->set_error(GL_INVALID_OPERATION);
  }
  Image8& target = object->requested[std::size_t(level)];
  if (x < 0 || y < 0 || x + image->width > target.width || y + image->height > target.height) {
    return ctx->set_error(GL_INVALID_VALUE);
  }
  ctx->touch();
  for (int row = 0; row < image->height; ++row) {
    std::copy_n(image->pixel(0, row), std::size_t(image->width) * 4, target.pixel(x, y + row));
  }
  if (level == 0) generate_levels(*object);
  rebuild_levels(*object);
}

bool texture_target(GLenum target) { return target == GL_TEXTURE_1D || target == GL_TEXTURE_2D; }

GLenum to_gl(render::Wrap w) {
  return w == render::Wrap::repeat ? GL_REPEAT : w == render::Wrap::clamp ? GL_CLAMP : GL_CLAMP_TO_EDGE;
}

GLenum to_gl(render::Filter f) {
  switch (f) {
    case render::Filter::nearest: return GL_NEAREST;
    case render::Filter::linear: return GL_LINEAR;
    case render::Filter::nearest_mipmap_nearest: return GL_NEAREST_MIPMAP_NEAREST;
    case render::Filter::linear_mipmap_nearest: return GL_LINEAR_MIPMAP_NEAREST;
    case render::Filter::nearest_mipmap_linear: return GL_NEAREST_MIPMAP_LINEAR;
    default: return GL_LINEAR_MIPMAP_LINEAR;
  }
}

// glGetTexParameter's values; false for an unknown name.
bool texture_parameter(const TextureObject& object, GLenum pname, std::array<float, 4>& out) {
  const render::Texture& t = object.texture;
  switch (pname) {
    case GL_TEXTURE_WRAP_S: out[0] = float(to_gl(t.wrap_s)); return true;
    case GL_TEXTURE_WRAP_T: out[0] = float(object.wrap_t); return true;
    case GL_TEXTURE_MAG_FILTER: out[0] = float(to_gl(t.mag_filter)); return true;
    case GL_TEXTURE_MIN_FILTER: out[0] = float(to_gl(t.min_filter)); return true;
    case GL_TEXTURE_BORDER_COLOR: out = {t.border.r, t.border.g, t.border.b, t.border.a}; return true;
    case GL_TEXTURE_PRIORITY: out[0] = 1.0f; return true;
    case GL_TEXTURE_RESIDENT: out[0] = 1.0f; return true;
    case GL_GENERATE_MIPMAP: out[0] = object.generate_mipmap ? 1.0f : 0.0f; return true;
    default: return false;
  }
}

// The same for the texture bound to `target`; false, with the error set,
// for a bad target or name, or inside glBegin/glEnd.
bool bound_texture_parameter(GLenum target, GLenum pname, std::array<float, 4>& out) {
  GLINT_CONTEXT_OR(ctx, false);
  if (ctx->refuse_inside_begin()) return false;
  if (!texture_target(target) || !texture_parameter(*ctx->bound_texture(target), pname, out)) {
    ctx->set_error(GL_INVALID_ENUM);
    return false;
  }
  return true;
}

void tex_parameter(GLenum target, GLenum pname, std::array<float, 4> p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, tex_parameter(target, pname, p));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (!texture_target(target)) return ctx->set_error(GL_INVALID_ENUM);
  TextureObject& object = *ctx->bound_texture(target);
  render::Texture& t = object.texture;
  const auto value = GLenum(p[0]);
  auto wrap = [&](render::Wrap& w) {
    switch (value) {
      case GL_REPEAT: w = render::Wrap::repeat; return true;
      case GL_CLAMP: w = render::Wrap::clamp; return true;
      case GL_CLAMP_TO_EDGE: w = render::Wrap::clamp_to_edge; return true;
      default: ctx->set_error(GL_INVALID_ENUM); return false;
    }
  };
  ctx->touch();
  switch (pname) {
    case GL_TEXTURE_WRAP_S: wrap(t.wrap_s); return;
    case GL_TEXTURE_WRAP_T: {
      render::Wrap w = t.wrap_t;
      if (!wrap(w)) return;
      object.wrap_t = value;
      if (object.target != GL_TEXTURE_1D) t.wrap_t = w;
      return;
    }
    case GL_TEXTURE_MAG_FILTER:
      if (value == GL_NEAREST)
        t.mag_filter = render::Filter::nearest;
      else if (value == GL_LINEAR)
        t.mag_filter = render::Filter::linear;
      else
        ctx->set_error(GL_INVALID_ENUM);
      return;
    case GL_TEXTURE_MIN_FILTER:
      switch (value) {
        case GL_NEAREST: t.min_filter = render::Filter::nearest; return;
        case GL_LINEAR: t.min_filter = render::Filter::linear; return;
        case GL_NEAREST_MIPMAP_NEAREST: t.min_filter = render::Filter::nearest_mipmap_nearest; return;
        case GL_LINEAR_MIPMAP_NEAREST: t.min_filter = render::Filter::linear_mipmap_nearest; return;
        case GL_NEAREST_MIPMAP_LINEAR: t.min_filter = render::Filter::nearest_mipmap_linear; return;
        case GL_LINEAR_MIPMAP_LINEAR: t.min_filter = render::Filter::linear_mipmap_linear; return;
        default: ctx->set_error(GL_INVALID_ENUM); return;
      }
    case GL_TEXTURE_BORDER_COLOR: t.border = glm::clamp(glm::vec4(p[0], p[1], p[2], p[3]), 0.0f, 1.0f); return;
    case GL_TEXTURE_PRIORITY: return;
    case GL_GENERATE_MIPMAP: object.generate_mipmap = p[0] != 0.0f; return;
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}

void tex_env(GLenum target, GLenum pname, std::array<float, 4> p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, tex_env(target, pname, p));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (target != GL_TEXTURE_ENV) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  if (pname == GL_TEXTURE_ENV_MODE) {
    const auto mode = GLenum(p[0]);
    if (mode != GL_MODULATE && mode != GL_DECAL && mode != GL_BLEND && mode != GL_REPLACE)
      return ctx->set_error(GL_INVALID_ENUM);
    ctx->attributes().texture.env_mode = mode;
  } else if (pname == GL_TEXTURE_ENV_COLOR) {
    ctx->attributes().texture.env_color = glm::clamp(glm::vec4(p[0], p[1], p[2], p[3]), 0.0f, 1.0f);
  } else {
    ctx->set_error(GL_INVALID_ENUM);
  }
}

void bind_texture(GLenum target, GLuint name) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, bind_texture(target, name));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (!texture_target(target)) return ctx->set_error(GL_INVALID_ENUM);
  if (name != 0) {
    TextureObject& object = ctx->texture_object(name);
    if (object.target != 0 && object.target != target) return ctx->set_error(GL_INVALID_OPERATION);
    if (object.target == 0 && target == GL_TEXTURE_1D) object.texture.wrap_t = render::Wrap::clamp_to_edge;
    object.target = target;
  }
  ctx->touch();
  (target == GL_TEXTURE_1D ? ctx->attributes().texture.bound_1d : ctx->attributes().texture.bound_2d) = name;
}

}  // namespace

Result<std::vector<float>> unpack_components(const Context& ctx, GLsizei width, GLsizei height, GLenum format,
                                             GLenum type, const GLvoid* pixels, int& components) {
  if (!texel_components(format, components)) return make_error("format");
  if (type != GL_UNSIGNED_BYTE && type != GL_FLOAT && type != GL_BYTE && type != GL_UNSIGNED_SHORT &&
      type != GL_SHORT && type != GL_UNSIGNED_INT && type != GL_INT)
    return make_error("type");
  std::vector<float> values(std::size_t(width) * std::size_t(height) * std::size_t(components), 0.0f);
  if (pixels == nullptr) return values;
  const std::size_t size = type_size(type);
  const std::size_t row_pixels =
      ctx.client().unpack_row_length > 0 ? std::size_t(ctx.client().unpack_row_length) : std::size_t(width);
  const std::size_t alignment = std::size_t(ctx.client().unpack_alignment);
  const std::size_t row_bytes = (row_pixels * std::size_t(components) * size + alignment - 1) / alignment * alignment;
  ClientArray element;
  element.size = components;
  element.type = type;
  float* out = values.data();
  for (int y = 0; y < height; ++y) {
    element.pointer = static_cast<const unsigned char*>(pixels) + std::size_t(y) * row_bytes;
    for (int x = 0; x < width; ++x) {
      for (int k = 0; k < components; ++k) *out++ = fetch(element, std::size_t(x), k, true);
    }
  }
  return values;
}

Result<Image8> unpack_image(const Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type,
                            const GLvoid* pixels, GLint internal) {
  int components = 0;
  Result<std::vector<float>> values = unpack_components(ctx, width, height, format, type, pixels, components);
  if (!values) return values.error();
  Image8 image(width, height, 4);
  const float* v = values->data();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x, v += components) {
      const glm::vec4 c = apply_internal_format(internal, to_rgba(format, v));
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 4; ++k) p[k] = to_unorm8(c[k]);
    }
  }
  return image;
}

TextureObject* Context::bound_texture(GLenum target) {
  if (target == GL_TEXTURE_1D) {
    return attributes_.texture.bound_1d == 0 ? &default_1d_ : &textures_[attributes_.texture.bound_1d];
  }
  return &textures_[attributes_.texture.bound_2d];
}
TextureObject& Context::texture_object(GLuint name) { return textures_[name]; }

void Context::delete_texture(GLuint name) {
  if (name == 0) return;
  touch();
  if (attributes_.texture.bound_1d == name) attributes_.texture.bound_1d = 0;
  if (attributes_.texture.bound_2d == name) attributes_.texture.bound_2d = 0;
  textures_.erase(name);
}

GLuint Context::gen_texture_name() {
  while (textures_.count(next_texture_) != 0) ++next_texture_;
  return next_texture_++;
}

}  // namespace glint::gl

using namespace glint;
using namespace glint::gl;

extern "C" {

void glGenTextures(GLsizei n, GLuint* textures) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) textures[i] = ctx->gen_texture_name();
}
void glDeleteTextures(GLsizei n, const GLuint* textures) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) ctx->delete_texture(textures[i]);
}
void glBindTexture(GLenum target, GLuint texture) { bind_texture(target, texture); }
GLboolean glIsTexture(GLuint texture) {
  GLINT_CONTEXT_OR(ctx, GL_FALSE);
  return texture != 0 && ctx->is_texture(texture) ? GL_TRUE : GL_FALSE;
}
void glTexImage2D(GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height, GLint border,
                  GLenum format, GLenum type, const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  if (target != GL_TEXTURE_2D) {
    if (target != GL_PROXY_TEXTURE_2D) return ctx->set_error(GL_INVALID_ENUM);
    diagnostic("glTexImage2D(GL_PROXY_TEXTURE_2D): proxy textures are not implemented");
    return;
  }
  if (level < 0 || level > 14 || width < 0 || height < 0 || width > max_texture_size || height > max_texture_size ||
      border != 0 || !valid_internal_format(internal))
    return ctx->set_error(GL_INVALID_VALUE);
  auto image = unpack_image(*ctx, width, height, format, type, pixels, internal);
  if (!image) return ctx->set_error(GL_INVALID_ENUM);
  tex_image(GL_TEXTURE_2D, level, internal, std::make_shared<Image8>(std::move(*image)));
}
void glTexImage1D(GLenum target, GLint level, GLint internal, GLsizei width, GLint border, GLenum format, GLenum type,
                  const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  if (target != GL_TEXTURE_1D) {
    if (target != GL_PROXY_TEXTURE_1D) return ctx->set_error(GL_INVALID_ENUM);
    diagnostic("glTexImage1D(GL_PROXY_TEXTURE_1D): proxy textures are not implemented");
    return;
  }
  if (level < 0 || level > 14 || width < 0 || width > max_texture_size || border != 0 ||
      !valid_internal_format(internal))
    return ctx->set_error(GL_INVALID_VALUE);
  auto image = unpack_image(*ctx, width, 1, format, type, pixels, internal);
  if (!image) return ctx->set_error(GL_INVALID_ENUM);
  tex_image(GL_TEXTURE_1D, level, internal, std::make_shared<Image8>(std::move(*image)));
}
void glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height,
                     GLenum format, GLenum type, const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  if (target != GL_TEXTURE_2D) return ctx->set_error(GL_INVALID_ENUM);
  if (level < 0 || level > 14 || width < 0 || height < 0) return ctx->set_error(GL_INVALID_VALUE);
  const TextureObject& object = *ctx->bound_texture(GL_TEXTURE_2D);
  const GLint internal =
      std::size_t(level) < object.internal_formats.size() ? object.internal_formats[std::size_t(level)] : GL_RGBA;
  auto image = unpack_image(*ctx, width, height, format, type, pixels, internal);
  if (!image) return ctx->set_error(GL_INVALID_ENUM);
  tex_sub_image(level, xoffset, yoffset, std::make_shared<Image8>(std::move(*image)));
}
void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  std::array<float, 4> values{};
  if (!bound_texture_parameter(target, pname, values)) return;
  std::copy_n(values.begin(), pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1, params);
}
void glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  std::array<float, 4> values{};
  if (!bound_texture_parameter(target, pname, values)) return;
  if (pname == GL_TEXTURE_BORDER_COLOR) {  // colours map [0, 1] onto the integers' range, as glGetIntegerv
    for (int i = 0; i < 4; ++i) params[i] = GLint(std::lround(double(values[std::size_t(i)]) * 2147483647.0));
  } else {
    params[0] = GLint(values[0]);
  }
}
void glTexParameteri(GLenum target, GLenum pname, GLint param) {
  tex_parameter(target, pname, {float(param), 0, 0, 0});
}
void glTexParameterf(GLenum target, GLenum pname, GLfloat param) { tex_parameter(target, pname, {param, 0, 0, 0}); }
void glTexParameterfv(GLenum target, GLenum pname, const GLfloat* p) {
  if (pname == GL_TEXTURE_BORDER_COLOR) return tex_parameter(target, pname, {p[0], p[1], p[2], p[3]});
  tex_parameter(target, pname, {p[0], 0, 0, 0});
}
void glTexParameteriv(GLenum target, GLenum pname, const GLint* p) {
  if (pname == GL_TEXTURE_BORDER_COLOR)
    return tex_parameter(target, pname,
                         {float(p[0] / 2147483647.0), float(p[1] / 2147483647.0), float(p[2] / 2147483647.0),
                          float(p[3] / 2147483647.0)});
  tex_parameter(target, pname, {float(p[0]), 0, 0, 0});
}
void glTexEnvi(GLenum target, GLenum pname, GLint param) { tex_env(target, pname, {float(param), 0, 0, 0}); }
void glTexEnvf(GLenum target, GLenum pname, GLfloat param) { tex_env(target, pname, {param, 0, 0, 0}); }
void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* p) {
  if (pname == GL_TEXTURE_ENV_COLOR) return tex_env(target, pname, {p[0], p[1], p[2], p[3]});
  tex_env(target, pname, {p[0], 0, 0, 0});
}
void glTexEnviv(GLenum target, GLenum pname, const GLint* p) {
  if (pname == GL_TEXTURE_ENV_COLOR)
    return tex_env(target, pname,
                   {float(p[0] / 2147483647.0), float(p[1] / 2147483647.0), float(p[2] / 2147483647.0),
                    float(p[3] / 2147483647.0)});
  tex_env(target, pname, {float(p[0]), 0, 0, 0});
}

}  // extern "C"
