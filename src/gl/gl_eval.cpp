// Evaluators (Mesa's eval.c): glMap1/glMap2, glGetMap, glEvalCoord,
// glEvalPoint, glMapGrid and glEvalMesh over glint's geometry::Evaluators.
#include <GL/gl.h>

#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include "entry.h"

namespace glint::gl {
namespace {

bool map_target(GLenum target, bool two_d, geometry::MapTarget& out) {
  const GLenum base = two_d ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4;
  if (target < base || target > base + 8) return false;
  static constexpr geometry::MapTarget order[] = {
      geometry::MapTarget::color4,         geometry::MapTarget::index,          geometry::MapTarget::normal,
      geometry::MapTarget::texture_coord1, geometry::MapTarget::texture_coord2, geometry::MapTarget::texture_coord3,
      geometry::MapTarget::texture_coord4, geometry::MapTarget::vertex3,        geometry::MapTarget::vertex4};
  out = order[target - base];
  return true;
}

GLenum to_gl_error(geometry::GlError e) {
  switch (e) {
    case geometry::GlError::invalid_enum: return GL_INVALID_ENUM;
    case geometry::GlError::invalid_value: return GL_INVALID_VALUE;
    case geometry::GlError::invalid_operation: return GL_INVALID_OPERATION;
    default: return GL_NO_ERROR;
  }
}

void report(Context& ctx, const geometry::GlStatus& status) {
  if (!status) ctx.set_error(to_gl_error(status.error));
}

void map1(GLenum target, double u1, double u2, GLint stride, GLint order, std::shared_ptr<std::vector<float>> points) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, map1(target, u1, u2, stride, order, points));
  GLINT_OUTSIDE_BEGIN(ctx);
  geometry::MapTarget t;
  if (!map_target(target, false, t)) return ctx->set_error(GL_INVALID_ENUM);
  report(*ctx, ctx->evaluators().map1(t, u1, u2, stride, order, *points));
}

void map2(GLenum target, double u1, double u2, GLint ustride, GLint uorder, double v1, double v2, GLint vstride,
          GLint vorder, std::shared_ptr<std::vector<float>> points) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points));
  GLINT_OUTSIDE_BEGIN(ctx);
  geometry::MapTarget t;
  if (!map_target(target, true, t)) return ctx->set_error(GL_INVALID_ENUM);
  report(*ctx, ctx->evaluators().map2(t, u1, u2, ustride, uorder, v1, v2, vstride, vorder, *points));
}

// How many floats glMap1/glMap2 read: (order - 1) * stride + k, per direction.
template <class T>
std::shared_ptr<std::vector<float>> copy_points(const T* points, GLint ustride, GLint uorder, GLint vstride,
                                                GLint vorder, int dimension) {
  auto out = std::make_shared<std::vector<float>>();
  if (points == nullptr || uorder < 1 || vorder < 1 || ustride < 1 || vstride < 1 || dimension < 1) return out;
  const std::size_t n = std::size_t(uorder - 1) * std::size_t(ustride) +
                        std::size_t(vorder - 1) * std::size_t(vstride) + std::size_t(dimension);
  out->reserve(n);
  for (std::size_t i = 0; i < n; ++i) out->push_back(float(points[i]));
  return out;
}

int target_dimension(GLenum target, bool two_d) {
  geometry::MapTarget t;
  if (!map_target(target, two_d, t)) return 0;
  return geometry::map_dimension(t);
}

void eval_coord(bool two_d, double u, double v) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, eval_coord(two_d, u, v));
  auto& e = ctx->evaluators();
  if (auto vertex = two_d ? e.eval_coord2(u, v) : e.eval_coord1(u)) ctx->emit_evaluated(*vertex);
}

void eval_point(bool two_d, GLint i, GLint j) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, eval_point(two_d, i, j));
  auto& e = ctx->evaluators();
  if (auto vertex = two_d ? e.eval_point2(i, j) : e.eval_point1(i)) ctx->emit_evaluated(*vertex);
}

void map_grid(bool two_d, GLint un, double u1, double u2, GLint vn, double v1, double v2) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, map_grid(two_d, un, u1, u2, vn, v1, v2));
  GLINT_OUTSIDE_BEGIN(ctx);
  auto& e = ctx->evaluators();
  report(*ctx, two_d ? e.map_grid2(un, u1, u2, vn, v1, v2) : e.map_grid1(un, u1, u2));
}
// glGetMap{d,f,i}v: GL_COEFF (the control points), GL_ORDER (1 or 2 values)
// or GL_DOMAIN (2 or 4 values) of a map; integers are rounded, as Mesa does.
template <class T>
void get_map(GLenum target, GLenum query, T* v) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  geometry::MapTarget t;
  const bool two_d = map_target(target, true, t);
  if (!two_d && !map_target(target, false, t)) return ctx->set_error(GL_INVALID_ENUM);
  if (query != GL_COEFF && query != GL_ORDER && query != GL_DOMAIN) return ctx->set_error(GL_INVALID_ENUM);
  if (v == nullptr) return;
  const auto put = [&](std::size_t i, double value) {
    if constexpr (std::is_integral_v<T>) {
      v[i] = T(std::lround(value));
    } else {
      v[i] = T(value);
    }
  };
  const auto map = ctx->evaluators().query(two_d, t);
  const int order_u = map ? map->order_u : 1, order_v = map ? map->order_v : 1;
  const double u1 = map ? map->u1 : 0, u2 = map ? map->u2 : 1, v1 = map ? map->v1 : 0, v2 = map ? map->v2 : 1;
  switch (query) {
    case GL_COEFF:
      if (map)
        for (std::size_t i = 0; i < map->points.size(); ++i) put(i, map->points[i]);
      return;
    case GL_ORDER:
      put(0, order_u);
      if (two_d) put(1, order_v);
      return;
    default:
      put(0, u1);
      put(1, u2);
      if (two_d) {
        put(2, v1);
        put(3, v2);
      }
  }
}


}  // namespace

