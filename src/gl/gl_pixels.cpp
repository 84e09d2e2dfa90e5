// Pixel rectangles (Mesa's drawpix.c, readpix.c, pixel.c, pixelstore.c and
// the state tracker's st_cb_drawpixels.c, st_cb_bitmap.c): glDrawPixels,
// glReadPixels, glCopyPixels, glBitmap, glPixelZoom, glPixelStore,
// glPixelTransfer and glPixelMap, and the unpacking and packing of client
// images they share (gl_pixels.h).
#include "gl_pixels.h"

#include <GL/gl.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>

#include <glint/render/pixel_rect.h>

#include "entry.h"

namespace glint::gl {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the framebuffer's packed RGBA8 pixels are GL_RGBA GL_UNSIGNED_BYTE bytes on little-endian machines");

constexpr int map_index(GLenum map) { return int(map - GL_PIXEL_MAP_I_TO_I); }
bool is_pixel_map(GLenum map) { return map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A; }

int format_components(GLenum format) {
  switch (format) {
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
    case GL_DEPTH_COMPONENT:
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB:
    case GL_BGR: return 3;
    case GL_RGBA:
    case GL_BGRA: return 4;
    default: return 0;
  }
}

bool is_index_format(GLenum format) { return format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX; }

// A packed type's components, first to last, as bit widths; `reverse`
// types hold the first component in the lowest bits (GL 1.2's table 3.8).
struct PackedLayout {
  int count = 0;
  int bits[4] = {0, 0, 0, 0};
  bool reverse = false;
  int total = 0;
};

bool packed_layout(GLenum type, PackedLayout& out) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: out = {3, {3, 3, 2, 0}, false, 8}; return true;
    case GL_UNSIGNED_BYTE_2_3_3_REV: out = {3, {3, 3, 2, 0}, true, 8}; return true;
    case GL_UNSIGNED_SHORT_5_6_5: out = {3, {5, 6, 5, 0}, false, 16}; return true;
    case GL_UNSIGNED_SHORT_5_6_5_REV: out = {3, {5, 6, 5, 0}, true, 16}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4: out = {4, {4, 4, 4, 4}, false, 16}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: out = {4, {4, 4, 4, 4}, true, 16}; return true;
    case GL_UNSIGNED_SHORT_5_5_5_1: out = {4, {5, 5, 5, 1}, false, 16}; return true;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: out = {4, {5, 5, 5, 1}, true, 16}; return true;
    case GL_UNSIGNED_INT_8_8_8_8: out = {4, {8, 8, 8, 8}, false, 32}; return true;
    case GL_UNSIGNED_INT_8_8_8_8_REV: out = {4, {8, 8, 8, 8}, true, 32}; return true;
    case GL_UNSIGNED_INT_10_10_10_2: out = {4, {10, 10, 10, 2}, false, 32}; return true;
    case GL_UNSIGNED_INT_2_10_10_10_REV: out = {4, {10, 10, 10, 2}, true, 32}; return true;
    default: return false;
  }
}

// The shift of component k of a packed layout.
int packed_shift(const PackedLayout& p, int k) {
  int below = 0;
  for (int i = 0; i < k; ++i) below += p.bits[i];
  return p.reverse ? below : p.total - below - p.bits[k];
}

// Bytes of one element: a component, or a whole packed pixel; 0 for GL_BITMAP.
std::size_t element_size(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
    case GL_UNSIGNED_BYTE_3_3_2:
    case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    default: return 4;
  }
}

// Where an image's pixels lie in client memory (GL 1.1 section 3.6.4): rows
// `row_stride` bytes apart from `offset`; a pixel `pixel_stride` bytes wide,
// or for GL_BITMAP one bit from bit `first_bit` of the row.
struct ClientLayout {
  std::size_t row_stride = 0, pixel_stride = 0, offset = 0, first_bit = 0;
  std::size_t row_bytes = 0;  // the bytes one row uses from its start
};

ClientLayout client_layout(GLsizei width, GLenum format, GLenum type, const PixelStorage& s) {
  const std::size_t length = s.row_length > 0 ? std::size_t(s.row_length) : std::size_t(width);
  const auto alignment = std::size_t(s.alignment);
  ClientLayout l;
  if (type == GL_BITMAP) {
    l.row_stride = (length + 8 * alignment - 1) / (8 * alignment) * alignment;
    l.offset = std::size_t(s.skip_rows) * l.row_stride + std::size_t(s.skip_pixels) / 8;
    l.first_bit = std::size_t(s.skip_pixels) % 8;
    l.row_bytes = (l.first_bit + std::size_t(width) + 7) / 8;
    return l;
  }
  PackedLayout packed;
  const std::size_t size = element_size(type);
  const std::size_t elements = packed_layout(type, packed) ? 1 : std::size_t(format_components(format));
  l.pixel_stride = elements * size;
  const std::size_t row_elements =
      size >= alignment ? elements * length : alignment / size * ((size * elements * length + alignment - 1) / alignment);
  l.row_stride = row_elements * size;
  l.offset = std::size_t(s.skip_rows) * l.row_stride + std::size_t(s.skip_pixels) * l.pixel_stride;
  l.row_bytes = std::size_t(width) * l.pixel_stride;
  return l;
}

// An element's bits as an unsigned value, bytes swapped under GL_*_SWAP_BYTES.
std::uint32_t read_element(const unsigned char* p, std::size_t size, bool swap) {
  unsigned char bytes[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < size; ++i) bytes[i] = p[swap ? size - 1 - i : i];
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < size; ++i) v |= std::uint32_t{bytes[i]} << (8 * i);
  return v;
}

void write_element(unsigned char* p, std::size_t size, bool swap, std::uint32_t v) {
  for (std::size_t i = 0; i < size; ++i) {
    const auto byte = static_cast<unsigned char>(v >> (8 * i));
    p[swap ? size - 1 - i : i] = byte;
  }
}

