// Multitexture (GL 1.3, ARB_multitexture): glActiveTexture, which chooses
// the unit that glTexEnv, glTexGen, glBindTexture, the texture enables and
// the texture matrix stack set; glClientActiveTexture, which chooses the
// unit glTexCoordPointer and GL_TEXTURE_COORD_ARRAY set; and
// glMultiTexCoord in all its variants, with the ARB names of each.
#include <GL/gl.h>

#include "entry.h"

namespace glint::gl {
namespace {

// The unit GL_TEXTUREi names, or -1 (GL_INVALID_ENUM) for one past GL_MAX_TEXTURE_UNITS.
int unit_of(GLenum texture) {
  return texture >= GL_TEXTURE0 && texture < GLenum(GL_TEXTURE0 + max_texture_units) ? int(texture - GL_TEXTURE0) : -1;
}

void active_texture(GLenum texture) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, active_texture(texture));
  GLINT_OUTSIDE_BEGIN(ctx);
  const int unit = unit_of(texture);
  if (unit < 0) return ctx->set_error(GL_INVALID_ENUM);
  ctx->attributes().texture.active = unit;
}

// Not compiled into display lists: client state.
void client_active_texture(GLenum texture) {
  GLINT_CONTEXT(ctx);
  const int unit = unit_of(texture);
  if (unit < 0) return ctx->set_error(GL_INVALID_ENUM);
  ctx->client().client_active_texture = unit;
}

void multi_texcoord(GLenum target, const glm::vec4& t) {
  const int unit = unit_of(target);
  if (unit < 0) {
    GLINT_CONTEXT(ctx);
    return ctx->set_error(GL_INVALID_ENUM);
  }
  set_unit_texcoord(unit, t);
}

}  // namespace
}  // namespace glint::gl

using namespace glint::gl;

extern "C" {

void glActiveTexture(GLenum texture) { active_texture(texture); }
void glActiveTextureARB(GLenum texture) { active_texture(texture); }
void glClientActiveTexture(GLenum texture) { client_active_texture(texture); }
void glClientActiveTextureARB(GLenum texture) { client_active_texture(texture); }

#define GLINT_MULTI_TEXCOORD(suffix, T)                                                                            \
  void glMultiTexCoord1##suffix(GLenum u, T s) { multi_texcoord(u, {float(s), 0, 0, 1}); }                         \
  void glMultiTexCoord2##suffix(GLenum u, T s, T t) { multi_texcoord(u, {float(s), float(t), 0, 1}); }             \
  void glMultiTexCoord3##suffix(GLenum u, T s, T t, T r) { multi_texcoord(u, {float(s), float(t), float(r), 1}); } \
  void glMultiTexCoord4##suffix(GLenum u, T s, T t, T r, T q) {                                                    \
    multi_texcoord(u, {float(s), float(t), float(r), float(q)});                                                   \
  }                                                                                                                \
  void glMultiTexCoord1##suffix##v(GLenum u, const T* v) { multi_texcoord(u, {float(v[0]), 0, 0, 1}); }            \
  void glMultiTexCoord2##suffix##v(GLenum u, const T* v) { multi_texcoord(u, {float(v[0]), float(v[1]), 0, 1}); }  \
  void glMultiTexCoord3##suffix##v(GLenum u, const T* v) {                                                         \
    multi_texcoord(u, {float(v[0]), float(v[1]), float(v[2]), 1});                                                 \
  }                                                                                                                \
  void glMultiTexCoord4##suffix##v(GLenum u, const T* v) {                                                         \
    multi_texcoord(u, {float(v[0]), float(v[1]), float(v[2]), float(v[3])});                                       \
  }                                                                                                                \
  void glMultiTexCoord1##suffix##ARB(GLenum u, T s) { glMultiTexCoord1##suffix(u, s); }                            \
  void glMultiTexCoord2##suffix##ARB(GLenum u, T s, T t) { glMultiTexCoord2##suffix(u, s, t); }                    \
  void glMultiTexCoord3##suffix##ARB(GLenum u, T s, T t, T r) { glMultiTexCoord3##suffix(u, s, t, r); }            \
  void glMultiTexCoord4##suffix##ARB(GLenum u, T s, T t, T r, T q) { glMultiTexCoord4##suffix(u, s, t, r, q); }    \
  void glMultiTexCoord1##suffix##vARB(GLenum u, const T* v) { glMultiTexCoord1##suffix##v(u, v); }                 \
  void glMultiTexCoord2##suffix##vARB(GLenum u, const T* v) { glMultiTexCoord2##suffix##v(u, v); }                 \
  void glMultiTexCoord3##suffix##vARB(GLenum u, const T* v) { glMultiTexCoord3##suffix##v(u, v); }                 \
  void glMultiTexCoord4##suffix##vARB(GLenum u, const T* v) { glMultiTexCoord4##suffix##v(u, v); }
GLINT_MULTI_TEXCOORD(s, GLshort)
GLINT_MULTI_TEXCOORD(i, GLint)
GLINT_MULTI_TEXCOORD(f, GLfloat)
GLINT_MULTI_TEXCOORD(d, GLdouble)

}  // extern "C"
