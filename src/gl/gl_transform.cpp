// Matrix stacks, glViewport's companions, user clip planes, lights, the light model and materials.
#include <GL/gl.h>

#include <array>
#include <cmath>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <glint/render/transforms.h>

#include "entry.h"

namespace glint::gl {
namespace {

int stack_limit(GLenum mode) {
  return mode == GL_PROJECTION ? projection_stack_depth
         : mode == GL_TEXTURE  ? texture_stack_depth
                               : modelview_stack_depth;
}

void load(const glm::mat4& m) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, load(m));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  ctx->matrix() = m;
}

void multiply(const glm::mat4& m) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, multiply(m));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->multiply(m);
}

void rotate(double angle, double x, double y, double z) {
  const double length = std::sqrt(x * x + y * y + z * z);
  if (length == 0) return multiply(glm::mat4(1.0f));  // GL leaves the matrix unchanged for a zero axis
  multiply(glm::mat4(glm::rotate(glm::dmat4(1.0), glm::radians(angle), glm::dvec3(x, y, z) / length)));
}

render::Light* light_of(Context& ctx, GLenum light) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + max_lights) {
    ctx.set_error(GL_INVALID_ENUM);
    return nullptr;
  }
  return &ctx.attributes().lighting.lights[light - GL_LIGHT0];
}

int light_parameter_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
  }
}

void light(GLenum which, GLenum pname, std::array<float, 4> p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, light(which, pname, p));
  GLINT_OUTSIDE_BEGIN(ctx);
  render::Light* l = light_of(*ctx, which);
  if (l == nullptr) return;
  if (light_parameter_count(pname) == 0) return ctx->set_error(GL_INVALID_ENUM);
  const glm::vec4 v(p[0], p[1], p[2], p[3]);
  switch (pname) {
    case GL_SPOT_EXPONENT:
      if (p[0] < 0 || p[0] > 128) return ctx->set_error(GL_INVALID_VALUE);
      break;
    case GL_SPOT_CUTOFF:
      if ((p[0] < 0 || p[0] > 90) && p[0] != 180) return ctx->set_error(GL_INVALID_VALUE);
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (p[0] < 0) return ctx->set_error(GL_INVALID_VALUE);
      break;
    default: break;
  }
  ctx->touch();
  switch (pname) {
    case GL_AMBIENT: l->ambient = v; break;
    case GL_DIFFUSE: l->diffuse = v; break;
    case GL_SPECULAR: l->specular = v; break;
    // GL stores the position and spot direction in eye coordinates, by the modelview in force now.
    case GL_POSITION: l->position = ctx->modelview() * v; break;
    case GL_SPOT_DIRECTION: l->spot_direction = glm::mat3(ctx->modelview()) * glm::vec3(v); break;
    case GL_SPOT_EXPONENT: l->spot_exponent = p[0]; break;
    case GL_SPOT_CUTOFF: l->spot_cutoff = p[0]; break;
    case GL_CONSTANT_ATTENUATION: l->constant_attenuation = p[0]; break;
    case GL_LINEAR_ATTENUATION: l->linear_attenuation = p[0]; break;
    default: l->quadratic_attenuation = p[0]; break;
  }
}

void light_model(GLenum pname, std::array<float, 4> p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, light_model(pname, p));
  GLINT_OUTSIDE_BEGIN(ctx);
  render::LightModel& m = ctx->attributes().lighting.model;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      ctx->touch();
      m.ambient = glm::vec4(p[0], p[1], p[2], p[3]);
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      ctx->touch();
      m.local_viewer = p[0] != 0;
      return;
    case GL_LIGHT_MODEL_TWO_SIDE:
      ctx->touch();
      m.two_sided = p[0] != 0;
      return;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      if (p[0] != float(GL_SEPARATE_SPECULAR_COLOR) && p[0] != float(GL_SINGLE_COLOR))
        return ctx->set_error(GL_INVALID_ENUM);
      ctx->touch();
      m.separate_specular = p[0] == float(GL_SEPARATE_SPECULAR_COLOR);
      return;
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}

bool is_material_parameter(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_SHININESS:
    case GL_AMBIENT_AND_DIFFUSE:
    case GL_COLOR_INDEXES: return true;
    default: return false;
  }
}

