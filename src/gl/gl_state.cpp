// glEnable and friends, glGet*, glGetError, the framebuffer and rasterization state.
#include <GL/gl.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "entry.h"
#include "gl_pixels.h"

namespace glint::gl {

void (*flush_hook)() = nullptr;

namespace {

// Capabilities glint accepts but does not implement: glIsEnabled reports
// them, and enabling one says once that the picture will not show it.
struct Unsupported {
  GLenum cap;
  const char* name;
};
constexpr Unsupported unsupported_caps[] = {
    {GL_INDEX_LOGIC_OP, "GL_INDEX_LOGIC_OP"},
};

std::set<GLenum>& unsupported_enabled() {
  static std::set<GLenum> caps;
  return caps;
}

// The flag of a capability, in the attribute group GL assigns it.
bool* capability(Context& ctx, GLenum cap) {
  Attributes& a = ctx.attributes();
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + max_lights) return &a.lighting.light_enabled[cap - GL_LIGHT0];
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + max_clip_planes)
    return &a.transform.clip_enabled[cap - GL_CLIP_PLANE0];
  if (cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4) {
    // GL's map enums are ordered colour, index, normal, texture 1-4, vertex 3, 4.
    static constexpr geometry::MapTarget order[] = {
        geometry::MapTarget::color4,         geometry::MapTarget::index,          geometry::MapTarget::normal,
        geometry::MapTarget::texture_coord1, geometry::MapTarget::texture_coord2, geometry::MapTarget::texture_coord3,
        geometry::MapTarget::texture_coord4, geometry::MapTarget::vertex3,        geometry::MapTarget::vertex4};
    return &a.eval.map1[int(order[cap - GL_MAP1_COLOR_4])];
  }
  if (cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4) {
    static constexpr geometry::MapTarget order[] = {
        geometry::MapTarget::color4,         geometry::MapTarget::index,          geometry::MapTarget::normal,
        geometry::MapTarget::texture_coord1, geometry::MapTarget::texture_coord2, geometry::MapTarget::texture_coord3,
        geometry::MapTarget::texture_coord4, geometry::MapTarget::vertex3,        geometry::MapTarget::vertex4};
    return &a.eval.map2[int(order[cap - GL_MAP2_COLOR_4])];
  }
  if (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q)
    return &a.texture.unit().texgen.coordinates[cap - GL_TEXTURE_GEN_S].enabled;
  if (const auto target = texture_target_index(cap)) return &a.texture.unit().enabled[std::size_t(*target)];
  switch (cap) {
    case GL_LIGHTING: return &a.lighting.enabled;
    case GL_DEPTH_TEST: return &a.depth.test;
    case GL_CULL_FACE: return &a.polygon.cull;
    case GL_NORMALIZE: return &a.transform.normalize;
    case GL_RESCALE_NORMAL: return &a.transform.rescale_normal;
    case GL_COLOR_MATERIAL: return &a.lighting.color_material;
    case GL_AUTO_NORMAL: return &a.eval.auto_normal;
    case GL_BLEND: return &a.color.blend;
    case GL_DITHER: return &a.color.dither;
    case GL_SCISSOR_TEST: return &a.scissor.test;
    case GL_ALPHA_TEST: return &a.color.alpha_test;
    case GL_POLYGON_OFFSET_FILL: return &a.polygon.offset_fill;
    case GL_POLYGON_OFFSET_LINE: return &a.polygon.offset_line;
    case GL_POLYGON_OFFSET_POINT: return &a.polygon.offset_point;
    case GL_LINE_STIPPLE: return &a.line.stipple;
    case GL_POLYGON_STIPPLE: return &a.polygon.stipple;
    case GL_LINE_SMOOTH: return &a.line.smooth;
    case GL_POINT_SMOOTH: return &a.point_smooth;
    case GL_POLYGON_SMOOTH: return &a.polygon.smooth;
    case GL_FOG: return &a.fog.enabled;
    case GL_STENCIL_TEST: return &a.stencil.test;
    case GL_COLOR_LOGIC_OP: return &a.color.logic_op;
    case GL_MULTISAMPLE: return &a.multisample.enabled;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: return &a.multisample.alpha_to_coverage;
    case GL_SAMPLE_ALPHA_TO_ONE: return &a.multisample.alpha_to_one;
    case GL_SAMPLE_COVERAGE: return &a.multisample.coverage;
    default: return nullptr;
  }
}

