// Texture objects and images (Mesa's texobj.c, teximage.c, texparam.c,
// texgetimage.c): glGenTextures, glBindTexture, glTexImage1D/2D/3D (cube
// map faces included) and their proxies, glTexSubImage1D/2D/3D,
// glCopyTexImage1D/2D, glCopyTexSubImage1D/2D/3D, depth textures
// (ARB_depth_texture, ARB_shadow), glGetTexImage, glTexParameter and its
// query, glGetTexLevelParameter, priorities and residence, and the
// unpacking and packing of client pixels.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "entry.h"
#include "gl_arrays.h"
#include "gl_texture_formats.h"

namespace glint::gl {
namespace {

// Texture images: converted to RGBA8 rows, first row first (t = 0 at row 0, as GL stores them).
bool texel_components(GLenum format, int& components) {
  switch (format) {
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: components = 1; return true;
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
    case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: return {v[0], v[0], v[0], 1};
    case GL_LUMINANCE_ALPHA: return {v[0], v[0], v[0], v[1]};
    case GL_RGB: return {v[0], v[1], v[2], 1};
    case GL_BGR: return {v[2], v[1], v[0], 1};
    case GL_RGBA: return {v[0], v[1], v[2], v[3]};
    default: return {v[2], v[1], v[0], v[3]};
  }
}

bool valid_type(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return true;
    default: return false;
  }
}

bool is_depth(GLint internal) {
  const std::optional<TextureFormat> format = texture_format(internal);
  return format && format->base == GL_DEPTH_COMPONENT;
}

// A depth as a depth texture of `bits` keeps it (unorm, as llvmpipe's Z16 and Z24; Z32 as a float).
float keep_depth(float d, int bits) {
  d = std::clamp(d, 0.0f, 1.0f);
  if (bits >= 32) return d;
  const double most = double((std::uint32_t{1} << bits) - 1);
  return float(std::round(double(d) * most) / most);
}

// GL_TEXTURE_CUBE_MAP_POSITIVE_X .. _NEGATIVE_Z: the face's index, else 0.
bool is_cube_face(GLenum target) {
  return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
}
std::size_t face_of(GLenum target) {
  return is_cube_face(target) ? std::size_t(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) : 0;
}

// An image without its border: `border` texels off each side and `side` off the top and bottom.
Image8 without_border(const Image8& image, int border, int side) {
  Image8 inner(image.width - 2 * border, image.height - 2 * side, 4);
  for (int y = 0; y < inner.height; ++y)
    std::copy_n(image.pixel(border, y + side), std::size_t(inner.width) * 4, inner.pixel(0, y));
  return inner;
}

// What the render layer samples of the levels as given: each face's levels
// from 0 while each halves the one before (a 3D level its depth too).
void rebuild_levels(TextureObject& object) {
  render::Texture& t = object.texture;
  const bool cube = object.target == GL_TEXTURE_CUBE_MAP;
  const bool volume = object.target == GL_TEXTURE_3D;
  const std::vector<RequestedLevel>& first = object.requested[0];
  const GLint internal = first.empty() || first[0].internal == 0 ? GL_RGBA : first[0].internal;
  const bool depth = is_depth(internal);
  t.levels.clear();
  t.depths.clear();
  t.depth_levels.clear();
  for (std::size_t f = 0; f < (cube ? std::size_t(render::cube_faces) : 1); ++f) {
    std::vector<Image8>& out = f == 0 ? t.levels : t.faces[f - 1];
    out.clear();
    const std::vector<RequestedLevel>& levels = object.requested[f];
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const RequestedLevel& level = levels[i];
      if (level.internal == 0) break;
      if (i > 0) {
        const RequestedLevel& previous = levels[i - 1];
        const int height = level.image.height / level.depth, previous_height = previous.image.height / previous.depth;
        if (level.image.width != std::max(1, previous.image.width / 2) || height != std::max(1, previous_height / 2) ||
            (volume && level.depth != std::max(1, previous.depth / 2)))
          break;
      }
      out.push_back(level.image);
      if (f == 0 && volume) t.depths.push_back(level.depth);
      if (f == 0 && depth) t.depth_levels.push_back(level.depths);
    }
  }
  if (depth) {
    t.base = object.depth_mode == GL_INTENSITY ? render::TextureBase::intensity
             : object.depth_mode == GL_ALPHA   ? render::TextureBase::alpha
                                               : render::TextureBase::luminance;
  } else {
    t.base = render_base(texture_format(internal).value_or(TextureFormat{GL_RGBA}).base);
  }
  t.compare = depth && object.compare_mode == GL_COMPARE_R_TO_TEXTURE;
  t.compare_func = render::CompareFunc(object.compare_func - GL_NEVER);
}

