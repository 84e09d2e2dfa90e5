// glutSolid* and glutWire*: freeglut's shapes from glint's geometry module.
#include <GL/freeglut.h>

#include <glint/geometry/glut_shapes.h>
#include <glint/geometry/teapot.h>

#include <glint/gl/context.h>

namespace glint::glut {
namespace {

void draw(const geometry::Mesh& mesh) { gl::draw_mesh(mesh); }

void draw(const Result<geometry::Mesh>& mesh) {
  if (mesh) draw(*mesh);  // freeglut draws nothing for counts it refuses
}

void platonic(geometry::PlatonicSolid solid, geometry::GlutStyle style, double size = 1.0) {
  draw(geometry::glut_platonic(solid, style, size));
}

constexpr auto solid = geometry::GlutStyle::solid;
constexpr auto wire = geometry::GlutStyle::wire;

}  // namespace
}  // namespace glint::glut

using namespace glint;
using namespace glint::glut;
using geometry::PlatonicSolid;

extern "C" {

void glutWireCube(GLdouble size) { platonic(PlatonicSolid::cube, wire, size); }
void glutSolidCube(GLdouble size) { platonic(PlatonicSolid::cube, solid, size); }
void glutWireTetrahedron(void) { platonic(PlatonicSolid::tetrahedron, wire); }
void glutSolidTetrahedron(void) { platonic(PlatonicSolid::tetrahedron, solid); }
void glutWireOctahedron(void) { platonic(PlatonicSolid::octahedron, wire); }
void glutSolidOctahedron(void) { platonic(PlatonicSolid::octahedron, solid); }
void glutWireDodecahedron(void) { platonic(PlatonicSolid::dodecahedron, wire); }
void glutSolidDodecahedron(void) { platonic(PlatonicSolid::dodecahedron, solid); }
void glutWireIcosahedron(void) { platonic(PlatonicSolid::icosahedron, wire); }
void glutSolidIcosahedron(void) { platonic(PlatonicSolid::icosahedron, solid); }
void glutWireSphere(GLdouble radius, GLint slices, GLint stacks) {
  draw(geometry::glut_sphere(radius, slices, stacks, wire));
}
void glutSolidSphere(GLdouble radius, GLint slices, GLint stacks) {
  draw(geometry::glut_sphere(radius, slices, stacks, solid));
}
void glutWireCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
  draw(geometry::glut_cone(base, height, slices, stacks, wire));
}
void glutSolidCone(GLdouble base, GLdouble height, GLint slices, GLint stacks) {
  draw(geometry::glut_cone(base, height, slices, stacks, solid));
}
void glutWireTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings) {
  draw(geometry::glut_torus(inner, outer, sides, rings, wire));
}
void glutSolidTorus(GLdouble inner, GLdouble outer, GLint sides, GLint rings) {
  draw(geometry::glut_torus(inner, outer, sides, rings, solid));
}
void glutWireCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks) {
  draw(geometry::glut_cylinder(radius, height, slices, stacks, wire));
}
void glutSolidCylinder(GLdouble radius, GLdouble height, GLint slices, GLint stacks) {
  draw(geometry::glut_cylinder(radius, height, slices, stacks, solid));
}
void glutWireRhombicDodecahedron(void) { draw(geometry::glut_rhombic_dodecahedron(wire)); }
void glutSolidRhombicDodecahedron(void) { draw(geometry::glut_rhombic_dodecahedron(solid)); }
void glutWireTeapot(GLdouble size) { draw(geometry::glut_teapot(size, wire)); }
void glutSolidTeapot(GLdouble size) { draw(geometry::glut_teapot(size, solid)); }

}  // extern "C"
