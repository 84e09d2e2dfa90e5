#include "reference/glut_reference.h"

#include "reference/scene_calls.h"
#include "support/xvfb.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <GL/freeglut.h>
#include <GL/gl.h>
#include <glm/gtc/type_ptr.hpp>

namespace glint::test {
namespace {

struct ReferenceState {
  XServer server;
  int window = 0;
  bool started = false;
};
ReferenceState state;

std::vector<float> flat_points(const scene::Json& points, int& k) {
  std::vector<float> out;
  k = points.at(0).size() == 4 ? 4 : 3;
  for (const auto& p : points) {
    for (std::size_t c = 0; c < 3; ++c) out.push_back(c < p.size() ? p[c].get<float>() : 0.f);
    if (k == 4) out.push_back(p[3].get<float>());
  }
  return out;
}

Status draw_object(const scene::SceneObject& object, bool lighting) {
  const scene::ParamValues& p = object.params;
  const std::string& type = object.type;
  const bool wire = p.string("style") == "line";
  if (type == "tetrahedron") {
    wire ? glutWireTetrahedron() : glutSolidTetrahedron();
  } else if (type == "cube") {
    wire ? glutWireCube(p.number("size")) : glutSolidCube(p.number("size"));
  } else if (type == "octahedron") {
    wire ? glutWireOctahedron() : glutSolidOctahedron();
  } else if (type == "dodecahedron") {
    wire ? glutWireDodecahedron() : glutSolidDodecahedron();
  } else if (type == "icosahedron") {
    wire ? glutWireIcosahedron() : glutSolidIcosahedron();
  } else if (type == "teapot") {
    wire ? glutWireTeapot(p.number("size")) : glutSolidTeapot(p.number("size"));
  } else if (type == "torus") {
    const double inner = p.number("innerRadius"), outer = p.number("outerRadius");
    const auto sides = int(p.integer("sides")), rings = int(p.integer("rings"));
    wire ? glutWireTorus(inner, outer, sides, rings) : glutSolidTorus(inner, outer, sides, rings);
  } else if (type == "cone") {
    const double base = p.number("base"), height = p.number("height");
    const auto slices = int(p.integer("slices")), stacks = int(p.integer("stacks"));
    wire ? glutWireCone(base, height, slices, stacks) : glutSolidCone(base, height, slices, stacks);
  } else if (type == "regularPolygon") {
    const auto n = int(p.integer("sides"));
    const double r = p.number("radius"), pi = 3.14159265358979323846;
    glBegin(wire ? GL_LINE_LOOP : GL_POLYGON);
    glNormal3f(0, 0, 1);
    for (int k = 0; k < n; ++k)
      glVertex3f(float(r * std::cos(2 * pi * k / n)), float(r * std::sin(2 * pi * k / n)), 0.f);
    glEnd();
  } else if (type == "bezierCurve") {
    int k = 3;
    const std::vector<float> points = flat_points(p.json("controlPoints"), k);
    const GLenum target = k == 4 ? GL_MAP1_VERTEX_4 : GL_MAP1_VERTEX_3;
    const auto grid = int(p.integer("grid"));
    // The curve is drawn unlit, in the material's diffuse colour (the current colour).
    glDisable(GL_LIGHTING);
    glMap1f(target, 0, 1, k, int(p.json("controlPoints").size()), points.data());
    glEnable(target);
    glMapGrid1f(grid, 0, 1);
    glEvalMesh1(p.string("style") == "point" ? GL_POINT : GL_LINE, 0, grid);
    glDisable(target);
    if (lighting) glEnable(GL_LIGHTING);
  } else if (type == "bezierSurface") {
    const scene::Json& rows = p.json("controlPoints");
    scene::Json all = scene::Json::array();
    for (const auto& row : rows)
      for (const auto& point : row) all.push_back(point);
    int k = 3;
    const std::vector<float> points = flat_points(all, k);
    const GLenum target = k == 4 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3;
    const auto uorder = int(rows.size()), vorder = int(rows[0].size());
    const std::vector<double>& grid = p.vector("grid");
    glMap2f(target, 0, 1, k * vorder, uorder, 0, 1, k, vorder, points.data());
    glEnable(target);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(int(grid[0]), 0, 1, int(grid[1]), 0, 1);
    const std::string& style = p.string("style");
    // The type's front is the dP/du x dP/dv side, around which the mesh winds clockwise.
    GLint front_face = GL_CCW;
    glGetIntegerv(GL_FRONT_FACE, &front_face);
    glFrontFace(front_face == GL_CCW ? GL_CW : GL_CCW);
    glEvalMesh2(style == "line" ? GL_LINE : style == "point" ? GL_POINT : GL_FILL, 0, int(grid[0]), 0, int(grid[1]));
    glFrontFace(GLenum(front_face));
    glDisable(GL_AUTO_NORMAL);
    glDisable(target);
  } else {
    return make_error("no freeglut reference for object type " + type);
  }
  return {};
}

}  // namespace

Status start_glut_reference() {
  if (state.started) return {};
  auto server = start_xvfb(glut_reference_max_side, glut_reference_max_side);
  if (!server) return server.error();
  state.server = *server;
  setenv("DISPLAY", state.server.display.c_str(), 1);
  int argc = 1;
  char program[] = "glint_geometry_golden_tests";
  char* argv[] = {program, nullptr};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_DOUBLE);
  glutInitWindowSize(glut_reference_max_side, glut_reference_max_side);
  state.window = glutCreateWindow("glint reference");
  state.started = true;
  return {};
}

void stop_glut_reference() {
  if (state.started) {
    glutDestroyWindow(state.window);
    glutExit();
    state.started = false;
  }
  stop_xvfb(state.server);
}

Result<Image8> render_with_glut(const scene::SceneDescription& scene) {
  if (!state.started) return make_error("the freeglut reference is not started");
  GLINT_TRY(check_fixed_function(scene));
  const int width = scene.image.width, height = scene.image.height;
  if (width > glut_reference_max_side || height > glut_reference_max_side)
    return make_error("the reference renders at most " + std::to_string(glut_reference_max_side) + " pixels a side");

  glutSetWindow(state.window);
  glDrawBuffer(GL_BACK);
  glReadBuffer(GL_BACK);
  const bool lighting = scene.lighting.enabled;
  GLINT_TRY(draw_scene(scene, [lighting](const scene::SceneObject& object) { return draw_object(object, lighting); }));

  std::vector<unsigned char> pixels(std::size_t(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return image_from_gl_rows(pixels, width, height);
}

}  // namespace glint::test
