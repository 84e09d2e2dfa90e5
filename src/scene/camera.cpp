#include <glm/geometric.hpp>

#include <glint/render/transforms.h>
#include <glint/scene/description.h>
#include <glint/scene/render.h>

namespace glint::scene {

Result<glm::mat4> look_at(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up) {
  const glm::dvec3 forward_raw = glm::dvec3(center) - glm::dvec3(eye);
  if (glm::length(forward_raw) == 0) return make_error("eye and center are the same point", "camera");
  if (glm::length(glm::dvec3(up)) == 0) return make_error("up vector has zero length", "camera.up");
  const glm::dvec3 forward = glm::normalize(forward_raw);
  const glm::dvec3 side_raw = glm::cross(forward, glm::dvec3(up));
  if (glm::length(side_raw) <= 1e-9 * glm::length(glm::dvec3(up)))
    return make_error("up vector is parallel to the direction of view", "camera.up");
  return render::look_at(glm::dvec3(eye), glm::dvec3(center), glm::dvec3(up));
}

// The loader accepts only cameras for which GLU builds a matrix (0 < fovy < 180, near < far).
glm::mat4 perspective(double fovy_degrees, double aspect, double near, double far) {
  return glm::mat4(render::perspective(fovy_degrees, aspect, near, far).value_or(glm::dmat4(1.0)));
}

glm::mat4 ortho(double left, double right, double bottom, double top, double near, double far) {
  return glm::mat4(render::ortho(left, right, bottom, top, near, far));
}

Result<glm::mat4> view_matrix(const Camera& camera) { return look_at(camera.eye, camera.center, camera.up); }

glm::mat4 projection_matrix(const Camera& camera, double aspect) {
  if (camera.orthographic)
    return ortho(camera.ortho[0], camera.ortho[1], camera.ortho[2], camera.ortho[3], camera.ortho[4], camera.ortho[5]);
  return perspective(camera.fovy, aspect, camera.near, camera.far);
}

}  // namespace glint::scene
