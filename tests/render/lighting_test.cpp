// The course's worked numbers for the Phong model and Phong shading, checked
// through the renderer's own illumination and normal-interpolation code.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <glint/render/lighting.h>
#include <glint/render/pipeline.h>

namespace glint::render {
namespace {

constexpr double pi = 3.14159265358979323846;

// Only a specular term: a white directional light along the viewer's axis,
// a white specular material, everything else black, so colour = (N.H)^n.
Lighting specular_only(SpecularModel model) {
  Lighting lighting;
  lighting.enabled = true;
  lighting.model.ambient = {0, 0, 0, 1};
  lighting.model.specular = model;
  Light light;
  light.position = {0, 0, 1, 0};
  light.diffuse = {0, 0, 0, 1};
  lighting.lights = {light};
  return lighting;
}

Material shiny(float exponent) {
  Material m;
  m.ambient = {0, 0, 0, 1};
  m.diffuse = {0, 0, 0, 1};
  m.specular = {1, 1, 1, 1};
  m.shininess = exponent;
  return m;
}

// cos^n(alpha) for alpha = 5, 10, 15, 20 degrees and n = 1, 2, 5, 10, 20, 50, 70,
// to 4 decimals (the course's table of specular fall-off).
constexpr int exponents[] = {1, 2, 5, 10, 20, 50, 70};
constexpr int angles[] = {5, 10, 15, 20};
constexpr double table[4][7] = {
    {0.9962, 0.9924, 0.9811, 0.9626, 0.9266, 0.8264, 0.7658},
    {0.9848, 0.9698, 0.9263, 0.8581, 0.7363, 0.4651, 0.3425},
    {0.9659, 0.9330, 0.8409, 0.7070, 0.4999, 0.1767, 0.0883},
    {0.9397, 0.8830, 0.7327, 0.5369, 0.2882, 0.0446, 0.0129},
};

TEST(SpecularFalloff, CourseTableThroughTheIlluminationModel) {
  const Lighting lighting = specular_only(SpecularModel::halfway);
  for (int a = 0; a < 4; ++a) {
    const double alpha = angles[a] * pi / 180;
    // The normal makes angle alpha with H = (0, 0, 1).
    const glm::vec3 normal(float(std::sin(alpha)), 0, float(std::cos(alpha)));
    for (int k = 0; k < 7; ++k) {
      const glm::vec4 c = illuminate(lighting, shiny(float(exponents[k])), {0, 0, -5}, normal);
      EXPECT_NEAR(c.r, table[a][k], 6e-5) << "cos^" << exponents[k] << "(" << angles[a] << " deg)";
      EXPECT_NEAR(specular_falloff(angles[a], exponents[k]), table[a][k], 5e-5);
    }
  }
  EXPECT_NEAR(specular_falloff(15, 50), 0.1767, 5e-5);
}

TEST(SpecularModel, ReflectionVectorUsesRDotV) {
  // With L = V = (0, 0, 1), R.V = 2 cos^2(a) - 1 = cos(2a): the reflection
  // model's lobe is twice as wide in angle as the halfway model's.
  const Lighting lighting = specular_only(SpecularModel::reflection);
  const double alpha = 10 * pi / 180;
  const glm::vec3 normal(float(std::sin(alpha)), 0, float(std::cos(alpha)));
  const glm::vec4 c = illuminate(lighting, shiny(20), {0, 0, -5}, normal);
  EXPECT_NEAR(c.r, std::pow(std::cos(2 * alpha), 20), 1e-5);
}

TEST(Illumination, DiffuseAmbientEmissionAttenuationAndClamp) {
  Lighting lighting;
  lighting.enabled = true;
  lighting.model.ambient = {0.2f, 0.2f, 0.2f, 1};
  Light light;
  light.position = {0, 0, 0, 1};  // positional, at the eye
  light.ambient = {0.1f, 0.1f, 0.1f, 1};
  light.diffuse = {1, 1, 1, 1};
  light.specular = {0, 0, 0, 1};
  light.constant_attenuation = 1;
  light.linear_attenuation = 0.5f;
  light.quadratic_attenuation = 0.25f;
  lighting.lights = {light};
  Material m;
  m.ambient = {0.5f, 0.5f, 0.5f, 1};
  m.diffuse = {0.6f, 0.4f, 0.2f, 0.5f};
  m.emission = {0.05f, 0, 0, 1};
  // Point at distance 2 straight ahead, facing the light, normal at 60 degrees.
  const glm::vec3 normal = glm::normalize(glm::vec3(std::sqrt(3.0f), 0, 1));
  const glm::vec4 c = illuminate(lighting, m, {0, 0, -2}, normal);
  const double attenuation = 1 / (1 + 0.5 * 2 + 0.25 * 4);
  const double n_dot_l = 0.5;
  EXPECT_NEAR(c.r, 0.05 + 0.5 * 0.2 + attenuation * (0.5 * 0.1 + n_dot_l * 0.6), 1e-6);
  EXPECT_NEAR(c.g, 0.5 * 0.2 + attenuation * (0.5 * 0.1 + n_dot_l * 0.4), 1e-6);
  EXPECT_NEAR(c.b, 0.5 * 0.2 + attenuation * (0.5 * 0.1 + n_dot_l * 0.2), 1e-6);
  EXPECT_FLOAT_EQ(c.a, 0.5f);

  m.emission = {3, 0, 0, 1};
  EXPECT_FLOAT_EQ(illuminate(lighting, m, {0, 0, -2}, normal).r, 1.0f);
}

TEST(Illumination, NoSpecularWhenTheLightIsBehindTheSurface) {
  const Lighting lighting = specular_only(SpecularModel::halfway);
  // N.L < 0 but N.H > 0 for this normal: OpenGL's f = 0 removes the highlight.
  const glm::vec3 normal = glm::normalize(glm::vec3(1, 0, -0.05f));
  EXPECT_EQ(illuminate(lighting, shiny(1), {0, 0, -5}, normal).r, 0.0f);
}

TEST(Spotlight, CutoffAndExponent) {
  Lighting lighting;
  lighting.enabled = true;
  lighting.model.ambient = {0, 0, 0, 1};
  Light spot;
  spot.position = {0, 0, 0, 1};
  spot.spot_direction = {0, 0, -1};
  spot.spot_cutoff = 30;
  spot.spot_exponent = 4;
  spot.specular = {0, 0, 0, 1};
  lighting.lights = {spot};
  Material m;
  m.ambient = {0, 0, 0, 1};
  m.diffuse = {1, 1, 1, 1};
  // A point 20 degrees off the spot axis, lit head-on.
  const double off = 20 * pi / 180;
  const glm::vec3 p(float(std::sin(off)) * 3, 0, -float(std::cos(off)) * 3);
  const glm::vec3 n = glm::normalize(-p);
  EXPECT_NEAR(illuminate(lighting, m, p, n).r, std::pow(std::cos(off), 4), 1e-5);
  // 35 degrees off: outside the cone.
  const double outside = 35 * pi / 180;
  const glm::vec3 q(float(std::sin(outside)) * 3, 0, -float(std::cos(outside)) * 3);
  EXPECT_EQ(illuminate(lighting, m, q, glm::normalize(-q)).r, 0.0f);
}

TEST(PhongShading, CourseNormalInterpolationExample) {
  const glm::vec3 a(1, 0, 0);
  const glm::vec3 b = glm::normalize(glm::vec3(1, 1, 0));
  const glm::vec3 ab[] = {a, b};
  const float two_thirds[] = {2.0f / 3, 1.0f / 3};
  const glm::vec3 n1 = interpolate_normal(ab, two_thirds, 2);
  EXPECT_NEAR(n1.x, 0.9675, 5e-5);
  EXPECT_NEAR(n1.y, 0.2527, 5e-5);
  EXPECT_NEAR(n1.z, 0.0, 1e-7);

  const glm::vec3 c(0, 0, 1);
  const glm::vec3 ac[] = {a, c};
  const float halves[] = {0.5f, 0.5f};
  const glm::vec3 n2 = interpolate_normal(ac, halves, 2);
  EXPECT_NEAR(n2.x, 0.7071, 5e-5);
  EXPECT_NEAR(n2.y, 0.0, 1e-7);
  EXPECT_NEAR(n2.z, 0.7071, 5e-5);

  // The course prints (0.9127, 0.1378, 0.3854) for the midpoint of n1 and n2;
  // that vector has length 1.00027 (a rounding slip in its normalisation).
  // The unit vector in the same direction, which glint computes, is
  // (0.9125, 0.1377, 0.3853): within 3e-4 of the course's figures.
  const glm::vec3 n12[] = {n1, n2};
  const glm::vec3 mid = interpolate_normal(n12, halves, 2);
  EXPECT_NEAR(mid.x, 0.9125, 5e-5);
  EXPECT_NEAR(mid.y, 0.1377, 5e-5);
  EXPECT_NEAR(mid.z, 0.3853, 5e-5);
  EXPECT_NEAR(mid.x, 0.9127, 3e-4);
  EXPECT_NEAR(mid.y, 0.1378, 3e-4);
  EXPECT_NEAR(mid.z, 0.3854, 3e-4);
  EXPECT_NEAR(glm::length(mid), 1.0, 1e-6);
}

TEST(NormalMatrix, InverseTransposeKeepsNormalsPerpendicular) {
  glm::mat4 m(1.0f);
  m[0][0] = 3;  // non-uniform scale
  m[1][1] = 0.5f;
  const glm::vec3 tangent(1, 1, 0), normal(1, -1, 0);  // perpendicular in object space
  const glm::vec3 t = glm::vec3(m * glm::vec4(tangent, 0));
  const glm::vec3 n = normal_matrix(m) * normal;
  EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-6);
}

// glColorMaterial's face and mode, as the GL layer (at glColor) and the
// pipeline (per vertex) both apply them.
TEST(ColorMaterial, SetsTheTrackedPropertyOnTheNamedSidesOnly) {
  const glm::vec4 color{0.1f, 0.2f, 0.3f, 0.4f};
  const Material untouched;
  Material front, back;
  apply_color_material(Face::front, ColorMaterialMode::diffuse, false, color, front);
  apply_color_material(Face::front, ColorMaterialMode::diffuse, true, color, back);
  EXPECT_EQ(front.diffuse, color);
  EXPECT_EQ(front.ambient, untouched.ambient);
  EXPECT_EQ(back.diffuse, untouched.diffuse);

  Material back_only;
  apply_color_material(Face::back, ColorMaterialMode::emission, true, color, back_only);
  EXPECT_EQ(back_only.emission, color);
  Material front_of_back;
  apply_color_material(Face::back, ColorMaterialMode::emission, false, color, front_of_back);
  EXPECT_EQ(front_of_back.emission, untouched.emission);

  for (bool side : {false, true}) {
    Material both;
    apply_color_material(Face::front_and_back, ColorMaterialMode::ambient_and_diffuse, side, color, both);
    EXPECT_EQ(both.ambient, color);
    EXPECT_EQ(both.diffuse, color);
    EXPECT_EQ(both.specular, untouched.specular);
    Material specular;
    apply_color_material(Face::front_and_back, ColorMaterialMode::specular, side, color, specular);
    EXPECT_EQ(specular.specular, color);
    EXPECT_EQ(specular.diffuse, untouched.diffuse);
  }
}

}  // namespace
}  // namespace glint::render
