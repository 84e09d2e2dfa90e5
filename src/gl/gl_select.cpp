// Selection (picking): glRenderMode(GL_SELECT), glSelectBuffer and the name
// stack. In selection mode primitives are transformed and clipped but not
// rasterized; every primitive with a part inside the view volume makes a
// hit, and the window depths of that part's vertices (after clipping) widen
// the hit's depth range. A hit record (the number of names, the minimum and
// maximum depth scaled to 0 .. 2^32 - 1 as Mesa scales them, the names from the bottom of the
// stack) is written when the name stack changes or selection ends.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "entry.h"

namespace glint::gl {
namespace {

using geometry::Primitive;

// A convex polygon in clip space, at most 3 + 6 + max_clip_planes vertices after clipping a triangle.
struct ClipPolygon {
  std::array<glm::vec4, 3 + 6 + max_clip_planes> vertices;
  int count = 0;
};

// Sutherland-Hodgman against -w <= x, y, z <= w and the enabled user clip
// planes (`user`, in clip space); `closed` false for a segment.
void clip(ClipPolygon& polygon, bool closed, std::span<const glm::vec4> user) {
  for (int plane = 0; plane < 6 + int(user.size()); ++plane) {
    const auto distance = [&](const glm::vec4& v) {
      if (plane >= 6) return glm::dot(user[std::size_t(plane - 6)], v);
      const int axis = plane / 2;
      return v.w + (plane % 2 == 0 ? v[axis] : -v[axis]);
    };
    ClipPolygon out;
    const int edges = closed ? polygon.count : polygon.count - 1;
    if (!closed && polygon.count == 1) {
      if (distance(polygon.vertices[0]) >= 0) out = polygon;
      polygon = out;
      continue;
    }
    for (int i = 0; i < edges; ++i) {
      const glm::vec4& a = polygon.vertices[i];
      const glm::vec4& b = polygon.vertices[(i + 1) % polygon.count];
      const float da = distance(a), db = distance(b);
      if (da >= 0 && (closed || i == 0)) out.vertices[out.count++] = a;
      if ((da >= 0) != (db >= 0)) out.vertices[out.count++] = a + (b - a) * (da / (da - db));
      if (!closed && db >= 0) out.vertices[out.count++] = b;
    }
    polygon = out;
    if (polygon.count == 0) return;
  }
}

// Whether a filled triangle, clipped, faces the culled way (window-space area, as GL culls).
bool culled(const render::DrawState& state, const ClipPolygon& polygon) {
  if (!state.cull || polygon.count < 3) return false;
  if (state.cull_face == render::Face::front_and_back) return true;
  double area = 0;
  for (int i = 0; i < polygon.count; ++i) {
    const glm::vec4& a = polygon.vertices[i];
    const glm::vec4& b = polygon.vertices[(i + 1) % polygon.count];
    area += double(a.x / a.w) * double(b.y / b.w) - double(b.x / b.w) * double(a.y / a.w);
  }
  const bool ccw = area > 0;
  const bool front = ccw == (state.front_face == render::Winding::ccw);
  return front == (state.cull_face == render::Face::front);
}

}  // namespace

void Context::select_primitives(const render::DrawState& state, const geometry::Mesh& mesh) {
  const glm::mat4 to_clip = state.projection * state.modelview;
  const auto clip_position = [&](std::uint32_t index) { return to_clip * glm::vec4(mesh.positions[index], 1.0f); };
  SelectionState& s = selection_;
  // User clip planes in clip space, as the renderer clips them.
  std::vector<glm::vec4> user_planes;
  if (!state.clip_planes.empty()) {
    const glm::mat4 inverse_projection = glm::inverse(state.projection);
    for (const glm::vec4& plane : state.clip_planes) user_planes.push_back(plane * inverse_projection);
  }
  const auto test = [&](std::initializer_list<std::uint32_t> corners, bool filled) {
    ClipPolygon polygon;
    for (const std::uint32_t c : corners) polygon.vertices[polygon.count++] = clip_position(c);
    clip(polygon, filled, user_planes);
    if (polygon.count == 0 || (filled && culled(state, polygon))) return;
    // Window depths in single precision, as Mesa's viewport mapping gives them.
    const float depth_scale = (state.depth_far - state.depth_near) / 2;
    const float depth_offset = (state.depth_far + state.depth_near) / 2;
    for (int i = 0; i < polygon.count; ++i) {
      const glm::vec4& v = polygon.vertices[i];
      s.note_hit(double(v.z / v.w * depth_scale + depth_offset));
    }
  };
  for (const geometry::PrimitiveRange& range : mesh.ranges) {
    const std::uint32_t* v = mesh.indices.data() + range.first;
    const std::uint32_t n = range.count;
    switch (range.type) {
      case Primitive::points:
        for (std::uint32_t i = 0; i < n; ++i) test({v[i]}, false);
        break;
      case Primitive::lines:
        for (std::uint32_t i = 0; i + 1 < n; i += 2) test({v[i], v[i + 1]}, false);
        break;
      case Primitive::line_strip:
      case Primitive::line_loop:
        for (std::uint32_t i = 0; i + 1 < n; ++i) test({v[i], v[i + 1]}, false);
        if (range.type == Primitive::line_loop && n > 2) test({v[n - 1], v[0]}, false);
        break;
      case Primitive::triangles:
        for (std::uint32_t i = 0; i + 2 < n; i += 3) test({v[i], v[i + 1], v[i + 2]}, true);
        break;
      case Primitive::triangle_strip:
        for (std::uint32_t i = 0; i + 2 < n; ++i) {
          if (i % 2 == 0)
            test({v[i], v[i + 1], v[i + 2]}, true);
          else
            test({v[i + 1], v[i], v[i + 2]}, true);
        }
        break;
      case Primitive::triangle_fan:
      case Primitive::polygon:
        for (std::uint32_t i = 1; i + 1 < n; ++i) test({v[0], v[i], v[i + 1]}, true);
        break;
      case Primitive::quads:
        for (std::uint32_t i = 0; i + 3 < n; i += 4) {
          test({v[i], v[i + 1], v[i + 2]}, true);
          test({v[i], v[i + 2], v[i + 3]}, true);
        }
        break;
      case Primitive::quad_strip:
        for (std::uint32_t i = 0; i + 3 < n; i += 2) {
          test({v[i], v[i + 1], v[i + 3]}, true);
          test({v[i], v[i + 3], v[i + 2]}, true);
        }
        break;
    }
  }
}

void Context::write_hit_record() {
  SelectionState& s = selection_;
  if (!s.hit) return;
  // Mesa scales in single precision, (GLuint)((float)0xffffffff * z): the
  // float is 2^32, so a hit at depth 1 (on the far plane) wraps to 0.
  const auto scaled = [](double z) {
    return GLuint(std::uint64_t(std::int64_t(float(4294967295.0) * float(z))) & 0xffffffffu);
  };
  const std::array<GLuint, 3> head = {GLuint(s.names.size()), scaled(s.min_z), scaled(s.max_z)};
  const auto put = [&](GLuint value) {
    if (s.written < s.size) {
      s.buffer[s.written++] = value;
    } else {
      s.overflow = true;
    }
  };
  for (const GLuint value : head) put(value);
  for (const GLuint name : s.names) put(name);
  ++s.hits;
  s.hit = false;
  s.min_z = 1;
  s.max_z = 0;
}

}  // namespace glint::gl

