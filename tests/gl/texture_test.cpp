// Texturing state, queries and errors call by call (texture generation,
// copies from the framebuffer, texture images read back, level and object
// queries, proxies), and worked texels drawn through them.
#include <GL/gl.h>

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

constexpr int size = 16;

class GlTexture : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(size, size)); }
  void TearDown() override { glint::gl::destroy_context(); }

  static std::array<GLubyte, 4> pixel(int x, int y) {
    std::array<GLubyte, 4> p{};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
  }
};

TEST_F(GlTexture, TexGenStartsAsGLSpecifies) {
  GLint mode = 0;
  glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, &mode);
  EXPECT_EQ(mode, GL_EYE_LINEAR);
  std::array<GLfloat, 4> plane{};
  glGetTexGenfv(GL_S, GL_OBJECT_PLANE, plane.data());
  EXPECT_EQ(plane, (std::array<GLfloat, 4>{1, 0, 0, 0}));
  glGetTexGenfv(GL_T, GL_EYE_PLANE, plane.data());
  EXPECT_EQ(plane, (std::array<GLfloat, 4>{0, 1, 0, 0}));
  glGetTexGenfv(GL_R, GL_OBJECT_PLANE, plane.data());
  EXPECT_EQ(plane, (std::array<GLfloat, 4>{0, 0, 0, 0}));
  for (GLenum cap : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q})
    EXPECT_EQ(glIsEnabled(cap), GLboolean(GL_FALSE));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlTexture, TexGenModesAndPlanesAreCheckedAndKept) {
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);  // the sphere map is for s and t only
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);  // q has no normal or reflection map
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_S + 4, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_S, GL_TEXTURE_ENV_MODE, GL_OBJECT_LINEAR);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  GLint mode = 0;
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &mode);
  EXPECT_EQ(mode, GL_SPHERE_MAP);
  GLdouble mode_value = 0;
  glGetTexGendv(GL_R, GL_TEXTURE_GEN_MODE, &mode_value);
  EXPECT_EQ(mode_value, double(GL_REFLECTION_MAP));
  glGetTexGeniv(GL_S, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));

  const GLdouble object[] = {0.5, -2, 3, 4};
  glTexGendv(GL_T, GL_OBJECT_PLANE, object);
  std::array<GLint, 4> as_integers{};
  glGetTexGeniv(GL_T, GL_OBJECT_PLANE, as_integers.data());
  EXPECT_EQ(as_integers, (std::array<GLint, 4>{0, -2, 3, 4}));  // truncated, as Mesa's
  // Mesa's scalar forms set a plane too, to (param, 0, 0, 0).
  glTexGenf(GL_Q, GL_OBJECT_PLANE, 7.0f);
  std::array<GLfloat, 4> plane{};
  glGetTexGenfv(GL_Q, GL_OBJECT_PLANE, plane.data());
  EXPECT_EQ(plane, (std::array<GLfloat, 4>{7, 0, 0, 0}));

  glBegin(GL_POINTS);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(GlTexture, EyePlanesAreTransformedByTheInverseModelview) {
  glTranslatef(2.0f, 0.0f, 0.0f);
  glScalef(2.0f, 1.0f, 1.0f);
  const GLfloat plane[] = {1, 0, 0, 0};  // x_eye = 0 ...
  glTexGenfv(GL_S, GL_EYE_PLANE, plane);
  std::array<GLfloat, 4> stored{};
  glGetTexGenfv(GL_S, GL_EYE_PLANE, stored.data());
  // ... as (1, 0, 0, 0) M^-1 = (0.5, 0, 0, -1) for M = translate(2) scale(2).
  EXPECT_FLOAT_EQ(stored[0], 0.5f);
  EXPECT_FLOAT_EQ(stored[1], 0.0f);
  EXPECT_FLOAT_EQ(stored[2], 0.0f);
  EXPECT_FLOAT_EQ(stored[3], -1.0f);
}

