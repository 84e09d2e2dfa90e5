#include <glint/render/transforms.h>

#include <cmath>
#include <numbers>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace glint::render {

glm::dmat4 frustum(double left, double right, double bottom, double top, double near, double far) {
  return glm::frustum(left, right, bottom, top, near, far);
}

glm::dmat4 ortho(double left, double right, double bottom, double top, double near, double far) {
  return glm::ortho(left, right, bottom, top, near, far);
}

std::optional<glm::dmat4> perspective(double fovy_degrees, double aspect, double near, double far) {
  const double half = fovy_degrees / 2 * std::numbers::pi / 180;
  const double depth = far - near;
  const double sine = std::sin(half);
  if (depth == 0 || sine == 0 || aspect == 0) return std::nullopt;
  const double cotangent = std::cos(half) / sine;
  glm::dmat4 m(0.0);
  m[0][0] = cotangent / aspect;
  m[1][1] = cotangent;
  m[2][2] = -(far + near) / depth;
  m[2][3] = -1;
  m[3][2] = -2 * near * far / depth;
  return m;
}

glm::dmat4 look_at_rotation(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& up) {
  auto normalize = [](const glm::dvec3& v) {
    const double length = glm::length(v);
    return length == 0 ? v : v / length;
  };
  const glm::dvec3 forward = normalize(center - eye);
  const glm::dvec3 side = normalize(glm::cross(forward, up));
  const glm::dvec3 true_up = glm::cross(side, forward);
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i) {
    m[i][0] = side[i];
    m[i][1] = true_up[i];
    m[i][2] = -forward[i];
  }
  return m;
}

glm::mat4 look_at(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& up) {
  return glm::mat4(look_at_rotation(eye, center, up)) * glm::mat4(glm::translate(glm::dmat4(1.0), -eye));
}

}  // namespace glint::render