using namespace glint::gl;

extern "C" {

void glSelectBuffer(GLsizei size, GLuint* buffer) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (size < 0) return ctx->set_error(GL_INVALID_VALUE);
  if (ctx->render_mode() == GL_SELECT) return ctx->set_error(GL_INVALID_OPERATION);
  ctx->selection().buffer = buffer;
  ctx->selection().size = size;
}

GLint glRenderMode(GLenum mode) {
  GLINT_CONTEXT_OR(ctx, 0);
  if (ctx->refuse_inside_begin()) return 0;
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    ctx->set_error(GL_INVALID_ENUM);
    return 0;
  }
  if (mode == GL_FEEDBACK) {  // glFeedbackBuffer is not implemented, so no buffer was given
    ctx->set_error(GL_INVALID_OPERATION);
    return 0;
  }
  if (mode == GL_SELECT && ctx->selection().buffer == nullptr) {
    ctx->set_error(GL_INVALID_OPERATION);
    return 0;
  }
  ctx->flush();
  GLint result = 0;
  SelectionState& s = ctx->selection();
  if (ctx->render_mode() == GL_SELECT) {
    ctx->write_hit_record();
    result = s.overflow ? -1 : s.hits;
  }
  s.written = 0;
  s.hits = 0;
  s.overflow = false;
  s.hit = false;
  s.min_z = 1;
  s.max_z = 0;
  s.names.clear();
  ctx->set_render_mode(mode);
  return result;
}

// The name stack is used only in selection mode; elsewhere its calls do nothing.
void glInitNames(void) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glInitNames());
  GLINT_OUTSIDE_BEGIN(ctx);
  if (ctx->render_mode() != GL_SELECT) return;
  ctx->flush();
  ctx->write_hit_record();
  ctx->selection().names.clear();
}

void glLoadName(GLuint name) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glLoadName(name));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (ctx->render_mode() != GL_SELECT) return;
  if (ctx->selection().names.empty()) return ctx->set_error(GL_INVALID_OPERATION);
  ctx->flush();
  ctx->write_hit_record();
  ctx->selection().names.back() = name;
}

void glPushName(GLuint name) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPushName(name));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (ctx->render_mode() != GL_SELECT) return;
  if (ctx->selection().names.size() >= std::size_t(name_stack_depth)) return ctx->set_error(GL_STACK_OVERFLOW);
  ctx->flush();
  ctx->write_hit_record();
  ctx->selection().names.push_back(name);
}

void glPopName(void) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPopName());
  GLINT_OUTSIDE_BEGIN(ctx);
  if (ctx->render_mode() != GL_SELECT) return;
  if (ctx->selection().names.empty()) return ctx->set_error(GL_STACK_UNDERFLOW);
  ctx->flush();
  ctx->write_hit_record();
  ctx->selection().names.pop_back();
}

}  // extern "C"
