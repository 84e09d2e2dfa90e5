#pragma once
// The OpenGL calls a scene stands for (docs/scene-format.md's program), shared
// by the reference renderers: OSMesa + GLU (gl_reference) and freeglut on
// Xvfb (glut_reference). Each is compiled into the binary of its GL library.
// docs/testing.md lists the mapping, scene key by scene key.

#include <functional>
#include <span>

#include <GL/gl.h>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/scene/description.h>

namespace glint::test {

// Fails for what fixed-function OpenGL cannot express: supersampling, the
// reflection-vector specular, Phong shading (scene-wide or per object).
Status check_fixed_function(const scene::SceneDescription& scene);

// glMaterial for one face (or GL_FRONT_AND_BACK): every field of `material`.
void set_material(GLenum face, const render::Material& material);

// The calls of one object between its transform's glPushMatrix/glPopMatrix.
using ObjectCalls = std::function<Status(const scene::SceneObject&)>;

// The whole picture into the current context: the viewport, clear, depth
// test, GL_NORMALIZE, culling, projection and camera, the light model and up
// to 8 lights (what the scene does not use is disabled, so a context reused
// from an earlier scene keeps nothing of it); then for each object its shade
// model, front and back materials and current colour, glPushMatrix,
// glMultMatrixf(transform), `draw`, glPopMatrix; then glFinish. Fails with
// the first object that fails, or if OpenGL reported an error.
Status draw_scene(const scene::SceneDescription& scene, const ObjectCalls& draw);

// An RGB image from GL's RGBA rows, which run bottom-up.
Image8 image_from_gl_rows(std::span<const unsigned char> rgba, int width, int height);

}  // namespace glint::test