TEST_F(GlTexture, TexGenStateIsSavedWithTheTextureAndEnableBits) {
  glPushAttrib(GL_TEXTURE_BIT);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glEnable(GL_TEXTURE_GEN_T);
  glPopAttrib();
  GLint mode = 0;
  glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &mode);
  EXPECT_EQ(mode, GL_EYE_LINEAR);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_T), GLboolean(GL_FALSE));
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_TEXTURE_GEN_Q);
  GLboolean on = GL_FALSE;
  glGetBooleanv(GL_TEXTURE_GEN_Q, &on);
  EXPECT_EQ(on, GLboolean(GL_TRUE));
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_Q), GLboolean(GL_FALSE));
}

// A 2-texel 1D texture, red then green, sampled nearest: the generated s
// picks the texel, so the colour shows which side of the plane a pixel is on.
void bind_red_green_1d() {
  const GLubyte texels[] = {255, 0, 0, 255, 0, 255, 0, 255};
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glEnable(GL_TEXTURE_1D);
}

TEST_F(GlTexture, ObjectLinearCoordinatesFollowTheObject) {
  bind_red_green_1d();
  // s = x_object + 0.5: red (s < 0.5) left of the object's x = 0, green right of it.
  const GLfloat plane[] = {1, 0, 0, 0.5f};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  glEnable(GL_TEXTURE_GEN_S);
  glTranslatef(0.5f, 0, 0);  // the object's x = 0 is now at window x = 12
  glRectf(-2, -1, 1, 1);
  EXPECT_EQ(pixel(10, 8), (std::array<GLubyte, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixel(13, 8), (std::array<GLubyte, 4>{0, 255, 0, 255}));
  glDisable(GL_TEXTURE_GEN_S);  // s from glTexCoord again: 0, red everywhere
  glRectf(-2, -1, 1, 1);
  EXPECT_EQ(pixel(13, 8), (std::array<GLubyte, 4>{255, 0, 0, 255}));
}

TEST_F(GlTexture, EyeLinearCoordinatesStayInEyeSpace) {
  bind_red_green_1d();
  const GLfloat plane[] = {1, 0, 0, 0.5f};  // s = x_eye + 0.5 under the identity
  glTexGenfv(GL_S, GL_EYE_PLANE, plane);
  glEnable(GL_TEXTURE_GEN_S);
  glTranslatef(0.5f, 0, 0);  // moving the object does not move the boundary (window x = 8)
  glRectf(-2, -1, 1, 1);
  EXPECT_EQ(pixel(6, 8), (std::array<GLubyte, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixel(9, 8), (std::array<GLubyte, 4>{0, 255, 0, 255}));
}

TEST_F(GlTexture, GeneratedCoordinatesGoThroughTheTextureMatrix) {
  bind_red_green_1d();
  const GLfloat plane[] = {1, 0, 0, 0};  // s = x_object
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  glEnable(GL_TEXTURE_GEN_S);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.75f, 0, 0);  // s = x + 0.75: green from window x = 6
  glMatrixMode(GL_MODELVIEW);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(5, 8), (std::array<GLubyte, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixel(7, 8), (std::array<GLubyte, 4>{0, 255, 0, 255}));
}

TEST_F(GlTexture, SphereMapOfAFacingSurfaceIsTheMapsCentre) {
  // Under an orthographic view down -z a normal (0, 0, 1) at the centre
  // reflects u = (0, 0, -1) back to r = (0, 0, 1): s = t = 1/2 there.
  const GLubyte texels[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glEnable(GL_TEXTURE_2D);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_PROJECTION);
  glTranslatef(0, 0, -0.5f);  // the eye at the origin, the square in front of it
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -0.25f);
  glNormal3f(0, 0, 1);
  glBegin(GL_QUADS);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glVertex2f(-1, 1);
  glEnd();
  // s grows with x (and t with y) across the square: each quadrant its texel.
  EXPECT_EQ(pixel(2, 2), (std::array<GLubyte, 4>{255, 0, 0, 255}));
  EXPECT_EQ(pixel(13, 2), (std::array<GLubyte, 4>{0, 255, 0, 255}));
  EXPECT_EQ(pixel(2, 13), (std::array<GLubyte, 4>{0, 0, 255, 255}));
  EXPECT_EQ(pixel(13, 13), (std::array<GLubyte, 4>{255, 255, 255, 255}));
}

}  // namespace