// A component element as GL converts it to a float (table 2.9 of GL 1.1: the
// signed types map onto [-1, 1] by (2c + 1) / (2^b - 1)).
float normalized_component(GLenum type, std::uint32_t bits) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return float(bits) / 255.0f;
    case GL_BYTE: return (2.0f * float(std::int8_t(bits)) + 1.0f) / 255.0f;
    case GL_UNSIGNED_SHORT: return float(bits) / 65535.0f;
    case GL_SHORT: return (2.0f * float(std::int16_t(bits)) + 1.0f) / 65535.0f;
    case GL_UNSIGNED_INT: return float(double(bits) / 4294967295.0);
    case GL_INT: return float((2.0 * double(std::int32_t(bits)) + 1.0) / 4294967295.0);
    default: return std::bit_cast<float>(bits);  // GL_FLOAT
  }
}

// An index element as an unsigned integer (indices are not normalised).
std::uint32_t index_component(GLenum type, std::uint32_t bits) {
  switch (type) {
    case GL_BYTE: return std::uint32_t(std::int32_t(std::int8_t(bits)));
    case GL_SHORT: return std::uint32_t(std::int32_t(std::int16_t(bits)));
    case GL_FLOAT: {
      const float f = std::bit_cast<float>(bits);
      return f > 0 ? std::uint32_t(std::min(double(f), 4294967295.0)) : 0;
    }
    default: return bits;
  }
}

// A value in [0, 1] as a component element (Mesa's _mesa_float_to_unorm and
// _mesa_float_to_snorm: rounded to nearest). In double precision, so that a
// stored byte b becomes exactly b * (2^n - 1) / 255 rounded.
std::uint32_t component_bits(GLenum type, double value) {
  const double v = std::clamp(value, 0.0, 1.0);
  switch (type) {
    case GL_UNSIGNED_BYTE: return std::uint32_t(std::lround(v * 255.0));
    case GL_BYTE: return std::uint32_t(std::uint8_t(std::int8_t(std::lround(v * 127.0))));
    case GL_UNSIGNED_SHORT: return std::uint32_t(std::lround(v * 65535.0));
    case GL_SHORT: return std::uint32_t(std::uint16_t(std::int16_t(std::lround(v * 32767.0))));
    case GL_UNSIGNED_INT: return std::uint32_t(std::llround(v * 4294967295.0));
    case GL_INT: return std::uint32_t(std::int32_t(std::llround(v * 2147483647.0)));
    default: return std::bit_cast<std::uint32_t>(float(v));  // GL_FLOAT
  }
}

// A format's components (in its order) as RGBA: missing colours are 0, a
// missing alpha is 1, luminance goes to red, green and blue.
glm::vec4 to_rgba(GLenum format, const float* c) {
  switch (format) {
    case GL_RED: return {c[0], 0, 0, 1};
    case GL_GREEN: return {0, c[0], 0, 1};
    case GL_BLUE: return {0, 0, c[0], 1};
    case GL_ALPHA: return {0, 0, 0, c[0]};
    case GL_LUMINANCE: return {c[0], c[0], c[0], 1};
    case GL_LUMINANCE_ALPHA: return {c[0], c[0], c[0], c[1]};
    case GL_RGB: return {c[0], c[1], c[2], 1};
    case GL_BGR: return {c[2], c[1], c[0], 1};
    case GL_BGRA: return {c[2], c[1], c[0], c[3]};
    default: return {c[0], c[1], c[2], c[3]};  // GL_RGBA
  }
}

// RGBA as a format's components, in its order; luminance is R + G + B,
// clamped (Mesa's _mesa_pack_luminance_from_rgba_float).
int from_rgba(GLenum format, const glm::dvec4& c, double* out) {
  const double luminance = std::min(1.0, c.r + c.g + c.b);
  switch (format) {
    case GL_RED: out[0] = c.r; return 1;
    case GL_GREEN: out[0] = c.g; return 1;
    case GL_BLUE: out[0] = c.b; return 1;
    case GL_ALPHA: out[0] = c.a; return 1;
    case GL_LUMINANCE: out[0] = luminance; return 1;
    case GL_LUMINANCE_ALPHA:
      out[0] = luminance;
      out[1] = c.a;
      return 2;
    case GL_RGB: out[0] = c.r, out[1] = c.g, out[2] = c.b; return 3;
    case GL_BGR: out[0] = c.b, out[1] = c.g, out[2] = c.r; return 3;
    case GL_BGRA: out[0] = c.b, out[1] = c.g, out[2] = c.r, out[3] = c.a; return 4;
    default: out[0] = c.r, out[1] = c.g, out[2] = c.b, out[3] = c.a; return 4;
  }
}

// Index arithmetic (GL_INDEX_SHIFT, GL_INDEX_OFFSET), Mesa's _mesa_shift_and_offset_ci.
std::uint32_t shift_and_offset(std::uint32_t index, const PixelModeState& mode) {
  const std::uint32_t shifted = mode.index_shift >= 0 ? index << std::min(mode.index_shift, 31)
                                                      : index >> std::min(-mode.index_shift, 31);
  return shifted + std::uint32_t(mode.index_offset);
}

// A map indexed by an integer: masked to the map's size, a power of two.
float map_entry(const std::vector<float>& map, std::uint32_t index) { return map[index & (map.size() - 1)]; }

// The colour maps as glDrawPixels reads them in Mesa's state tracker
// (st_atom_pixeltransfer.c): each map resampled into 256 RGBA8 texels, entry
// j holding map[j * size / 256], looked up at the nearest texel to the colour.
float draw_map(const std::vector<float>& map, float c) {
  const int texel = std::clamp(int(std::floor(c * 256.0f)), 0, 255);
  return float(to_unorm8(map[std::size_t(texel) * map.size() / 256])) / 255.0f;
}