// With GL_GENERATE_MIPMAP, a new level 0 replaces the levels below it by its
// 2x2 (for 1D, 2x1) box-filtered reductions down to 1 x 1 (not for 3D and depth textures).
void generate_levels(TextureObject& object, std::size_t face) {
  std::vector<RequestedLevel>& levels = object.requested[face];
  if (!object.generate_mipmap || levels.empty() || levels[0].internal == 0 || levels[0].depth != 1 ||
      is_depth(levels[0].internal))
    return;
  render::Texture reduced;
  reduced.levels.push_back(levels[0].image);
  reduced.generate_mipmaps();
  const GLint internal = levels[0].internal;
  levels.resize(reduced.levels.size());
  for (std::size_t i = 1; i < levels.size(); ++i) levels[i] = {std::move(reduced.levels[i]), 1, {}, internal};
}

// Where glTexImage and glCopyTexImage store a level (not recorded in display lists: their callers are).
void store_image(Context& ctx, GLenum target, GLint level, RequestedLevel image) {
  ctx.touch();
  TextureObject* object = ctx.bound_texture(target);
  std::vector<RequestedLevel>& levels = object->requested[face_of(target)];
  if (levels.size() <= std::size_t(level)) levels.resize(std::size_t(level) + 1);
  levels[std::size_t(level)] = std::move(image);
  if (level == 0) generate_levels(*object, face_of(target));
  rebuild_levels(*object);
}

void tex_image(GLenum target, GLint level, std::shared_ptr<RequestedLevel> image) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, tex_image(target, level, image));
  GLINT_OUTSIDE_BEGIN(ctx);
  store_image(*ctx, target, level, *image);
}

// The level glTexSubImage and glCopyTexSubImage write into; nullptr, with
// GL_INVALID_OPERATION, where it has no image.
RequestedLevel* defined_level(Context& ctx, GLenum target, GLint level) {
  std::vector<RequestedLevel>& levels = ctx.bound_texture(target)->requested[face_of(target)];
  if (std::size_t(level) >= levels.size() || levels[std::size_t(level)].internal == 0) {
    ctx.set_error(GL_INVALID_OPERATION);
    return nullptr;
  }
  return &levels[std::size_t(level)];
}

// Replaces the texels of `level` from (x, y, z) with `image`'s (`depth`
// slices one above the other, with their depths for a depth texture; not
// recorded in display lists).
void store_sub_image(Context& ctx, GLenum target, GLint level, GLint x, GLint y, GLint z, const RequestedLevel& image) {
  RequestedLevel* destination = defined_level(ctx, target, level);
  if (destination == nullptr) return;
  const int height = image.image.height / image.depth, level_height = destination->image.height / destination->depth;
  if (x < 0 || y < 0 || z < 0 || x + image.image.width > destination->image.width || y + height > level_height ||
      z + image.depth > destination->depth) {
    return ctx.set_error(GL_INVALID_VALUE);
  }
  ctx.touch();
  const bool depths = !destination->depths.empty() && !image.depths.empty();
  for (int slice = 0; slice < image.depth; ++slice) {
    for (int row = 0; row < height; ++row) {
      const int from = slice * height + row, to = (z + slice) * level_height + y + row;
      std::copy_n(image.image.pixel(0, from), std::size_t(image.image.width) * 4, destination->image.pixel(x, to));
      if (depths)
        std::copy_n(image.depths.begin() + std::ptrdiff_t(from) * image.image.width, image.image.width,
                    destination->depths.begin() + std::ptrdiff_t(to) * destination->image.width + x);
    }
  }
  TextureObject& object = *ctx.bound_texture(target);
  if (level == 0) generate_levels(object, face_of(target));
  rebuild_levels(object);
}

