// GLU: viewing matrices, projection helpers, error strings, mipmaps and quadrics.
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <GL/gl.h>

#include <glint/geometry/quadrics.h>
#include <glint/gl/context.h>
#include <glint/render/texture.h>
#include <glint/render/transforms.h>

class GLUquadric {
 public:
  glint::geometry::QuadricStyle style;
  void (*error_callback)(GLenum) = nullptr;
};

namespace glint::glu {
namespace {

void draw_quadric(GLUquadric* quad, const Result<geometry::Mesh>& mesh, const glm::vec3& normal_after) {
  if (!mesh) {
    if (quad->error_callback != nullptr) quad->error_callback(GLU_INVALID_VALUE);
    return;
  }
  if (!gl::has_context()) return;
  gl::draw_mesh(*mesh);
  glNormal3f(normal_after.x, normal_after.y, normal_after.z);  // GLU leaves the current normal at the last one it sent
}

// GLU's image scaling: every output pixel averages the input pixels that its
// footprint covers, each weighted by the area covered. gluScaleImage centres
// the footprint on the output pixel's centre, one output pixel wide in input
// pixels when shrinking and one input pixel wide when enlarging, with
// indices wrapping around, on 16-bit values (0..65535) rounded down after
// adding 0.5. gluBuild2DMipmaps (`exact_footprint`) takes the output pixel's
// own extent, which never leaves the image, on byte values rounded down.
std::vector<double> scale_box(const std::vector<double>& in, int components, int win, int hin, int wout, int hout,
                              bool exact_footprint) {
  std::vector<double> out(std::size_t(wout) * std::size_t(hout) * std::size_t(components));
  const double sx = double(win) / wout, sy = double(hin) / hout;
  const double half_x = exact_footprint || win > wout ? sx / 2 : 0.5;
  const double half_y = exact_footprint || hin > hout ? sy / 2 : 0.5;
  const double rounding = exact_footprint ? 0.0 : 0.5;
  std::vector<double> totals(static_cast<std::size_t>(components));
  for (int i = 0; i < hout; ++i) {
    const double cy = sy * (i + 0.5), low_y = cy - half_y, high_y = cy + half_y;
    for (int j = 0; j < wout; ++j) {
      const double cx = sx * (j + 0.5), low_x = cx - half_x, high_x = cx + half_x;
      std::fill(totals.begin(), totals.end(), 0.0);
      double area = 0;
      for (double y = low_y, row = std::floor(low_y); y < high_y; y = ++row) {
        const double cover_y = std::min(high_y, row + 1) - y;
        const int yi = int((static_cast<long long>(row) % hin + hin) % hin);
        for (double x = low_x, column = std::floor(low_x); x < high_x; x = ++column) {
          const double cover = (std::min(high_x, column + 1) - x) * cover_y;
          const int xi = int((static_cast<long long>(column) % win + win) % win);
          const double* pixel = &in[(std::size_t(yi) * std::size_t(win) + std::size_t(xi)) * std::size_t(components)];
          for (int k = 0; k < components; ++k) totals[std::size_t(k)] += pixel[k] * cover;
          area += cover;
        }
      }
      double* pixel = &out[(std::size_t(i) * std::size_t(wout) + std::size_t(j)) * std::size_t(components)];
      for (int k = 0; k < components; ++k) pixel[k] = std::floor((totals[std::size_t(k)] + rounding) / area);
    }
  }
  return out;
}

// Writes 16-bit component values as `type` with the pack alignment and row length.
bool pack_components(const std::vector<double>& values, int components, int width, int height, GLenum type,
                     void* data) {
  std::size_t size = 0;
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE: size = 1; break;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT: size = 2; break;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: size = 4; break;
    default: return false;
  }
  GLint row_length = 0, pack_alignment = 4;
  glGetIntegerv(GL_PACK_ROW_LENGTH, &row_length);
  glGetIntegerv(GL_PACK_ALIGNMENT, &pack_alignment);
  const std::size_t row_pixels = row_length > 0 ? std::size_t(row_length) : std::size_t(width);
  const std::size_t alignment = std::size_t(pack_alignment);
  const std::size_t row_bytes = (row_pixels * std::size_t(components) * size + alignment - 1) / alignment * alignment;
  const double* v = values.data();
  for (int y = 0; y < height; ++y) {
    auto* p = static_cast<unsigned char*>(data) + std::size_t(y) * row_bytes;
    for (int i = 0; i < width * components; ++i, p += size) {
      const auto u = std::uint32_t(*v++);
      auto put = [&](auto value) { std::memcpy(p, &value, sizeof value); };
      switch (type) {
        case GL_UNSIGNED_BYTE: put(std::uint8_t(u >> 8)); break;
        case GL_BYTE: put(std::int8_t(u >> 9)); break;
        case GL_UNSIGNED_SHORT: put(std::uint16_t(u)); break;
        case GL_SHORT: put(std::int16_t(u >> 1)); break;
        case GL_UNSIGNED_INT: put(std::uint32_t(u * 65537u)); break;
        case GL_INT: put(std::int32_t(u * 32768u + (u >> 1))); break;
        default: put(float(u / 65535.0)); break;
      }
    }
  }
  return true;
}

// GLU's choice of a power-of-two size: the nearer one, rounding up from 3 x 2^k.
int nearest_power_of_two(int value) {
  int power = 1;
  while (value > 1) {
    if (value == 3) return power * 4;
    value >>= 1;
    power *= 2;
  }
  return power;
}

glm::vec3& current_normal_of(glm::vec3& fallback) {
  GLfloat normal[3] = {fallback.x, fallback.y, fallback.z};
  glGetFloatv(GL_CURRENT_NORMAL, normal);
  fallback = {normal[0], normal[1], normal[2]};
  return fallback;
}

GLint max_texture_size() {
  GLint size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
  return size;
}

bool project(const glm::dvec4& in, const GLdouble* model, const GLdouble* proj, glm::dvec4& out) {
  out = glm::make_mat4(proj) * (glm::make_mat4(model) * in);
  return out.w != 0.0;
}

}  // namespace
}  // namespace glint::glu