void set_capability(GLenum cap, bool on) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, on ? glEnable(cap) : glDisable(cap));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (bool* flag = capability(*ctx, cap)) {
    if (*flag != on) ctx->touch();
    // Mesa does not apply the current colour when colour material is enabled (LightingState).
    if (cap == GL_COLOR_MATERIAL && on && !*flag) ctx->attributes().lighting.material_holds_color = false;
    *flag = on;
    return;
  }
  for (const Unsupported& u : unsupported_caps) {
    if (u.cap != cap) continue;
    if (on) {
      unsupported_enabled().insert(cap);
      diagnostic(std::string("glEnable(") + u.name + "): not implemented; drawing as if it were disabled");
    } else {
      unsupported_enabled().erase(cap);
    }
    return;
  }
  ctx->set_error(GL_INVALID_ENUM);
}

bool is_color_query(GLenum pname) {
  switch (pname) {
    case GL_CURRENT_COLOR:
    case GL_CURRENT_RASTER_COLOR:
    case GL_COLOR_CLEAR_VALUE:
    case GL_LIGHT_MODEL_AMBIENT:
    case GL_FOG_COLOR:
    case GL_ACCUM_CLEAR_VALUE: return true;
    default: return false;
  }
}

void push_matrix_values(const glm::mat4& m, std::vector<double>& out) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(m[c][r]);
}

void push_vec(const glm::vec4& v, std::vector<double>& out) {
  for (int i = 0; i < 4; ++i) out.push_back(v[i]);
}