geometry::Evaluators& Context::evaluators() {
  for (int t = 0; t < geometry::map_target_count; ++t) {
    evaluators_.enable_map1(static_cast<geometry::MapTarget>(t), attributes_.eval.map1[t]);
    evaluators_.enable_map2(static_cast<geometry::MapTarget>(t), attributes_.eval.map2[t]);
  }
  evaluators_.set_auto_normal(attributes_.eval.auto_normal);
  const CurrentState& c = attributes_.current;
  evaluators_.set_current_normal(glm::dvec3(c.normal));
  evaluators_.set_current_color(glm::dvec4(c.color));
  evaluators_.set_current_texcoord(glm::dvec4(c.texcoord[0]));
  return evaluators_;
}

void Context::emit_evaluated(const geometry::EvaluatedVertex& v) {
  if (!inside_begin_) return;
  const CurrentState& c = attributes_.current;
  const glm::dvec3 position = glm::dvec3(v.position) / v.position.w;
  append_vertex(glm::vec3(position), glm::vec3(v.normal), v.has_color ? glm::vec4(v.color) : c.color,
                v.has_texcoord ? glm::vec4(v.texcoord) : c.texcoord[0]);
}

}  // namespace glint::gl

using namespace glint;
using namespace glint::gl;

extern "C" {

void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  map1(target, u1, u2, stride, order, copy_points(points, stride, order, 1, 1, target_dimension(target, false)));
}
void glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points) {
  map1(target, u1, u2, stride, order, copy_points(points, stride, order, 1, 1, target_dimension(target, false)));
}
void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride,
             GLint vorder, const GLfloat* points) {
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder,
       copy_points(points, ustride, uorder, vstride, vorder, target_dimension(target, true)));
}
void glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2,
             GLint vstride, GLint vorder, const GLdouble* points) {
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder,
       copy_points(points, ustride, uorder, vstride, vorder, target_dimension(target, true)));
}
void glEvalCoord1f(GLfloat u) { eval_coord(false, u, 0); }
void glEvalCoord1d(GLdouble u) { eval_coord(false, u, 0); }
void glEvalCoord1fv(const GLfloat* u) { eval_coord(false, u[0], 0); }
void glEvalCoord1dv(const GLdouble* u) { eval_coord(false, u[0], 0); }
void glEvalCoord2f(GLfloat u, GLfloat v) { eval_coord(true, u, v); }
void glEvalCoord2d(GLdouble u, GLdouble v) { eval_coord(true, u, v); }
void glEvalCoord2fv(const GLfloat* u) { eval_coord(true, u[0], u[1]); }
void glEvalCoord2dv(const GLdouble* u) { eval_coord(true, u[0], u[1]); }
void glEvalPoint1(GLint i) { eval_point(false, i, 0); }
void glEvalPoint2(GLint i, GLint j) { eval_point(true, i, j); }
void glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) { map_grid(false, un, u1, u2, 1, 0, 1); }
void glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { map_grid(false, un, u1, u2, 1, 0, 1); }
void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  map_grid(true, un, u1, u2, vn, v1, v2);
}
void glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  map_grid(true, un, u1, u2, vn, v1, v2);
}
void glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glEvalMesh1(mode, i1, i2));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (mode != GL_POINT && mode != GL_LINE) return ctx->set_error(GL_INVALID_ENUM);
  geometry::Mesh mesh;
  report(*ctx, ctx->evaluators().eval_mesh1(
                   mode == GL_POINT ? geometry::EvalMeshMode::point : geometry::EvalMeshMode::line, i1, i2, mesh));
  ctx->emit_mesh(mesh, false);
}
void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glEvalMesh2(mode, i1, i2, j1, j2));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return ctx->set_error(GL_INVALID_ENUM);
  const auto m = mode == GL_POINT  ? geometry::EvalMeshMode::point
                 : mode == GL_LINE ? geometry::EvalMeshMode::line
                                   : geometry::EvalMeshMode::fill;
  geometry::Mesh mesh;
  report(*ctx, ctx->evaluators().eval_mesh2(m, i1, i2, j1, j2, mesh));
  ctx->emit_mesh(mesh, false);
}

void glGetMapdv(GLenum target, GLenum query, GLdouble* v) { get_map(target, query, v); }
void glGetMapfv(GLenum target, GLenum query, GLfloat* v) { get_map(target, query, v); }
void glGetMapiv(GLenum target, GLenum query, GLint* v) { get_map(target, query, v); }

}  // extern "C"
