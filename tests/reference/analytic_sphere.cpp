#include "reference/analytic_sphere.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <glint/render/lighting.h>
#include <glint/scene/render.h>

namespace glint::test {

Result<Image8> ray_cast_sphere(const scene::SceneDescription& scene) {
  if (scene.objects.size() != 1 || scene.objects[0].type != "sphere")
    return make_error("the analytic reference draws exactly one sphere");
  if (!scene.lighting.enabled) return make_error("the analytic reference needs lighting on");
  if (scene.camera.orthographic) return make_error("the analytic reference casts perspective rays only");
  if (scene.image.samples != 1) return make_error("the analytic reference takes one sample a pixel");
  const scene::SceneObject& sphere = scene.objects[0];
  const glm::mat3 linear(sphere.transform);
  const float scale = glm::length(linear[0]);
  for (int axis = 1; axis < 3; ++axis)
    if (std::abs(glm::length(linear[axis]) - scale) > 1e-5f * scale)
      return make_error("the analytic reference needs the sphere's scale to be uniform");

  const int w = scene.image.width, h = scene.image.height;
  auto view = scene::view_matrix(scene.camera);
  if (!view) return view.error();
  const glm::mat4 inverse_projection = glm::inverse(scene::projection_matrix(scene.camera, double(w) / h));
  render::Lighting lighting;
  lighting.enabled = true;
  lighting.model = scene.lighting.model;
  for (const auto& l : scene.lights) {
    render::Light light = l.light;
    light.position = *view * light.position;
    lighting.lights.push_back(light);
  }
  const glm::dvec3 centre = glm::dvec3(*view * sphere.transform * glm::vec4(0, 0, 0, 1));
  const double radius = sphere.params.number("radius") * double(scale);
  Image8 image(w, h, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double ndc_x = (x + 0.5) / w * 2 - 1;
      const double ndc_y = 1 - (y + 0.5) / h * 2;  // image row 0 is the top
      const glm::vec4 far_point = inverse_projection * glm::vec4(float(ndc_x), float(ndc_y), 1, 1);
      const glm::dvec3 direction = glm::normalize(glm::dvec3(far_point) / double(far_point.w));
      // |t d - c|^2 = r^2 with the eye at the origin.
      const double b = glm::dot(direction, centre);
      const double disc = b * b - glm::dot(centre, centre) + radius * radius;
      glm::vec4 color(scene.image.background, 1);
      if (disc >= 0) {
        const glm::dvec3 hit = direction * (b - std::sqrt(disc));
        const glm::vec3 normal = glm::vec3(glm::normalize(hit - centre));
        color = render::illuminate(lighting, sphere.front_material, glm::vec3(hit), normal);
      }
      for (int c = 0; c < 3; ++c) image.pixel(x, y)[c] = to_unorm8(color[c]);
    }
  }
  return image;
}

}  // namespace glint::test