void tex_sub_image(GLenum target, GLint level, GLint x, GLint y, GLint z, std::shared_ptr<RequestedLevel> image) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, tex_sub_image(target, level, x, y, z, image));
  GLINT_OUTSIDE_BEGIN(ctx);
  store_sub_image(*ctx, target, level, x, y, z, *image);
}

// The colour buffer's pixels [x, x + width) x [y, y + height) as texels of
// `format` (for a depth format, the depth buffer's), bottom row first;
// pixels outside the framebuffer read as zero (GL leaves them undefined).
RequestedLevel read_framebuffer(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height,
                                const TextureFormat& format, GLint internal) {
  ctx.flush();
  const render::Framebuffer& fb = ctx.framebuffer();
  const bool depth = format.base == GL_DEPTH_COMPONENT;
  RequestedLevel level{Image8(width, height, 4), 1, {}, internal};
  if (depth) level.depths.assign(std::size_t(width) * std::size_t(height), 0.0f);
  for (int j = 0; j < height; ++j) {
    const std::int64_t fy = std::int64_t(y) + j;
    if (fy < 0 || fy >= fb.height()) continue;
    for (int i = 0; i < width; ++i) {
      const std::int64_t fx = std::int64_t(x) + i;
      if (fx < 0 || fx >= fb.width()) continue;
      glm::vec4 c;
      if (depth) {
        const float d = keep_depth(fb.depth_at(int(fx), int(fy)), format.depth);
        level.depths[std::size_t(j) * std::size_t(width) + std::size_t(i)] = d;
        c = {d, d, d, 1};
      } else {
        c = store_texel(format, render::unpack_rgba8(fb.color_at(int(fx), int(fy))));
      }
      std::uint8_t* p = level.image.pixel(i, j);
      for (int k = 0; k < 4; ++k) p[k] = to_unorm8(c[k]);
    }
  }
  return level;
}

// GL's limits on a level and its size (Mesa's _mesa_legal_teximage_level
// and _mesa_legal_texture_dimensions, with llvmpipe's maximum sizes).
bool legal_level(GLint level, bool volume = false) {
  return level >= 0 && level < (volume ? max_3d_texture_levels : max_texture_levels);
}
bool legal_size(GLsizei size, GLint level, GLint border, bool volume = false) {
  return size >= 2 * border && size <= 2 * border + ((volume ? max_3d_texture_size : max_texture_size) >> level);
}

// The targets glTexImage2D and glCopyTexImage2D take: GL_TEXTURE_2D and the cube map's faces.
bool image_2d_target(GLenum target) { return target == GL_TEXTURE_2D || is_cube_face(target); }

void copy_tex_image(GLenum target, GLint level, GLenum internal, GLint x, GLint y, GLsizei width, GLsizei height,
                    GLint border) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, copy_tex_image(target, level, internal, x, y, width, height, border));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (target != GL_TEXTURE_1D && !image_2d_target(target)) return ctx->set_error(GL_INVALID_ENUM);
  const std::optional<TextureFormat> format = texture_format(GLint(internal));
  if (!format) return ctx->set_error(GL_INVALID_ENUM);  // Mesa's error for a copy (glTexImage's is GL_INVALID_VALUE)
  if (!legal_level(level) || (border != 0 && border != 1) || !legal_size(width, level, border) ||
      !legal_size(height, level, target == GL_TEXTURE_1D ? 0 : border) || (is_cube_face(target) && width != height))
    return ctx->set_error(GL_INVALID_VALUE);
  // llvmpipe keeps no border texels: Mesa strips them (StripTextureBorder).
  const GLint side = target == GL_TEXTURE_1D ? 0 : border;
  store_image(
      *ctx, target, level,
      read_framebuffer(*ctx, x + border, y + side, width - 2 * border, height - 2 * side, *format, GLint(internal)));
}

void copy_tex_sub_image(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y,
                        GLsizei width, GLsizei height) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, copy_tex_sub_image(target, level, xoffset, yoffset, zoffset, x, y, width, height));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_3D && !image_2d_target(target))
    return ctx->set_error(GL_INVALID_ENUM);
  if (!legal_level(level, target == GL_TEXTURE_3D) || width < 0 || height < 0) return ctx->set_error(GL_INVALID_VALUE);
  const RequestedLevel* destination = defined_level(*ctx, target, level);
  if (destination == nullptr) return;
  const GLint internal = destination->internal;
  const TextureFormat format = texture_format(internal).value_or(TextureFormat{GL_RGBA, 8, 8, 8, 8});
  store_sub_image(*ctx, target, level, xoffset, yoffset, zoffset,
                  read_framebuffer(*ctx, x, y, width, height, format, internal));
}

