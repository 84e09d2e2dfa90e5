// GLU's NURBS interface over glint's NURBS geometry: curves, surfaces,
// trimming loops (piecewise-linear and NURBS), the normal, colour and
// texture coordinate maps beside the vertex map, the sampling properties,
// and GLU_NURBS_TESSELLATOR mode, which hands the primitives to callbacks.
#include <GL/glu.h>

#include <map>
#include <optional>
#include <vector>

#include <GL/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include <glint/geometry/nurbs.h>
#include <glint/gl/context.h>

#include "glu_nurbs_maps.h"
#include "glu_nurbs_trim.h"

class GLUnurbs {
 public:
  std::map<GLenum, float> properties{{GLU_SAMPLING_TOLERANCE, 50.0f},
                                     {GLU_PARAMETRIC_TOLERANCE, 0.5f},
                                     {GLU_SAMPLING_METHOD, float(GLU_PATH_LENGTH)},
                                     {GLU_U_STEP, 100.0f},
                                     {GLU_V_STEP, 100.0f},
                                     {GLU_DISPLAY_MODE, float(GLU_FILL)},
                                     {GLU_CULLING, 0.0f},
                                     {GLU_AUTO_LOAD_MATRIX, 1.0f},
                                     {GLU_NURBS_MODE, float(GLU_NURBS_RENDERER)}};
  void (*error_callback)(GLenum) = nullptr;
  // GLU_NURBS_TESSELLATOR mode's callbacks: the primitives go to these
  // instead of GL. The *_DATA forms, given user_data, win when both are set.
  void(GLAPIENTRY* begin)(GLenum) = nullptr;
  void(GLAPIENTRY* vertex)(GLfloat*) = nullptr;
  void(GLAPIENTRY* normal)(GLfloat*) = nullptr;
  void(GLAPIENTRY* color)(GLfloat*) = nullptr;
  void(GLAPIENTRY* texcoord)(GLfloat*) = nullptr;
  void(GLAPIENTRY* end)() = nullptr;
  void(GLAPIENTRY* begin_data)(GLenum, void*) = nullptr;
  void(GLAPIENTRY* vertex_data)(GLfloat*, void*) = nullptr;
  void(GLAPIENTRY* normal_data)(GLfloat*, void*) = nullptr;
  void(GLAPIENTRY* color_data)(GLfloat*, void*) = nullptr;
  void(GLAPIENTRY* texcoord_data)(GLfloat*, void*) = nullptr;
  void(GLAPIENTRY* end_data)(void*) = nullptr;
  void* user_data = nullptr;
  bool in_curve = false, in_surface = false, in_trim = false;
  // Cleared by a map of an unknown type: libnurbs then draws nothing of the curve or surface.
  bool valid = true;
  std::optional<glint::geometry::NurbsCurve> curve;
  std::optional<glint::geometry::NurbsSurface> surface;
  // The other maps of the curve or surface being given: normals, colours, texture coordinates.
  std::vector<glint::glu::CurveMap> curve_maps;
  std::vector<glint::glu::SurfaceMap> surface_maps;
  std::vector<glint::geometry::TrimLoop> trims;
  glint::geometry::TrimLoop loop;
  // The same loops as the trim curves that made them, for GLU_OUTLINE_PATCH.
  std::vector<glint::glu::TrimCurves> trim_curves;
  glint::glu::TrimCurves loop_curves;
  glm::dmat4 loaded_sampling{1.0};  // gluLoadSamplingMatrices, used when GLU_AUTO_LOAD_MATRIX is off
};

