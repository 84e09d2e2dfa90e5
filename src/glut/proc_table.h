#pragma once
// The table behind glutGetProcAddress, generated at build time from glint's
// GL headers (cmake/GlintProcTable.cmake), sorted by name.

#include <GL/freeglut.h>

#include <span>

namespace glint::glut {

struct NamedProc {
  const char* name;
  GLUTproc proc;
};

std::span<const NamedProc> named_procs();

}  // namespace glint::glut
