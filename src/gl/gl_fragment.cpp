// The fragment operations' state: fog (and EXT_fog_coord), the stencil
// buffer, the accumulation buffer and the logic op, their glGet values, and
// what the render layer draws with (apply_fragment_state).
#include <GL/gl.h>

#include <algorithm>
#include <climits>
#include <vector>

#include "entry.h"

namespace glint::gl {
namespace {

// EXT_stencil_wrap (GL 1.4), which Mesa always accepts.
constexpr GLenum incr_wrap = 0x8507;  // GL_INCR_WRAP
constexpr GLenum decr_wrap = 0x8508;  // GL_DECR_WRAP

constexpr int stencil_bits = 8;
constexpr int accum_bits = 16;

bool valid_stencil_op(GLenum op) {
  switch (op) {
    case GL_KEEP:
    case GL_ZERO:
    case GL_REPLACE:
    case GL_INCR:
    case GL_DECR:
    case GL_INVERT:
    case incr_wrap:
    case decr_wrap: return true;
    default: return false;
  }
}

render::StencilOp to_stencil_op(GLenum op) {
  switch (op) {
    case GL_ZERO: return render::StencilOp::zero;
    case GL_REPLACE: return render::StencilOp::replace;
    case GL_INCR: return render::StencilOp::increment;
    case GL_DECR: return render::StencilOp::decrement;
    case GL_INVERT: return render::StencilOp::invert;
    case incr_wrap: return render::StencilOp::increment_wrap;
    case decr_wrap: return render::StencilOp::decrement_wrap;
    default: return render::StencilOp::keep;
  }
}

// The reference value as drawing uses it: clamped to [0, 2^bits - 1] (Mesa's _mesa_get_stencil_ref).
GLint stencil_reference(const Attributes& a, const DrawableBuffers& buffers) {
  return std::clamp(a.stencil.reference, 0, buffers.stencil ? (1 << stencil_bits) - 1 : 0);
}

// GL's mapping of an integer colour component onto [-1, 1].
float integer_to_float(GLint value) { return float((2.0 * double(value) + 1.0) / double(UINT_MAX)); }

void set_fog(GLenum pname, const GLfloat* params) {
  GLINT_CONTEXT(ctx);
  const auto copy = copy_array<GLfloat, 4>(params, pname == GL_FOG_COLOR ? 4 : 1);
  GLINT_LIST(ctx, set_fog(pname, copy.data()));
  GLINT_OUTSIDE_BEGIN(ctx);
  FogState& fog = ctx->attributes().fog;
  switch (pname) {
    case GL_FOG_MODE: {
      const auto mode = GLenum(GLint(params[0]));
      if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2) return ctx->set_error(GL_INVALID_ENUM);
      ctx->touch();
      fog.mode = mode;
      return;
    }
    case GL_FOG_DENSITY:
      if (params[0] < 0) return ctx->set_error(GL_INVALID_VALUE);
      ctx->touch();
      fog.density = params[0];
      return;
    case GL_FOG_START: ctx->touch(); fog.start = params[0]; return;
    case GL_FOG_END: ctx->touch(); fog.end = params[0]; return;
    case GL_FOG_INDEX: return;  // colour-index mode only
    case GL_FOG_COLOR:
      ctx->touch();
      fog.color = glm::clamp(glm::vec4(params[0], params[1], params[2], params[3]), glm::vec4(0), glm::vec4(1));
      return;
    case GL_FOG_COORDINATE_SOURCE_EXT: {
      const auto source = GLenum(GLint(params[0]));
      if (source != GL_FOG_COORDINATE_EXT && source != GL_FRAGMENT_DEPTH_EXT) return ctx->set_error(GL_INVALID_ENUM);
      ctx->touch();
      fog.coordinate_source = source;
      return;
    }
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}

void set_fog_coord(float value) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, set_fog_coord(value));
  ctx->attributes().current.fog_coord = value;
}

}  // namespace

