#pragma once
// The reference renderer for golden-image tests: the same scene drawn by real
// OpenGL (Mesa's OSMesa, with Mesa's GLU), issuing the calls an OpenGL 1.x
// program would make for it.

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/scene/description.h>

namespace glint::test {

// Renders `scene` through OSMesa. Fails for what fixed-function OpenGL cannot
// express (Phong shading, the reflection-vector specular, supersampling) and
// for object types it has no GL calls for.
Result<Image8> render_with_mesa(const scene::SceneDescription& scene);

// The same with glPolygonMode(GL_FRONT_AND_BACK, GL_LINE) set first: the
// reference for `glint render --wireframe` (scene::RenderOptions::wireframe).
Result<Image8> render_with_mesa_wireframe(const scene::SceneDescription& scene);

}  // namespace glint::test