// A proxy's level after glTexImage: its size and format where the image fits, zeros where not.
void set_proxy(Context& ctx, GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height, GLsizei depth,
               bool fits) {
  std::vector<ProxyLevel>& levels = ctx.proxy_levels(target);
  if (levels.size() <= std::size_t(level)) levels.resize(std::size_t(level) + 1);
  levels[std::size_t(level)] = fits ? ProxyLevel{width, height, depth, internal} : ProxyLevel{};
}

// Client pixels as a level of `internal`: the texels, and for a depth format its depths.
Result<RequestedLevel> unpack_level(const Context& ctx, GLsizei width, GLsizei height, GLsizei depth, GLenum format,
                                    GLenum type, const GLvoid* pixels, GLint internal) {
  auto image = unpack_image(ctx, width, height * depth, format, type, pixels, internal);
  if (!image) return image.error();
  RequestedLevel level{std::move(*image), depth, {}, internal};
  if (format == GL_DEPTH_COMPONENT) {
    int components = 0;
    auto values = unpack_components(ctx, width, height * depth, format, type, pixels, components);
    if (!values) return values.error();
    const int bits = texture_format(internal).value_or(TextureFormat{GL_DEPTH_COMPONENT}).depth;
    level.depths.reserve(values->size());
    for (const float d : *values) level.depths.push_back(keep_depth(d, bits));
  }
  return level;
}

// glTexImage1D, 2D and 3D (height 1 for 1D, depth 1 for 1D and 2D).
void tex_image_entry(GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height, GLsizei depth,
                     GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  const bool one_d = target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D;
  const bool volume = target == GL_TEXTURE_3D || target == GL_PROXY_TEXTURE_3D;
  const bool proxy = target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D;
  if (!one_d && !volume && !image_2d_target(target) && target != GL_PROXY_TEXTURE_2D)
    return ctx->set_error(GL_INVALID_ENUM);
  if (!legal_level(level, volume) || width < 0 || height < 0 || depth < 0 || (border != 0 && border != 1) ||
      !texture_format(internal))
    return ctx->set_error(GL_INVALID_VALUE);
  int components = 0;
  if (!texel_components(format, components) || !valid_type(type)) return ctx->set_error(GL_INVALID_ENUM);
  // A depth format takes depth pixels and nothing else takes them (ARB_depth_texture).
  if ((format == GL_DEPTH_COMPONENT) != is_depth(internal)) return ctx->set_error(GL_INVALID_OPERATION);
  if (is_depth(internal) && volume) return ctx->set_error(GL_INVALID_OPERATION);
  const GLint side = one_d ? 0 : border;
  const bool fits = legal_size(width, level, border, volume) && legal_size(height, level, side, volume) &&
                    (!volume || legal_size(depth, level, border, true));
  if (proxy) {
    if (ctx->refuse_inside_begin()) return;
    return set_proxy(*ctx, target, level, internal, width, height, depth, fits);
  }
  if (!fits || (is_cube_face(target) && width != height)) return ctx->set_error(GL_INVALID_VALUE);
  auto unpacked = unpack_level(*ctx, width, height, depth, format, type, pixels, internal);
  if (!unpacked) return ctx->set_error(GL_INVALID_ENUM);
  if (border != 0) {
    if (volume) return ctx->set_error(GL_INVALID_VALUE);  // glint keeps no 3D borders
    unpacked->image = without_border(unpacked->image, border, side);
  }
  tex_image(target, level, std::make_shared<RequestedLevel>(std::move(*unpacked)));
}

void tex_sub_image_entry(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width,
                         GLsizei height, GLsizei depth, GLenum format, GLenum type, const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  if (!legal_level(level, target == GL_TEXTURE_3D) || width < 0 || height < 0 || depth < 0)
    return ctx->set_error(GL_INVALID_VALUE);
  const std::vector<RequestedLevel>& levels = ctx->bound_texture(target)->requested[face_of(target)];
  const GLint internal = std::size_t(level) < levels.size() && levels[std::size_t(level)].internal != 0
                             ? levels[std::size_t(level)].internal
                             : GL_RGBA;
  auto unpacked = unpack_level(*ctx, width, height, depth, format, type, pixels, internal);
  if (!unpacked) return ctx->set_error(GL_INVALID_ENUM);
  tex_sub_image(target, level, xoffset, yoffset, zoffset, std::make_shared<RequestedLevel>(std::move(*unpacked)));
}