using namespace glint;
using namespace glint::glu;

extern "C" {

void gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  glOrtho(left, right, bottom, top, -1, 1);
}

void gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
  // As GLU: nothing happens for a degenerate frustum.
  if (const auto m = render::perspective(fovy, aspect, zNear, zFar)) glMultMatrixd(glm::value_ptr(*m));
}

void gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX, GLdouble centerY, GLdouble centerZ,
               GLdouble upX, GLdouble upY, GLdouble upZ) {
  const glm::dmat4 rotation =
      render::look_at_rotation({eyeX, eyeY, eyeZ}, {centerX, centerY, centerZ}, {upX, upY, upZ});
  glMultMatrixd(glm::value_ptr(rotation));
  glTranslated(-eyeX, -eyeY, -eyeZ);
}

void gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY, GLint* viewport) {
  if (delX <= 0 || delY <= 0) return;
  glTranslated((viewport[2] - 2 * (x - viewport[0])) / delX, (viewport[3] - 2 * (y - viewport[1])) / delY, 0);
  glScaled(viewport[2] / delX, viewport[3] / delY, 1.0);
}

GLint gluProject(GLdouble objX, GLdouble objY, GLdouble objZ, const GLdouble* model, const GLdouble* proj,
                 const GLint* view, GLdouble* winX, GLdouble* winY, GLdouble* winZ) {
  glm::dvec4 clip;
  if (!project({objX, objY, objZ, 1}, model, proj, clip)) return GL_FALSE;
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  *winX = view[0] + view[2] * (ndc.x + 1) / 2;
  *winY = view[1] + view[3] * (ndc.y + 1) / 2;
  *winZ = (ndc.z + 1) / 2;
  return GL_TRUE;
}

GLint gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ, const GLdouble* model, const GLdouble* proj,
                   const GLint* view, GLdouble* objX, GLdouble* objY, GLdouble* objZ) {
  const glm::dmat4 m = glm::make_mat4(proj) * glm::make_mat4(model);
  if (glm::determinant(m) == 0 || view[2] == 0 || view[3] == 0) return GL_FALSE;
  const glm::dvec4 ndc((winX - view[0]) / view[2] * 2 - 1, (winY - view[1]) / view[3] * 2 - 1, winZ * 2 - 1, 1);
  const glm::dvec4 obj = glm::inverse(m) * ndc;
  if (obj.w == 0) return GL_FALSE;
  *objX = obj.x / obj.w;
  *objY = obj.y / obj.w;
  *objZ = obj.z / obj.w;
  return GL_TRUE;
}

