#pragma once
// What the headless GLUT's files share (glut.cpp, glut_ext.cpp).

#include <GL/freeglut.h>

#include <string>

namespace glint::glut {

// Passes a fatal error to the program's glutInitErrorFunc callback; false when it set none.
bool call_error_function(const std::string& message);
// glutGet's GLUT_INIT_MAJOR_VERSION, _MINOR_VERSION, _FLAGS and _PROFILE, as the program set them; -1 for another query.
int context_setting(GLenum query);

}  // namespace glint::glut