// The targets glTexParameter, glBindTexture and their queries take.
bool texture_target(GLenum target) { return texture_target_index(target).has_value(); }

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
    case GL_TEXTURE_WRAP_R: out[0] = float(to_gl(t.wrap_r)); return true;
    case GL_TEXTURE_MAG_FILTER: out[0] = float(to_gl(t.mag_filter)); return true;
    case GL_TEXTURE_MIN_FILTER: out[0] = float(to_gl(t.min_filter)); return true;
    case GL_TEXTURE_BORDER_COLOR: out = {t.border.r, t.border.g, t.border.b, t.border.a}; return true;
    case GL_TEXTURE_PRIORITY: out[0] = object.priority; return true;
    case GL_TEXTURE_RESIDENT: out[0] = 1.0f; return true;
    case GL_GENERATE_MIPMAP: out[0] = object.generate_mipmap ? 1.0f : 0.0f; return true;
    case GL_TEXTURE_COMPARE_MODE: out[0] = float(object.compare_mode); return true;
    case GL_TEXTURE_COMPARE_FUNC: out[0] = float(object.compare_func); return true;
    case GL_DEPTH_TEXTURE_MODE: out[0] = float(object.depth_mode); return true;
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
    case GL_TEXTURE_WRAP_R: wrap(t.wrap_r); return;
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
    case GL_TEXTURE_PRIORITY: object.priority = std::clamp(p[0], 0.0f, 1.0f); return;
    case GL_GENERATE_MIPMAP: object.generate_mipmap = p[0] != 0.0f; return;
    case GL_TEXTURE_COMPARE_MODE:
      if (value != GL_NONE && value != GL_COMPARE_R_TO_TEXTURE) return ctx->set_error(GL_INVALID_ENUM);
      object.compare_mode = value;
      return rebuild_levels(object);
    case GL_TEXTURE_COMPARE_FUNC:
      if (value < GL_NEVER || value > GL_ALWAYS) return ctx->set_error(GL_INVALID_ENUM);
      object.compare_func = value;
      return rebuild_levels(object);
    case GL_DEPTH_TEXTURE_MODE:
      if (value != GL_LUMINANCE && value != GL_INTENSITY && value != GL_ALPHA) return ctx->set_error(GL_INVALID_ENUM);
      object.depth_mode = value;
      return rebuild_levels(object);
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}

render::TextureTarget render_target(GLenum target) {
  return target == GL_TEXTURE_3D         ? render::TextureTarget::three_d
         : target == GL_TEXTURE_CUBE_MAP ? render::TextureTarget::cube_map
                                         : render::TextureTarget::two_d;
}

void bind_texture(GLenum target, GLuint name) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, bind_texture(target, name));
  GLINT_OUTSIDE_BEGIN(ctx);
  const std::optional<TextureTargetIndex> index = texture_target_index(target);
  if (!index) return ctx->set_error(GL_INVALID_ENUM);
  if (name != 0) {
    TextureObject& object = ctx->texture_object(name);
    if (object.target != 0 && object.target != target) return ctx->set_error(GL_INVALID_OPERATION);
    if (object.target == 0) {
      if (target == GL_TEXTURE_1D) object.texture.wrap_t = render::Wrap::clamp_to_edge;
      object.texture.target = render_target(target);
    }
    object.target = target;
  }
  ctx->touch();
  ctx->attributes().texture.unit().bound[std::size_t(*index)] = name;
}

// glPrioritizeTextures (recorded in display lists), for the names of existing textures.
void prioritize(std::vector<GLuint> names, std::vector<GLclampf> priorities) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, prioritize(names, priorities));
  GLINT_OUTSIDE_BEGIN(ctx);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (ctx->texture_exists(names[i])) ctx->texture_object(names[i]).priority = std::clamp(priorities[i], 0.0f, 1.0f);
}

bool is_proxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D;
}