// GLU 1.3's gluUnProject4: window coordinates with the depth range and a
// clip w back to object coordinates, the w kept (not divided through).
GLint gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW, const GLdouble* model,
                    const GLdouble* proj, const GLint* view, GLdouble nearVal, GLdouble farVal, GLdouble* objX,
                    GLdouble* objY, GLdouble* objZ, GLdouble* objW) {
  const glm::dmat4 m = glm::make_mat4(proj) * glm::make_mat4(model);
  if (glm::determinant(m) == 0 || view[2] == 0 || view[3] == 0 || farVal == nearVal) return GL_FALSE;
  const glm::dvec4 ndc((winX - view[0]) / view[2] * 2 - 1, (winY - view[1]) / view[3] * 2 - 1,
                       (winZ - nearVal) / (farVal - nearVal) * 2 - 1, clipW);
  const glm::dvec4 obj = glm::inverse(m) * ndc;
  if (obj.w == 0) return GL_FALSE;
  *objX = obj.x;
  *objY = obj.y;
  *objZ = obj.z;
  *objW = obj.w;
  return GL_TRUE;
}

const GLubyte* gluErrorString(GLenum error) {
  const char* text = nullptr;
  switch (error) {
    case GL_NO_ERROR: text = "no error"; break;
    case GL_INVALID_ENUM: text = "invalid enumerant"; break;
    case GL_INVALID_VALUE: text = "invalid value"; break;
    case GL_INVALID_OPERATION: text = "invalid operation"; break;
    case GL_STACK_OVERFLOW: text = "stack overflow"; break;
    case GL_STACK_UNDERFLOW: text = "stack underflow"; break;
    case GL_OUT_OF_MEMORY: text = "out of memory"; break;
    case GLU_INVALID_ENUM: text = "invalid enumerant"; break;
    case GLU_INVALID_VALUE: text = "invalid value"; break;
    case GLU_OUT_OF_MEMORY: text = "out of memory"; break;
    case GLU_INCOMPATIBLE_GL_VERSION: text = "incompatible gl version"; break;
    case GLU_INVALID_OPERATION: text = "invalid operation"; break;
    case GLU_TESS_MISSING_BEGIN_POLYGON: text = "gluTessBeginPolygon() must precede a gluTessEndPolygon()"; break;
    case GLU_TESS_MISSING_BEGIN_CONTOUR: text = "gluTessBeginContour() must precede a gluTessEndContour()"; break;
    case GLU_TESS_MISSING_END_POLYGON: text = "gluTessEndPolygon() must follow a gluTessBeginPolygon()"; break;
    case GLU_TESS_MISSING_END_CONTOUR: text = "gluTessEndContour() must follow a gluTessBeginContour()"; break;
    case GLU_TESS_COORD_TOO_LARGE: text = "a coordinate is too large"; break;
    case GLU_TESS_NEED_COMBINE_CALLBACK: text = "need combine callback"; break;
    default:
      if (error >= GLU_NURBS_ERROR1 && error <= GLU_NURBS_ERROR37) text = "NURBS error";
      break;
  }
  return reinterpret_cast<const GLubyte*>(text);
}

const GLubyte* gluGetString(GLenum name) {
  if (name == GLU_VERSION) return reinterpret_cast<const GLubyte*>("1.3 glint");
  if (name == GLU_EXTENSIONS) return reinterpret_cast<const GLubyte*>("");
  return nullptr;
}

GLboolean gluCheckExtension(const GLubyte* extName, const GLubyte* extString) {
  if (extName == nullptr || extString == nullptr) return GL_FALSE;
  const std::string_view name(reinterpret_cast<const char*>(extName));
  std::string_view all(reinterpret_cast<const char*>(extString));
  while (!all.empty()) {
    const auto space = all.find(' ');
    if (!name.empty() && all.substr(0, space) == name) return GL_TRUE;
    if (space == std::string_view::npos) break;
    all.remove_prefix(space + 1);
  }
  return GL_FALSE;
}

GLint gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn, const void* dataIn, GLsizei wOut,
                    GLsizei hOut, GLenum typeOut, GLvoid* dataOut) {
  if (!gl::has_context()) return GLU_INVALID_OPERATION;
  if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
  if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0) return 0;
  int components = 0;
  Result<std::vector<float>> in = gl::unpack_pixels(wIn, hIn, format, typeIn, dataIn, components);
  if (!in) return GLU_INVALID_ENUM;
  std::vector<double> values(in->size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::round(std::clamp((*in)[i], 0.0f, 1.0f) * 65535.0);
  const std::vector<double> out = scale_box(values, components, wIn, hIn, wOut, hOut, false);
  return pack_components(out, components, wOut, hOut, typeOut, dataOut) ? 0 : GLU_INVALID_ENUM;
}