namespace glint::glu {
namespace {

void fail(GLUnurbs* nurb, const std::string& what, GLenum code = GLU_NURBS_ERROR1) {
  gl::diagnostic("GLU NURBS: " + what);
  if (nurb->error_callback != nullptr) nurb->error_callback(code);
}

// The window-space transform GLU measures sampling tolerances in: viewport x projection x modelview.
glm::dmat4 screen_matrix(const GLUnurbs* nurb) {
  if (nurb->properties.at(GLU_AUTO_LOAD_MATRIX) == 0) return nurb->loaded_sampling;
  if (!gl::has_context()) return glm::dmat4(1.0);
  GLint v[4] = {0, 0, 0, 0};
  GLdouble projection[16], modelview[16];
  glGetIntegerv(GL_VIEWPORT, v);
  glGetDoublev(GL_PROJECTION_MATRIX, projection);
  glGetDoublev(GL_MODELVIEW_MATRIX, modelview);
  glm::dmat4 viewport(1.0);
  viewport[0][0] = v[2] / 2.0;
  viewport[1][1] = v[3] / 2.0;
  viewport[3][0] = v[0] + v[2] / 2.0;
  viewport[3][1] = v[1] + v[3] / 2.0;
  return viewport * glm::make_mat4(projection) * glm::make_mat4(modelview);
}

geometry::Sampling sampling_of(const GLUnurbs* nurb) {
  geometry::Sampling s;
  const auto method = GLenum(nurb->properties.at(GLU_SAMPLING_METHOD));
  s.u_step = nurb->properties.at(GLU_U_STEP);
  s.v_step = nurb->properties.at(GLU_V_STEP);
  switch (method) {
    case GLU_PARAMETRIC_ERROR:
      s.method = geometry::SamplingMethod::parametric_error;
      s.tolerance = nurb->properties.at(GLU_PARAMETRIC_TOLERANCE);
      s.to_screen = screen_matrix(nurb);
      break;
    case GLU_DOMAIN_DISTANCE: s.method = geometry::SamplingMethod::domain_distance; break;
    case GLU_OBJECT_PARAMETRIC_ERROR:
      s.method = geometry::SamplingMethod::parametric_error;
      s.tolerance = nurb->properties.at(GLU_PARAMETRIC_TOLERANCE);
      break;
    case GLU_OBJECT_PATH_LENGTH:
      s.method = geometry::SamplingMethod::path_length;
      s.tolerance = nurb->properties.at(GLU_SAMPLING_TOLERANCE);
      break;
    default:
      s.method = geometry::SamplingMethod::path_length;
      s.tolerance = nurb->properties.at(GLU_SAMPLING_TOLERANCE);
      s.to_screen = screen_matrix(nurb);
      break;
  }
  return s;
}

std::vector<double> to_doubles(const GLfloat* values, GLint count) {
  return std::vector<double>(values, values + std::max(count, 0));
}

// Appends a trimming curve's samples (in parameter space) to the open loop.
void add_trim_points(GLUnurbs* nurb, const std::vector<glm::dvec2>& points) {
  nurb->loop_curves.push_back(points);
  auto& loop = nurb->loop.points;
  for (const glm::dvec2& p : points) {
    if (!loop.empty() && loop.back() == p) continue;  // pieces share their end points
    loop.push_back(p);
  }
}

bool tessellator_mode(const GLUnurbs* nurb) {
  return GLenum(nurb->properties.at(GLU_NURBS_MODE)) == GLU_NURBS_TESSELLATOR;
}

GLenum gl_primitive(geometry::Primitive type) {
  switch (type) {
    case geometry::Primitive::points: return GL_POINTS;
    case geometry::Primitive::lines: return GL_LINES;
    case geometry::Primitive::line_strip: return GL_LINE_STRIP;
    case geometry::Primitive::line_loop: return GL_LINE_LOOP;
    case geometry::Primitive::triangles: return GL_TRIANGLES;
    case geometry::Primitive::triangle_strip: return GL_TRIANGLE_STRIP;
    case geometry::Primitive::triangle_fan: return GL_TRIANGLE_FAN;
    case geometry::Primitive::quads: return GL_QUADS;
    case geometry::Primitive::quad_strip: return GL_QUAD_STRIP;
    case geometry::Primitive::polygon: return GL_POLYGON;
  }
  return GL_TRIANGLES;
}

// One vertex's values from the maps other than the vertex map, and which of them there are.
struct VertexMaps {
  MapSlots slots;
  std::vector<MapValues> values;  // one per mesh position, or empty where there are no maps
};

// The other maps evaluated at each vertex's parameters, which the mesh's
// texture coordinates hold over the domain [low, high] (u, then v).
VertexMaps surface_map_values(std::span<const SurfaceMap> maps, const geometry::Mesh& mesh, const glm::dvec2& low,
                              const glm::dvec2& high) {
  VertexMaps out{slots_of(maps), {}};
  if (maps.empty()) return out;
  for (const glm::vec2& t : mesh.texcoords)
    out.values.push_back(evaluate_maps(maps, low + glm::dvec2(t) * (high - low)));
  return out;
}

// GLU_NURBS_TESSELLATOR mode: the tessellated primitives through the
// callbacks, each vertex's texture coordinate, colour and normal (those
// there are) before its position, libnurbs' order. A normal map's value
// goes out as it is (not normalised); without one, the vertex map's own
// normal (the mesh's, where it has them: libnurbs computes it whenever a
// normal callback is set).
void emit(const GLUnurbs* nurb, const geometry::Mesh& mesh, const VertexMaps& maps = {}) {
  for (const geometry::PrimitiveRange& range : mesh.ranges) {
    if (nurb->begin_data != nullptr) nurb->begin_data(gl_primitive(range.type), nurb->user_data);
    else if (nurb->begin != nullptr) nurb->begin(gl_primitive(range.type));
    for (std::uint32_t k = range.first; k < range.first + range.count; ++k) {
      const std::uint32_t i = mesh.indices[k];
      MapValues values = maps.values.empty() ? MapValues{} : maps.values[i];
      if (maps.slots.texcoord > 0) {
        if (nurb->texcoord_data != nullptr) nurb->texcoord_data(values.texcoord.data(), nurb->user_data);
        else if (nurb->texcoord != nullptr) nurb->texcoord(values.texcoord.data());
      }
      if (maps.slots.color > 0) {
        if (nurb->color_data != nullptr) nurb->color_data(values.color.data(), nurb->user_data);
        else if (nurb->color != nullptr) nurb->color(values.color.data());
      }
      if (maps.slots.normal == 0 && !mesh.normals.empty())
        values.normal = {mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z, 0};
      if (maps.slots.normal > 0 || !mesh.normals.empty()) {
        if (nurb->normal_data != nullptr) nurb->normal_data(values.normal.data(), nurb->user_data);
        else if (nurb->normal != nullptr) nurb->normal(values.normal.data());
      }
      GLfloat p[3] = {mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z};
      if (nurb->vertex_data != nullptr) nurb->vertex_data(p, nurb->user_data);
      else if (nurb->vertex != nullptr) nurb->vertex(p);
    }
    if (nurb->end_data != nullptr) nurb->end_data(nurb->user_data);
    else if (nurb->end != nullptr) nurb->end();
  }
}

// Renderer mode with maps beside the vertex map: libnurbs hands them all to
// GL's evaluators, which set each vertex's texture coordinate, colour (or
// colour index) and normal from them, and GL_AUTO_NORMAL's normal, where it
// is enabled, over the normal map's. The mesh's normals are that automatic one.
// The evaluators leave the current values as they were, so they are put back
// after: the colour but under GL_COLOR_MATERIAL, where setting it would set
// the material too.
void draw_with_maps(const geometry::Mesh& mesh, const VertexMaps& maps, bool auto_normal) {
  GLfloat texcoord[4] = {0, 0, 0, 1}, color[4] = {1, 1, 1, 1}, normal[3] = {0, 0, 1};
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, texcoord);
  glGetFloatv(GL_CURRENT_COLOR, color);
  glGetFloatv(GL_CURRENT_NORMAL, normal);
  for (const geometry::PrimitiveRange& range : mesh.ranges) {
    glBegin(gl_primitive(range.type));
    for (std::uint32_t k = range.first; k < range.first + range.count; ++k) {
      const std::uint32_t i = mesh.indices[k];
      const MapValues& values = maps.values[i];
      switch (maps.slots.texcoord) {
        case 1: glTexCoord1fv(values.texcoord.data()); break;
        case 2: glTexCoord2fv(values.texcoord.data()); break;
        case 3: glTexCoord3fv(values.texcoord.data()); break;
        case 4: glTexCoord4fv(values.texcoord.data()); break;
        default: break;
      }
      if (maps.slots.color == 4) glColor4fv(values.color.data());
      if (maps.slots.color == 1) glIndexfv(values.color.data());
      if (auto_normal && !mesh.normals.empty()) glNormal3f(mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z);
      else if (maps.slots.normal > 0) glNormal3fv(values.normal.data());
      glVertex3f(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
    }
    glEnd();
  }
  glTexCoord4fv(texcoord);
  glNormal3fv(normal);
  if (glIsEnabled(GL_COLOR_MATERIAL) == GL_FALSE) glColor4fv(color);
}

template <typename Function>
void set_callback(Function& slot, _GLUfuncptr fn) {
  slot = reinterpret_cast<Function>(fn);
}

}  // namespace
}  // namespace glint::glu