// The colour maps as glReadPixels applies them (Mesa's _mesa_map_rgba).
float read_map(const std::vector<float>& map, float c) {
  const float scaled = std::clamp(c, 0.0f, 1.0f) * float(map.size() - 1);
  return map[std::size_t(std::nearbyint(scaled))];  // round half to even, as _mesa_lroundevenf
}

template <class Lookup>
void transfer(std::span<glm::vec4> colors, const PixelModeState& mode, const PixelMaps& maps, Lookup lookup) {
  if (mode.scale != glm::vec4(1) || mode.bias != glm::vec4(0)) {
    for (glm::vec4& c : colors) c = c * mode.scale + mode.bias;
  }
  if (mode.map_color) {
    const auto& r = maps[map_index(GL_PIXEL_MAP_R_TO_R)];
    const auto& g = maps[map_index(GL_PIXEL_MAP_G_TO_G)];
    const auto& b = maps[map_index(GL_PIXEL_MAP_B_TO_B)];
    const auto& a = maps[map_index(GL_PIXEL_MAP_A_TO_A)];
    for (glm::vec4& c : colors) c = {lookup(r, c.r), lookup(g, c.g), lookup(b, c.b), lookup(a, c.a)};
  }
  for (glm::vec4& c : colors) c = glm::clamp(c, glm::vec4(0), glm::vec4(1));
}

// The 24 bits of depth Mesa's llvmpipe keeps (a Z24 buffer): depths are
// stored and read back at that resolution.
float depth_as_stored(float d) { return float(std::lround(double(d) * 16777215.0)) / 16777215.0f; }

}  // namespace

GLenum check_pixel_format(GLenum format, GLenum type, bool reading) {
  const int components = format_components(format);
  if (components == 0) return GL_INVALID_ENUM;
  if (reading && format == GL_COLOR_INDEX) return GL_INVALID_OPERATION;  // an RGBA drawable holds no indices
  PackedLayout packed;
  if (packed_layout(type, packed)) {
    // The three-component types go with GL_RGB alone, the four-component ones with GL_RGBA and GL_BGRA.
    return packed.count == components && (packed.count == 3) == (format == GL_RGB) ? GL_NO_ERROR
                                                                                     : GL_INVALID_OPERATION;
  }
  switch (type) {
    case GL_BITMAP: return is_index_format(format) ? GL_NO_ERROR : GL_INVALID_ENUM;
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return GL_NO_ERROR;
    default: return GL_INVALID_ENUM;
  }
}

std::size_t client_image_bytes(GLsizei width, GLsizei height, GLenum format, GLenum type,
                               const PixelStorage& storage) {
  if (width <= 0 || height <= 0) return 0;
  const ClientLayout l = client_layout(width, format, type, storage);
  return l.offset + std::size_t(height - 1) * l.row_stride + l.row_bytes;
}

void transfer_colors(std::span<glm::vec4> colors, const PixelModeState& mode, const PixelMaps& maps) {
  transfer(colors, mode, maps, draw_map);
}

PixelGroups unpack_groups(GLsizei width, GLsizei height, GLenum format, GLenum type, const PixelStorage& storage,
                          const void* pixels, const PixelModeState& mode, const PixelMaps& maps) {
  PixelGroups groups;
  const std::size_t count = std::size_t(width) * std::size_t(height);
  const ClientLayout l = client_layout(width, format, type, storage);
  const auto* base = static_cast<const unsigned char*>(pixels) + l.offset;
  const std::size_t size = element_size(type);
  const int components = format_components(format);

  if (is_index_format(format)) {
    groups.indices.resize(count);
    for (int y = 0; y < height; ++y) {
      const unsigned char* row = base + std::size_t(y) * l.row_stride;
      for (int x = 0; x < width; ++x) {
        std::uint32_t index;
        if (type == GL_BITMAP) {
          const std::size_t bit = l.first_bit + std::size_t(x);
          const unsigned byte = row[bit / 8];
          index = (storage.lsb_first ? byte >> (bit % 8) : byte >> (7 - bit % 8)) & 1u;
        } else {
          index = index_component(type, read_element(row + std::size_t(x) * l.pixel_stride, size, storage.swap_bytes));
        }
        groups.indices[std::size_t(y) * std::size_t(width) + std::size_t(x)] = shift_and_offset(index, mode);
      }
    }
    if (format == GL_STENCIL_INDEX) {
      if (mode.map_stencil) {
        for (std::uint32_t& s : groups.indices)
          s = std::uint32_t(map_entry(maps[map_index(GL_PIXEL_MAP_S_TO_S)], s));
      }
      return groups;
    }
    // In an RGBA drawable colour indices become colours through the I_TO_* maps.
    groups.colors.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t index = groups.indices[i];
      groups.colors[i] = glm::clamp(glm::vec4(map_entry(maps[map_index(GL_PIXEL_MAP_I_TO_R)], index),
                                              map_entry(maps[map_index(GL_PIXEL_MAP_I_TO_G)], index),
                                              map_entry(maps[map_index(GL_PIXEL_MAP_I_TO_B)], index),
                                              map_entry(maps[map_index(GL_PIXEL_MAP_I_TO_A)], index)),
                                    glm::vec4(0), glm::vec4(1));
    }
    groups.indices.clear();
    return groups;
  }

  PackedLayout packed;
  const bool is_packed = packed_layout(type, packed);
  float values[4] = {0, 0, 0, 0};
  if (format == GL_DEPTH_COMPONENT) groups.depths.resize(count);
  else groups.colors.resize(count);
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = base + std::size_t(y) * l.row_stride;
    for (int x = 0; x < width; ++x) {
      const unsigned char* p = row + std::size_t(x) * l.pixel_stride;
      if (is_packed) {
        const std::uint32_t bits = read_element(p, size, storage.swap_bytes);
        for (int k = 0; k < packed.count; ++k) {
          const std::uint32_t max = (1u << packed.bits[k]) - 1u;
          values[k] = float((bits >> packed_shift(packed, k)) & max) / float(max);
        }
      } else {
        for (int k = 0; k < components; ++k)
          values[k] = normalized_component(type, read_element(p + std::size_t(k) * size, size, storage.swap_bytes));
      }
      const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
      if (format == GL_DEPTH_COMPONENT) {
        groups.depths[i] = std::clamp(values[0] * mode.depth_scale + mode.depth_bias, 0.0f, 1.0f);
      } else {
        groups.colors[i] = to_rgba(format, values);
      }
    }
  }
  if (!groups.colors.empty()) transfer_colors(groups.colors, mode, maps);
  return groups;
}

