#include <glint/render/lighting.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace glint::render {

glm::vec4 illuminate(const Lighting& lighting, const Material& material, const glm::vec3& eye_position,
                     const glm::vec3& normal) {
  const LightModel& model = lighting.model;
  glm::vec3 color = glm::vec3(material.emission) + glm::vec3(material.ambient) * glm::vec3(model.ambient);
  const glm::vec3 to_viewer = model.local_viewer ? glm::normalize(-eye_position) : glm::vec3(0, 0, 1);

  for (const Light& light : lighting.lights) {
    glm::vec3 to_light;
    float attenuation = 1;
    if (light.position.w == 0) {
      to_light = glm::normalize(glm::vec3(light.position));
    } else {
      const glm::vec3 offset = glm::vec3(light.position) / light.position.w - eye_position;
      const float distance = glm::length(offset);
      to_light = distance > 0 ? offset / distance : glm::vec3(0, 0, 1);
      attenuation = 1.0f / (light.constant_attenuation + light.linear_attenuation * distance +
                            light.quadratic_attenuation * distance * distance);
    }

    float spot = 1;
    if (light.spot_cutoff != 180) {
      const float cos_angle = glm::dot(-to_light, glm::normalize(light.spot_direction));
      const float cos_cutoff = std::cos(glm::radians(light.spot_cutoff));
      spot = cos_angle < cos_cutoff ? 0.0f : std::pow(std::max(cos_angle, 0.0f), light.spot_exponent);
    }
    if (attenuation * spot == 0) continue;

    glm::vec3 contribution = glm::vec3(material.ambient) * glm::vec3(light.ambient);
    const float n_dot_l = glm::dot(normal, to_light);
    if (n_dot_l > 0) {
      contribution += n_dot_l * glm::vec3(material.diffuse) * glm::vec3(light.diffuse);
      float highlight;
      if (model.specular == SpecularModel::halfway) {
        highlight = glm::dot(normal, glm::normalize(to_light + to_viewer));
      } else {
        const glm::vec3 reflected = 2 * n_dot_l * normal - to_light;
        highlight = glm::dot(reflected, to_viewer);
      }
      if (highlight > 0) {
        contribution +=
            std::pow(highlight, material.shininess) * glm::vec3(material.specular) * glm::vec3(light.specular);
      }
    }
    color += attenuation * spot * contribution;
  }
  return {std::clamp(color.r, 0.0f, 1.0f), std::clamp(color.g, 0.0f, 1.0f), std::clamp(color.b, 0.0f, 1.0f),
          std::clamp(material.diffuse.a, 0.0f, 1.0f)};
}

double specular_falloff(double angle_degrees, double exponent) {
  return std::pow(std::cos(angle_degrees * 3.14159265358979323846 / 180.0), exponent);
}

}  // namespace glint::render
