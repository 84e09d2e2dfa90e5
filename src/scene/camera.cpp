#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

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

Camera moved_camera(const Camera& camera, const CameraMove& move) {
  if (move == CameraMove{}) return camera;
  Camera out = camera;
  const glm::vec3 view = camera.eye - camera.center;
  const float distance = glm::length(view);
  if (distance == 0) return out;
  const glm::vec3 up = glm::normalize(camera.up);
  glm::vec3 right = glm::cross(-view, up);
  right = glm::length(right) > 0 ? glm::normalize(right) : glm::vec3(1, 0, 0);
  glm::mat4 turn = glm::rotate(glm::mat4(1), static_cast<float>(glm::radians(move.yaw)), up);
  turn = turn * glm::rotate(glm::mat4(1), static_cast<float>(glm::radians(-move.pitch)), right);
  const glm::vec3 turned = glm::vec3(turn * glm::vec4(view, 0)) * static_cast<float>(move.dolly);
  const glm::vec3 new_right = glm::vec3(turn * glm::vec4(right, 0));
  const glm::vec3 new_up = glm::vec3(turn * glm::vec4(up, 0));
  const glm::vec3 shift =
      (new_right * static_cast<float>(move.pan_x) + new_up * static_cast<float>(move.pan_y)) * distance;
  out.center = camera.center + shift;
  out.eye = out.center + turned;
  out.up = new_up;
  return out;
}

Result<glm::mat4> view_matrix(const Camera& camera) { return look_at(camera.eye, camera.center, camera.up); }

glm::mat4 projection_matrix(const Camera& camera, double aspect) {
  if (camera.orthographic)
    return ortho(camera.ortho[0], camera.ortho[1], camera.ortho[2], camera.ortho[3], camera.ortho[4], camera.ortho[5]);
  return perspective(camera.fovy, aspect, camera.near, camera.far);
}

}  // namespace glint::scene
