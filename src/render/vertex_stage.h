#pragma once
// Stage 1, the vertex stage (vertex_stage.cpp): transform and lighting.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <glint/render/lighting.h>

#include "stages.h"

namespace glint::render::detail {

// GL's lighting of one vertex for the common case of directional lights
// without spotlights and an infinite viewer with the halfway vector: the
// arithmetic of render::illuminate, in the same order (so the same bits),
// with the directions that do not depend on the vertex computed once per
// draw and the specular term left out where a zero factor makes it zero.
class DirectionalLighting {
 public:
  static bool applies(const Lighting& lighting) {
    if (lighting.model.local_viewer || lighting.model.specular != SpecularModel::halfway) return false;
    for (const Light& light : lighting.lights)
      if (light.position.w != 0 || light.spot_cutoff != 180) return false;
    return true;
  }

  explicit DirectionalLighting(const Lighting& lighting) : lighting_(lighting) {
    for (const Light& light : lighting.lights) {
      const glm::vec3 to_light = glm::normalize(glm::vec3(light.position));
      to_light_.push_back(to_light);
      halfway_.push_back(glm::normalize(to_light + glm::vec3(0, 0, 1)));
    }
  }

  // A zero specular colour makes every specular term zero: they are skipped.
  static bool has_specular(const Material& material) {
    return material.specular.r != 0 || material.specular.g != 0 || material.specular.b != 0;
  }

  // Light i's direction in eye space, normalised, and its halfway vector.
  [[nodiscard]] const glm::vec3& to_light(std::size_t i) const { return to_light_[i]; }
  [[nodiscard]] const glm::vec3& halfway(std::size_t i) const { return halfway_[i]; }

  [[nodiscard]] glm::vec4 illuminate(const Material& material, const glm::vec3& normal) const {
    glm::vec3 color = glm::vec3(material.emission) + glm::vec3(material.ambient) * glm::vec3(lighting_.model.ambient);
    const bool specular = has_specular(material);
    for (std::size_t i = 0; i < lighting_.lights.size(); ++i) {
      const Light& light = lighting_.lights[i];
      glm::vec3 contribution = glm::vec3(material.ambient) * glm::vec3(light.ambient);
      const float n_dot_l = glm::dot(normal, to_light_[i]);
      if (n_dot_l > 0) {
        contribution += n_dot_l * glm::vec3(material.diffuse) * glm::vec3(light.diffuse);
        const float highlight = specular ? glm::dot(normal, halfway_[i]) : 0.0f;
        if (highlight > 0) {
          contribution +=
              std::pow(highlight, material.shininess) * glm::vec3(material.specular) * glm::vec3(light.specular);
        }
      }
      color += contribution;  // illuminate's attenuation x spot is 1 x 1 here
    }
    return {std::clamp(color.r, 0.0f, 1.0f), std::clamp(color.g, 0.0f, 1.0f), std::clamp(color.b, 0.0f, 1.0f),
            std::clamp(material.diffuse.a, 0.0f, 1.0f)};
  }

 private:
  const Lighting& lighting_;
  std::vector<glm::vec3> to_light_, halfway_;
};

// Transform and lighting of one vertex, the same bits whenever it runs: the
// vertex stage shades every vertex with it, and clipping the corners of
// triangles whose vertices the stage kept in window space alone.
class VertexShader {
 public:
  VertexShader(const DrawPlan& plan, const DrawState& state, const MeshView& mesh);

  void shade(std::size_t i, ShadedVertex& v) const;

  [[nodiscard]] const glm::mat4& mvp() const { return mvp_; }
  [[nodiscard]] const glm::mat3& to_eye_normal() const { return to_eye_normal_; }
  [[nodiscard]] const std::optional<DirectionalLighting>& directional() const { return directional_; }

 private:
  // Lighting with GL_SEPARATE_SPECULAR_COLOR: primary and secondary colours
  // of both faces, `back_base` the back material before colour tracking.
  void shade_separate(const Material& front, const Material& back_base, ShadedVertex& v) const;

  const DrawPlan& plan_;
  const DrawState& state_;
  const MeshView& mesh_;
  glm::mat4 mvp_;
  glm::mat3 to_eye_normal_;
  std::optional<DirectionalLighting> directional_;
};

}  // namespace glint::render::detail