// The values of a glGet query, false for an unknown name.
bool query(Context& ctx, GLenum pname, std::vector<double>& out) {
  const Attributes& a = ctx.attributes();
  if (bool* flag = capability(ctx, pname)) {
    out.push_back(*flag ? 1 : 0);
    return true;
  }
  if (query_fragment_state(ctx, pname, out)) return true;
  if (query_multisample_state(ctx, pname, out)) return true;
  switch (pname) {
    case GL_MATRIX_MODE: out.push_back(a.transform.matrix_mode); return true;
    case GL_MODELVIEW_MATRIX: push_matrix_values(ctx.modelview(), out); return true;
    case GL_PROJECTION_MATRIX: push_matrix_values(ctx.projection(), out); return true;
    case GL_TEXTURE_MATRIX: push_matrix_values(ctx.texture_matrix(), out); return true;
    case GL_MODELVIEW_STACK_DEPTH: out.push_back(double(ctx.modelview_depth())); return true;
    case GL_PROJECTION_STACK_DEPTH: out.push_back(double(ctx.projection_depth())); return true;
    case GL_TEXTURE_STACK_DEPTH: out.push_back(double(ctx.texture_depth())); return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH: out.push_back(modelview_stack_depth); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH: out.push_back(projection_stack_depth); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH: out.push_back(texture_stack_depth); return true;
    case GL_MAX_ATTRIB_STACK_DEPTH: out.push_back(attrib_stack_depth); return true;
    case GL_ATTRIB_STACK_DEPTH: out.push_back(ctx.attrib_depth()); return true;
    case GL_RENDER_MODE: out.push_back(ctx.render_mode()); return true;
    case GL_NAME_STACK_DEPTH: out.push_back(double(ctx.selection().names.size())); return true;
    case GL_MAX_NAME_STACK_DEPTH: out.push_back(name_stack_depth); return true;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: out.push_back(attrib_stack_depth); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: out.push_back(ctx.client_attrib_depth()); return true;
    case GL_MAX_LIGHTS: out.push_back(max_lights); return true;
    case GL_MAX_TEXTURE_SIZE: out.push_back(max_texture_size); return true;
    case GL_MAX_EVAL_ORDER: out.push_back(geometry::max_eval_order); return true;
    case GL_MAX_LIST_NESTING: out.push_back(max_list_nesting); return true;
    case GL_MAX_VIEWPORT_DIMS: out = {double(render::max_image_side), double(render::max_image_side)}; return true;
    case GL_VIEWPORT: {
      const render::Viewport& v = a.viewport.viewport;
      out = {double(v.x), double(v.y), double(v.width), double(v.height)};
      return true;
    }
    case GL_DEPTH_RANGE: out = {a.viewport.depth_near, a.viewport.depth_far}; return true;
    case GL_SCISSOR_BOX: {
      const render::Viewport& b = a.scissor.box;
      out = {double(b.x), double(b.y), double(b.width), double(b.height)};
      return true;
    }
    case GL_CURRENT_COLOR: push_vec(a.current.color, out); return true;
    case GL_CURRENT_NORMAL: out = {a.current.normal.x, a.current.normal.y, a.current.normal.z}; return true;
    case GL_CURRENT_TEXTURE_COORDS: push_vec(a.current.texcoord[std::size_t(a.texture.active)], out); return true;
    case GL_ACTIVE_TEXTURE: out.push_back(GL_TEXTURE0 + a.texture.active); return true;
    case GL_CLIENT_ACTIVE_TEXTURE: out.push_back(GL_TEXTURE0 + ctx.client().client_active_texture); return true;
    case GL_MAX_TEXTURE_UNITS: out.push_back(max_texture_units); return true;
    case GL_MAX_3D_TEXTURE_SIZE: out.push_back(max_3d_texture_size); return true;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: out.push_back(max_texture_size); return true;
    case GL_CURRENT_RASTER_POSITION: push_vec(a.current.raster_position, out); return true;
    case GL_CURRENT_RASTER_POSITION_VALID: out.push_back(a.current.raster_valid ? 1 : 0); return true;
    case GL_CURRENT_RASTER_COLOR: push_vec(a.current.raster_color, out); return true;
    case GL_COLOR_CLEAR_VALUE: push_vec(a.color.clear, out); return true;
    case GL_DEPTH_CLEAR_VALUE: out.push_back(a.depth.clear); return true;
    case GL_DEPTH_FUNC: out.push_back(a.depth.func); return true;
    case GL_DEPTH_WRITEMASK: out.push_back(a.depth.mask ? 1 : 0); return true;
    case GL_ALPHA_TEST_FUNC: out.push_back(a.color.alpha_func); return true;
    case GL_POLYGON_OFFSET_FACTOR: out.push_back(a.polygon.offset_factor); return true;
    case GL_POLYGON_OFFSET_UNITS: out.push_back(a.polygon.offset_units); return true;
    case GL_ALPHA_TEST_REF: out.push_back(a.color.alpha_reference); return true;
    case GL_COLOR_WRITEMASK:
      out = {a.color.write.r ? 1.0 : 0.0, a.color.write.g ? 1.0 : 0.0, a.color.write.b ? 1.0 : 0.0,
             a.color.write.a ? 1.0 : 0.0};
      return true;
    case GL_SHADE_MODEL: out.push_back(a.lighting.shade_model); return true;
    case GL_CULL_FACE_MODE: out.push_back(a.polygon.cull_face); return true;
    case GL_FRONT_FACE: out.push_back(a.polygon.front_face); return true;
    case GL_POLYGON_MODE: out = {double(a.polygon.mode_front), double(a.polygon.mode_back)}; return true;
    case GL_LINE_WIDTH: out.push_back(a.line_width); return true;
    case GL_POINT_SIZE: out.push_back(a.point_size); return true;
    // llvmpipe's limits (the smooth and aliased ranges are the same there).
    case GL_LINE_WIDTH_RANGE:
    case GL_POINT_SIZE_RANGE: out = {1, 255}; return true;
    case GL_LINE_WIDTH_GRANULARITY:
    case GL_POINT_SIZE_GRANULARITY: out.push_back(0.1); return true;
    case GL_LINE_STIPPLE_PATTERN: out.push_back(a.line.stipple_pattern); return true;
    case GL_LINE_STIPPLE_REPEAT: out.push_back(a.line.stipple_factor); return true;
    case GL_MAX_CLIP_PLANES: out.push_back(max_clip_planes); return true;
    case GL_LIGHT_MODEL_AMBIENT: push_vec(a.lighting.model.ambient, out); return true;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: out.push_back(a.lighting.model.local_viewer ? 1 : 0); return true;
    case GL_LIGHT_MODEL_TWO_SIDE: out.push_back(a.lighting.model.two_sided ? 1 : 0); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      out.push_back(a.lighting.model.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
      return true;
    case GL_COLOR_MATERIAL_FACE: out.push_back(a.lighting.color_material_face); return true;
    case GL_COLOR_MATERIAL_PARAMETER: out.push_back(a.lighting.color_material_mode); return true;
    case GL_BLEND_SRC: out.push_back(a.color.blend_source); return true;
    case GL_BLEND_DST: out.push_back(a.color.blend_destination); return true;
    case GL_LIST_BASE: out.push_back(a.list_base); return true;
    case GL_LIST_INDEX: out.push_back(ctx.list_index()); return true;
    case GL_LIST_MODE: out.push_back(ctx.list_mode()); return true;
    case GL_TEXTURE_BINDING_1D: out.push_back(a.texture.unit().bound[0]); return true;
    case GL_TEXTURE_BINDING_2D: out.push_back(a.texture.unit().bound[1]); return true;
    case GL_TEXTURE_BINDING_3D: out.push_back(a.texture.unit().bound[2]); return true;
    case GL_TEXTURE_BINDING_CUBE_MAP: out.push_back(a.texture.unit().bound[3]); return true;
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS:
    case GL_ALPHA_BITS: out.push_back(8); return true;
    case GL_INDEX_MODE:
    case GL_STEREO:
    case GL_AUX_BUFFERS: out.push_back(0); return true;
    case GL_SUBPIXEL_BITS: out.push_back(8); return true;
    case GL_RGBA_MODE:
    case GL_DOUBLEBUFFER: out.push_back(1); return true;
    case GL_PACK_ALIGNMENT: out.push_back(ctx.client().pack_alignment); return true;
    case GL_UNPACK_ALIGNMENT: out.push_back(ctx.client().unpack_alignment); return true;
    case GL_PACK_ROW_LENGTH: out.push_back(ctx.client().pack_row_length); return true;
    case GL_UNPACK_ROW_LENGTH: out.push_back(ctx.client().unpack_row_length); return true;
    case GL_VERTEX_ARRAY: out.push_back(ctx.client().vertex.enabled); return true;
    case GL_NORMAL_ARRAY: out.push_back(ctx.client().normal.enabled); return true;
    case GL_COLOR_ARRAY: out.push_back(ctx.client().color.enabled); return true;
    case GL_TEXTURE_COORD_ARRAY:
      out.push_back(ctx.client().texcoord[std::size_t(ctx.client().client_active_texture)].enabled);
      return true;
    default: break;
  }
  if (query_pixel_state(ctx, pname, out)) return true;
  for (const Unsupported& u : unsupported_caps) {
    if (u.cap == pname) {
      out.push_back(unsupported_enabled().count(pname) != 0 ? 1 : 0);
      return true;
    }
  }
  return false;
}

template <class T, class Convert>
void get(GLenum pname, T* params, Convert convert) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  std::vector<double> values;
  if (!query(*ctx, pname, values)) return ctx->set_error(GL_INVALID_ENUM);
  const bool color = is_color_query(pname);
  for (std::size_t i = 0; i < values.size(); ++i) params[i] = convert(values[i], color);
}

}  // namespace
}  // namespace glint::gl