bool query_pixel_state(const Context& ctx, GLenum pname, std::vector<double>& out) {
  const PixelStoreState& s = ctx.client();
  const PixelModeState& m = ctx.attributes().pixel;
  const CurrentState& c = ctx.attributes().current;
  if (pname >= GL_PIXEL_MAP_I_TO_I_SIZE && pname <= GL_PIXEL_MAP_A_TO_A_SIZE) {
    out.push_back(double(ctx.pixel_maps()[pname - GL_PIXEL_MAP_I_TO_I_SIZE].size()));
    return true;
  }
  switch (pname) {
    case GL_PACK_SKIP_PIXELS: out.push_back(s.pack_skip_pixels); return true;
    case GL_PACK_SKIP_ROWS: out.push_back(s.pack_skip_rows); return true;
    case GL_PACK_SWAP_BYTES: out.push_back(s.pack_swap_bytes ? 1 : 0); return true;
    case GL_PACK_LSB_FIRST: out.push_back(s.pack_lsb_first ? 1 : 0); return true;
    case GL_UNPACK_SKIP_PIXELS: out.push_back(s.unpack_skip_pixels); return true;
    case GL_UNPACK_SKIP_ROWS: out.push_back(s.unpack_skip_rows); return true;
    case GL_UNPACK_SWAP_BYTES: out.push_back(s.unpack_swap_bytes ? 1 : 0); return true;
    case GL_UNPACK_LSB_FIRST: out.push_back(s.unpack_lsb_first ? 1 : 0); return true;
    case GL_RED_SCALE: out.push_back(m.scale.r); return true;
    case GL_GREEN_SCALE: out.push_back(m.scale.g); return true;
    case GL_BLUE_SCALE: out.push_back(m.scale.b); return true;
    case GL_ALPHA_SCALE: out.push_back(m.scale.a); return true;
    case GL_RED_BIAS: out.push_back(m.bias.r); return true;
    case GL_GREEN_BIAS: out.push_back(m.bias.g); return true;
    case GL_BLUE_BIAS: out.push_back(m.bias.b); return true;
    case GL_ALPHA_BIAS: out.push_back(m.bias.a); return true;
    case GL_DEPTH_SCALE: out.push_back(m.depth_scale); return true;
    case GL_DEPTH_BIAS: out.push_back(m.depth_bias); return true;
    case GL_INDEX_SHIFT: out.push_back(m.index_shift); return true;
    case GL_INDEX_OFFSET: out.push_back(m.index_offset); return true;
    case GL_MAP_COLOR: out.push_back(m.map_color ? 1 : 0); return true;
    case GL_MAP_STENCIL: out.push_back(m.map_stencil ? 1 : 0); return true;
    case GL_ZOOM_X: out.push_back(m.zoom_x); return true;
    case GL_ZOOM_Y: out.push_back(m.zoom_y); return true;
    case GL_MAX_PIXEL_MAP_TABLE: out.push_back(max_pixel_map_table); return true;
    case GL_CURRENT_RASTER_DISTANCE: out.push_back(c.raster_distance); return true;
    case GL_CURRENT_RASTER_TEXTURE_COORDS:
      for (int i = 0; i < 4; ++i) out.push_back(c.raster_texcoords[std::size_t(ctx.attributes().texture.active)][i]);
      return true;
    case GL_CURRENT_RASTER_INDEX: out.push_back(1); return true;  // GL's initial index; RGBA drawables keep it
    case GL_INDEX_BITS: out.push_back(0); return true;
    case GL_READ_BUFFER: out.push_back(GL_BACK); return true;
    default: return false;
  }
}

// ---------------------------------------------------------------------------
// The Context's pixel rectangles.

