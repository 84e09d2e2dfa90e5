// Line and polygon stipple: glLineStipple, glPolygonStipple and
// glGetPolygonStipple. The render layer applies them (DrawState's
// line_stipple and polygon_stipple) where GL_LINE_STIPPLE and
// GL_POLYGON_STIPPLE are enabled.
#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "entry.h"

namespace glint::gl {
namespace {

// Bytes from one row of a 32 x 32 bitmap to the next, as the pixel store's
// row length (in pixels, here bits) and alignment say.
std::size_t stipple_row_stride(GLint row_length, GLint alignment) {
  const std::size_t bits = row_length > 0 ? std::size_t(row_length) : 32;
  const std::size_t bytes = (bits + 7) / 8;
  const std::size_t a = std::size_t(alignment);
  return (bytes + a - 1) / a * a;
}

void set_polygon_stipple(const PolygonStipple& rows) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, set_polygon_stipple(rows));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  ctx->attributes().polygon_stipple = rows;
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

extern "C" {

void glLineStipple(GLint factor, GLushort pattern) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glLineStipple(factor, pattern));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  LineState& line = ctx->attributes().line;
  line.stipple_factor = std::clamp(factor, 1, 256);  // GL clamps the repeat count
  line.stipple_pattern = pattern;
}

// The mask is unpacked when the call is made (also inside glNewList), with
// the unpack alignment and row length then in force, most significant bit first.
void glPolygonStipple(const GLubyte* mask) {
  GLINT_CONTEXT(ctx);
  if (mask == nullptr) return;
  const ClientState& c = ctx->client();
  const std::size_t stride = stipple_row_stride(c.unpack_row_length, c.unpack_alignment);
  PolygonStipple rows{};
  for (std::size_t y = 0; y < 32; ++y) {
    const GLubyte* row = mask + y * stride;
    rows[y] = std::uint32_t(row[0]) << 24 | std::uint32_t(row[1]) << 16 | std::uint32_t(row[2]) << 8 | row[3];
  }
  set_polygon_stipple(rows);
}

void glGetPolygonStipple(GLubyte* mask) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (mask == nullptr) return;
  const ClientState& c = ctx->client();
  const std::size_t stride = stipple_row_stride(c.pack_row_length, c.pack_alignment);
  const PolygonStipple& rows = ctx->attributes().polygon_stipple;
  for (std::size_t y = 0; y < 32; ++y) {
    GLubyte* row = mask + y * stride;
    for (int k = 0; k < 4; ++k) row[k] = GLubyte(rows[y] >> (24 - 8 * k));
  }
}

}  // extern "C"