// glGetTexLevelParameter's value; false, with the error set, for a bad target, level or name.
bool level_parameter(GLenum target, GLint level, GLenum pname, GLint& out) {
  GLINT_CONTEXT_OR(ctx, false);
  if (ctx->refuse_inside_begin()) return false;
  const bool proxy = is_proxy(target);
  if (!proxy && target != GL_TEXTURE_1D && target != GL_TEXTURE_3D && !image_2d_target(target)) {
    ctx->set_error(GL_INVALID_ENUM);
    return false;
  }
  if (!legal_level(level, target == GL_TEXTURE_3D || target == GL_PROXY_TEXTURE_3D)) {
    ctx->set_error(GL_INVALID_VALUE);
    return false;
  }
  // The level's size and internal format (0: no image there).
  GLsizei width = 0, height = 0, depth = 0;
  GLint internal = 0;
  if (proxy) {
    const std::vector<ProxyLevel>& levels = ctx->proxy_levels(target);
    if (std::size_t(level) < levels.size()) {
      width = levels[std::size_t(level)].width;
      height = levels[std::size_t(level)].height;
      depth = levels[std::size_t(level)].depth;
      internal = levels[std::size_t(level)].internal;
    }
  } else {
    const std::vector<RequestedLevel>& levels = ctx->bound_texture(target)->requested[face_of(target)];
    if (std::size_t(level) < levels.size() && levels[std::size_t(level)].internal != 0) {
      const RequestedLevel& l = levels[std::size_t(level)];
      width = l.image.width;
      height = l.image.height / l.depth;
      depth = l.depth;
      internal = l.internal;
    }
  }
  const TextureFormat format = texture_format(internal).value_or(TextureFormat{0});
  switch (pname) {
    case GL_TEXTURE_WIDTH: out = width; return true;
    case GL_TEXTURE_HEIGHT: out = height; return true;
    case GL_TEXTURE_DEPTH: out = depth; return true;
    case GL_TEXTURE_BORDER: out = 0; return true;  // borders are stripped, as Mesa on llvmpipe does
    case GL_TEXTURE_INTERNAL_FORMAT: out = internal != 0 ? internal : GL_RGBA; return true;  // Mesa's default
    case GL_TEXTURE_RED_SIZE: out = format.red; return true;
    case GL_TEXTURE_GREEN_SIZE: out = format.green; return true;
    case GL_TEXTURE_BLUE_SIZE: out = format.blue; return true;
    case GL_TEXTURE_ALPHA_SIZE: out = format.alpha; return true;
    case GL_TEXTURE_LUMINANCE_SIZE: out = format.luminance; return true;
    case GL_TEXTURE_INTENSITY_SIZE: out = format.intensity; return true;
    case GL_TEXTURE_DEPTH_SIZE: out = format.depth; return true;
    default: ctx->set_error(GL_INVALID_ENUM); return false;
  }
}

void get_tex_image(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_3D && !image_2d_target(target))
    return ctx->set_error(GL_INVALID_ENUM);
  if (!legal_level(level, target == GL_TEXTURE_3D)) return ctx->set_error(GL_INVALID_VALUE);
  int components = 0;
  if (!texel_components(format, components) || !valid_type(type)) return ctx->set_error(GL_INVALID_ENUM);
  const std::vector<RequestedLevel>& levels = ctx->bound_texture(target)->requested[face_of(target)];
  if (std::size_t(level) >= levels.size() || levels[std::size_t(level)].internal == 0)
    return;  // no image: nothing written, and no error (as Mesa)
  const RequestedLevel& requested = levels[std::size_t(level)];
  const Image8& image = requested.image;
  const GLenum base = texture_format(requested.internal).value_or(TextureFormat{GL_RGBA}).base;
  std::vector<glm::vec4> texels;
  texels.reserve(std::size_t(image.width) * std::size_t(image.height));
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!requested.depths.empty()) {
        texels.emplace_back(requested.depths[std::size_t(y) * std::size_t(image.width) + std::size_t(x)]);
        continue;
      }
      const std::uint8_t* p = image.pixel(x, y);
      texels.push_back(texel_for_reading(base, glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f));
    }
  }
  pack_image(ctx->client(), image.width, image.height, format, type, texels, pixels);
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
  const TextureFormat stored = texture_format(internal).value_or(TextureFormat{GL_RGBA, 8, 8, 8, 8});
  Image8 image(width, height, 4);
  const float* v = values->data();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x, v += components) {
      const glm::vec4 c = store_texel(stored, to_rgba(format, v));
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 4; ++k) p[k] = to_unorm8(c[k]);
    }
  }
  return image;
}