void Context::read_pixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                          const PixelStorage& storage, GLvoid* pixels) {
  flush();
  settle_clear();
  if (pixels == nullptr || width == 0 || height == 0) return;
  const ClientLayout l = client_layout(width, format, type, storage);
  auto* base = static_cast<unsigned char*>(pixels) + l.offset;
  // Only pixels inside the framebuffer are written (GL leaves the others undefined).
  const int x0 = std::max(x, 0), x1 = int(std::min<std::int64_t>(std::int64_t(x) + width, framebuffer_.width()));
  const int y0 = std::max(y, 0), y1 = int(std::min<std::int64_t>(std::int64_t(y) + height, framebuffer_.height()));
  if (x0 >= x1 || y0 >= y1) return;
  const PixelModeState& mode = attributes_.pixel;

  if (format == GL_RGBA && type == GL_UNSIGNED_BYTE && !mode.transfers_color()) {  // the bytes as stored
    for (int fy = y0; fy < y1; ++fy)
      std::memcpy(base + std::size_t(fy - y) * l.row_stride + std::size_t(x0 - x) * 4, framebuffer_.color_row(fy) + x0,
                  std::size_t(x1 - x0) * 4);
    return;
  }

  const std::size_t size = element_size(type);
  PackedLayout packed;
  const bool is_packed = packed_layout(type, packed);
  std::vector<glm::vec4> colors(std::size_t(x1 - x0));
  double values[4];
  for (int fy = y0; fy < y1; ++fy) {
    unsigned char* row = base + std::size_t(fy - y) * l.row_stride;
    if (format == GL_DEPTH_COMPONENT) {
      for (int fx = x0; fx < x1; ++fx) {
        const float d = std::clamp(depth_as_stored(framebuffer_.depth_at(fx, fy)) * mode.depth_scale + mode.depth_bias,
                                   0.0f, 1.0f);
        write_element(row + std::size_t(fx - x) * l.pixel_stride, size, storage.swap_bytes, component_bits(type, d));
      }
      continue;
    }
    const bool transfers = mode.transfers_color();
    if (transfers) {
      for (int fx = x0; fx < x1; ++fx)
        colors[std::size_t(fx - x0)] = render::unpack_rgba8(framebuffer_.color_at(fx, fy));
      transfer(std::span(colors), mode, pixel_maps_, read_map);
    }
    for (int fx = x0; fx < x1; ++fx) {
      const std::uint32_t stored = framebuffer_.color_at(fx, fy);
      const glm::dvec4 c = transfers ? glm::dvec4(colors[std::size_t(fx - x0)])
                                     : glm::dvec4(stored & 0xffu, (stored >> 8) & 0xffu, (stored >> 16) & 0xffu,
                                                  stored >> 24) / 255.0;
      const int n = from_rgba(format, c, values);
      unsigned char* p = row + std::size_t(fx - x) * l.pixel_stride;
      if (is_packed) {
        std::uint32_t bits = 0;
        for (int k = 0; k < n; ++k) {
          const std::uint32_t max = (1u << packed.bits[k]) - 1u;
          bits |= std::uint32_t(std::lround(values[k] * double(max))) << packed_shift(packed, k);
        }
        write_element(p, size, storage.swap_bytes, bits);
      } else {
        for (int k = 0; k < n; ++k)
          write_element(p + std::size_t(k) * size, size, storage.swap_bytes, component_bits(type, values[k]));
      }
    }
  }
}

namespace {

// Which source column or row each destination pixel shows under a zoom.
// Mesa's state tracker draws a pixel rectangle as a textured quad from the
// raster position to raster + size * zoom, sampled at the nearest texel, so
// a pixel belongs to it where its centre lies in [min, max) of the quad's
// edges and shows texel floor((centre - origin) / zoom): the same for a
// negative zoom, which mirrors the image about the raster position.
struct ZoomAxis {
  int origin;  // the raster position, rounded
  float zoom;
  int size;  // source pixels
  int first = 0, last = 0;  // destination pixels [first, last) within `limit`

  ZoomAxis(int o, float z, int n, int limit_low, int limit_high) : origin(o), zoom(z), size(n) {
    const double a = double(o), b = double(o) + double(n) * double(z);
    first = std::max(limit_low, int(std::ceil(std::min(a, b) - 0.5)));
    last = std::min(limit_high, int(std::ceil(std::max(a, b) - 0.5)));
  }
  [[nodiscard]] int source(int pixel) const {
    if (zoom == 1.0f) return pixel - origin;
    const float t = (float(pixel) + 0.5f - float(origin)) / zoom;
    return std::clamp(int(lower_on_ties ? std::ceil(t) - 1.0f : std::floor(t)), 0, size - 1);
  }
  bool lower_on_ties = false;  // a centre on a source pixels' boundary shows the lower one
};

int round_half_up(float v) { return int(std::floor(v + 0.5f)); }  // Mesa's IROUND

}  // namespace

glm::vec4 Context::pixel_texcoord() const {
  // GL textures a pixel rectangle at the raster texture coordinates; Mesa's
  // state tracker reads gl_MultiTexCoord0 there (nir_lower_drawpixels), the
  // current texture coordinates as they are now, without the texture matrix.
  // glint follows Mesa on purpose, the picture users compare with.
  return attributes_.current.texcoord[0];
}

void Context::draw_pixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const PixelStorage& storage,
                          const GLvoid* pixels) {
  CurrentState& c = attributes_.current;
  if (!c.raster_valid || width == 0 || height == 0) return;
  flush();
  if (render_mode_ == GL_FEEDBACK) feedback_raster_token(GL_DRAW_PIXEL_TOKEN);
  if (render_mode_ != GL_RENDER) return;  // selection and feedback draw no pixels (glRasterPos made the hit)
  settle_clear();
  damaged_ = true;
  // Pixel rectangles write the resolved picture, sample 0's: glSampleCoverage may leave it out.
  if (pixels == nullptr || (sample_mask() & 1u) == 0) return;
  const PixelModeState& mode = attributes_.pixel;
  const render::DrawState state = draw_state();
  const render::PixelBox box = drawable_box();
  const int origin_x = round_half_up(c.raster_position.x);
  const int origin_y = round_half_up(c.raster_position.y);
  const ZoomAxis across(origin_x, mode.zoom_x, width, box.x0, box.x1);
  const ZoomAxis up(origin_y, mode.zoom_y, height, box.y0, box.y1);
  if (across.first >= across.last || up.first >= up.last) return;

  // The fast path: an RGBA8 image copied row by row into the colour buffer.
  if (format == GL_RGBA && type == GL_UNSIGNED_BYTE && mode.zoom_x == 1.0f && mode.zoom_y == 1.0f &&
      !mode.transfers_color() && render::stores_fragments_unchanged(state)) {
    const ClientLayout l = client_layout(width, format, type, storage);
    const auto* base = static_cast<const unsigned char*>(pixels) + l.offset;
    for (int y = up.first; y < up.last; ++y)
      std::memcpy(framebuffer_.color_row(y) + across.first,
                  base + std::size_t(up.source(y)) * l.row_stride + std::size_t(across.source(across.first)) * 4,
                  std::size_t(across.last - across.first) * 4);
    return;
  }

  if (format == GL_STENCIL_INDEX) {
    diagnostic("glDrawPixels(GL_STENCIL_INDEX): the drawable has no stencil buffer; nothing is drawn");
    return;
  }
  const PixelGroups groups = unpack_groups(width, height, format, type, storage, pixels, mode, pixel_maps_);
  const glm::vec4 texcoord = pixel_texcoord();
  const glm::vec4 raster_color = glm::clamp(c.raster_color, glm::vec4(0), glm::vec4(1));
  const auto span = std::size_t(across.last - across.first);
  std::vector<glm::vec4> colors(span, raster_color);
  std::vector<float> depths;
  if (format == GL_DEPTH_COMPONENT) depths.resize(span);
  for (int y = up.first; y < up.last; ++y) {
    const std::size_t row = std::size_t(up.source(y)) * std::size_t(width);
    for (int x = across.first; x < across.last; ++x) {
      const std::size_t i = row + std::size_t(across.source(x));
      if (format == GL_DEPTH_COMPONENT) {
        depths[std::size_t(x - across.first)] = groups.depths[i];
      } else {
        colors[std::size_t(x - across.first)] = groups.colors[i];
      }
    }
    render::write_fragments(framebuffer_, state, {across.first, y, colors, depths, c.raster_position.z, {}, texcoord, c.raster_distance});
  }
}

