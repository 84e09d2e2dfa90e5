#include <glint/render/lighting.h>

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace glint::render {
namespace {

// The one evaluation of the illumination equation. `record` sees each
// light's terms as they are computed; illuminate's records nothing (and
// compiles to the sum alone), illumination_terms's keeps them, so an
// explanation shows the numbers the renderer adds up, not a second copy.
// With `specular_sum` the specular terms go there instead of into the colour.
template <class Record>
glm::vec4 evaluate(const Lighting& lighting, const Material& material, const glm::vec3& eye_position,
                   const glm::vec3& normal, Record&& record, glm::vec3* specular_sum = nullptr) {
  const LightModel& model = lighting.model;
  glm::vec3 color = glm::vec3(material.emission) + glm::vec3(material.ambient) * glm::vec3(model.ambient);
  const glm::vec3 to_viewer = model.local_viewer ? glm::normalize(-eye_position) : glm::vec3(0, 0, 1);

  for (const Light& light : lighting.lights) {
    LightTerms terms;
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
      terms.distance = distance;
    }

    float spot = 1;
    if (light.spot_cutoff != 180) {
      const float cos_angle = glm::dot(-to_light, glm::normalize(light.spot_direction));
      const float cos_cutoff = std::cos(glm::radians(light.spot_cutoff));
      spot = cos_angle < cos_cutoff ? 0.0f : std::pow(std::max(cos_angle, 0.0f), light.spot_exponent);
    }
    terms.to_light = to_light;
    terms.attenuation = attenuation;
    terms.spot = spot;
    if (attenuation * spot == 0) {
      record(terms);
      continue;
    }

    glm::vec3 contribution = glm::vec3(material.ambient) * glm::vec3(light.ambient);
    terms.ambient = contribution;
    const float n_dot_l = glm::dot(normal, to_light);
    terms.n_dot_l = n_dot_l;
    if (n_dot_l > 0) {
      terms.diffuse = n_dot_l * glm::vec3(material.diffuse) * glm::vec3(light.diffuse);
      contribution += terms.diffuse;
      float highlight;
      if (model.specular == SpecularModel::halfway) {
        terms.halfway = glm::normalize(to_light + to_viewer);
        highlight = glm::dot(normal, terms.halfway);
      } else {
        terms.reflected = 2 * n_dot_l * normal - to_light;
        highlight = glm::dot(terms.reflected, to_viewer);
      }
      terms.highlight = highlight;
      if (highlight > 0) {
        terms.specular =
            std::pow(highlight, material.shininess) * glm::vec3(material.specular) * glm::vec3(light.specular);
        if (specular_sum == nullptr) contribution += terms.specular;
      }
    }
    if (specular_sum != nullptr) *specular_sum += attenuation * spot * terms.specular;
    terms.total = attenuation * spot * contribution;
    color += terms.total;
    record(terms);
  }
  return {color, material.diffuse.a};
}

glm::vec4 clamped(const glm::vec4& color) {
  return {std::clamp(color.r, 0.0f, 1.0f), std::clamp(color.g, 0.0f, 1.0f), std::clamp(color.b, 0.0f, 1.0f),
          std::clamp(color.a, 0.0f, 1.0f)};
}

}  // namespace

glm::vec4 illuminate(const Lighting& lighting, const Material& material, const glm::vec3& eye_position,
                     const glm::vec3& normal) {
  return clamped(evaluate(lighting, material, eye_position, normal, [](const LightTerms&) {}));
}

SeparateColors illuminate_separate(const Lighting& lighting, const Material& material, const glm::vec3& eye_position,
                                   const glm::vec3& normal) {
  glm::vec3 specular(0.0f);
  auto record_nothing = [](const LightTerms&) {};
  const glm::vec4 primary = evaluate(lighting, material, eye_position, normal, record_nothing, &specular);
  return {clamped(primary), glm::clamp(specular, glm::vec3(0.0f), glm::vec3(1.0f))};
}

IlluminationTerms illumination_terms(const Lighting& lighting, const Material& material,
                                     const glm::vec3& eye_position, const glm::vec3& normal) {
  IlluminationTerms terms;
  terms.position = eye_position;
  terms.normal = normal;
  terms.to_viewer = lighting.model.local_viewer ? glm::normalize(-eye_position) : glm::vec3(0, 0, 1);
  terms.emission = glm::vec3(material.emission);
  terms.global_ambient = glm::vec3(material.ambient) * glm::vec3(lighting.model.ambient);
  terms.unclamped = evaluate(lighting, material, eye_position, normal,
                             [&](const LightTerms& light) { terms.lights.push_back(light); });
  terms.color = clamped(terms.unclamped);
  return terms;
}

double specular_falloff(double angle_degrees, double exponent) {
  return std::pow(std::cos(angle_degrees * 3.14159265358979323846 / 180.0), exponent);
}

}  // namespace glint::render
