#pragma once
// The GLU quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk) with
// GLU's exact vertex layout: the same primitives in the same order, the same
// vertices, normals and texture coordinates as SGI's (and Mesa's) GLU, so that
// flat shading picks the same provoking vertices.
//
// GLU sends some vertices without setting a normal first (GLU_NONE, and a few
// in GLU_FLAT mode); those take OpenGL's *current* normal. `current_normal`
// plays that role: it is read for such vertices and, on return, holds the
// last normal GLU set, exactly as the GL state would.

#include <glm/vec3.hpp>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>

namespace glint::geometry {

enum class DrawStyle { fill, line, point, silhouette };  // GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE
enum class NormalMode { smooth, flat, none };            // GLU_SMOOTH, GLU_FLAT, GLU_NONE
enum class Orientation { outside, inside };              // GLU_OUTSIDE, GLU_INSIDE

struct QuadricStyle {
  DrawStyle draw = DrawStyle::fill;
  NormalMode normals = NormalMode::smooth;
  Orientation orientation = Orientation::outside;
  bool texture = false;  // gluQuadricTexture
};

// GLU draws at most this many slices (and sphere stacks): larger counts are
// silently reduced to 239, a limit of its fixed-size sine tables (CACHE_SIZE).
inline constexpr int glu_max_slices = 239;

// Each returns GLU's GLU_INVALID_VALUE cases as errors (and draws nothing).
Result<Mesh> glu_sphere(double radius, int slices, int stacks, const QuadricStyle& style, glm::vec3& current_normal);
Result<Mesh> glu_cylinder(double base_radius, double top_radius, double height, int slices, int stacks,
                          const QuadricStyle& style, glm::vec3& current_normal);
Result<Mesh> glu_disk(double inner_radius, double outer_radius, int slices, int loops, const QuadricStyle& style,
                      glm::vec3& current_normal);
Result<Mesh> glu_partial_disk(double inner_radius, double outer_radius, int slices, int loops, double start_angle,
                              double sweep_angle, const QuadricStyle& style, glm::vec3& current_normal);

}  // namespace glint::geometry