void Context::copy_pixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  CurrentState& c = attributes_.current;
  if (!c.raster_valid || width == 0 || height == 0) return;
  flush();
  if (render_mode_ == GL_FEEDBACK) feedback_raster_token(GL_COPY_PIXEL_TOKEN);
  if (render_mode_ != GL_RENDER) return;
  settle_clear();
  damaged_ = true;
  if (type == GL_STENCIL) {
    diagnostic("glCopyPixels(GL_STENCIL): the drawable has no stencil buffer; nothing is copied");
    return;
  }
  if ((sample_mask() & 1u) == 0) return;  // as glDrawPixels
  // Source pixels outside the framebuffer are not copied: the rectangle is
  // cut to the framebuffer and the destination moves with its corner.
  const int sx0 = std::max(x, 0), sy0 = std::max(y, 0);
  const int sx1 = int(std::min<std::int64_t>(std::int64_t(x) + width, framebuffer_.width()));
  const int sy1 = int(std::min<std::int64_t>(std::int64_t(y) + height, framebuffer_.height()));
  if (sx0 >= sx1 || sy0 >= sy1) return;
  const int w = sx1 - sx0, h = sy1 - sy0;
  const PixelModeState& mode = attributes_.pixel;
  // The whole source is read before anything is written, so the rectangles may overlap.
  std::vector<glm::vec4> colors;
  std::vector<float> depths;
  for (int sy = sy0; sy < sy1; ++sy) {
    for (int sx = sx0; sx < sx1; ++sx) {
      if (type == GL_DEPTH) {
        depths.push_back(std::clamp(
            depth_as_stored(framebuffer_.depth_at(sx, sy)) * mode.depth_scale + mode.depth_bias, 0.0f, 1.0f));
      } else {
        colors.push_back(render::unpack_rgba8(framebuffer_.color_at(sx, sy)));
      }
    }
  }
  if (type == GL_COLOR) transfer_colors(colors, mode, pixel_maps_);
  const render::DrawState state = draw_state();
  const render::PixelBox box = drawable_box();
  const float origin_x = c.raster_position.x + float(sx0 - x) * mode.zoom_x;
  const float origin_y = c.raster_position.y + float(sy0 - y) * mode.zoom_y;
  const ZoomAxis across(round_half_up(origin_x), mode.zoom_x, w, box.x0, box.x1);
  ZoomAxis up(round_half_up(origin_y), mode.zoom_y, h, box.y0, box.y1);
  // The state tracker copies the source rows as the window system stores
  // them, top down, so a pixel centre exactly between two source rows takes
  // the lower one (glDrawPixels' client image, bottom up, takes the upper).
  up.lower_on_ties = true;
  if (across.first >= across.last || up.first >= up.last) return;
  const glm::vec4 texcoord = pixel_texcoord();
  const auto span = std::size_t(across.last - across.first);
  std::vector<glm::vec4> row_colors(span, glm::clamp(c.raster_color, glm::vec4(0), glm::vec4(1)));
  std::vector<float> row_depths(type == GL_DEPTH ? span : 0);
  for (int dy = up.first; dy < up.last; ++dy) {
    const std::size_t row = std::size_t(up.source(dy)) * std::size_t(w);
    for (int dx = across.first; dx < across.last; ++dx) {
      const std::size_t i = row + std::size_t(across.source(dx));
      if (type == GL_DEPTH) {
        row_depths[std::size_t(dx - across.first)] = depths[i];
      } else {
        row_colors[std::size_t(dx - across.first)] = colors[i];
      }
    }
    render::write_fragments(framebuffer_, state,
                            {across.first, dy, row_colors, row_depths, c.raster_position.z, {}, texcoord,
                             c.raster_distance});
  }
}

