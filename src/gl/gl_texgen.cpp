// Texture coordinate generation (Mesa's texgen.c): glTexGen and
// glGetTexGen. The coordinates themselves are generated in the render
// layer's vertex stage (render::TexGen::generate).
#include <GL/gl.h>

#include <array>

#include <glm/matrix.hpp>

#include "entry.h"

namespace glint::gl {

render::TexGen default_texgen() {
  render::TexGen t;
  t.coordinates[0].object_plane = t.coordinates[0].eye_plane = {1, 0, 0, 0};
  t.coordinates[1].object_plane = t.coordinates[1].eye_plane = {0, 1, 0, 0};
  return t;
}

namespace {

render::TexGenCoordinate* coordinate(Context& ctx, GLenum coord) {
  if (coord < GL_S || coord > GL_Q) return nullptr;
  return &ctx.attributes().texture.unit().texgen.coordinates[coord - GL_S];
}

// GL_TEXTURE_GEN_MODE's values; the sphere map only for s and t, the
// reflection and normal maps for all but q (as Mesa's texgenfv).
bool to_mode(GLenum coord, GLenum mode, render::TexGenMode& out) {
  switch (mode) {
    case GL_OBJECT_LINEAR: out = render::TexGenMode::object_linear; return true;
    case GL_EYE_LINEAR: out = render::TexGenMode::eye_linear; return true;
    case GL_SPHERE_MAP: out = render::TexGenMode::sphere_map; return coord == GL_S || coord == GL_T;
    case GL_REFLECTION_MAP: out = render::TexGenMode::reflection_map; return coord != GL_Q;
    case GL_NORMAL_MAP: out = render::TexGenMode::normal_map; return coord != GL_Q;
    default: return false;
  }
}

GLenum to_gl(render::TexGenMode mode) {
  switch (mode) {
    case render::TexGenMode::object_linear: return GL_OBJECT_LINEAR;
    case render::TexGenMode::eye_linear: return GL_EYE_LINEAR;
    case render::TexGenMode::sphere_map: return GL_SPHERE_MAP;
    case render::TexGenMode::reflection_map: return GL_REFLECTION_MAP;
    case render::TexGenMode::normal_map: return GL_NORMAL_MAP;
  }
  return GL_EYE_LINEAR;
}

// Every glTexGen form comes here with four values. As in Mesa, the scalar
// forms also set a plane, to (param, 0, 0, 0).
void tex_gen(GLenum coord, GLenum pname, std::array<float, 4> p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, tex_gen(coord, pname, p));
  GLINT_OUTSIDE_BEGIN(ctx);
  render::TexGenCoordinate* c = coordinate(*ctx, coord);
  if (c == nullptr) return ctx->set_error(GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      render::TexGenMode mode;
      if (!to_mode(coord, GLenum(GLint(p[0])), mode)) return ctx->set_error(GL_INVALID_ENUM);
      ctx->touch();
      c->mode = mode;
      return;
    }
    case GL_OBJECT_PLANE:
      ctx->touch();
      c->object_plane = {p[0], p[1], p[2], p[3]};
      return;
    case GL_EYE_PLANE:
      // Kept in eye space: the plane times the inverse of the modelview matrix now in force.
      ctx->touch();
      c->eye_plane = glm::vec4(p[0], p[1], p[2], p[3]) * glm::inverse(ctx->modelview());
      return;
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}

// glGetTexGen's values (one for the mode, four for a plane); false, with the error set, for a bad name.
bool get_tex_gen(GLenum coord, GLenum pname, std::array<double, 4>& out, int& count) {
  GLINT_CONTEXT_OR(ctx, false);
  if (ctx->refuse_inside_begin()) return false;
  const render::TexGenCoordinate* c = coordinate(*ctx, coord);
  if (c == nullptr) {
    ctx->set_error(GL_INVALID_ENUM);
    return false;
  }
  const auto plane = [&](const glm::vec4& v) {
    for (int k = 0; k < 4; ++k) out[std::size_t(k)] = v[k];
    count = 4;
  };
  switch (pname) {
    case GL_TEXTURE_GEN_MODE:
      out[0] = to_gl(c->mode);
      count = 1;
      return true;
    case GL_OBJECT_PLANE: plane(c->object_plane); return true;
    case GL_EYE_PLANE: plane(c->eye_plane); return true;
    default: ctx->set_error(GL_INVALID_ENUM); return false;
  }
}

template <class T>
void get_tex_gen_as(GLenum coord, GLenum pname, T* params) {
  std::array<double, 4> values{};
  int count = 0;
  if (!get_tex_gen(coord, pname, values, count)) return;
  for (int k = 0; k < count; ++k) params[k] = T(values[std::size_t(k)]);
}

// The vector forms read one value for GL_TEXTURE_GEN_MODE, four for a plane.
template <class T>
std::array<float, 4> tex_gen_values(GLenum pname, const T* params) {
  if (pname == GL_TEXTURE_GEN_MODE) return {float(params[0]), 0, 0, 0};
  return {float(params[0]), float(params[1]), float(params[2]), float(params[3])};
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

extern "C" {

void glTexGeni(GLenum coord, GLenum pname, GLint param) { tex_gen(coord, pname, {float(param), 0, 0, 0}); }
void glTexGenf(GLenum coord, GLenum pname, GLfloat param) { tex_gen(coord, pname, {param, 0, 0, 0}); }
void glTexGend(GLenum coord, GLenum pname, GLdouble param) { tex_gen(coord, pname, {float(param), 0, 0, 0}); }
void glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  tex_gen(coord, pname, tex_gen_values(pname, params));
}
void glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  tex_gen(coord, pname, tex_gen_values(pname, params));
}
void glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  tex_gen(coord, pname, tex_gen_values(pname, params));
}
void glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) { get_tex_gen_as(coord, pname, params); }
void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) { get_tex_gen_as(coord, pname, params); }
void glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) { get_tex_gen_as(coord, pname, params); }

}  // extern "C"