void apply_fragment_state(const Attributes& a, const DrawableBuffers& buffers, render::DrawState& s) {
  s.depth_test = a.depth.test && buffers.depth;
  s.depth_func = static_cast<render::CompareFunc>(a.depth.func - GL_NEVER);

  render::Stencil& stencil = s.stencil;
  stencil.enabled = a.stencil.test && buffers.stencil;
  stencil.func = static_cast<render::CompareFunc>(a.stencil.func - GL_NEVER);
  stencil.reference = std::uint8_t(stencil_reference(a, buffers));
  stencil.value_mask = std::uint8_t(a.stencil.value_mask & 0xffu);
  stencil.write_mask = std::uint8_t(a.stencil.write_mask & 0xffu);
  stencil.fail = to_stencil_op(a.stencil.fail);
  stencil.depth_fail = to_stencil_op(a.stencil.depth_fail);
  stencil.depth_pass = to_stencil_op(a.stencil.depth_pass);

  render::Fog& fog = s.fog;
  fog.enabled = a.fog.enabled;
  fog.mode = a.fog.mode == GL_LINEAR ? render::FogMode::linear
             : a.fog.mode == GL_EXP2 ? render::FogMode::exp2
                                     : render::FogMode::exp;
  fog.density = float(a.fog.density);
  fog.start = float(a.fog.start);
  fog.end = float(a.fog.end);
  fog.color = a.fog.color;
  fog.from_depth = a.fog.coordinate_source == GL_FRAGMENT_DEPTH_EXT;
  s.current_fog_coord = a.current.fog_coord;

  s.logic_op_enabled = a.color.logic_op;
  s.logic_op = static_cast<render::LogicOp>(a.color.logic_op_mode - GL_CLEAR);
}

bool query_fragment_state(const Context& ctx, GLenum pname, std::vector<double>& out) {
  const Attributes& a = ctx.attributes();
  const DrawableBuffers& buffers = ctx.buffers();
  auto push_vec = [&](const glm::vec4& v) {
    for (int i = 0; i < 4; ++i) out.push_back(v[i]);
  };
  switch (pname) {
    case GL_DEPTH_BITS: out.push_back(buffers.depth ? 24 : 0); return true;
    case GL_FOG_MODE: out.push_back(a.fog.mode); return true;
    case GL_FOG_DENSITY: out.push_back(a.fog.density); return true;
    case GL_FOG_START: out.push_back(a.fog.start); return true;
    case GL_FOG_END: out.push_back(a.fog.end); return true;
    case GL_FOG_INDEX: out.push_back(0); return true;
    case GL_FOG_COLOR: push_vec(a.fog.color); return true;
    case GL_FOG_HINT: out.push_back(a.fog_hint); return true;
    case GL_FOG_COORDINATE_SOURCE_EXT: out.push_back(a.fog.coordinate_source); return true;
    case GL_CURRENT_FOG_COORDINATE_EXT: out.push_back(a.current.fog_coord); return true;
    case GL_STENCIL_BITS: out.push_back(buffers.stencil ? stencil_bits : 0); return true;
    case GL_STENCIL_FUNC: out.push_back(a.stencil.func); return true;
    case GL_STENCIL_REF: out.push_back(stencil_reference(a, buffers)); return true;
    // The masks as Mesa reports them: the bits of an 8-bit buffer.
    case GL_STENCIL_VALUE_MASK: out.push_back(a.stencil.value_mask & 0xffu); return true;
    case GL_STENCIL_WRITEMASK: out.push_back(a.stencil.write_mask & 0xffu); return true;
    case GL_STENCIL_FAIL: out.push_back(a.stencil.fail); return true;
    case GL_STENCIL_PASS_DEPTH_FAIL: out.push_back(a.stencil.depth_fail); return true;
    case GL_STENCIL_PASS_DEPTH_PASS: out.push_back(a.stencil.depth_pass); return true;
    case GL_STENCIL_CLEAR_VALUE: out.push_back(a.stencil.clear); return true;
    case GL_ACCUM_RED_BITS:
    case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS: out.push_back(buffers.accum ? accum_bits : 0); return true;
    case GL_ACCUM_CLEAR_VALUE: push_vec(a.accum.clear); return true;
    case GL_LOGIC_OP_MODE: out.push_back(a.color.logic_op_mode); return true;
    default: return false;
  }
}

}  // namespace glint::gl