void material(GLenum face, GLenum pname, std::array<float, 4> p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, material(face, pname, p));
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return ctx->set_error(GL_INVALID_ENUM);
  if (!is_material_parameter(pname)) return ctx->set_error(GL_INVALID_ENUM);
  if (pname == GL_SHININESS && (p[0] < 0 || p[0] > 128)) return ctx->set_error(GL_INVALID_VALUE);
  if (pname == GL_COLOR_INDEXES) return;  // colour-index lighting does not exist in an RGBA context
  const glm::vec4 v(p[0], p[1], p[2], p[3]);
  auto set = [&](render::Material& m) {
    switch (pname) {
      case GL_AMBIENT: m.ambient = v; break;
      case GL_DIFFUSE: m.diffuse = v; break;
      case GL_SPECULAR: m.specular = v; break;
      case GL_EMISSION: m.emission = v; break;
      case GL_SHININESS: m.shininess = p[0]; break;
      default: m.ambient = m.diffuse = v; break;
    }
  };
  auto set_faces = [&](render::Material& front, render::Material& back) {
    if (face != GL_BACK) set(front);
    if (face != GL_FRONT) set(back);
  };
  if (ctx->inside_begin()) return ctx->change_vertex_material(set_faces);
  ctx->touch();
  set_faces(ctx->attributes().lighting.front, ctx->attributes().lighting.back);
}

// Integer forms of colour parameters map the integer range onto [-1, 1].
float integer_color(GLint v) { return float(double(v) / 2147483647.0); }

}  // namespace
}  // namespace glint::gl

using namespace glint;
using namespace glint::gl;

extern "C" {

void glMatrixMode(GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glMatrixMode(mode));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) return ctx->set_error(GL_INVALID_ENUM);
  ctx->attributes().transform.matrix_mode = mode;
}
void glLoadIdentity(void) { load(glm::mat4(1.0f)); }
void glPushMatrix(void) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPushMatrix());
  GLINT_OUTSIDE_BEGIN(ctx);
  auto& stack = ctx->current_stack();
  if (int(stack.size()) >= stack_limit(ctx->attributes().transform.matrix_mode))
    return ctx->set_error(GL_STACK_OVERFLOW);
  const glm::mat4 top = stack.back();
  stack.push_back(top);
}
void glPopMatrix(void) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPopMatrix());
  GLINT_OUTSIDE_BEGIN(ctx);
  auto& stack = ctx->current_stack();
  if (stack.size() <= 1) return ctx->set_error(GL_STACK_UNDERFLOW);
  ctx->touch();
  stack.pop_back();
}
void glLoadMatrixf(const GLfloat* m) { load(glm::make_mat4(m)); }
void glLoadMatrixd(const GLdouble* m) { load(glm::mat4(glm::make_mat4(m))); }
void glMultMatrixf(const GLfloat* m) { multiply(glm::make_mat4(m)); }
void glMultMatrixd(const GLdouble* m) { multiply(glm::mat4(glm::make_mat4(m))); }
void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) { rotate(angle, x, y, z); }
void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) { rotate(angle, x, y, z); }
void glScalef(GLfloat x, GLfloat y, GLfloat z) { multiply(glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z))); }
void glScaled(GLdouble x, GLdouble y, GLdouble z) {
  multiply(glm::mat4(glm::scale(glm::dmat4(1.0), glm::dvec3(x, y, z))));
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { multiply(glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z))); }
void glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  multiply(glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(x, y, z))));
}
void glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val, GLdouble far_val) {
  GLINT_CONTEXT(ctx);
  if (!ctx->recording() && (left == right || bottom == top || near_val == far_val)) {
    GLINT_OUTSIDE_BEGIN(ctx);
    return ctx->set_error(GL_INVALID_VALUE);
  }
  multiply(glm::mat4(render::ortho(left, right, bottom, top, near_val, far_val)));
}
void glFrustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val, GLdouble far_val) {
  GLINT_CONTEXT(ctx);
  if (!ctx->recording() && (near_val <= 0 || far_val <= 0 || left == right || bottom == top || near_val == far_val)) {
    GLINT_OUTSIDE_BEGIN(ctx);
    return ctx->set_error(GL_INVALID_VALUE);
  }
  multiply(glm::mat4(render::frustum(left, right, bottom, top, near_val, far_val)));
}