bool pack_image(const PixelStoreState& store, GLsizei width, GLsizei height, GLenum format, GLenum type,
                std::span<const glm::vec4> rgba, GLvoid* pixels) {
  int components = 0;
  if (!texel_components(format, components) || !valid_type(type)) return false;
  // Which of r, g, b, a each packed component is.
  std::array<int, 4> order{};
  switch (format) {
    case GL_RED:
    case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: order = {0}; break;
    case GL_GREEN: order = {1}; break;
    case GL_BLUE: order = {2}; break;
    case GL_ALPHA: order = {3}; break;
    case GL_LUMINANCE_ALPHA: order = {0, 3}; break;
    case GL_RGB: order = {0, 1, 2}; break;
    case GL_BGR: order = {2, 1, 0}; break;
    case GL_RGBA: order = {0, 1, 2, 3}; break;
    default: order = {2, 1, 0, 3}; break;  // GL_BGRA
  }
  const std::size_t size = type_size(type);
  const std::size_t row_pixels = store.pack_row_length > 0 ? std::size_t(store.pack_row_length) : std::size_t(width);
  const auto alignment = std::size_t(store.pack_alignment);
  const std::size_t row_bytes = (row_pixels * std::size_t(components) * size + alignment - 1) / alignment * alignment;
  auto* out = static_cast<unsigned char*>(pixels);
  for (int y = 0; y < height; ++y) {
    unsigned char* row = out + std::size_t(y) * row_bytes;
    for (int x = 0; x < width; ++x) {
      const glm::vec4& c = rgba[std::size_t(y) * std::size_t(width) + std::size_t(x)];
      for (int k = 0; k < components; ++k) {
        const double v = std::clamp(double(c[order[std::size_t(k)]]), 0.0, 1.0);
        unsigned char* at = row + (std::size_t(x) * std::size_t(components) + std::size_t(k)) * size;
        const auto put = [&](auto value) { std::memcpy(at, &value, sizeof value); };
        switch (type) {
          case GL_UNSIGNED_BYTE: put(GLubyte(std::lround(v * 255.0))); break;
          case GL_BYTE: put(GLbyte(std::lround(v * 127.0))); break;
          case GL_UNSIGNED_SHORT: put(GLushort(std::lround(v * 65535.0))); break;
          case GL_SHORT: put(GLshort(std::lround(v * 32767.0))); break;
          // The values come from 8-bit storage (texels, the colour buffer): Mesa widens
          // them to 32 bits by replicating the byte (_mesa_unorm_to_unorm), exactly.
          case GL_UNSIGNED_INT: put(GLuint(std::lround(v * 255.0)) * 0x01010101u); break;
          case GL_INT: put(GLint(std::llround(v * 2147483647.0))); break;
          default: put(GLfloat(v)); break;
        }
      }
    }
  }
  return true;
}

TextureObject* Context::bound_texture(GLenum target) {
  if (is_cube_face(target)) target = GL_TEXTURE_CUBE_MAP;
  const TextureUnitState& unit = attributes_.texture.unit();
  const auto index = texture_target_index(target).value_or(TextureTargetIndex::two_d);
  const GLuint name = unit.bound[std::size_t(index)];
  if (name == 0) {
    switch (index) {
      case TextureTargetIndex::one_d: return &default_1d_;
      case TextureTargetIndex::three_d: return &default_3d_;
      case TextureTargetIndex::cube_map: return &default_cube_;
      default: break;
    }
  }
  return &textures_[name];
}
TextureObject& Context::texture_object(GLuint name) { return textures_[name]; }

