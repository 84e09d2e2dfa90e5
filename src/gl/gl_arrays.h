#pragma once
// Reading client arrays (glVertexPointer and friends), shared by the arrays,
// glCallLists' list of names and the pixel unpacking of textures.

#include <GL/gl.h>

#include <cstddef>

#include <glm/vec4.hpp>

#include "gl_context.h"

namespace glint::gl {

// Bytes of one component of `type`; 0 for a type that is not a component type.
std::size_t type_size(GLenum type);
// Component k of element i of an array; `normalize` maps integers to [0, 1] / [-1, 1] (colours, normals).
float fetch(const ClientArray& a, std::size_t i, int k, bool normalize);
// Element i's components over `value` (whose other components stay).
glm::vec4 fetch4(const ClientArray& a, std::size_t i, bool normalize, glm::vec4 value);
// Index k of an index list of `type` (GL_UNSIGNED_BYTE, _SHORT or _INT).
std::size_t index_at(GLenum type, const GLvoid* indices, std::size_t k);

}  // namespace glint::gl
