// The texture environment (Mesa's texenv.c): glTexEnv and glGetTexEnv, with
// GL 1.3's GL_ADD and GL_COMBINE, and its translation for the render layer.
#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "entry.h"

namespace glint::gl {
namespace {

render::CombineFunction to_function(GLenum f) {
  switch (f) {
    case GL_REPLACE: return render::CombineFunction::replace;
    case GL_ADD: return render::CombineFunction::add;
    case GL_ADD_SIGNED: return render::CombineFunction::add_signed;
    case GL_INTERPOLATE: return render::CombineFunction::interpolate;
    case GL_SUBTRACT: return render::CombineFunction::subtract;
    case GL_DOT3_RGB: return render::CombineFunction::dot3_rgb;
    case GL_DOT3_RGBA: return render::CombineFunction::dot3_rgba;
    default: return render::CombineFunction::modulate;
  }
}

// A source of unit `own`'s combiner: GL_TEXTUREi of another unit is the crossbar's.
render::CombineSource to_source(GLenum source, int own) {
  switch (source) {
    case GL_CONSTANT: return render::CombineSource::constant;
    case GL_PRIMARY_COLOR: return render::CombineSource::primary_color;
    case GL_PREVIOUS: return render::CombineSource::previous;
    case GL_TEXTURE: return render::CombineSource::texture;
    default: {
      const int unit = int(source - GL_TEXTURE0);
      return unit == own ? render::CombineSource::texture : render::unit_texture_source(unit);
    }
  }
}

render::CombineOperand to_operand(GLenum operand) {
  switch (operand) {
    case GL_ONE_MINUS_SRC_COLOR: return render::CombineOperand::one_minus_src_color;
    case GL_SRC_ALPHA: return render::CombineOperand::src_alpha;
    case GL_ONE_MINUS_SRC_ALPHA: return render::CombineOperand::one_minus_src_alpha;
    default: return render::CombineOperand::src_color;
  }
}

// Which of GL_COMBINE's three arguments a GL_SOURCEn_* or GL_OPERANDn_* name is, or -1.
int argument(GLenum pname, GLenum first) { return pname >= first && pname < first + 3 ? int(pname - first) : -1; }

// Sets one combiner value, as Mesa's set_combiner_mode, _source, _operand
// and _scale check it; false (with the error set) for a bad name or value.
bool set_combine(Context& ctx, CombineState& c, GLenum pname, float value) {
  const auto e = GLenum(GLint(value));
  int k = -1;
  switch (pname) {
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA: {
      const bool valid = e == GL_REPLACE || e == GL_MODULATE || e == GL_ADD || e == GL_ADD_SIGNED ||
                         e == GL_INTERPOLATE || e == GL_SUBTRACT ||
                         (pname == GL_COMBINE_RGB && (e == GL_DOT3_RGB || e == GL_DOT3_RGBA));
      if (!valid) break;
      (pname == GL_COMBINE_RGB ? c.rgb : c.alpha) = e;
      return true;
    }
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      if (value != 1.0f && value != 2.0f && value != 4.0f) {
        ctx.set_error(GL_INVALID_VALUE);
        return false;
      }
      (pname == GL_RGB_SCALE ? c.rgb_scale : c.alpha_scale) = value;
      return true;
    default: break;
  }
  if ((k = argument(pname, GL_SOURCE0_RGB)) >= 0 || (k = argument(pname, GL_SOURCE0_ALPHA)) >= 0) {
    // GL_TEXTUREi of any unit (GL 1.4, ARB_texture_env_crossbar), as Mesa accepts it.
    const bool unit_texture = e >= GL_TEXTURE0 && e < GLenum(GL_TEXTURE0 + max_texture_units);
    if (e == GL_TEXTURE || unit_texture || e == GL_CONSTANT || e == GL_PRIMARY_COLOR || e == GL_PREVIOUS) {
      (pname < GL_SOURCE0_ALPHA ? c.source_rgb : c.source_alpha)[std::size_t(k)] = e;
      return true;
    }
  } else if ((k = argument(pname, GL_OPERAND0_RGB)) >= 0) {
    if (e == GL_SRC_COLOR || e == GL_ONE_MINUS_SRC_COLOR || e == GL_SRC_ALPHA || e == GL_ONE_MINUS_SRC_ALPHA) {
      c.operand_rgb[std::size_t(k)] = e;
      return true;
    }
  } else if ((k = argument(pname, GL_OPERAND0_ALPHA)) >= 0) {
    if (e == GL_SRC_ALPHA || e == GL_ONE_MINUS_SRC_ALPHA) {
      c.operand_alpha[std::size_t(k)] = e;
      return true;
    }
  }
  ctx.set_error(GL_INVALID_ENUM);
  return false;
}

void tex_env(GLenum target, GLenum pname, std::array<float, 4> p) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, tex_env(target, pname, p));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (target != GL_TEXTURE_ENV) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  TextureUnitState& unit = ctx->attributes().texture.unit();
  if (pname == GL_TEXTURE_ENV_MODE) {
    const auto mode = GLenum(p[0]);
    if (mode != GL_MODULATE && mode != GL_DECAL && mode != GL_BLEND && mode != GL_REPLACE && mode != GL_ADD &&
        mode != GL_COMBINE)
      return ctx->set_error(GL_INVALID_ENUM);
    unit.env_mode = mode;
  } else if (pname == GL_TEXTURE_ENV_COLOR) {
    unit.env_color = glm::clamp(glm::vec4(p[0], p[1], p[2], p[3]), 0.0f, 1.0f);
  } else {
    set_combine(*ctx, unit.combine, pname, p[0]);
  }
}