using namespace glint;
using namespace glint::glu;

extern "C" {

GLUnurbs* gluNewNurbsRenderer(void) { return new GLUnurbs; }
void gluDeleteNurbsRenderer(GLUnurbs* nurb) { delete nurb; }

void gluNurbsProperty(GLUnurbs* nurb, GLenum property, GLfloat value) {
  switch (property) {
    case GLU_SAMPLING_TOLERANCE:
    case GLU_PARAMETRIC_TOLERANCE:
    case GLU_U_STEP:
    case GLU_V_STEP:
      if (!(value > 0)) return fail(nurb, "gluNurbsProperty: the value must be positive");
      break;
    case GLU_SAMPLING_METHOD: {
      const auto m = GLenum(value);
      if (m != GLU_PATH_LENGTH && m != GLU_PARAMETRIC_ERROR && m != GLU_DOMAIN_DISTANCE &&
          m != GLU_OBJECT_PATH_LENGTH && m != GLU_OBJECT_PARAMETRIC_ERROR)
        return fail(nurb, "gluNurbsProperty: unknown GLU_SAMPLING_METHOD");
      break;
    }
    case GLU_DISPLAY_MODE: {
      const auto m = GLenum(value);
      if (m != GLU_FILL && m != GLU_OUTLINE_POLYGON && m != GLU_OUTLINE_PATCH)
        return fail(nurb, "gluNurbsProperty: unknown GLU_DISPLAY_MODE");
      break;
    }
    case GLU_CULLING:
    case GLU_AUTO_LOAD_MATRIX: break;
    case GLU_NURBS_MODE:
      if (GLenum(value) != GLU_NURBS_TESSELLATOR && GLenum(value) != GLU_NURBS_RENDERER)
        return fail(nurb, "gluNurbsProperty: unknown GLU_NURBS_MODE");
      break;
    default: return fail(nurb, "gluNurbsProperty: unknown property");
  }
  nurb->properties[property] = value;
}

void gluGetNurbsProperty(GLUnurbs* nurb, GLenum property, GLfloat* data) {
  auto it = nurb->properties.find(property);
  if (it != nurb->properties.end()) *data = it->second;
}

void gluLoadSamplingMatrices(GLUnurbs* nurb, const GLfloat* model, const GLfloat* perspective, const GLint* view) {
  glm::dmat4 viewport(1.0);
  viewport[0][0] = view[2] / 2.0;
  viewport[1][1] = view[3] / 2.0;
  viewport[3][0] = view[0] + view[2] / 2.0;
  viewport[3][1] = view[1] + view[3] / 2.0;
  glm::dmat4 m, p;
  for (int i = 0; i < 16; ++i) {
    m[i / 4][i % 4] = model[i];
    p[i / 4][i % 4] = perspective[i];
  }
  nurb->loaded_sampling = viewport * p * m;
}

void gluNurbsCallback(GLUnurbs* nurb, GLenum which, _GLUfuncptr callback) {
  switch (which) {
    case GLU_NURBS_ERROR: nurb->error_callback = reinterpret_cast<void (*)(GLenum)>(callback); break;
    case GLU_NURBS_BEGIN: set_callback(nurb->begin, callback); break;
    case GLU_NURBS_VERTEX: set_callback(nurb->vertex, callback); break;
    case GLU_NURBS_NORMAL: set_callback(nurb->normal, callback); break;
    case GLU_NURBS_COLOR: set_callback(nurb->color, callback); break;
    case GLU_NURBS_TEXTURE_COORD: set_callback(nurb->texcoord, callback); break;
    case GLU_NURBS_END: set_callback(nurb->end, callback); break;
    case GLU_NURBS_BEGIN_DATA: set_callback(nurb->begin_data, callback); break;
    case GLU_NURBS_VERTEX_DATA: set_callback(nurb->vertex_data, callback); break;
    case GLU_NURBS_NORMAL_DATA: set_callback(nurb->normal_data, callback); break;
    case GLU_NURBS_COLOR_DATA: set_callback(nurb->color_data, callback); break;
    case GLU_NURBS_TEXTURE_COORD_DATA: set_callback(nurb->texcoord_data, callback); break;
    case GLU_NURBS_END_DATA: set_callback(nurb->end_data, callback); break;
    default: fail(nurb, "gluNurbsCallback: unknown callback"); break;
  }
}

void gluNurbsCallbackData(GLUnurbs* nurb, GLvoid* userData) { nurb->user_data = userData; }
void gluNurbsCallbackDataEXT(GLUnurbs* nurb, GLvoid* userData) { nurb->user_data = userData; }

void gluBeginCurve(GLUnurbs* nurb) {
  nurb->in_curve = true;
  nurb->valid = true;
  nurb->curve.reset();
  nurb->curve_maps.clear();
}

void gluNurbsCurve(GLUnurbs* nurb, GLint knotCount, GLfloat* knots, GLint stride, GLfloat* control, GLint order,
                   GLenum type) {
  const bool trim = type == GLU_MAP1_TRIM_2 || type == GLU_MAP1_TRIM_3;
  if (trim != nurb->in_trim) return fail(nurb, "gluNurbsCurve: a trimming curve outside gluBeginTrim, or the reverse");
  const std::optional<MapType> kind = map_type(type, false);
  if (!trim && !kind) {
    // libnurbs evaluates a GL_MAP2_* type given here as a curve of garbage, reporting nothing.
    if (map_type(type, true)) return gl::diagnostic("gluNurbsCurve: a GL_MAP2_* type; this curve is ignored");
    nurb->valid = false;
    return fail(nurb, "gluNurbsCurve: unknown type", GLU_NURBS_ERROR35);
  }
  if (order < 1 || knotCount < 2 * order || stride < 1)
    return fail(nurb, "gluNurbsCurve: bad order, knot count or stride");
  const int dimension = trim ? (type == GLU_MAP1_TRIM_3 ? 3 : 2) : kind->components;
  if (stride < dimension) return fail(nurb, "gluNurbsCurve: the stride is smaller than a control point");
  geometry::NurbsCurve curve;
  curve.order = order;
  curve.knots = to_doubles(knots, knotCount);
  const int count = knotCount - order;
  for (int i = 0; i < count; ++i) {
    const GLfloat* p = control + std::size_t(i) * std::size_t(stride);
    glm::dvec4 point(0, 0, 0, 1);
    if (trim) {
      point = type == GLU_MAP1_TRIM_3 ? glm::dvec4(p[0], p[1], 0, p[2]) : glm::dvec4(p[0], p[1], 0, 1);
    } else if (kind->slot != MapSlot::vertex) {
      point = glm::dvec4(0.0);
      for (int k = 0; k < dimension; ++k) point[k] = p[k];
    } else {
      point = dimension == 4 ? glm::dvec4(p[0], p[1], p[2], p[3]) : glm::dvec4(p[0], p[1], p[2], 1);
    }
    curve.points.push_back(point);
  }
  if (Status valid = geometry::validate(curve); !valid) return fail(nurb, "gluNurbsCurve: " + valid.error().message());
  if (!trim && kind->slot != MapSlot::vertex) return set_map(nurb->curve_maps, CurveMap{type, *kind, std::move(curve)});
  if (!trim) {
    nurb->curve = std::move(curve);
    return;
  }
  // libnurbs' samples where it can be reproduced (the surface given first, as GLU programs give it).
  if (nurb->surface)
    if (const std::optional<std::vector<glm::dvec2>> points =
            trim_curve_like_libnurbs(*nurb->surface, sampling_of(nurb), curve)) {
      add_trim_points(nurb, *points);
      return;
    }
  geometry::Sampling sampling;
  sampling.method = geometry::SamplingMethod::parametric_error;
  sampling.tolerance = 1e-3;  // in parameter units: trims are sampled finely in (u, v)
  auto parameters = geometry::sample_parameters(curve, sampling);
  if (!parameters) return fail(nurb, "gluNurbsCurve: " + parameters.error().message());
  std::vector<glm::dvec2> points;
  for (double t : *parameters) points.push_back(glm::dvec2(geometry::evaluate(curve, t)));
  add_trim_points(nurb, points);
}

void gluEndCurve(GLUnurbs* nurb) {
  nurb->in_curve = false;
  const std::vector<CurveMap> maps = std::move(nurb->curve_maps);
  nurb->curve_maps.clear();
  if (!nurb->valid) nurb->curve.reset();
  if (!nurb->curve) {
    // libnurbs evaluates an undefined vertex map here, reporting nothing.
    if (!maps.empty()) gl::diagnostic("gluEndCurve: maps without a vertex curve draw nothing");
    return;
  }
  if (!maps_cover(*nurb->curve, maps))
    gl::diagnostic("gluEndCurve: a map's domain does not cover the vertex curve's; it is extrapolated");
  // libnurbs splits the curve at every map's knots, and samples each piece at the vertex map's steps.
  const geometry::NurbsCurve curve = split_at_map_knots(*nurb->curve, maps);
  nurb->curve.reset();
  const geometry::Sampling sampling = sampling_of(nurb);
  auto mesh = geometry::tessellate(curve, sampling);
  if (!mesh) return fail(nurb, mesh.error().message());
  // The curve's vertices carry no normal of their own in GL: they take the current one (or the normal map's).
  mesh->normals.clear();
  VertexMaps values{slots_of(maps), {}};
  if (!maps.empty()) {
    auto parameters = geometry::sample_parameters(curve, sampling);
    if (!parameters) return fail(nurb, parameters.error().message());
    for (double t : *parameters) values.values.push_back(evaluate_maps(maps, t));
  }
  if (tessellator_mode(nurb)) return emit(nurb, *mesh, values);
  if (maps.empty()) return gl::draw_mesh(*mesh);
  draw_with_maps(*mesh, values, false);
}

void gluBeginSurface(GLUnurbs* nurb) {
  nurb->in_surface = true;
  nurb->valid = true;
  nurb->surface.reset();
  nurb->surface_maps.clear();
  nurb->trims.clear();
  nurb->trim_curves.clear();
}

void gluNurbsSurface(GLUnurbs* nurb, GLint sKnotCount, GLfloat* sKnots, GLint tKnotCount, GLfloat* tKnots,
                     GLint sStride, GLint tStride, GLfloat* control, GLint sOrder, GLint tOrder, GLenum type) {
  const std::optional<MapType> kind = map_type(type, true);
  if (!kind) {
    // libnurbs takes a GL_MAP1_* type here and draws nothing of it, reporting nothing.
    if (map_type(type, false)) return gl::diagnostic("gluNurbsSurface: a GL_MAP1_* type; this surface is ignored");
    nurb->valid = false;
    return fail(nurb, "gluNurbsSurface: unknown type", GLU_NURBS_ERROR35);
  }
  if (sOrder < 1 || tOrder < 1 || sKnotCount < 2 * sOrder || tKnotCount < 2 * tOrder || sStride < 1 || tStride < 1)
    return fail(nurb, "gluNurbsSurface: bad orders, knot counts or strides");
  geometry::NurbsSurface s;
  s.order_u = sOrder;
  s.order_v = tOrder;
  s.knots_u = to_doubles(sKnots, sKnotCount);
  s.knots_v = to_doubles(tKnots, tKnotCount);
  s.count_u = sKnotCount - sOrder;
  s.count_v = tKnotCount - tOrder;
  const bool vertex = kind->slot == MapSlot::vertex;
  for (int i = 0; i < s.count_u; ++i) {
    for (int j = 0; j < s.count_v; ++j) {
      const GLfloat* p = control + std::size_t(i) * std::size_t(sStride) + std::size_t(j) * std::size_t(tStride);
      glm::dvec4 point(0.0);
      for (int k = 0; k < kind->components; ++k) point[k] = p[k];
      if (vertex && kind->components == 3) point.w = 1;
      s.points.push_back(point);
    }
  }
  if (Status valid = geometry::validate(s); !valid) return fail(nurb, "gluNurbsSurface: " + valid.error().message());
  if (!vertex) return set_map(nurb->surface_maps, SurfaceMap{type, *kind, std::move(s)});
  nurb->surface = std::move(s);
}

void gluBeginTrim(GLUnurbs* nurb) {
  if (!nurb->in_surface) return fail(nurb, "gluBeginTrim outside gluBeginSurface");
  nurb->in_trim = true;
  nurb->loop.points.clear();
  nurb->loop_curves.clear();
}

void gluPwlCurve(GLUnurbs* nurb, GLint count, GLfloat* data, GLint stride, GLenum type) {
  if (!nurb->in_trim) return fail(nurb, "gluPwlCurve outside gluBeginTrim");
  if (type != GLU_MAP1_TRIM_2 && type != GLU_MAP1_TRIM_3) return fail(nurb, "gluPwlCurve: unknown type");
  const int dimension = type == GLU_MAP1_TRIM_3 ? 3 : 2;
  if (count < 2 || stride < dimension) return fail(nurb, "gluPwlCurve: bad count or stride");
  std::vector<glm::dvec2> points;
  for (int i = 0; i < count; ++i) {
    const GLfloat* p = data + std::size_t(i) * std::size_t(stride);
    points.push_back(dimension == 3 ? glm::dvec2(p[0] / p[2], p[1] / p[2]) : glm::dvec2(p[0], p[1]));
  }
  add_trim_points(nurb, points);
}

void gluEndTrim(GLUnurbs* nurb) {
  nurb->in_trim = false;
  auto& points = nurb->loop.points;
  if (points.size() >= 2 && points.front() != points.back()) points.push_back(points.front());
  nurb->trims.push_back(nurb->loop);
  nurb->loop.points.clear();
  nurb->trim_curves.push_back(std::move(nurb->loop_curves));
  nurb->loop_curves.clear();
}

void gluEndSurface(GLUnurbs* nurb) {
  nurb->in_surface = false;
  const std::vector<SurfaceMap> maps = std::move(nurb->surface_maps);
  nurb->surface_maps.clear();
  if (!nurb->valid) nurb->surface.reset();
  if (!nurb->surface) {
    // libnurbs evaluates an undefined vertex map here, reporting nothing.
    if (!maps.empty()) gl::diagnostic("gluEndSurface: maps without a vertex surface draw nothing");
    nurb->trims.clear();
    nurb->trim_curves.clear();
    return;
  }
  if (Status valid = geometry::validate_trim(nurb->trims); !valid) {
    nurb->surface.reset();
    return fail(nurb, "trimming loops: " + valid.error().message());
  }
  if (!maps_cover(*nurb->surface, maps))
    gl::diagnostic("gluEndSurface: a map's domain does not cover the vertex surface's; it is extrapolated");
  // libnurbs splits the surface at every map's knots; the pieces take the vertex map's steps, but
  // glint reproduces libnurbs' tessellation only where no map adds a split (see split_at_map_knots).
  AddedKnots added;
  *nurb->surface = split_at_map_knots(*nurb->surface, maps, added);
  const geometry::NurbsSurface& vertex_map = *nurb->surface;
  const glm::dvec2 low(vertex_map.knots_u[std::size_t(vertex_map.order_u - 1)],
                       vertex_map.knots_v[std::size_t(vertex_map.order_v - 1)]);
  const glm::dvec2 high(vertex_map.knots_u[std::size_t(vertex_map.count_u)],
                        vertex_map.knots_v[std::size_t(vertex_map.count_v)]);
  const auto mode = GLenum(nurb->properties.at(GLU_DISPLAY_MODE));
  const geometry::Sampling sampling = sampling_of(nurb);
  // The trimmed patches whose libnurbs tessellation glint reproduces take it; the rest glint's own clipping.
  // GLU_OUTLINE_POLYGON is libnurbs' GLU_FILL tessellation: in tessellator mode the same primitives
  // (Mesa's stream is GLU_FILL's, line for line), in renderer mode drawn with GL_LINE polygons.
  // An untrimmed surface's GLU_OUTLINE_PATCH that glint cannot draw as libnurbs does is drawn as its fill.
  std::optional<geometry::Mesh> libnurbs;
  const bool outline_trims = mode == GLU_OUTLINE_PATCH && !nurb->trims.empty();
  const bool outline_border = mode == GLU_OUTLINE_PATCH && nurb->trims.empty() && added.empty();
  if (outline_trims) libnurbs = outline_like_libnurbs(*nurb->surface, nurb->trim_curves);
  else if (outline_border) libnurbs = outline_untrimmed_like_libnurbs(*nurb->surface, sampling);
  const bool border_drawn = outline_border && libnurbs;
  if (!outline_trims && !libnurbs && added.empty())
    libnurbs = tessellate_like_libnurbs(*nurb->surface, sampling, nurb->trims);
  if (mode == GLU_OUTLINE_PATCH && nurb->trims.empty() && !border_drawn)
    gl::diagnostic("GLU_OUTLINE_PATCH of an untrimmed surface whose steps glint does not reproduce is drawn as "
                   "GLU_OUTLINE_POLYGON");
  Result<geometry::Mesh> mesh =
      libnurbs ? Result<geometry::Mesh>(std::move(*libnurbs))
               : geometry::tessellate(*nurb->surface, sampling, nurb->trims, geometry::SurfaceStyle::fill);
  if (!mesh) {
    nurb->surface.reset();
    return fail(nurb, mesh.error().message());
  }
  const VertexMaps values = surface_map_values(maps, *mesh, low, high);
  nurb->surface.reset();
  nurb->trims.clear();
  nurb->trim_curves.clear();
  // The texture coordinates held the parameters: GL gets them from a texture map only.
  mesh->texcoords.clear();
  // In tessellator mode the surface's normals always go to the normal callback.
  if (tessellator_mode(nurb)) return emit(nurb, *mesh, values);
  if (!gl::has_context()) return;
  // GLU draws surfaces through GL's evaluators: normals exist only with GL_AUTO_NORMAL (or a normal map).
  const bool auto_normal = glIsEnabled(GL_AUTO_NORMAL) == GL_TRUE;
  if (!auto_normal) mesh->normals.clear();
  // libnurbs sets both faces' polygon mode for the surface, GL_FILL for GLU_FILL and GL_LINE for the
  // outlines, whatever the program set, and puts the program's modes back after it.
  GLint program_modes[2] = {GL_FILL, GL_FILL};
  glGetIntegerv(GL_POLYGON_MODE, program_modes);
  glPolygonMode(GL_FRONT_AND_BACK, mode == GLU_FILL ? GL_FILL : GL_LINE);
  if (maps.empty()) gl::draw_mesh(*mesh);
  else draw_with_maps(*mesh, values, auto_normal);
  glPolygonMode(GL_FRONT, GLenum(program_modes[0]));
  glPolygonMode(GL_BACK, GLenum(program_modes[1]));
}

}  // extern "C"
