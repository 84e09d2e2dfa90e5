#pragma once
// The Phong illumination model exactly as OpenGL 1.x evaluates it (the
// OpenGL 1.5 specification, section 2.14.1):
//   colour = e_m + a_m a_scene + sum_i att_i spot_i (a_m a_i + max(N.L,0) d_m d_i
//            + f_i max(N.H,0)^s_m s_m s_i),   f_i = 0 where N.L <= 0,
// each channel clamped to [0, 1]; alpha is the material's diffuse alpha.

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glint/render/state.h>

namespace glint::render {

// Illuminates an eye-space point with unit normal `normal` (already flipped
// for a back face) under `lighting` with `material`.
glm::vec4 illuminate(const Lighting& lighting, const Material& material, const glm::vec3& eye_position,
                     const glm::vec3& normal);

// GL_COLOR_MATERIAL: where glColorMaterial's `face` takes in this side of
// the material (`back` or front), the property `mode` names (both, for
// ambient and diffuse) becomes `color`. The one place it is done: the GL
// layer's glColor and the pipeline's lighting with vertex colours both call it.
inline void apply_color_material(Face face, ColorMaterialMode mode, bool back, const glm::vec4& color,
                                 Material& material) {
  if (face != Face::front_and_back && (face == Face::back) != back) return;
  switch (mode) {
    case ColorMaterialMode::emission: material.emission = color; break;
    case ColorMaterialMode::ambient: material.ambient = color; break;
    case ColorMaterialMode::diffuse: material.diffuse = color; break;
    case ColorMaterialMode::specular: material.specular = color; break;
    case ColorMaterialMode::ambient_and_diffuse: material.ambient = material.diffuse = color; break;
  }
}

// cos^n of an angle in degrees: the specular fall-off table of the course.
double specular_falloff(double angle_degrees, double exponent);

}  // namespace glint::render
