// Immediate mode: glBegin/glEnd, glVertex, glNormal, glColor, glTexCoord in
// their variants, glRect, glRasterPos and glWindowPos.
#include <GL/gl.h>

#include <limits>

#include <glint/render/lighting.h>

#include "entry.h"

namespace glint::gl {
namespace {

// GL's conversion of signed and unsigned integer colour and normal components to [-1, 1] / [0, 1].
template <class T>
float normalized(T value) {
  using limits = std::numeric_limits<T>;
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    return float(value);
  } else if constexpr (limits::is_signed) {
    return float((2.0 * double(value) + 1.0) / (2.0 * double(limits::max()) + 1.0));
  } else {
    return float(double(value) / double(limits::max()));
  }
}

void apply_color_material(Context& ctx, const glm::vec4& c) {
  // GL_COLOR_MATERIAL makes glColor set the tracked material property itself.
  LightingState& l = ctx.attributes().lighting;
  const render::Face face = to_face(l.color_material_face);
  const render::ColorMaterialMode mode = to_color_material(l.color_material_mode);
  render::apply_color_material(face, mode, false, c, l.front);
  render::apply_color_material(face, mode, true, c, l.back);
}

}  // namespace

void set_color(const glm::vec4& c) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, set_color(c));
  ctx->attributes().current.color = c;
  if (ctx->attributes().lighting.color_material) {
    apply_color_material(*ctx, c);
    ctx->attributes().lighting.material_holds_color = true;
  }
}
void set_normal(glm::vec3 n) {
  GLINT_CONTEXT(ctx);
  if (ctx->recording()) {
    ctx->record_normal(n);
    if (!ctx->executing()) return;
  }
  ctx->attributes().current.normal = n;
}
void set_texcoord(const glm::vec4& t) { set_unit_texcoord(0, t); }
void set_unit_texcoord(int unit, const glm::vec4& t) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, set_unit_texcoord(unit, t));
  ctx->attributes().current.texcoord[std::size_t(unit)] = t;
}
void send_vertex(glm::vec4 p) {
  GLINT_CONTEXT(ctx);
  if (ctx->recording()) {
    ctx->record_vertex(p);
    if (!ctx->executing()) return;
  }
  ctx->vertex(p);
}
void raster_position(const glm::vec4& p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, raster_position(p));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->set_raster_position(p);
}

void window_position(const glm::vec3& p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, window_position(p));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->set_window_position(p);
}

template <class T>
glm::vec4 color_of(T r, T g, T b, T a) {
  return {normalized(r), normalized(g), normalized(b), normalized(a)};
}
template <class T>
constexpr T opaque() {
  if constexpr (std::is_floating_point_v<T>) {
    return T(1);
  } else {
    return std::numeric_limits<T>::max();
  }
}

}  // namespace glint::gl

using namespace glint;
using namespace glint::gl;

#define GLINT_VERTEX_VARIANTS(suffix, T)                                                                          \
  void glVertex2##suffix(T x, T y) { send_vertex({float(x), float(y), 0, 1}); }                                   \
  void glVertex3##suffix(T x, T y, T z) { send_vertex({float(x), float(y), float(z), 1}); }                       \
  void glVertex4##suffix(T x, T y, T z, T w) { send_vertex({float(x), float(y), float(z), float(w)}); }           \
  void glVertex2##suffix##v(const T* v) { send_vertex({float(v[0]), float(v[1]), 0, 1}); }                        \
  void glVertex3##suffix##v(const T* v) { send_vertex({float(v[0]), float(v[1]), float(v[2]), 1}); }              \
  void glVertex4##suffix##v(const T* v) { send_vertex({float(v[0]), float(v[1]), float(v[2]), float(v[3])}); }    \
  void glTexCoord1##suffix(T s) { set_texcoord({float(s), 0, 0, 1}); }                                            \
  void glTexCoord2##suffix(T s, T t) { set_texcoord({float(s), float(t), 0, 1}); }                                \
  void glTexCoord3##suffix(T s, T t, T r) { set_texcoord({float(s), float(t), float(r), 1}); }                    \
  void glTexCoord4##suffix(T s, T t, T r, T q) { set_texcoord({float(s), float(t), float(r), float(q)}); }        \
  void glTexCoord1##suffix##v(const T* v) { set_texcoord({float(v[0]), 0, 0, 1}); }                               \
  void glTexCoord2##suffix##v(const T* v) { set_texcoord({float(v[0]), float(v[1]), 0, 1}); }                     \
  void glTexCoord3##suffix##v(const T* v) { set_texcoord({float(v[0]), float(v[1]), float(v[2]), 1}); }           \
  void glTexCoord4##suffix##v(const T* v) { set_texcoord({float(v[0]), float(v[1]), float(v[2]), float(v[3])}); } \
  void glRasterPos2##suffix(T x, T y) { raster_position({float(x), float(y), 0, 1}); }                            \
  void glRasterPos3##suffix(T x, T y, T z) { raster_position({float(x), float(y), float(z), 1}); }                \
  void glRasterPos4##suffix(T x, T y, T z, T w) { raster_position({float(x), float(y), float(z), float(w)}); }    \
  /* A quad, as Mesa draws it (vbo's Rectf), so that it splits as Mesa's quads do. */                             \
  void glRect##suffix(T x1, T y1, T x2, T y2) {                                                                   \
    glBegin(GL_QUADS);                                                                                            \
    glVertex2##suffix(x1, y1);                                                                                    \
    glVertex2##suffix(x2, y1);                                                                                    \
    glVertex2##suffix(x2, y2);                                                                                    \
    glVertex2##suffix(x1, y2);                                                                                    \
    glEnd();                                                                                                      \
  }                                                                                                               \
  void glRect##suffix##v(const T* a, const T* b) { glRect##suffix(a[0], a[1], b[0], b[1]); }