void Context::bitmap(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove,
                     const PixelStorage& storage, const GLubyte* bits) {
  CurrentState& c = attributes_.current;
  if (!c.raster_valid) return;
  flush();
  settle_clear();
  if (render_mode_ == GL_FEEDBACK) feedback_raster_token(GL_BITMAP_TOKEN);
  // Selection and feedback make no pixels, nor a sample mask without sample 0 (as glDrawPixels).
  if (bits != nullptr && render_mode_ == GL_RENDER && width > 0 && height > 0 && (sample_mask() & 1u) != 0) {
    // Mesa floors the raster position after adding 1e-4 ("to satisfy
    // conformance tests", drawpix.c): a bitmap at an exact pixel centre
    // minus 1/2, as glutBitmapCharacter's text often is, starts on that pixel.
    constexpr float epsilon = 1e-4f;
    const int x0 = int(std::floor(c.raster_position.x + epsilon - xorig));
    const int y0 = int(std::floor(c.raster_position.y + epsilon - yorig));
    const ClientLayout l = client_layout(width, GL_COLOR_INDEX, GL_BITMAP, storage);
    const render::DrawState state = draw_state();
    const std::vector<glm::vec4> colors(std::size_t(width), glm::clamp(c.raster_color, glm::vec4(0), glm::vec4(1)));
    std::vector<std::uint8_t> coverage(static_cast<std::size_t>(width));
    for (int j = 0; j < height; ++j) {
      const GLubyte* row = bits + l.offset + std::size_t(j) * l.row_stride;
      for (int i = 0; i < width; ++i) {
        const std::size_t bit = l.first_bit + std::size_t(i);
        const unsigned byte = row[bit / 8];
        coverage[std::size_t(i)] = std::uint8_t((storage.lsb_first ? byte >> (bit % 8) : byte >> (7 - bit % 8)) & 1u);
      }
      render::write_fragments(
          framebuffer_, state,
          {x0, y0 + j, colors, {}, c.raster_position.z, coverage, c.raster_texcoords[0], c.raster_distance});
    }
    damaged_ = true;
  }
  c.raster_position.x += xmove;
  c.raster_position.y += ymove;
}

}  // namespace glint::gl

using namespace glint;
using namespace glint::gl;

namespace {

// A copy of the client's image for a display list: the bytes the image
// occupies under the unpack state now, replayed under the same state.
struct CopiedImage {
  std::shared_ptr<const std::vector<unsigned char>> bytes;
  PixelStorage storage;
};

CopiedImage copy_client_image(const Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type,
                              const void* pixels) {
  const PixelStorage storage = ctx.client().unpack();
  auto bytes = std::make_shared<std::vector<unsigned char>>();
  if (pixels != nullptr) {
    const auto* p = static_cast<const unsigned char*>(pixels);
    bytes->assign(p, p + client_image_bytes(width, height, format, type, storage));
  }
  return {std::move(bytes), storage};
}

const void* image_data(const CopiedImage& image) { return image.bytes->empty() ? nullptr : image.bytes->data(); }

void pixel_transfer(GLenum pname, float param) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, pixel_transfer(pname, param));
  GLINT_OUTSIDE_BEGIN(ctx);
  PixelModeState& m = ctx->attributes().pixel;
  switch (pname) {
    case GL_MAP_COLOR: m.map_color = param != 0; return;
    case GL_MAP_STENCIL: m.map_stencil = param != 0; return;
    case GL_INDEX_SHIFT: m.index_shift = GLint(param); return;
    case GL_INDEX_OFFSET: m.index_offset = GLint(param); return;
    case GL_RED_SCALE: m.scale.r = param; return;
    case GL_GREEN_SCALE: m.scale.g = param; return;
    case GL_BLUE_SCALE: m.scale.b = param; return;
    case GL_ALPHA_SCALE: m.scale.a = param; return;
    case GL_RED_BIAS: m.bias.r = param; return;
    case GL_GREEN_BIAS: m.bias.g = param; return;
    case GL_BLUE_BIAS: m.bias.b = param; return;
    case GL_ALPHA_BIAS: m.bias.a = param; return;
    case GL_DEPTH_SCALE: m.depth_scale = param; return;
    case GL_DEPTH_BIAS: m.depth_bias = param; return;
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}

// glPixelMap with its values as floats (Mesa's store_pixelmap): colour maps
// clamped to [0, 1], S_TO_S rounded to integers, I_TO_I kept as given.
void pixel_map(GLenum map, GLsizei size, std::vector<float> values) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, pixel_map(map, size, values));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (!is_pixel_map(map)) return ctx->set_error(GL_INVALID_ENUM);
  if (size < 1 || size > max_pixel_map_table) return ctx->set_error(GL_INVALID_VALUE);
  if (map <= GL_PIXEL_MAP_I_TO_A && !std::has_single_bit(unsigned(size))) return ctx->set_error(GL_INVALID_VALUE);
  for (float& v : values) {
    if (map == GL_PIXEL_MAP_S_TO_S) v = std::floor(v + 0.5f);
    else if (map != GL_PIXEL_MAP_I_TO_I) v = std::clamp(v, 0.0f, 1.0f);
  }
  ctx->pixel_maps()[std::size_t(map_index(map))] = std::move(values);
}

// Converts a map's stored values for glGetPixelMap: `index` for I_TO_I and
// S_TO_S, `color` for the colour maps.
template <class T, class Index, class Color>
void get_pixel_map(GLenum map, T* values, Index index, Color color) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (!is_pixel_map(map)) return ctx->set_error(GL_INVALID_ENUM);
  if (values == nullptr) return;
  const std::vector<float>& m = ctx->pixel_maps()[std::size_t(map_index(map))];
  const bool is_index = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
  for (std::size_t i = 0; i < m.size(); ++i) values[i] = is_index ? index(m[i]) : color(m[i]);
}

// glPixelMap{fv,uiv,usv}: the values as floats, integers normalised for
// the colour maps (Mesa's UINT_TO_FLOAT, USHORT_TO_FLOAT), read only once
// the size is known to be valid.
template <class T>
void pixel_map_from(GLenum map, GLsizei size, const T* values) {
  GLINT_CONTEXT(ctx);
  if (size < 1 || size > max_pixel_map_table) return ctx->set_error(GL_INVALID_VALUE);
  if (values == nullptr) return;
  const bool is_index = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
  std::vector<float> out;
  for (GLsizei i = 0; i < size; ++i) {
    const double v = double(values[i]);
    out.push_back(is_index || std::is_floating_point_v<T> ? float(v)
                                                           : float(v / double(std::numeric_limits<T>::max())));
  }
  pixel_map(map, size, std::move(out));
}

}  // namespace

