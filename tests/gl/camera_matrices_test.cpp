// The camera matrices of <glint/render/transforms.h> are the ones GL and
// GLU build: the same floats after glFrustum, glOrtho, gluPerspective and
// gluLookAt on an identity matrix.
#include <GL/glu.h>

#include <cstring>

#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <glint/gl/context.h>
#include <glint/render/transforms.h>

namespace {

class CameraMatrices : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(glint::gl::create_context(8, 8));
    glMatrixMode(GL_PROJECTION);
  }
  void TearDown() override { glint::gl::destroy_context(); }
  static glm::mat4 projection() {
    glm::mat4 m;
    glGetFloatv(GL_PROJECTION_MATRIX, glm::value_ptr(m));
    return m;
  }
  // Bit for bit, so that images drawn with either are the same.
  static void expect_same(const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_EQ(a[c][r], b[c][r]) << "column " << c << " row " << r;
  }
};

TEST_F(CameraMatrices, FrustumAndOrthoAreGLs) {
  glFrustum(-1, 2, -0.5, 1.5, 0.5, 30);
  expect_same(projection(), glm::mat4(glint::render::frustum(-1, 2, -0.5, 1.5, 0.5, 30)));
  EXPECT_FLOAT_EQ(projection()[2][3], -1.0f);
  glLoadIdentity();
  glOrtho(-3, 1, -2, 2, -1, 10);
  expect_same(projection(), glm::mat4(glint::render::ortho(-3, 1, -2, 2, -1, 10)));
  EXPECT_FLOAT_EQ(projection()[0][0], 0.5f);
}

TEST_F(CameraMatrices, PerspectiveIsGluPerspectives) {
  gluPerspective(50, 1.5, 0.25, 40);
  const auto m = glint::render::perspective(50, 1.5, 0.25, 40);
  ASSERT_TRUE(m.has_value());
  expect_same(projection(), glm::mat4(*m));
  // A near plane at -near in eye space maps to depth -1.
  const glm::dvec4 clip = *m * glm::dvec4(0, 0, -0.25, 1);
  EXPECT_NEAR(clip.z / clip.w, -1.0, 1e-12);
}

TEST_F(CameraMatrices, DegeneratePerspectivesAreRefusedAsGluDoesNothing) {
  EXPECT_FALSE(glint::render::perspective(50, 1.5, 2, 2).has_value());
  EXPECT_FALSE(glint::render::perspective(0, 1.5, 1, 2).has_value());
  EXPECT_FALSE(glint::render::perspective(50, 0, 1, 2).has_value());
  gluPerspective(50, 0, 1, 2);
  expect_same(projection(), glm::mat4(1.0f));
}

TEST_F(CameraMatrices, LookAtIsGluLookAtsOnTheIdentity) {
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(1, 2, 5, 0.5, -0.25, 0, 0.1, 1, 0);
  glm::mat4 gl;
  glGetFloatv(GL_MODELVIEW_MATRIX, glm::value_ptr(gl));
  expect_same(gl, glint::render::look_at({1, 2, 5}, {0.5, -0.25, 0}, {0.1, 1, 0}));
  // The eye goes to the origin, the centre onto -z.
  const glm::vec4 eye = gl * glm::vec4(1, 2, 5, 1);
  EXPECT_NEAR(glm::length(glm::vec3(eye)), 0.0f, 1e-5f);
  const glm::vec4 center = gl * glm::vec4(0.5f, -0.25f, 0, 1);
  EXPECT_NEAR(center.x, 0.0f, 1e-5f);
  EXPECT_NEAR(center.y, 0.0f, 1e-5f);
  EXPECT_LT(center.z, 0.0f);
}

}  // namespace