void glLightf(GLenum l, GLenum pname, GLfloat param) {
  GLINT_CONTEXT(ctx);
  if (light_parameter_count(pname) > 1) return ctx->set_error(GL_INVALID_ENUM);
  light(l, pname, {param, 0, 0, 0});
}
void glLighti(GLenum l, GLenum pname, GLint param) { glLightf(l, pname, GLfloat(param)); }
void glLightfv(GLenum l, GLenum pname, const GLfloat* params) {
  const int n = light_parameter_count(pname);
  std::array<float, 4> p{0, 0, 0, 1};
  for (int i = 0; i < n; ++i) p[i] = params[i];
  light(l, pname, p);
}
void glLightiv(GLenum l, GLenum pname, const GLint* params) {
  const int n = light_parameter_count(pname);
  const bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
  std::array<float, 4> p{0, 0, 0, 1};
  for (int i = 0; i < n; ++i) p[i] = color ? integer_color(params[i]) : float(params[i]);
  light(l, pname, p);
}
void glLightModelf(GLenum pname, GLfloat param) {
  GLINT_CONTEXT(ctx);
  if (pname == GL_LIGHT_MODEL_AMBIENT) return ctx->set_error(GL_INVALID_ENUM);
  light_model(pname, {param, 0, 0, 0});
}
void glLightModeli(GLenum pname, GLint param) { glLightModelf(pname, GLfloat(param)); }
void glLightModelfv(GLenum pname, const GLfloat* params) {
  std::array<float, 4> p{params[0], 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT) p = {params[0], params[1], params[2], params[3]};
  light_model(pname, p);
}
void glLightModeliv(GLenum pname, const GLint* params) {
  std::array<float, 4> p{float(params[0]), 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT)
    p = {integer_color(params[0]), integer_color(params[1]), integer_color(params[2]), integer_color(params[3])};
  light_model(pname, p);
}
void glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  GLINT_CONTEXT(ctx);
  if (pname != GL_SHININESS) return ctx->set_error(GL_INVALID_ENUM);
  material(face, pname, {param, 0, 0, 0});
}
void glMateriali(GLenum face, GLenum pname, GLint param) { glMaterialf(face, pname, GLfloat(param)); }
void glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  std::array<float, 4> p{params[0], 0, 0, 0};
  if (pname != GL_SHININESS && pname != GL_COLOR_INDEXES) p = {params[0], params[1], params[2], params[3]};
  material(face, pname, p);
}
void glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  std::array<float, 4> p{float(params[0]), 0, 0, 0};
  if (pname != GL_SHININESS && pname != GL_COLOR_INDEXES)
    p = {integer_color(params[0]), integer_color(params[1]), integer_color(params[2]), integer_color(params[3])};
  material(face, pname, p);
}
}  // extern "C"