extern "C" {

void glPixelStorei(GLenum pname, GLint param) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  ClientState& c = ctx->client();
  switch (pname) {
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT:
      if (param != 1 && param != 2 && param != 4 && param != 8) return ctx->set_error(GL_INVALID_VALUE);
      (pname == GL_PACK_ALIGNMENT ? c.pack_alignment : c.unpack_alignment) = param;
      return;
    case GL_PACK_SWAP_BYTES: c.pack_swap_bytes = param != 0; return;
    case GL_PACK_LSB_FIRST: c.pack_lsb_first = param != 0; return;
    case GL_UNPACK_SWAP_BYTES: c.unpack_swap_bytes = param != 0; return;
    case GL_UNPACK_LSB_FIRST: c.unpack_lsb_first = param != 0; return;
    default: break;
  }
  GLint* value = nullptr;
  switch (pname) {
    case GL_PACK_ROW_LENGTH: value = &c.pack_row_length; break;
    case GL_UNPACK_ROW_LENGTH: value = &c.unpack_row_length; break;
    case GL_PACK_SKIP_PIXELS: value = &c.pack_skip_pixels; break;
    case GL_PACK_SKIP_ROWS: value = &c.pack_skip_rows; break;
    case GL_UNPACK_SKIP_PIXELS: value = &c.unpack_skip_pixels; break;
    case GL_UNPACK_SKIP_ROWS: value = &c.unpack_skip_rows; break;
    default: return ctx->set_error(GL_INVALID_ENUM);
  }
  if (param < 0) return ctx->set_error(GL_INVALID_VALUE);
  *value = param;
}
void glPixelStoref(GLenum pname, GLfloat param) {
  // Booleans are true for any nonzero value; the integers round (as Mesa's IROUND).
  const bool boolean = pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST || pname == GL_UNPACK_SWAP_BYTES ||
                       pname == GL_UNPACK_LSB_FIRST;
  glPixelStorei(pname, boolean ? (param != 0 ? 1 : 0) : GLint(std::floor(param + 0.5f)));
}

void glPixelTransferf(GLenum pname, GLfloat param) { pixel_transfer(pname, param); }
void glPixelTransferi(GLenum pname, GLint param) { pixel_transfer(pname, float(param)); }

void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPixelZoom(xfactor, yfactor));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->attributes().pixel.zoom_x = xfactor;
  ctx->attributes().pixel.zoom_y = yfactor;
}

void glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) { pixel_map_from(map, mapsize, values); }
void glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) { pixel_map_from(map, mapsize, values); }
void glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) { pixel_map_from(map, mapsize, values); }

void glGetPixelMapfv(GLenum map, GLfloat* values) {
  get_pixel_map(map, values, [](float v) { return v; }, [](float v) { return v; });
}
void glGetPixelMapuiv(GLenum map, GLuint* values) {
  get_pixel_map(
      map, values, [](float v) { return v > 0 ? GLuint(v) : 0u; },
      [](float v) { return GLuint(std::llround(double(v) * 4294967295.0)); });
}
void glGetPixelMapusv(GLenum map, GLushort* values) {
  get_pixel_map(
      map, values, [](float v) { return GLushort(std::clamp(v, 0.0f, 65535.0f)); },
      [](float v) { return GLushort(std::lround(double(v) * 65535.0)); });
}

void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (width < 0 || height < 0) return ctx->set_error(GL_INVALID_VALUE);
  if (const GLenum error = check_pixel_format(format, type, true); error != GL_NO_ERROR) return ctx->set_error(error);
  if (format == GL_STENCIL_INDEX) return ctx->set_error(GL_INVALID_OPERATION);  // no stencil buffer
  ctx->read_pixels(x, y, width, height, format, type, ctx->client().pack(), pixels);
}

void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  GLINT_CONTEXT(ctx);
  if (width < 0 || height < 0) return ctx->set_error(GL_INVALID_VALUE);
  if (const GLenum error = check_pixel_format(format, type, false); error != GL_NO_ERROR)
    return ctx->set_error(error);
  if (ctx->recording()) {
    // GL unpacks the image when the list is compiled; the list keeps its own copy.
    const CopiedImage image = copy_client_image(*ctx, width, height, format, type, pixels);
    ctx->record([=] {
      if (Context* c = current()) c->draw_pixels(width, height, format, type, image.storage, image_data(image));
    });
    if (!ctx->executing()) return;
  }
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->draw_pixels(width, height, format, type, ctx->client().unpack(), pixels);
}

void glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glCopyPixels(x, y, width, height, type));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (width < 0 || height < 0) return ctx->set_error(GL_INVALID_VALUE);
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL) return ctx->set_error(GL_INVALID_ENUM);
  ctx->copy_pixels(x, y, width, height, type);
}

void glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
              const GLubyte* bitmap) {
  GLINT_CONTEXT(ctx);
  if (width < 0 || height < 0) return ctx->set_error(GL_INVALID_VALUE);
  if (ctx->recording()) {
    const CopiedImage image = copy_client_image(*ctx, width, height, GL_COLOR_INDEX, GL_BITMAP, bitmap);
    ctx->record([=] {
      if (Context* c = current())
        c->bitmap(width, height, xorig, yorig, xmove, ymove, image.storage,
                  static_cast<const GLubyte*>(image_data(image)));
    });
    if (!ctx->executing()) return;
  }
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->bitmap(width, height, xorig, yorig, xmove, ymove, ctx->client().unpack(), bitmap);
}

}  // extern "C"