#define GLINT_COLOR_VARIANTS(suffix, T)                                                           \
  void glColor3##suffix(T r, T g, T b) { set_color(color_of<T>(r, g, b, opaque<T>())); }          \
  void glColor4##suffix(T r, T g, T b, T a) { set_color(color_of<T>(r, g, b, a)); }               \
  void glColor3##suffix##v(const T* v) { set_color(color_of<T>(v[0], v[1], v[2], opaque<T>())); } \
  void glColor4##suffix##v(const T* v) { set_color(color_of<T>(v[0], v[1], v[2], v[3])); }

#define GLINT_NORMAL_VARIANTS(suffix, T)                                                               \
  void glNormal3##suffix(T x, T y, T z) { set_normal({normalized(x), normalized(y), normalized(z)}); } \
  void glNormal3##suffix##v(const T* v) { set_normal({normalized(v[0]), normalized(v[1]), normalized(v[2])}); }

extern "C" {

GLINT_VERTEX_VARIANTS(s, GLshort)
GLINT_VERTEX_VARIANTS(i, GLint)
GLINT_VERTEX_VARIANTS(f, GLfloat)
GLINT_VERTEX_VARIANTS(d, GLdouble)

GLINT_COLOR_VARIANTS(b, GLbyte)
GLINT_COLOR_VARIANTS(s, GLshort)
GLINT_COLOR_VARIANTS(i, GLint)
GLINT_COLOR_VARIANTS(ub, GLubyte)
GLINT_COLOR_VARIANTS(us, GLushort)
GLINT_COLOR_VARIANTS(ui, GLuint)
GLINT_COLOR_VARIANTS(f, GLfloat)
GLINT_COLOR_VARIANTS(d, GLdouble)

GLINT_NORMAL_VARIANTS(b, GLbyte)
GLINT_NORMAL_VARIANTS(s, GLshort)
GLINT_NORMAL_VARIANTS(i, GLint)
GLINT_NORMAL_VARIANTS(f, GLfloat)
GLINT_NORMAL_VARIANTS(d, GLdouble)

void glRasterPos2fv(const GLfloat* v) { raster_position({v[0], v[1], 0, 1}); }
void glRasterPos2dv(const GLdouble* v) { raster_position({float(v[0]), float(v[1]), 0, 1}); }
void glRasterPos2iv(const GLint* v) { raster_position({float(v[0]), float(v[1]), 0, 1}); }
void glRasterPos3fv(const GLfloat* v) { raster_position({v[0], v[1], v[2], 1}); }
void glRasterPos3dv(const GLdouble* v) { raster_position({float(v[0]), float(v[1]), float(v[2]), 1}); }
void glRasterPos3iv(const GLint* v) { raster_position({float(v[0]), float(v[1]), float(v[2]), 1}); }
void glRasterPos4fv(const GLfloat* v) { raster_position({v[0], v[1], v[2], v[3]}); }
void glRasterPos4dv(const GLdouble* v) { raster_position({float(v[0]), float(v[1]), float(v[2]), float(v[3])}); }
void glRasterPos4iv(const GLint* v) { raster_position({float(v[0]), float(v[1]), float(v[2]), float(v[3])}); }
void glRasterPos2sv(const GLshort* v) { raster_position({float(v[0]), float(v[1]), 0, 1}); }
void glRasterPos3sv(const GLshort* v) { raster_position({float(v[0]), float(v[1]), float(v[2]), 1}); }
void glRasterPos4sv(const GLshort* v) { raster_position({float(v[0]), float(v[1]), float(v[2]), float(v[3])}); }

void glBegin(GLenum mode) {
  GLINT_CONTEXT(ctx);
  if (ctx->recording()) {
    ctx->record_begin(mode);
    if (!ctx->executing()) return;
  }
  ctx->begin(mode);
}
void glEnd(void) {
  GLINT_CONTEXT(ctx);
  if (ctx->recording()) {
    ctx->record_end();
    if (!ctx->executing()) return;
  }
  ctx->end();
}

// glWindowPos (OpenGL 1.4; ARB_window_pos's names too): the raster position in window coordinates.
#define GLINT_WINDOW_POS(suffix, T)                                                                     \
  void glWindowPos2##suffix(T x, T y) { window_position({float(x), float(y), 0}); }                     \
  void glWindowPos3##suffix(T x, T y, T z) { window_position({float(x), float(y), float(z)}); }         \
  void glWindowPos2##suffix##v(const T* v) { window_position({float(v[0]), float(v[1]), 0}); }          \
  void glWindowPos3##suffix##v(const T* v) { window_position({float(v[0]), float(v[1]), float(v[2])}); } \
  void glWindowPos2##suffix##ARB(T x, T y) { window_position({float(x), float(y), 0}); }                \
  void glWindowPos3##suffix##ARB(T x, T y, T z) { window_position({float(x), float(y), float(z)}); }
GLINT_WINDOW_POS(s, GLshort)
GLINT_WINDOW_POS(i, GLint)
GLINT_WINDOW_POS(f, GLfloat)
GLINT_WINDOW_POS(d, GLdouble)

}  // extern "C"