namespace {

// Whether `value` is 2^k, and k.
int log2_exact(int value) {
  int k = 0;
  while (value > 1 && value % 2 == 0) {
    value /= 2;
    ++k;
  }
  return value == 1 ? k : -1;
}

// The mipmap chain of an image whose level is `user_level`, its levels from
// `base_level` to `max_level` given to glTexImage1D or glTexImage2D (a 1D
// chain has height 1), as GLU's gluBuild*MipmapLevels do. The image is
// already of power-of-two sides.
GLint upload_levels(GLenum target, GLint internal_format, Image8 image, GLint user_level, GLint base_level,
                    GLint max_level) {
  render::Texture texture;
  texture.levels.push_back(std::move(image));
  texture.generate_mipmaps();
  GLint saved_alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &saved_alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t i = 0; i < texture.levels.size(); ++i) {
    const GLint level = user_level + GLint(i);
    if (level < base_level || level > max_level) continue;
    const Image8& l = texture.levels[i];
    if (target == GL_TEXTURE_1D) {
      glTexImage1D(target, level, internal_format, l.width, 0, GL_RGBA, GL_UNSIGNED_BYTE, l.samples.data());
    } else {
      glTexImage2D(target, level, internal_format, l.width, l.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   l.samples.data());
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, saved_alignment);
  return 0;
}

// gluBuild1DMipmaps and gluBuild2DMipmaps: sides that are not powers of two
// are first scaled to the nearer powers (within the largest texture), then
// every level is built.
GLint build_mipmaps(GLenum target, GLint internal_format, GLsizei width, GLsizei height, GLenum format, GLenum type,
                    const void* data) {
  if (!gl::has_context()) return GLU_INVALID_OPERATION;
  const GLint max_size = max_texture_size();
  if (width < 1 || height < 1 || width > max_size || height > max_size) return GLU_INVALID_VALUE;
  auto image = gl::unpack_texture_image(width, height, format, type, data, internal_format);
  if (!image) return GLU_INVALID_ENUM;
  const int scaled_width = std::min(nearest_power_of_two(width), max_size);
  const int scaled_height = std::min(nearest_power_of_two(height), max_size);
  if (scaled_width != width || scaled_height != height) {
    const std::vector<double> values(image->samples.begin(), image->samples.end());
    const std::vector<double> scaled = scale_box(values, 4, width, height, scaled_width, scaled_height, true);
    Image8 resized(scaled_width, scaled_height, 4);
    for (std::size_t i = 0; i < scaled.size(); ++i) resized.samples[i] = std::uint8_t(scaled[i]);
    *image = std::move(resized);
  }
  return upload_levels(target, internal_format, std::move(*image), 0, 0, 1000);
}

// gluBuild1DMipmapLevels and gluBuild2DMipmapLevels: the image must have
// power-of-two sides, and 0 <= base <= max <= the chain's last level, with
// user_level <= base (GLU's isLegalLevels).
GLint build_mipmap_levels(GLenum target, GLint internal_format, GLsizei width, GLsizei height, GLenum format,
                          GLenum type, GLint user_level, GLint base_level, GLint max_level, const void* data) {
  if (!gl::has_context()) return GLU_INVALID_OPERATION;
  if (width < 1 || height < 1 || width > max_texture_size() || height > max_texture_size()) return GLU_INVALID_VALUE;
  const int levels = std::max(log2_exact(width), log2_exact(height));
  if (log2_exact(width) < 0 || log2_exact(height) < 0) return GLU_INVALID_VALUE;
  const int last_level = levels + user_level;
  if (base_level < 0 || base_level < user_level || max_level < base_level || max_level > last_level)
    return GLU_INVALID_VALUE;
  auto image = gl::unpack_texture_image(width, height, format, type, data, internal_format);
  if (!image) return GLU_INVALID_ENUM;
  return upload_levels(target, internal_format, std::move(*image), user_level, base_level, max_level);
}

// A 3D image (`depth` slices of width x height, one above the other) and
// its mipmap chain down to 1 x 1 x 1, each texel the mean of the 2 x 2 x 2
// (fewer along a side already 1) below it, as GLU's halveImage3D.
struct Volume {
  Image8 image;
  int depth;
};

std::vector<Volume> volume_chain(Volume level) {
  std::vector<Volume> chain;
  chain.push_back(std::move(level));
  for (;;) {
    const Volume& v = chain.back();
    const int w = v.image.width, h = v.image.height / v.depth, d = v.depth;
    if (w == 1 && h == 1 && d == 1) break;
    const int nw = std::max(1, w / 2), nh = std::max(1, h / 2), nd = std::max(1, d / 2);
    const int sx = w > 1 ? 2 : 1, sy = h > 1 ? 2 : 1, sz = d > 1 ? 2 : 1;
    Volume next{Image8(nw, nh * nd, 4), nd};
    for (int z = 0; z < nd; ++z)
      for (int y = 0; y < nh; ++y)
        for (int x = 0; x < nw; ++x)
          for (int c = 0; c < 4; ++c) {
            unsigned sum = 0;
            for (int dz = 0; dz < sz; ++dz)
              for (int dy = 0; dy < sy; ++dy)
                for (int dx = 0; dx < sx; ++dx) sum += v.image.pixel(x * sx + dx, (z * sz + dz) * h + y * sy + dy)[c];
            const unsigned n = unsigned(sx * sy * sz);
            next.image.pixel(x, z * nh + y)[c] = std::uint8_t((sum + n / 2) / n);
          }
    chain.push_back(std::move(next));
  }
  return chain;
}

GLint upload_volume_levels(GLint internal_format, Volume volume, GLint user_level, GLint base_level, GLint max_level) {
  const std::vector<Volume> chain = volume_chain(std::move(volume));
  GLint saved_alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &saved_alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const GLint level = user_level + GLint(i);
    if (level < base_level || level > max_level) continue;
    const Volume& v = chain[i];
    glTexImage3D(GL_TEXTURE_3D, level, internal_format, v.image.width, v.image.height / v.depth, v.depth, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, v.image.samples.data());
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, saved_alignment);
  return 0;
}