void Context::delete_texture(GLuint name) {
  if (name == 0) return;
  touch();
  for (TextureUnitState& unit : attributes_.texture.units)
    for (GLuint& bound : unit.bound)
      if (bound == name) bound = 0;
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
  for (GLsizei i = 0; i < n; ++i) {
    textures[i] = ctx->gen_texture_name();
    ctx->texture_object(textures[i]);  // the object exists, without a target until first bound
  }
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
  return ctx->is_texture(texture) ? GL_TRUE : GL_FALSE;
}
void glTexImage2D(GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height, GLint border,
                  GLenum format, GLenum type, const GLvoid* pixels) {
  if (target != GL_PROXY_TEXTURE_2D && !image_2d_target(target)) target = 0;  // not a 2D target
  tex_image_entry(target, level, internal, width, height, 1, border, format, type, pixels);
}
void glTexImage1D(GLenum target, GLint level, GLint internal, GLsizei width, GLint border, GLenum format, GLenum type,
                  const GLvoid* pixels) {
  if (target != GL_TEXTURE_1D && target != GL_PROXY_TEXTURE_1D) target = 0;
  tex_image_entry(target, level, internal, width, 1, 1, border, format, type, pixels);
}
void glTexImage3D(GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height, GLsizei depth,
                  GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  if (target != GL_TEXTURE_3D && target != GL_PROXY_TEXTURE_3D) target = 0;
  tex_image_entry(target, level, internal, width, height, depth, border, format, type, pixels);
}
void glTexImage3DEXT(GLenum target, GLint level, GLenum internal, GLsizei width, GLsizei height, GLsizei depth,
                     GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  glTexImage3D(target, level, GLint(internal), width, height, depth, border, format, type, pixels);
}
void glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height,
                     GLenum format, GLenum type, const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  if (!image_2d_target(target)) return ctx->set_error(GL_INVALID_ENUM);
  tex_sub_image_entry(target, level, xoffset, yoffset, 0, width, height, 1, format, type, pixels);
}
void glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type,
                     const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  if (target != GL_TEXTURE_1D) return ctx->set_error(GL_INVALID_ENUM);
  tex_sub_image_entry(target, level, xoffset, 0, 0, width, 1, 1, format, type, pixels);
}
void glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width,
                     GLsizei height, GLsizei depth, GLenum format, GLenum type, const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  if (target != GL_TEXTURE_3D) return ctx->set_error(GL_INVALID_ENUM);
  tex_sub_image_entry(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels);
}
void glTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei width,
                        GLsizei height, GLsizei depth, GLenum format, GLenum type, const GLvoid* pixels) {
  glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels);
}
void glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset, GLint x, GLint y,
                         GLsizei width, GLsizei height) {
  copy_tex_sub_image(target == GL_TEXTURE_3D ? target : 0, level, xoffset, yoffset, zoffset, x, y, width, height);
}
void glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width,
                      GLsizei height, GLint border) {
  copy_tex_image(image_2d_target(target) ? target : 0, level, internalformat, x, y, width, height, border);
}
void glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei width,
                      GLint border) {
  copy_tex_image(target == GL_TEXTURE_1D ? target : 0, level, internalformat, x, y, width, 1, border);
}
void glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei width,
                         GLsizei height) {
  copy_tex_sub_image(image_2d_target(target) ? target : 0, level, xoffset, yoffset, 0, x, y, width, height);
}
void glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) {
  copy_tex_sub_image(target == GL_TEXTURE_1D ? target : 0, level, xoffset, 0, 0, x, y, width, 1);
}
void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  get_tex_image(target, level, format, type, pixels);
}
void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  GLint value = 0;
  if (level_parameter(target, level, pname, value)) params[0] = value;
}
void glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  GLint value = 0;
  if (level_parameter(target, level, pname, value)) params[0] = GLfloat(value);
}
// Every texture is resident: as Mesa, only the names are checked, and
// `residences` is left as it is (as GL 1.1 section 3.8.9 says when all are).
GLboolean glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* /*residences*/) {
  GLINT_CONTEXT_OR(ctx, GL_FALSE);
  if (ctx->refuse_inside_begin()) return GL_FALSE;
  if (n < 0) {
    ctx->set_error(GL_INVALID_VALUE);
    return GL_FALSE;
  }
  for (GLsizei i = 0; i < n; ++i) {
    if (!ctx->texture_exists(textures[i])) {
      ctx->set_error(GL_INVALID_VALUE);
      return GL_FALSE;
    }
  }
  return GL_TRUE;
}
void glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  GLINT_CONTEXT(ctx);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE);
  const std::vector<GLuint> names(textures, textures + n);
  const std::vector<GLclampf> values(priorities, priorities + n);
  prioritize(names, values);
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
}  // extern "C"