using namespace glint;
using namespace glint::gl;

extern "C" {

void glEnable(GLenum cap) { set_capability(cap, true); }
void glDisable(GLenum cap) { set_capability(cap, false); }

GLboolean glIsEnabled(GLenum cap) {
  GLINT_CONTEXT_OR(ctx, GL_FALSE);
  if (ctx->refuse_inside_begin()) return GL_FALSE;
  if (bool* flag = capability(*ctx, cap)) return *flag ? GL_TRUE : GL_FALSE;
  const ClientState& c = ctx->client();
  switch (cap) {
    case GL_VERTEX_ARRAY: return c.vertex.enabled ? GL_TRUE : GL_FALSE;
    case GL_NORMAL_ARRAY: return c.normal.enabled ? GL_TRUE : GL_FALSE;
    case GL_COLOR_ARRAY: return c.color.enabled ? GL_TRUE : GL_FALSE;
    case GL_TEXTURE_COORD_ARRAY: return c.texcoord[std::size_t(c.client_active_texture)].enabled ? GL_TRUE : GL_FALSE;
    default: break;
  }
  for (const Unsupported& u : unsupported_caps)
    if (u.cap == cap) return unsupported_enabled().count(cap) != 0 ? GL_TRUE : GL_FALSE;
  ctx->set_error(GL_INVALID_ENUM);
  return GL_FALSE;
}

void glGetBooleanv(GLenum pname, GLboolean* params) {
  get(pname, params, [](double v, bool) -> GLboolean { return v != 0 ? GL_TRUE : GL_FALSE; });
}
void glGetIntegerv(GLenum pname, GLint* params) {
  get(pname, params, [](double v, bool color) -> GLint {
    // Colours map [-1, 1] linearly onto the integers, as GL specifies.
    if (color) return GLint(std::llround(std::clamp(v, -1.0, 1.0) * double(INT_MAX)));
    return GLint(std::llround(v));
  });
}
void glGetFloatv(GLenum pname, GLfloat* params) {
  get(pname, params, [](double v, bool) { return GLfloat(v); });
}
void glGetDoublev(GLenum pname, GLdouble* params) {
  get(pname, params, [](double v, bool) { return v; });
}

GLenum glGetError(void) {
  GLINT_CONTEXT_OR(ctx, GL_NO_ERROR);
  if (ctx->inside_begin()) return GL_INVALID_OPERATION;
  return ctx->take_error();
}

const GLubyte* glGetString(GLenum name) {
  GLINT_CONTEXT_OR(ctx, nullptr);
  switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte*>("glint");
    case GL_RENDERER: return reinterpret_cast<const GLubyte*>("glint software rasterizer");
    case GL_VERSION: return reinterpret_cast<const GLubyte*>("1.1 glint");
    case GL_EXTENSIONS:
      // Only what is implemented whole (GLEW's flags read this, GL/glew.h).
      return reinterpret_cast<const GLubyte*>(
          "GL_WIN_phong_shading GL_ARB_depth_texture GL_ARB_multisample GL_ARB_multitexture GL_ARB_point_parameters "
          "GL_ARB_shadow GL_ARB_texture_cube_map GL_ARB_texture_env_add GL_ARB_texture_env_combine "
          "GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 "
          "GL_ARB_window_pos GL_EXT_bgra GL_EXT_draw_range_elements GL_EXT_fog_coord GL_EXT_multi_draw_arrays "
          "GL_EXT_point_parameters GL_EXT_stencil_wrap GL_EXT_texture3D GL_EXT_texture_cube_map "
          "GL_EXT_texture_env_add GL_EXT_texture_env_combine");
    default: ctx->set_error(GL_INVALID_ENUM); return nullptr;
  }
}

