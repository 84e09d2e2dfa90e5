// glutSolid* and glutWire*: freeglut's shapes from glint's geometry module.
#include <GL/freeglut.h>

#include <glm/geometric.hpp>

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

// freeglut's Sierpinski sponge: at level 0 a tetrahedron (freeglut's, of
// circumradius 1) scaled by `scale` about `offset`; at level n the four
// sponges of level n − 1 at half the scale, one towards each vertex, in
// vertex order. Each face carries its flat normal; the solid sponge is
// GL_TRIANGLES, the wire one a GL_LINE_LOOP per face.
void sponge_faces(const geometry::Polyhedron& tetrahedron, int levels, const glm::dvec3& offset, double scale,
                  geometry::Mesh& mesh) {
  if (levels == 0) {
    for (const std::vector<int>& face : tetrahedron.faces) {
      const glm::dvec3 &a = tetrahedron.vertices[std::size_t(face[0])], &b = tetrahedron.vertices[std::size_t(face[1])],
                       &c = tetrahedron.vertices[std::size_t(face[2])];
      const glm::vec3 normal(glm::normalize(glm::cross(b - a, c - a)));
      for (const int v : face) {
        mesh.positions.push_back(glm::vec3(offset + scale * tetrahedron.vertices[std::size_t(v)]));
        mesh.normals.push_back(normal);
      }
    }
    return;
  }
  for (const glm::dvec3& corner : tetrahedron.vertices)
    sponge_faces(tetrahedron, levels - 1, offset + scale / 2 * corner, scale / 2, mesh);
}

void sierpinski_sponge(int levels, const double* offset, double scale, geometry::GlutStyle style) {
  if (levels < 0 || offset == nullptr) return;  // freeglut draws nothing
  geometry::Mesh mesh;
  sponge_faces(geometry::platonic_polyhedron(geometry::PlatonicSolid::tetrahedron), levels,
               {offset[0], offset[1], offset[2]}, scale, mesh);
  const auto vertices = std::uint32_t(mesh.positions.size());
  if (style == solid) {
    mesh.begin(geometry::Primitive::triangles);
    for (std::uint32_t i = 0; i < vertices; ++i) mesh.indices.push_back(i);
    mesh.ranges.back().count = vertices;
  } else {
    for (std::uint32_t i = 0; i < vertices; i += 3) {
      mesh.begin(geometry::Primitive::line_loop);
      for (std::uint32_t k = 0; k < 3; ++k) mesh.indices.push_back(i + k);
      mesh.ranges.back().count = 3;
    }
  }
  draw(mesh);
}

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

void glutWireSierpinskiSponge(int num_levels, double offset[3], double scale) {
  sierpinski_sponge(num_levels, offset, scale, wire);
}
void glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale) {
  sierpinski_sponge(num_levels, offset, scale, solid);
}

}  // extern "C"
