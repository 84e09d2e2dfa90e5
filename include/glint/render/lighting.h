#pragma once
// The Phong illumination model exactly as OpenGL 1.x evaluates it (the
// OpenGL 1.5 specification, section 2.14.1):
//   colour = e_m + a_m a_scene + sum_i att_i spot_i (a_m a_i + max(N.L,0) d_m d_i
//            + f_i max(N.H,0)^s_m s_m s_i),   f_i = 0 where N.L <= 0,
// each channel clamped to [0, 1]; alpha is the material's diffuse alpha.

#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glint/render/state.h>

namespace glint::render {

// Illuminates an eye-space point with unit normal `normal` (already flipped
// for a back face) under `lighting` with `material`.
glm::vec4 illuminate(const Lighting& lighting, const Material& material, const glm::vec3& eye_position,
                     const glm::vec3& normal);

// GL_SEPARATE_SPECULAR_COLOR (OpenGL 1.2): illuminate's sum split in two,
// each clamped to [0, 1]: the primary colour without the specular terms
// (alpha the diffuse alpha) and the secondary, their sum.
struct SeparateColors {
  glm::vec4 primary{0.0f};
  glm::vec3 secondary{0.0f};
};
SeparateColors illuminate_separate(const Lighting& lighting, const Material& material, const glm::vec3& eye_position,
                                   const glm::vec3& normal);

// One light's share of the equation at a point, as illuminate adds it up:
// total = attenuation x spot x (ambient + diffuse + specular).
struct LightTerms {
  glm::vec3 to_light{0.0f};   // L, unit
  glm::vec3 halfway{0.0f};    // H = normalise(L + V) (halfway model, where N.L > 0)
  glm::vec3 reflected{0.0f};  // R = 2 (N.L) N - L (reflection model, where N.L > 0)
  float distance = 0;         // to a positional light (0: directional)
  float attenuation = 1;      // 1 / (k_c + k_l d + k_q d^2); 1 for a directional light
  float spot = 1;             // the spotlight factor (1: not a spotlight)
  float n_dot_l = 0;
  float highlight = 0;  // N.H or R.V, before the exponent
  glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};  // a_m a_i, (N.L) d_m d_i, f_i (N.H)^s s_m s_i
  glm::vec3 total{0.0f};
};

// Every term of illuminate's sum at one point: the numbers behind its colour,
// from the same evaluation (`color` is illuminate's value, bit for bit).
struct IlluminationTerms {
  glm::vec3 position{0.0f};   // eye space
  glm::vec3 normal{0.0f};     // N, as given
  glm::vec3 to_viewer{0.0f};  // V
  glm::vec3 emission{0.0f};        // e_m
  glm::vec3 global_ambient{0.0f};  // a_m a_scene
  std::vector<LightTerms> lights;  // one per lighting.lights, in order
  glm::vec4 unclamped{0.0f};       // the sum before clamping (alpha: the diffuse alpha)
  glm::vec4 color{0.0f};           // clamped to [0, 1]
};

IlluminationTerms illumination_terms(const Lighting& lighting, const Material& material,
                                     const glm::vec3& eye_position, const glm::vec3& normal);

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