// The client's 3D image as RGBA8 slices; sides that are not powers of two
// (gluBuild3DMipmaps only) scaled to the nearer powers: each slice by
// gluScaleImage's box filter, the slices by the nearest one.
std::optional<Volume> unpack_volume(GLint internal_format, GLsizei width, GLsizei height, GLsizei depth, GLenum format,
                                    GLenum type, const void* data, bool scale) {
  auto image = gl::unpack_texture_image(width, height * depth, format, type, data, internal_format);
  if (!image) return std::nullopt;
  Volume volume{std::move(*image), depth};
  if (!scale) return volume;
  const int sw = nearest_power_of_two(width), sh = nearest_power_of_two(height), sd = nearest_power_of_two(depth);
  if (sw == width && sh == height && sd == depth) return volume;
  Volume scaled{Image8(sw, sh * sd, 4), sd};
  for (int z = 0; z < sd; ++z) {
    const int source = std::min(depth - 1, int((double(z) + 0.5) * double(depth) / double(sd)));
    const auto first = volume.image.samples.begin() + std::ptrdiff_t(source) * height * width * 4;
    const std::vector<double> values(first, first + std::ptrdiff_t(height) * width * 4);
    const std::vector<double> slice = scale_box(values, 4, width, height, sw, sh, true);
    for (std::size_t i = 0; i < slice.size(); ++i)
      scaled.image.samples[std::size_t(z) * std::size_t(sh * sw * 4) + i] = std::uint8_t(slice[i]);
  }
  return scaled;
}

}  // namespace

GLint gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth,
                        GLenum format, GLenum type, const void* data) {
  if (target != GL_TEXTURE_3D) return GLU_INVALID_ENUM;
  if (!gl::has_context()) return GLU_INVALID_OPERATION;
  if (width < 1 || height < 1 || depth < 1) return GLU_INVALID_VALUE;
  auto volume = unpack_volume(internalFormat, width, height, depth, format, type, data, true);
  if (!volume) return GLU_INVALID_ENUM;
  return upload_volume_levels(internalFormat, std::move(*volume), 0, 0, 1000);
}

GLint gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth,
                             GLenum format, GLenum type, GLint level, GLint base, GLint max, const void* data) {
  if (target != GL_TEXTURE_3D) return GLU_INVALID_ENUM;
  if (!gl::has_context()) return GLU_INVALID_OPERATION;
  if (width < 1 || height < 1 || depth < 1) return GLU_INVALID_VALUE;
  if (log2_exact(width) < 0 || log2_exact(height) < 0 || log2_exact(depth) < 0) return GLU_INVALID_VALUE;
  const int last_level = std::max({log2_exact(width), log2_exact(height), log2_exact(depth)}) + level;
  if (base < 0 || base < level || max < base || max > last_level) return GLU_INVALID_VALUE;
  auto volume = unpack_volume(internalFormat, width, height, depth, format, type, data, false);
  if (!volume) return GLU_INVALID_ENUM;
  return upload_volume_levels(internalFormat, std::move(*volume), level, base, max);
}

