#pragma once
// The reference renderer for the geometry golden tests: real freeglut
// (glutSolid*/glutWire*) and real OpenGL evaluators (glMap1f/glMap2f,
// glMapGrid, glEvalMesh), drawn by Mesa through GLX on a private Xvfb
// server. freeglut refuses to draw before glutInit, and glutInit needs an X
// display, hence the server (support/xvfb.h), stopped when the reference is
// torn down.

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/scene/description.h>

namespace glint::test {

// Largest image the reference renders (the size of its window).
inline constexpr int glut_reference_max_side = 256;

// Starts Xvfb, initialises freeglut and opens its window; a second call does nothing.
Status start_glut_reference();
// Closes the window, shuts freeglut down and stops Xvfb.
void stop_glut_reference();

// Renders `scene` with freeglut and OpenGL's evaluators. Fails for what
// fixed-function OpenGL cannot express (Phong shading, the reflection-vector
// specular, supersampling) and for object types it has no calls for.
Result<Image8> render_with_glut(const scene::SceneDescription& scene);

}  // namespace glint::test
