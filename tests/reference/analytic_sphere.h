#pragma once
// The closed-form reference: a scene of one lit sphere under a perspective
// camera, ray cast pixel by pixel and lit with the true normal at the true
// hit point, by the same illumination model the renderer evaluates (so it
// checks the tessellation, interpolation and rasterization around it).

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/scene/description.h>

namespace glint::test {

// For each pixel centre, the eye ray's first hit on the scene's one sphere
// (any radius, any rotation, translation and uniform scale), lit there; the
// background elsewhere. Fails for any other scene: another object count or
// type, lighting off, an orthographic camera, supersampling.
Result<Image8> ray_cast_sphere(const scene::SceneDescription& scene);

}  // namespace glint::test