GLint gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type,
                        const void* data) {
  if (target != GL_TEXTURE_1D) return GLU_INVALID_ENUM;
  return build_mipmaps(target, internalFormat, width, 1, format, type, data);
}

GLint gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, GLenum type,
                        const void* data) {
  if (target != GL_TEXTURE_2D) return GLU_INVALID_ENUM;
  return build_mipmaps(target, internalFormat, width, height, format, type, data);
}

GLint gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type,
                             GLint level, GLint base, GLint max, const void* data) {
  if (target != GL_TEXTURE_1D) return GLU_INVALID_ENUM;
  return build_mipmap_levels(target, internalFormat, width, 1, format, type, level, base, max, data);
}

GLint gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format,
                             GLenum type, GLint level, GLint base, GLint max, const void* data) {
  if (target != GL_TEXTURE_2D) return GLU_INVALID_ENUM;
  return build_mipmap_levels(target, internalFormat, width, height, format, type, level, base, max, data);
}

GLUquadric* gluNewQuadric(void) { return new GLUquadric; }
void gluDeleteQuadric(GLUquadric* quad) { delete quad; }

void gluQuadricDrawStyle(GLUquadric* quad, GLenum draw) {
  switch (draw) {
    case GLU_FILL: quad->style.draw = geometry::DrawStyle::fill; return;
    case GLU_LINE: quad->style.draw = geometry::DrawStyle::line; return;
    case GLU_POINT: quad->style.draw = geometry::DrawStyle::point; return;
    case GLU_SILHOUETTE: quad->style.draw = geometry::DrawStyle::silhouette; return;
    default:
      if (quad->error_callback != nullptr) quad->error_callback(GLU_INVALID_ENUM);
  }
}
void gluQuadricNormals(GLUquadric* quad, GLenum normal) {
  switch (normal) {
    case GLU_SMOOTH: quad->style.normals = geometry::NormalMode::smooth; return;
    case GLU_FLAT: quad->style.normals = geometry::NormalMode::flat; return;
    case GLU_NONE: quad->style.normals = geometry::NormalMode::none; return;
    default:
      if (quad->error_callback != nullptr) quad->error_callback(GLU_INVALID_ENUM);
  }
}
void gluQuadricOrientation(GLUquadric* quad, GLenum orientation) {
  switch (orientation) {
    case GLU_OUTSIDE: quad->style.orientation = geometry::Orientation::outside; return;
    case GLU_INSIDE: quad->style.orientation = geometry::Orientation::inside; return;
    default:
      if (quad->error_callback != nullptr) quad->error_callback(GLU_INVALID_ENUM);
  }
}
void gluQuadricTexture(GLUquadric* quad, GLboolean texture) { quad->style.texture = texture != GL_FALSE; }
void gluQuadricCallback(GLUquadric* quad, GLenum which, _GLUfuncptr callback) {
  if (which == GLU_ERROR) quad->error_callback = reinterpret_cast<void (*)(GLenum)>(callback);
}

void gluSphere(GLUquadric* quad, GLdouble radius, GLint slices, GLint stacks) {
  glm::vec3 normal(0, 0, 1);
  auto mesh = geometry::glu_sphere(radius, slices, stacks, quad->style, current_normal_of(normal));
  draw_quadric(quad, mesh, normal);
}
void gluCylinder(GLUquadric* quad, GLdouble base, GLdouble top, GLdouble height, GLint slices, GLint stacks) {
  glm::vec3 normal(0, 0, 1);
  auto mesh = geometry::glu_cylinder(base, top, height, slices, stacks, quad->style, current_normal_of(normal));
  draw_quadric(quad, mesh, normal);
}
void gluDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
  glm::vec3 normal(0, 0, 1);
  auto mesh = geometry::glu_disk(inner, outer, slices, loops, quad->style, current_normal_of(normal));
  draw_quadric(quad, mesh, normal);
}
void gluPartialDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices, GLint loops, GLdouble start,
                    GLdouble sweep) {
  glm::vec3 normal(0, 0, 1);
  auto mesh =
      geometry::glu_partial_disk(inner, outer, slices, loops, start, sweep, quad->style, current_normal_of(normal));
  draw_quadric(quad, mesh, normal);
}

}  // extern "C"
