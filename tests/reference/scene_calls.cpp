#include "reference/scene_calls.h"

#include <GL/glu.h>
#include <glm/gtc/type_ptr.hpp>

namespace glint::test {
namespace {

Status set_scene_state(const scene::SceneDescription& scene) {
  const int width = scene.image.width, height = scene.image.height;
  if (scene.lights.size() > 8) return make_error("Mesa has 8 lights");
  glViewport(0, 0, width, height);
  glClearColor(scene.image.background.r, scene.image.background.g, scene.image.background.b, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_NORMALIZE);
  if (scene.cull) {
    glEnable(GL_CULL_FACE);
    glCullFace(scene.cull_face == render::Face::back    ? GL_BACK
               : scene.cull_face == render::Face::front ? GL_FRONT
                                                        : GL_FRONT_AND_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glFrontFace(scene.front_face == render::Winding::ccw ? GL_CCW : GL_CW);

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const scene::Camera& cam = scene.camera;
  if (cam.orthographic) {
    glOrtho(cam.ortho[0], cam.ortho[1], cam.ortho[2], cam.ortho[3], cam.ortho[4], cam.ortho[5]);
  } else {
    gluPerspective(cam.fovy, double(width) / height, cam.near, cam.far);
  }
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(cam.eye.x, cam.eye.y, cam.eye.z, cam.center.x, cam.center.y, cam.center.z, cam.up.x, cam.up.y, cam.up.z);

  const auto& model = scene.lighting.model;
  if (scene.lighting.enabled)
    glEnable(GL_LIGHTING);
  else
    glDisable(GL_LIGHTING);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(model.ambient));
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? 1 : 0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_sided ? 1 : 0);
  for (int i = 0; i < 8; ++i) glDisable(GLenum(GL_LIGHT0 + i));
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const render::Light& l = scene.lights[i].light;
    const GLenum id = GLenum(GL_LIGHT0 + i);
    glEnable(id);
    glLightfv(id, GL_AMBIENT, glm::value_ptr(l.ambient));
    glLightfv(id, GL_DIFFUSE, glm::value_ptr(l.diffuse));
    glLightfv(id, GL_SPECULAR, glm::value_ptr(l.specular));
    glLightfv(id, GL_POSITION, glm::value_ptr(l.position));
    glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(l.spot_direction));
    glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
    glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
    glLightf(id, GL_CONSTANT_ATTENUATION, l.constant_attenuation);
    glLightf(id, GL_LINEAR_ATTENUATION, l.linear_attenuation);
    glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation);
  }
  return {};
}

void set_object_state(const scene::SceneDescription& scene, const scene::SceneObject& object) {
  const render::Shading shading = object.shading.value_or(scene.shading);
  glShadeModel(shading == render::Shading::flat ? GL_FLAT : GL_SMOOTH);
  set_material(GL_FRONT, object.front_material);
  set_material(GL_BACK, object.back_material);
  glColor4fv(glm::value_ptr(object.front_material.diffuse));
}

}  // namespace

void set_material(GLenum face, const render::Material& m) {
  glMaterialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient));
  glMaterialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse));
  glMaterialfv(face, GL_SPECULAR, glm::value_ptr(m.specular));
  glMaterialfv(face, GL_EMISSION, glm::value_ptr(m.emission));
  glMaterialf(face, GL_SHININESS, m.shininess);
}

Status check_fixed_function(const scene::SceneDescription& scene) {
  if (scene.image.samples != 1) return make_error("OpenGL has no N x N supersampling to compare with");
  if (scene.lighting.model.specular != render::SpecularModel::halfway)
    return make_error("OpenGL has no reflection-vector specular");
  if (scene.shading == render::Shading::phong) return make_error("OpenGL 1.x has no Phong shading");
  for (const auto& o : scene.objects)
    if (o.shading == render::Shading::phong) return make_error("OpenGL 1.x has no Phong shading");
  return {};
}

Status draw_scene(const scene::SceneDescription& scene, const ObjectCalls& draw) {
  GLINT_TRY(set_scene_state(scene));
  for (const scene::SceneObject& object : scene.objects) {
    set_object_state(scene, object);
    glPushMatrix();
    glMultMatrixf(glm::value_ptr(object.transform));
    Status drawn = draw(object);
    glPopMatrix();
    if (!drawn) return drawn.error();
  }
  glFinish();
  if (glGetError() != GL_NO_ERROR) return make_error("OpenGL reported an error");
  return {};
}

Image8 image_from_gl_rows(std::span<const unsigned char> rgba, int width, int height) {
  Image8 image(width, height, 3);
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = rgba.data() + std::size_t(height - 1 - y) * std::size_t(width) * 4;
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) image.pixel(x, y)[c] = row[x * 4 + c];
  }
  return image;
}

}  // namespace glint::test