void glHint(GLenum target, GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glHint(target, mode));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return ctx->set_error(GL_INVALID_ENUM);
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT:
    case GL_POINT_SMOOTH_HINT:
    case GL_LINE_SMOOTH_HINT:
    case GL_POLYGON_SMOOTH_HINT: return;  // glint always interpolates with perspective correction
    // Kept for glGet only: Mesa's fog is per fragment whatever the hint.
    case GL_FOG_HINT: ctx->attributes().fog_hint = mode; return;
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}

void glFlush(void) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->flush();
  if (flush_hook != nullptr) flush_hook();
}
void glFinish(void) { glFlush(); }

void glPushAttrib(GLbitfield mask) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPushAttrib(mask));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->push_attrib(mask);
}
void glPopAttrib(void) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPopAttrib());
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->pop_attrib();
}

void glClear(GLbitfield mask) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glClear(mask));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->clear(mask);
}
void glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glClearColor(red, green, blue, alpha));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->attributes().color.clear = glm::clamp(glm::vec4(red, green, blue, alpha), glm::vec4(0), glm::vec4(1));
}
void glClearDepth(GLclampd depth) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glClearDepth(depth));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->attributes().depth.clear = std::clamp(depth, 0.0, 1.0);
}
void glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glViewport(x, y, width, height));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (width < 0 || height < 0) return ctx->set_error(GL_INVALID_VALUE);
  ctx->touch();
  ctx->attributes().viewport.viewport = {x, y, std::min(width, GLsizei(render::max_image_side)),
                                         std::min(height, GLsizei(render::max_image_side))};
}
void glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glScissor(x, y, width, height));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (width < 0 || height < 0) return ctx->set_error(GL_INVALID_VALUE);
  ctx->touch();
  ctx->attributes().scissor.box = {x, y, width, height};
}
void glDepthRange(GLclampd near_val, GLclampd far_val) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glDepthRange(near_val, far_val));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  ctx->attributes().viewport.depth_near = std::clamp(near_val, 0.0, 1.0);
  ctx->attributes().viewport.depth_far = std::clamp(far_val, 0.0, 1.0);
}
void glDepthFunc(GLenum func) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glDepthFunc(func));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (func < GL_NEVER || func > GL_ALWAYS) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  ctx->attributes().depth.func = func;
}
void glDepthMask(GLboolean flag) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glDepthMask(flag));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  ctx->attributes().depth.mask = flag != GL_FALSE;
}
void glPolygonOffset(GLfloat factor, GLfloat units) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPolygonOffset(factor, units));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  ctx->attributes().polygon.offset_factor = factor;
  ctx->attributes().polygon.offset_units = units;
}
void glAlphaFunc(GLenum func, GLclampf ref) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glAlphaFunc(func, ref));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (func < GL_NEVER || func > GL_ALWAYS) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  ctx->attributes().color.alpha_func = func;
  ctx->attributes().color.alpha_reference = std::clamp(double(ref), 0.0, 1.0);
}
void glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glColorMask(red, green, blue, alpha));
  GLINT_OUTSIDE_BEGIN(ctx);
  ctx->touch();
  ctx->attributes().color.write = {red != GL_FALSE, green != GL_FALSE, blue != GL_FALSE, alpha != GL_FALSE};
}
void glBlendFunc(GLenum sfactor, GLenum dfactor) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glBlendFunc(sfactor, dfactor));
  GLINT_OUTSIDE_BEGIN(ctx);
  auto valid = [](GLenum f, bool source) {
    switch (f) {
      case GL_ZERO:
      case GL_ONE:
      case GL_SRC_ALPHA:
      case GL_ONE_MINUS_SRC_ALPHA:
      case GL_DST_ALPHA:
      case GL_ONE_MINUS_DST_ALPHA: return true;
      case GL_DST_COLOR:
      case GL_ONE_MINUS_DST_COLOR: return source;
      case GL_SRC_COLOR:
      case GL_ONE_MINUS_SRC_COLOR: return !source;
      default: return false;
    }
  };
  // GL_SRC_ALPHA_SATURATE: GL 1.1 names it a source factor; Mesa takes it for either.
  auto valid_or_saturate = [&](GLenum f, bool source) { return f == GL_SRC_ALPHA_SATURATE || valid(f, source); };
  if (!valid_or_saturate(sfactor, true) || !valid_or_saturate(dfactor, false)) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  ctx->attributes().color.blend_source = sfactor;
  ctx->attributes().color.blend_destination = dfactor;
}
void glShadeModel(GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glShadeModel(mode));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (mode != GL_FLAT && mode != GL_SMOOTH && mode != GL_PHONG_WIN) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  ctx->attributes().lighting.shade_model = mode;
}
void glCullFace(GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glCullFace(mode));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  ctx->attributes().polygon.cull_face = mode;
}
void glFrontFace(GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glFrontFace(mode));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (mode != GL_CW && mode != GL_CCW) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  ctx->attributes().polygon.front_face = mode;
}
void glPolygonMode(GLenum face, GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPolygonMode(face, mode));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return ctx->set_error(GL_INVALID_ENUM);
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return ctx->set_error(GL_INVALID_ENUM);
  ctx->touch();
  if (face != GL_BACK) ctx->attributes().polygon.mode_front = mode;
  if (face != GL_FRONT) ctx->attributes().polygon.mode_back = mode;
}
void glLineWidth(GLfloat width) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glLineWidth(width));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (!(width > 0)) return ctx->set_error(GL_INVALID_VALUE);
  ctx->touch();
  ctx->attributes().line_width = std::min(width, 255.0f);  // GL_LINE_WIDTH_RANGE's end
}
void glPointSize(GLfloat size) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glPointSize(size));
  GLINT_OUTSIDE_BEGIN(ctx);
  if (!(size > 0)) return ctx->set_error(GL_INVALID_VALUE);
  ctx->touch();
  ctx->attributes().point_size = std::min(size, 255.0f);  // GL_POINT_SIZE_RANGE's end
}
void glDrawBuffer(GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_LIST(ctx, glDrawBuffer(mode));
  GLINT_OUTSIDE_BEGIN(ctx);
  // One colour buffer: drawing to the front or the back is the same picture.
  switch (mode) {
    case GL_FRONT:
    case GL_BACK:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_LEFT:
    case GL_FRONT_AND_BACK: return;
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}
void glReadBuffer(GLenum mode) {
  GLINT_CONTEXT(ctx);
  GLINT_OUTSIDE_BEGIN(ctx);
  switch (mode) {
    case GL_FRONT:
    case GL_BACK:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_LEFT: return;
    default: ctx->set_error(GL_INVALID_ENUM);
  }
}
}  // extern "C"
