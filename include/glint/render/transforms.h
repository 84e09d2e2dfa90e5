#pragma once
// The camera matrices, built one way for GL (glFrustum, glOrtho), GLU
// (gluPerspective, gluLookAt) and the scene camera, each computed in the
// order of operations GL and GLU use, so that a scene and the same calls
// through glint's OpenGL give the same matrices.

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace glint::render {

// glFrustum's perspective matrix (GL 1.1 section 2.10.2), in double as GL takes it.
glm::dmat4 frustum(double left, double right, double bottom, double top, double near, double far);
// glOrtho's parallel projection.
glm::dmat4 ortho(double left, double right, double bottom, double top, double near, double far);
// gluPerspective's matrix (fovy in degrees); nullopt where GLU does nothing:
// near equal to far, fovy a multiple of 360, or aspect 0.
std::optional<glm::dmat4> perspective(double fovy_degrees, double aspect, double near, double far);
// gluLookAt's rotation: the eye looks down -z with `up` projected to +y. GLU
// multiplies it onto the current matrix, then translates by -eye. A zero
// direction of view or an `up` parallel to it gives zero rows, as in GLU.
glm::dmat4 look_at_rotation(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& up);
// gluLookAt's whole matrix as GL computes it on an identity matrix: the
// rotation, then the translation, multiplied in float.
glm::mat4 look_at(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& up);

}  // namespace glint::render