using namespace glint;
using namespace glint::gl;

extern "C" {

// glFogf and glFogi pass one value, as Mesa's do: GL_FOG_COLOR through
// them sets the colour (value, 0, 0, 0).
void glFogf(GLenum pname, GLfloat param) {
  const GLfloat params[4] = {param, 0, 0, 0};
  set_fog(pname, params);
}
void glFogi(GLenum pname, GLint param) { glFogf(pname, GLfloat(param)); }
void glFogfv(GLenum pname, const GLfloat* params) { set_fog(pname, params); }
void glFogiv(GLenum pname, const GLint* params) {
  GLfloat values[4] = {0, 0, 0, 0};
  if (pname == GL_FOG_COLOR) {
    for (int i = 0; i < 4; ++i) values[i] = integer_to_float(params[i]);
  } else {
    values[0] = GLfloat(params[0]);
  }
  set_fog(pname, values);
}

void glFogCoordfEXT(GLfloat coord) { set_fog_coord(coord); }
void glFogCoordfvEXT(const GLfloat* coord) { set_fog_coord(coord[0]); }
void glFogCoorddEXT(GLdouble coord) { set_fog_coord(float(coord)); }
void glFogCoorddvEXT(const GLdouble* coord) { set_fog_coord(float(coord[0])); }

void glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glStencilFunc(func, ref, mask));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (func < GL_NEVER || func > GL_ALWAYS) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  StencilState& s = ctx->attributes().stencil;
  s.func = func;
  s.reference = ref;
  s.value_mask = mask;
}
void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glStencilOp(fail, zfail, zpass));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (!valid_stencil_op(fail) || !valid_stencil_op(zfail) || !valid_stencil_op(zpass))
    return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  StencilState& s = ctx->attributes().stencil;
  s.fail = fail;
  s.depth_fail = zfail;
  s.depth_pass = zpass;
}
void glStencilMask(GLuint mask) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glStencilMask(mask));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  ctx->attributes().stencil.write_mask = mask;
}
void glClearStencil(GLint s) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glClearStencil(s));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->attributes().stencil.clear = s;
}

void glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glClearAccum(red, green, blue, alpha));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->attributes().accum.clear = glm::clamp(glm::vec4(red, green, blue, alpha), glm::vec4(-1), glm::vec4(1));
}
void glAccum(GLenum op, GLfloat value) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glAccum(op, value));
  GLINT_OUTSIDE_BEGIN(ctx);
  render::AccumOp accum_op;
  switch (op) {
    case GL_ACCUM: accum_op = render::AccumOp::accum; break;
    case GL_LOAD: accum_op = render::AccumOp::load; break;
    case GL_ADD: accum_op = render::AccumOp::add; break;
    case GL_MULT: accum_op = render::AccumOp::mult; break;
    case GL_RETURN: accum_op = render::AccumOp::return_; break;
    default: return ctx->set_error(GL_INVALID_ENUM);
  }
  if (!ctx->buffers().accum) return ctx->set_error(GL_INVALID_OPERATION);
  ctx->flush();
  if (ctx->render_mode() != GL_RENDER) return;
  // Over the framebuffer, or with GL_SCISSOR_TEST the scissor box within it (as Mesa's _Xmin .. _Ymax).
  render::Framebuffer& fb = ctx->framebuffer();
  const render::PixelBox whole{0, 0, fb.width(), fb.height()};
  const Attributes& a = ctx->attributes();
  const render::PixelBox box = a.scissor.test ? render::pixels_within(a.scissor.box, 1, whole) : whole;
  const glm::bvec4& w = a.color.write;
  const std::uint32_t write =
      (w.r ? 0xffu : 0u) | (w.g ? 0xff00u : 0u) | (w.b ? 0xff0000u : 0u) | (w.a ? 0xff000000u : 0u);
  fb.accumulate(accum_op, value, box.x0, box.y0, box.x1, box.y1, write);
}

void glLogicOp(GLenum opcode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glLogicOp(opcode));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (opcode < GL_CLEAR || opcode > GL_SET) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  ctx->attributes().color.logic_op_mode = opcode;
}

}  // extern "C"
