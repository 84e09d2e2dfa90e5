// Per-vertex state an RGBA window keeps without drawing differently: colour
// indices (glIndex, glIndexMask, glClearIndex, accepted as Mesa accepts them
// in RGBA mode) and edge flags (glEdgeFlag); and glPointParameter (OpenGL
// 1.4, GL_ARB_point_parameters, GL_EXT_point_parameters), whose size range
// and attenuation are kept in the point attribute group.
#include <GL/gl.h>

#include <glm/vec3.hpp>

#include "entry.h"

namespace glint::gl {
namespace {

void set_index(float c) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, set_index(c));
  ctx->attributes().current.index = c;
}

void set_edge_flag(bool flag) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, set_edge_flag(flag));
  ctx->attributes().current.edge_flag = flag;
}

// `count` values of `params` for `pname`: GL_POINT_SIZE_MIN, _MAX and
// GL_POINT_FADE_THRESHOLD_SIZE take one (not negative), GL_POINT_DISTANCE_ATTENUATION three.
void point_parameter(GLenum pname, const float* params) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (params == nullptr) return;
  Attributes& a = ctx->attributes();
  switch (pname) {
    case GL_POINT_SIZE_MIN:
    case GL_POINT_SIZE_MAX:
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (params[0] < 0) return ctx->set_error(GL_INVALID_VALUE);
      ctx->touch();
      (pname == GL_POINT_SIZE_MIN   ? a.point_size_min
       : pname == GL_POINT_SIZE_MAX ? a.point_size_max
                                    : a.point_fade_threshold) = params[0];
      return;
    case GL_POINT_DISTANCE_ATTENUATION:
      ctx->touch();
      a.point_attenuation = glm::vec3(params[0], params[1], params[2]);
      return;
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

extern "C" {

void glIndexd(GLdouble c) { set_index(float(c)); }
void glIndexf(GLfloat c) { set_index(c); }
void glIndexi(GLint c) { set_index(float(c)); }
void glIndexs(GLshort c) { set_index(float(c)); }
void glIndexub(GLubyte c) { set_index(float(c)); }
void glIndexdv(const GLdouble* c) { set_index(float(*c)); }
void glIndexfv(const GLfloat* c) { set_index(*c); }
void glIndexiv(const GLint* c) { set_index(float(*c)); }
void glIndexsv(const GLshort* c) { set_index(float(*c)); }
void glIndexubv(const GLubyte* c) { set_index(float(*c)); }
void glIndexMask(GLuint) {}
void glClearIndex(GLfloat) {}

void glEdgeFlag(GLboolean flag) { set_edge_flag(flag != GL_FALSE); }
void glEdgeFlagv(const GLboolean* flag) { set_edge_flag(*flag != GL_FALSE); }

void glPointParameterf(GLenum pname, GLfloat param) {
  if (pname == GL_POINT_DISTANCE_ATTENUATION) {
    GLINT_CONTEXT(ctx);
    return ctx->set_error(GL_INVALID_ENUM);  // a vector: glPointParameterfv only
  }
  point_parameter(pname, &param);
}
void glPointParameterfv(GLenum pname, const GLfloat* params) { point_parameter(pname, params); }
void glPointParameteri(GLenum pname, GLint param) { glPointParameterf(pname, GLfloat(param)); }
void glPointParameteriv(GLenum pname, const GLint* params) {
  if (params == nullptr) return;
  const GLfloat values[3] = {GLfloat(params[0]), pname == GL_POINT_DISTANCE_ATTENUATION ? GLfloat(params[1]) : 0.0f,
                             pname == GL_POINT_DISTANCE_ATTENUATION ? GLfloat(params[2]) : 0.0f};
  point_parameter(pname, values);
}
void glPointParameterfARB(GLenum pname, GLfloat param) { glPointParameterf(pname, param); }
void glPointParameterfvARB(GLenum pname, const GLfloat* params) { glPointParameterfv(pname, params); }
void glPointParameterfEXT(GLenum pname, GLfloat param) { glPointParameterf(pname, param); }
void glPointParameterfvEXT(GLenum pname, const GLfloat* params) { glPointParameterfv(pname, params); }

}  // extern "C"
