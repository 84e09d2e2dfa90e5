// Selection (picking) and feedback: glRenderMode(GL_SELECT), glSelectBuffer
// and the name stack; glRenderMode(GL_FEEDBACK), glFeedbackBuffer and
// glPassThrough. In both modes primitives are transformed and clipped but
// not rasterized.
//
// Selection: every primitive with a part inside the view volume makes a
// hit, and the window depths of that part's vertices (after clipping) widen
// the hit's depth range. A hit record (the number of names, the minimum and
// maximum depth scaled to 0 .. 2^32 - 1 as Mesa scales them, the names from the bottom of the
// stack) is written when the name stack changes or selection ends.
//
// Feedback, as Mesa's draw module gives it: every primitive is decomposed
// into points, lines and triangles (quads and polygons into triangles, in
// Mesa's vertex order), clipped, and written as a token and its vertices in
// window coordinates (x, y, depth, clip w), with the lit colour and the
// transformed texture coordinates as the buffer's type asks; a clipped
// triangle becomes a fan of triangles, each a GL_POLYGON_TOKEN of 3.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include <glint/render/lighting.h>
#include <glint/render/pipeline.h>

#include "entry.h"

namespace glint::gl {
namespace {

using geometry::Primitive;

// What clipping carries for a vertex: its clip-space position, and for
// feedback its colour, texture coordinates and whether the polygon's edge
// from it to the next vertex is a boundary edge (drawn in GL_LINE mode).
struct ClipVertex {
  glm::vec4 position;
  glm::vec4 color{0};
  glm::vec4 texcoord{0};
  bool edge = true;
};

ClipVertex mix(const ClipVertex& a, const ClipVertex& b, float t) {
  return {a.position + (b.position - a.position) * t, a.color + (b.color - a.color) * t,
          a.texcoord + (b.texcoord - a.texcoord) * t};
}

// A convex polygon in clip space, at most 3 + 6 + max_clip_planes vertices after clipping a triangle.
struct ClipPolygon {
  std::array<ClipVertex, 3 + 6 + max_clip_planes> vertices;
  int count = 0;
};

// Sutherland-Hodgman against -w <= x, y, z <= w and the enabled user clip
// planes (`user`, in clip space); `closed` false for a segment.
void clip(ClipPolygon& polygon, bool closed, std::span<const glm::vec4> user) {
  for (int plane = 0; plane < 6 + int(user.size()); ++plane) {
    const auto distance = [&](const ClipVertex& vertex) {
      const glm::vec4& v = vertex.position;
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
      const ClipVertex& a = polygon.vertices[i];
      const ClipVertex& b = polygon.vertices[(i + 1) % polygon.count];
      const float da = distance(a), db = distance(b);
      if (da >= 0 && (closed || i == 0)) out.vertices[out.count++] = a;
      if ((da >= 0) != (db >= 0)) {
        // Entering, the new vertex starts the rest of edge a-b; leaving, an edge along the clip plane.
        ClipVertex cut = mix(a, b, da / (da - db));
        cut.edge = da < 0 && a.edge;
        out.vertices[out.count++] = cut;
      }
      if (!closed && db >= 0) out.vertices[out.count++] = b;
    }
    polygon = out;
    if (polygon.count == 0) return;
  }
}

// The enabled user clip planes in clip space, as the renderer clips them.
std::vector<glm::vec4> clip_space_planes(const render::DrawState& state) {
  std::vector<glm::vec4> planes;
  if (state.clip_planes.empty()) return planes;
  const glm::mat4 inverse_projection = glm::inverse(state.projection);
  for (const glm::vec4& plane : state.clip_planes) planes.push_back(plane * inverse_projection);
  return planes;
}

// Whether a clipped polygon shows its back (its window-space area, as GL decides).
bool shows_back(const render::DrawState& state, const ClipPolygon& polygon) {
  double area = 0;
  for (int i = 0; i < polygon.count; ++i) {
    const glm::vec4& a = polygon.vertices[i].position;
    const glm::vec4& b = polygon.vertices[(i + 1) % polygon.count].position;
    area += double(a.x / a.w) * double(b.y / b.w) - double(b.x / b.w) * double(a.y / a.w);
  }
  const bool ccw = area > 0;
  return ccw != (state.front_face == render::Winding::ccw);
}

// Whether a filled triangle, clipped, faces the culled way.
bool culled(const render::DrawState& state, const ClipPolygon& polygon) {
  if (!state.cull || polygon.count < 3) return false;
  if (state.cull_face == render::Face::front_and_back) return true;
  return shows_back(state, polygon) == (state.cull_face == render::Face::back);
}

}  // namespace

void Context::select_primitives(const render::DrawState& state, const geometry::Mesh& mesh) {
  const glm::mat4 to_clip = state.projection * state.modelview;
  const auto clip_position = [&](std::uint32_t index) { return to_clip * glm::vec4(mesh.positions[index], 1.0f); };
  SelectionState& s = selection_;
  const std::vector<glm::vec4> user_planes = clip_space_planes(state);
  const auto test = [&](std::initializer_list<std::uint32_t> corners, bool filled) {
    ClipPolygon polygon;
    for (const std::uint32_t c : corners) polygon.vertices[polygon.count++].position = clip_position(c);
    clip(polygon, filled, user_planes);
    if (polygon.count == 0 || (filled && culled(state, polygon))) return;
    // Window depths in single precision, as Mesa's viewport mapping gives them.
    const float depth_scale = (state.depth_far - state.depth_near) / 2;
    const float depth_offset = (state.depth_far + state.depth_near) / 2;
    for (int i = 0; i < polygon.count; ++i) {
      const glm::vec4& v = polygon.vertices[i].position;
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

namespace {

// Values per vertex of each feedback type: window x and y, then depth, clip w, colour, texture coordinates.
struct FeedbackLayout {
  bool depth, w, color, texcoord;
};

FeedbackLayout feedback_layout(GLenum type) {
  switch (type) {
    case GL_2D: return {false, false, false, false};
    case GL_3D: return {true, false, false, false};
    case GL_3D_COLOR: return {true, false, true, false};
    case GL_3D_COLOR_TEXTURE: return {true, false, true, true};
    default: return {true, true, true, true};  // GL_4D_COLOR_TEXTURE
  }
}

}  // namespace

void Context::feedback_primitives(const render::DrawState& state, const geometry::Mesh& mesh) {
  FeedbackState& f = feedback_;
  const FeedbackLayout layout = feedback_layout(f.type);
  const glm::mat4 to_clip = state.projection * state.modelview;
  const glm::mat3 to_eye_normal = render::normal_matrix(state.modelview);
  const render::Viewport& view = state.viewport;
  const std::vector<glm::vec4> user_planes = clip_space_planes(state);
  const auto vertex = [&](std::uint32_t index) {
    const glm::vec4 object(mesh.positions[index], 1.0f);
    ClipVertex v;
    v.position = to_clip * object;
    v.color = mesh.colors.empty() ? state.current_color : mesh.colors[index];
    if (state.lighting.enabled) {
      // A vertex's own material where glMaterial came between glBegin and glEnd.
      render::Material material =
          pending_material_of_.empty() ? state.front_material : pending_materials_[pending_material_of_[index]].front;
      if (state.color_material)
        render::apply_color_material(state.color_material_face, state.color_material_mode, false, v.color, material);
      const glm::vec3 normal = mesh.normals.empty() ? state.current_normal : mesh.normals[index];
      const glm::vec3 eye_normal = glm::normalize(to_eye_normal * normal);
      const glm::vec3 eye(state.modelview * object);
      // Mesa's feedback stage reports the primary colour: with GL_SEPARATE_SPECULAR_COLOR, without the specular terms.
      v.color = state.lighting.model.separate_specular
                    ? render::illuminate_separate(state.lighting, material, eye, eye_normal).primary
                    : render::illuminate(state.lighting, material, eye, eye_normal);
    }
    const glm::vec2 st = mesh.texcoords.empty() ? glm::vec2(0) : mesh.texcoords[index];
    // Mesa applies the texture matrix only while a texture is enabled (its fixed-function vertex program's key).
    v.texcoord = glm::vec4(st, 0, 1);
    if (state.texture_units[0].texture != nullptr) v.texcoord = state.texture_units[0].matrix * v.texcoord;
    return v;
  };
  const auto put_vertex = [&](const ClipVertex& v) {
    const glm::vec4& c = v.position;
    f.put(float(view.x) + (c.x / c.w + 1) * float(view.width) / 2);
    f.put(float(view.y) + (c.y / c.w + 1) * float(view.height) / 2);
    if (layout.depth) f.put(state.depth_near + (c.z / c.w + 1) / 2 * (state.depth_far - state.depth_near));
    if (layout.w) f.put(c.w);
    if (layout.color)
      for (int i = 0; i < 4; ++i) f.put(std::clamp(v.color[i], 0.0f, 1.0f));
    if (layout.texcoord)
      for (int i = 0; i < 4; ++i) f.put(v.texcoord[i]);
  };
  const auto point = [&](std::uint32_t a) {
    ClipPolygon p;
    p.vertices[p.count++] = vertex(a);
    clip(p, false, user_planes);
    if (p.count == 0) return;
    f.put(GL_POINT_TOKEN);
    put_vertex(p.vertices[0]);
  };
  const auto line = [&](const ClipVertex& a, const ClipVertex& b) {
    ClipPolygon p;
    p.vertices[p.count++] = a;
    p.vertices[p.count++] = b;
    clip(p, false, user_planes);
    if (p.count < 2) return;
    f.put(GL_LINE_TOKEN);
    put_vertex(p.vertices[0]);
    put_vertex(p.vertices[1]);
  };
  // GL_LINE polygon mode, as Mesa's draw module's unfilled stage: each
  // triangle's boundary edges in the order c-a, a-b, b-c; the first line
  // after a primitive starts is a GL_LINE_RESET_TOKEN. GL_POINT mode: the
  // corners that start a boundary edge, in the order a, b, c.
  bool reset = true;
  const auto unfilled = [&](render::PolygonMode mode, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                            unsigned edges) {
    const ClipVertex* corners[] = {&a, &b, &c};
    if (mode == render::PolygonMode::point) {
      for (int i = 0; i < 3; ++i)
        if (edges & (1u << i)) {
          f.put(GL_POINT_TOKEN);
          put_vertex(*corners[i]);
        }
      return;
    }
    for (const int i : {2, 0, 1}) {
      if ((edges & (1u << i)) == 0) continue;
      f.put(reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN);
      reset = false;
      put_vertex(*corners[i]);
      put_vertex(*corners[(i + 1) % 3]);
    }
  };
  // A triangle in Mesa's vertex order, filled or unfilled, with the edges
  // (bit 0 a-b, 1 b-c, 2 c-a) that are boundary edges of the primitive it
  // came from. One that crosses the view volume's boundary is clipped into a
  // polygon p0 .. pn-1, drawn as Mesa's clipper draws it: the triangles
  // (p[i-1], p[i], p0).
  const auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, unsigned edges = 7) {
    ClipPolygon p;
    for (const std::uint32_t i : {a, b, c}) p.vertices[p.count++] = vertex(i);
    for (int i = 0; i < 3; ++i) p.vertices[i].edge = (edges & (1u << i)) != 0;
    const bool inside = std::all_of(p.vertices.begin(), p.vertices.begin() + 3, [&](const ClipVertex& cv) {
      const glm::vec4& q = cv.position;
      return std::fabs(q.x) <= q.w && std::fabs(q.y) <= q.w && std::fabs(q.z) <= q.w &&
             std::all_of(user_planes.begin(), user_planes.end(),
                         [&](const glm::vec4& plane) { return glm::dot(plane, q) >= 0; });
    });
    if (!inside) clip(p, true, user_planes);
    if (p.count < 3 || culled(state, p)) return;
    const render::PolygonMode mode = shows_back(state, p) ? state.polygon_back : state.polygon_front;
    const int n = p.count;
    for (int i = 2; i < n; ++i) {
      const ClipVertex& first = inside ? p.vertices[0] : p.vertices[i - 1];
      const ClipVertex& second = inside ? p.vertices[1] : p.vertices[i];
      const ClipVertex& third = inside ? p.vertices[2] : p.vertices[0];
      if (mode != render::PolygonMode::fill) {
        const unsigned fan_edges = inside ? edges
                                          : (p.vertices[i - 1].edge ? 1u : 0u) |
                                                (i == n - 1 && p.vertices[i].edge ? 2u : 0u) |
                                                (i == 2 && p.vertices[0].edge ? 4u : 0u);
        unfilled(mode, first, second, third, fan_edges);
        continue;
      }
      f.put(GL_POLYGON_TOKEN);
      f.put(3);
      put_vertex(first);
      put_vertex(second);
      put_vertex(third);
    }
  };
  // The boundary edges of a triangle that glEdgeFlag leaves in (edge k starts
  // at corner k), for every polygonal type as Mesa's draw module (see render::MeshView).
  const auto flagged = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, unsigned edges) {
    if (!edge_flags_pending_) return edges;
    const std::vector<std::uint8_t>& flags = pending_edge_flags_;
    return edges & ((flags[a] != 0 ? 1u : 0u) | (flags[b] != 0 ? 2u : 0u) | (flags[c] != 0 ? 4u : 0u));
  };
  for (const geometry::PrimitiveRange& range : mesh.ranges) {
    const std::uint32_t* v = mesh.indices.data() + range.first;
    const std::uint32_t n = range.count;
    switch (range.type) {
      case Primitive::points:
        for (std::uint32_t i = 0; i < n; ++i) point(v[i]);
        break;
      case Primitive::lines:
        for (std::uint32_t i = 0; i + 1 < n; i += 2) line(vertex(v[i]), vertex(v[i + 1]));
        break;
      case Primitive::line_strip:
      case Primitive::line_loop:
        for (std::uint32_t i = 0; i + 1 < n; ++i) line(vertex(v[i]), vertex(v[i + 1]));
        if (range.type == Primitive::line_loop && n > 2) line(vertex(v[n - 1]), vertex(v[0]));
        break;
      case Primitive::triangles:
        for (std::uint32_t i = 0; i + 2 < n; i += 3) {
          reset = true;
          triangle(v[i], v[i + 1], v[i + 2], flagged(v[i], v[i + 1], v[i + 2], 7u));
        }
        break;
      case Primitive::triangle_strip:
        for (std::uint32_t i = 0; i + 2 < n; ++i) {
          reset = true;
          if (i % 2 == 0)
            triangle(v[i], v[i + 1], v[i + 2], flagged(v[i], v[i + 1], v[i + 2], 7u));
          else
            triangle(v[i + 1], v[i], v[i + 2], flagged(v[i + 1], v[i], v[i + 2], 7u));
        }
        break;
      case Primitive::triangle_fan:
        for (std::uint32_t i = 1; i + 1 < n; ++i) {
          reset = true;
          triangle(v[0], v[i], v[i + 1], flagged(v[0], v[i], v[i + 1], 7u));
        }
        break;
      case Primitive::polygon:  // Mesa's draw module: the last vertex provokes, so the centre comes last
        reset = true;
        for (std::uint32_t i = 1; i + 1 < n; ++i)
          triangle(v[i], v[i + 1], v[0], flagged(v[i], v[i + 1], v[0], 1u | (i + 2 == n ? 2u : 0u) | (i == 1 ? 4u : 0u)));
        break;
      case Primitive::quads:
        for (std::uint32_t i = 0; i + 3 < n; i += 4) {
          reset = true;
          triangle(v[i], v[i + 1], v[i + 3], flagged(v[i], v[i + 1], v[i + 3], 1u | 4u));
          triangle(v[i + 1], v[i + 2], v[i + 3], flagged(v[i + 1], v[i + 2], v[i + 3], 1u | 2u));
        }
        break;
      case Primitive::quad_strip:
        for (std::uint32_t i = 0; i + 3 < n; i += 2) {
          reset = true;
          triangle(v[i + 2], v[i], v[i + 3], flagged(v[i + 2], v[i], v[i + 3], 1u | 4u));
          triangle(v[i], v[i + 1], v[i + 3], flagged(v[i], v[i + 1], v[i + 3], 1u | 2u));
        }
        break;
    }
  }
}

void Context::feedback_raster_token(GLenum token) {
  const CurrentState& c = attributes_.current;
  if (!c.raster_valid) return;
  FeedbackState& f = feedback_;
  const FeedbackLayout layout = feedback_layout(f.type);
  f.put(GLfloat(token));
  f.put(c.raster_position.x);
  f.put(c.raster_position.y);
  if (layout.depth) f.put(c.raster_position.z);
  if (layout.w) f.put(c.raster_position.w);
  if (layout.color)
    for (int i = 0; i < 4; ++i) f.put(c.raster_color[i]);
  // glRasterPos transforms the texture coordinates whether or not a texture is enabled (Mesa's rastpos.c).
  const glm::vec4 texcoord = texture_matrix(0) * c.texcoord[0];
  if (layout.texcoord)
    for (int i = 0; i < 4; ++i) f.put(texcoord[i]);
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

void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (type != GL_2D && type != GL_3D && type != GL_3D_COLOR && type != GL_3D_COLOR_TEXTURE &&
      type != GL_4D_COLOR_TEXTURE)
    return ctx->set_error(GL_INVALID_ENUM);
  if (size < 0) return ctx->set_error(GL_INVALID_VALUE);
  if (ctx->render_mode() == GL_FEEDBACK) return ctx->set_error(GL_INVALID_OPERATION);
  FeedbackState& f = ctx->feedback();
  f.buffer = buffer;
  f.size = size;
  f.type = type;
}

void glPassThrough(GLfloat token) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPassThrough(token));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (ctx->render_mode() != GL_FEEDBACK) return;
  ctx->flush();  // after the primitives sent before it
  ctx->feedback().put(GL_PASS_THROUGH_TOKEN);
  ctx->feedback().put(token);
}

GLint glRenderMode(GLenum mode) {
  GLINT_CONTEXT_OR(ctx, 0);
  if (ctx->refuse_inside_begin()) return 0;
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    ctx->set_error(GL_INVALID_ENUM);
    return 0;
  }
  if ((mode == GL_SELECT && ctx->selection().buffer == nullptr) ||
      (mode == GL_FEEDBACK && ctx->feedback().buffer == nullptr)) {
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
  FeedbackState& f = ctx->feedback();
  if (ctx->render_mode() == GL_FEEDBACK) result = f.written > f.size ? -1 : f.written;
  f.written = 0;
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