namespace {

// glGetLight's and glGetMaterial's values; false (with the error set) when the call is refused.
bool get_light(GLenum l, GLenum pname, GLfloat* params) {
  GLINT_CONTEXT_OR(ctx, false);
  if (ctx->refuse_inside_begin()) return false;
  const render::Light* light = light_of(*ctx, l);
  if (light == nullptr) return false;
  switch (pname) {
    case GL_AMBIENT:
      for (int i = 0; i < 4; ++i) params[i] = light->ambient[i];
      return true;
    case GL_DIFFUSE:
      for (int i = 0; i < 4; ++i) params[i] = light->diffuse[i];
      return true;
    case GL_SPECULAR:
      for (int i = 0; i < 4; ++i) params[i] = light->specular[i];
      return true;
    case GL_POSITION:
      for (int i = 0; i < 4; ++i) params[i] = light->position[i];
      return true;
    case GL_SPOT_DIRECTION:
      for (int i = 0; i < 3; ++i) params[i] = light->spot_direction[i];
      return true;
    case GL_SPOT_EXPONENT: params[0] = light->spot_exponent; return true;
    case GL_SPOT_CUTOFF: params[0] = light->spot_cutoff; return true;
    case GL_CONSTANT_ATTENUATION: params[0] = light->constant_attenuation; return true;
    case GL_LINEAR_ATTENUATION: params[0] = light->linear_attenuation; return true;
    case GL_QUADRATIC_ATTENUATION: params[0] = light->quadratic_attenuation; return true;
    default: ctx->set_error(GL_INVALID_ENUM); return false;
  }
}
bool get_material(GLenum face, GLenum pname, GLfloat* params) {
  GLINT_CONTEXT_OR(ctx, false);
  if (ctx->refuse_inside_begin()) return false;
  if (face != GL_FRONT && face != GL_BACK) {
    ctx->set_error(GL_INVALID_ENUM);
    return false;
  }
  const render::Material& m = face == GL_FRONT ? ctx->attributes().lighting.front : ctx->attributes().lighting.back;
  auto put = [&](const glm::vec4& v) {
    for (int i = 0; i < 4; ++i) params[i] = v[i];
  };
  switch (pname) {
    case GL_AMBIENT: put(m.ambient); return true;
    case GL_DIFFUSE: put(m.diffuse); return true;
    case GL_SPECULAR: put(m.specular); return true;
    case GL_EMISSION: put(m.emission); return true;
    case GL_SHININESS: params[0] = m.shininess; return true;
    default: ctx->set_error(GL_INVALID_ENUM); return false;
  }
}
// Colours map [-1, 1] onto the integers, as GL specifies; other values round.
GLint color_integer(float v) { return GLint(std::llround(std::clamp(double(v), -1.0, 1.0) * 2147483647.0)); }

}  // namespace

extern "C" {

void glGetLightfv(GLenum l, GLenum pname, GLfloat* params) { get_light(l, pname, params); }
void glGetLightiv(GLenum l, GLenum pname, GLint* params) {
  GLfloat values[4] = {0, 0, 0, 0};
  if (!get_light(l, pname, values)) return;
  const bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
  const int n = color || pname == GL_POSITION ? 4 : pname == GL_SPOT_DIRECTION ? 3 : 1;
  for (int i = 0; i < n; ++i) params[i] = color ? color_integer(values[i]) : GLint(std::lround(values[i]));
}
void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) { get_material(face, pname, params); }
void glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  GLfloat values[4] = {0, 0, 0, 0};
  if (!get_material(face, pname, values)) return;
  if (pname == GL_SHININESS) {
    params[0] = GLint(std::lround(values[0]));
    return;
  }
  for (int i = 0; i < 4; ++i) params[i] = color_integer(values[i]);
}
void glClipPlane(GLenum plane, const GLdouble* equation) {
  GLINT_CONTEXT(ctx);
  const std::array<GLdouble, 4> values = copy_array<GLdouble, 4>(equation);
  GLINT_LIST(ctx, glClipPlane(plane, values.data()));
  const glm::dvec4 coefficients(values[0], values[1], values[2], values[3]);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (plane < GL_CLIP_PLANE0 || plane >= GLenum(GL_CLIP_PLANE0 + max_clip_planes))
    return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  // Kept in eye coordinates, through the inverse of the modelview matrix now
  // in force (as a row vector: p_eye = p M^-1).
  ctx->attributes().transform.clip_planes[plane - GL_CLIP_PLANE0] =
      coefficients * glm::inverse(glm::dmat4(ctx->modelview()));
}
void glGetClipPlane(GLenum plane, GLdouble* equation) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  if (plane < GL_CLIP_PLANE0 || plane >= GLenum(GL_CLIP_PLANE0 + max_clip_planes))
    return ctx->set_error(GL_INVALID_ENUM);
  const glm::dvec4& p = ctx->attributes().transform.clip_planes[plane - GL_CLIP_PLANE0];
  for (int i = 0; i < 4; ++i) equation[i] = p[i];
}

void glColorMaterial(GLenum face, GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glColorMaterial(face, mode));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return ctx->set_error(GL_INVALID_ENUM);
  if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
      mode != GL_AMBIENT_AND_DIFFUSE)
    return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  ctx->attributes().lighting.color_material_face = face;
  ctx->attributes().lighting.color_material_mode = mode;
}

}  // extern "C"
