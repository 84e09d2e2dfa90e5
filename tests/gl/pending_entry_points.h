#pragma once
// The OpenGL 1.1, GLU 1.3 and freeglut entry points of Mesa's headers that glint does
// not implement, each with the reason. glint's headers do not
// declare them (every declared function links); header_values_test.cpp
// checks that every other entry point of Mesa's gl.h (up to OpenGL 1.1) and
// glu.h is declared, and link_test.cpp that each one listed here still fails
// to link, so that whoever implements one must move it from here into the
// header.

#include <array>
#include <string_view>

namespace glint::test {

struct PendingEntryPoint {
  std::string_view name;
  std::string_view reason;
};

// None now: every OpenGL 1.1 and GLU 1.3 entry point is declared and links.
inline constexpr std::array<PendingEntryPoint, 0> pending_entry_points{};

// freeglut's functions glint's GLUT does not implement yet (none now).
inline constexpr std::array<PendingEntryPoint, 0> pending_glut_functions{};

}  // namespace glint::test