// glGetTexEnv's values; false, with the error set, for a bad target or name.
bool env_parameter(GLenum target, GLenum pname, std::array<float, 4>& out, int& count) {
  GLINT_CONTEXT_OR(ctx, false);
  if (ctx->refuse_inside_begin()) return false;
  if (target != GL_TEXTURE_ENV) {
    ctx->set_error(GL_INVALID_ENUM);
    return false;
  }
  const TextureUnitState& unit = ctx->attributes().texture.unit();
  const CombineState& c = unit.combine;
  count = 1;
  int k = -1;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: out[0] = float(unit.env_mode); return true;
    case GL_TEXTURE_ENV_COLOR:
      out = {unit.env_color.r, unit.env_color.g, unit.env_color.b, unit.env_color.a};
      count = 4;
      return true;
    case GL_COMBINE_RGB: out[0] = float(c.rgb); return true;
    case GL_COMBINE_ALPHA: out[0] = float(c.alpha); return true;
    case GL_RGB_SCALE: out[0] = c.rgb_scale; return true;
    case GL_ALPHA_SCALE: out[0] = c.alpha_scale; return true;
    default: break;
  }
  if ((k = argument(pname, GL_SOURCE0_RGB)) >= 0) {
    out[0] = float(c.source_rgb[std::size_t(k)]);
  } else if ((k = argument(pname, GL_SOURCE0_ALPHA)) >= 0) {
    out[0] = float(c.source_alpha[std::size_t(k)]);
  } else if ((k = argument(pname, GL_OPERAND0_RGB)) >= 0) {
    out[0] = float(c.operand_rgb[std::size_t(k)]);
  } else if ((k = argument(pname, GL_OPERAND0_ALPHA)) >= 0) {
    out[0] = float(c.operand_alpha[std::size_t(k)]);
  } else {
    ctx->set_error(GL_INVALID_ENUM);
    return false;
  }
  return true;
}

}  // namespace

render::TextureEnv texture_env(const TextureUnitState& unit, int index) {
  render::TextureEnv env;
  switch (unit.env_mode) {
    case GL_REPLACE: env.mode = render::TextureEnvMode::replace; break;
    case GL_DECAL: env.mode = render::TextureEnvMode::decal; break;
    case GL_BLEND: env.mode = render::TextureEnvMode::blend; break;
    case GL_ADD: env.mode = render::TextureEnvMode::add; break;
    case GL_COMBINE: env.mode = render::TextureEnvMode::combine; break;
    default: env.mode = render::TextureEnvMode::modulate; break;
  }
  env.color = unit.env_color;
  const CombineState& c = unit.combine;
  env.combine.rgb = to_function(c.rgb);
  env.combine.alpha = to_function(c.alpha);
  for (std::size_t k = 0; k < 3; ++k) {
    env.combine.rgb_source[k] = to_source(c.source_rgb[k], index);
    env.combine.alpha_source[k] = to_source(c.source_alpha[k], index);
    env.combine.rgb_operand[k] = to_operand(c.operand_rgb[k]);
    env.combine.alpha_operand[k] = to_operand(c.operand_alpha[k]);
  }
  env.combine.rgb_scale = c.rgb_scale;
  env.combine.alpha_scale = c.alpha_scale;
  return env;
}

}  // namespace glint::gl

using namespace glint::gl;

extern "C" {

void glTexEnvi(GLenum target, GLenum pname, GLint param) { tex_env(target, pname, {float(param), 0, 0, 0}); }
void glTexEnvf(GLenum target, GLenum pname, GLfloat param) { tex_env(target, pname, {param, 0, 0, 0}); }
void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* p) {
  if (pname == GL_TEXTURE_ENV_COLOR) return tex_env(target, pname, {p[0], p[1], p[2], p[3]});
  tex_env(target, pname, {p[0], 0, 0, 0});
}
void glTexEnviv(GLenum target, GLenum pname, const GLint* p) {
  if (pname == GL_TEXTURE_ENV_COLOR)
    return tex_env(target, pname,
                   {float(p[0] / 2147483647.0), float(p[1] / 2147483647.0), float(p[2] / 2147483647.0),
                    float(p[3] / 2147483647.0)});
  tex_env(target, pname, {float(p[0]), 0, 0, 0});
}
void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  std::array<float, 4> values{};
  int count = 0;
  if (env_parameter(target, pname, values, count)) std::copy_n(values.begin(), count, params);
}
void glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  std::array<float, 4> values{};
  int count = 0;
  if (!env_parameter(target, pname, values, count)) return;
  if (pname == GL_TEXTURE_ENV_COLOR) {  // colours map [0, 1] onto the integers' range, as glGetIntegerv
    for (int i = 0; i < 4; ++i) params[i] = GLint(std::lround(double(values[std::size_t(i)]) * 2147483647.0));
  } else {
    params[0] = GLint(values[0]);
  }
}

}  // extern "C"
