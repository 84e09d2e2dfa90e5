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

GLint level_parameter(GLenum target, GLint level, GLenum pname) {
  GLint v = -12345;
  glGetTexLevelParameteriv(target, level, pname, &v);
  return v;
}

TEST_F(GlTexture, CopyTexImageTakesTheFramebuffersPixels) {
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 0, 0);  // the lower-left quarter red
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 8, 8, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 8);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 8);
  std::vector<GLubyte> texels(8 * 8 * 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  // Texel (0, 0) is window pixel (4, 4): red; texel (7, 7) is (11, 11): the clear colour.
  EXPECT_EQ(texels[0], 255);
  EXPECT_EQ(texels[1], 0);
  const std::size_t last = (7 * 8 + 7) * 4;
  EXPECT_EQ(texels[last + 0], 51);
  EXPECT_EQ(texels[last + 1], 102);
  EXPECT_EQ(texels[last + 2], 153);
  EXPECT_EQ(texels[last + 3], 255);

  // A sub-image copy replaces the 2 x 2 texels from (6, 6) with window pixels (0, 0) ..
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 0, 0, 2, 2);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(texels[last + 0], 255);
  EXPECT_EQ(texels[last + 2], 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlTexture, CopiesAreCheckedAsMesaChecksThem) {
  glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB + 100, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 4, 4, 2);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glCopyTexImage2D(GL_TEXTURE_2D, 15, GL_RGB, 0, 0, 4, 4, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 0, 0, 1, 1);  // no level 1 yet
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 0, 0, 4, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 2, 0, 0, 3);  // 2 + 3 > 4
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glCopyTexSubImage1D(GL_TEXTURE_2D, 0, 0, 0, 0, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(level_parameter(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT), 1);
  EXPECT_EQ(level_parameter(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_LUMINANCE);
}

TEST_F(GlTexture, CopyTexImageIsRecordedInDisplayListsAndReadsWhenCalled) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 2, 2, 0);
  glEndList();
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(list);
  std::array<GLubyte, 2 * 2 * 3> texels{};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(texels[0], 0);
  EXPECT_EQ(texels[1], 255);
}

TEST_F(GlTexture, TexSubImage1DReplacesTexelsInside) {
  const GLubyte row[] = {10, 20, 30, 40};
  glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, row);
  const GLubyte two[] = {200, 210};
  glTexSubImage1D(GL_TEXTURE_1D, 0, 1, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, two);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  std::array<GLubyte, 4> out{};
  glGetTexImage(GL_TEXTURE_1D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out, (std::array<GLubyte, 4>{10, 200, 210, 40}));
  glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, two);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glTexSubImage1D(GL_TEXTURE_2D, 0, 0, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, two);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexSubImage1D(GL_TEXTURE_1D, 2, 0, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, two);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(GlTexture, GetTexImageReadsBackByTheBaseFormat) {
  const GLubyte luminance[] = {100, 200};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, luminance);
  std::array<GLubyte, 8> rgba{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // (L, 0, 0, 1), not (L, L, L, 1): Mesa's texgetimage.c.
  EXPECT_EQ(rgba, (std::array<GLubyte, 8>{100, 0, 0, 255, 200, 0, 0, 255}));

  const GLubyte color[] = {255, 128, 0, 64};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, color);
  GLubyte l = 0;
  glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, &l);
  EXPECT_EQ(l, 255);  // L = R, where glReadPixels gives R + G + B
  std::array<GLubyte, 3> bgr{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_BGR, GL_UNSIGNED_BYTE, bgr.data());
  EXPECT_EQ(bgr, (std::array<GLubyte, 3>{0, 128, 255}));
  std::array<GLushort, 4> us{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, us.data());
  EXPECT_EQ(us, (std::array<GLushort, 4>{65535, 128 * 257, 0, 64 * 257}));
  std::array<GLbyte, 4> sb{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_BYTE, sb.data());
  EXPECT_EQ(sb, (std::array<GLbyte, 4>{127, 64, 0, 32}));
  std::array<GLshort, 4> ss{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_SHORT, ss.data());
  EXPECT_EQ(ss[0], 32767);
  std::array<GLuint, 4> ui{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_INT, ui.data());
  EXPECT_EQ(ui[1], 128u * 16843009u);
  std::array<GLint, 4> si{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_INT, si.data());
  EXPECT_EQ(si[0], 2147483647);
  std::array<GLfloat, 4> f{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, f.data());
  EXPECT_FLOAT_EQ(f[1], 128.0f / 255.0f);
  GLubyte alpha = 0;
  glGetTexImage(GL_TEXTURE_2D, 0, GL_ALPHA, GL_UNSIGNED_BYTE, &alpha);
  EXPECT_EQ(alpha, 64);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_BITMAP, rgba.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  rgba.fill(7);
  glGetTexImage(GL_TEXTURE_2D, 3, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());  // no image: nothing written
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(rgba[0], 7);
}

TEST_F(GlTexture, GetTexImagePacksRowsByThePackAlignment) {
  const GLubyte texels[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};  // 2 x 2 RGB, rows of 6 bytes
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  std::array<GLubyte, 16> out{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, out.data());  // rows padded to 8 bytes
  EXPECT_EQ(out, (std::array<GLubyte, 16>{1, 2, 3, 4, 5, 6, 0, 0, 7, 8, 9, 10, 11, 12, 0, 0}));
}

TEST_F(GlTexture, SizedFormatsKeepMesasPrecision) {
  const GLubyte texel[] = {128, 127, 255, 128};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5_A1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  std::array<GLubyte, 4> out{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  // 5 bits: 128 -> 16 -> 132 and 127 -> 15 -> 123; one alpha bit: 128 -> 1.
  EXPECT_EQ(out, (std::array<GLubyte, 4>{132, 123, 255, 255}));
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE), 5);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE), 1);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_LUMINANCE_SIZE), 0);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGB5_A1);

  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA4, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out, (std::array<GLubyte, 4>{136, 119, 255, 136}));  // 4 bits: 128 -> 8 -> 136, 127 -> 7 -> 119

  glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_INTENSITY_SIZE), 8);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE), 0);
  glTexImage2D(GL_TEXTURE_2D, 0, 3, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), 3);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE), 0);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_GREEN_SIZE), 8);
  for (GLint internal : {GL_ALPHA12, GL_LUMINANCE16_ALPHA16, GL_R3_G3_B2, GL_RGB10_A2, GL_RGBA16, GL_INTENSITY4}) {
    glTexImage2D(GL_TEXTURE_2D, 0, internal, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << internal;
  }
  glTexImage2D(GL_TEXTURE_2D, 0, 5, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

TEST_F(GlTexture, LevelParametersOfMissingLevelsAreGLsDefaults) {
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH), 0);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 3, GL_TEXTURE_RED_SIZE), 0);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 3, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA);
  EXPECT_EQ(level_parameter(GL_TEXTURE_1D, 0, GL_TEXTURE_BORDER), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 15, GL_TEXTURE_WIDTH), -12345);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(level_parameter(GL_TEXTURE_ENV, 0, GL_TEXTURE_WIDTH), -12345);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER), -12345);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  GLfloat width = -1;
  glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 0.0f);
}

TEST_F(GlTexture, ProxiesReportWhetherAnImageWouldFit) {
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level_parameter(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 16384);
  EXPECT_EQ(level_parameter(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA8);
  EXPECT_EQ(level_parameter(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE), 8);
  // llvmpipe's largest is 16384 at level 0, half that at level 1.
  glTexImage2D(GL_PROXY_TEXTURE_2D, 1, GL_RGBA8, 16384, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level_parameter(GL_PROXY_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 0);
  EXPECT_EQ(level_parameter(GL_PROXY_TEXTURE_2D, 1, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA);
  glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_LUMINANCE, 16385, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(level_parameter(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 0);
  glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_LUMINANCE, 300, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(level_parameter(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 300);
  EXPECT_EQ(level_parameter(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT), 1);
  // The proxy does not touch the real texture; bad arguments are errors still.
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_SHORT + 100, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16385, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  GLint max = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
  EXPECT_EQ(max, 16384);
}

TEST_F(GlTexture, BordersAreStrippedAsMesaDoesOnLlvmpipe) {
  std::array<GLubyte, 4 * 4> texels{};
  texels[5] = 99;  // texel (1, 1): the first inside the border
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 2);
  EXPECT_EQ(level_parameter(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER), 0);
  std::array<GLubyte, 4> inner{};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, inner.data());
  EXPECT_EQ(inner[0], 99);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));  // narrower than its two borders
}

TEST_F(GlTexture, TexEnvQueriesReturnWhatWasSet) {
  GLint mode = 0;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(mode, GL_MODULATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  const GLfloat color[] = {0.25f, 0.5f, 1.0f, 2.0f};  // clamped to [0, 1]
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  GLfloat mode_value = 0;
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode_value);
  EXPECT_EQ(mode_value, float(GL_DECAL));
  std::array<GLfloat, 4> got{};
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, got.data());
  EXPECT_EQ(got, (std::array<GLfloat, 4>{0.25f, 0.5f, 1.0f, 1.0f}));
  std::array<GLint, 4> as_integers{};
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, as_integers.data());
  EXPECT_EQ(as_integers[3], 2147483647);
  EXPECT_EQ(as_integers[2], 2147483647);
  glGetTexEnviv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_WRAP_S, &mode);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlTexture, EveryTextureIsResidentAndKeepsItsPriority) {
  GLuint names[2] = {0, 0};
  glGenTextures(2, names);
  EXPECT_EQ(glIsTexture(names[0]), GLboolean(GL_FALSE));  // a name, not yet a texture until bound
  GLboolean residences[2] = {GL_FALSE, GL_FALSE};
  EXPECT_EQ(glAreTexturesResident(2, names, residences), GLboolean(GL_TRUE));
  EXPECT_EQ(residences[0], GLboolean(GL_FALSE));  // left as it was
  const GLuint with_zero[2] = {names[0], 0};
  EXPECT_EQ(glAreTexturesResident(2, with_zero, residences), GLboolean(GL_FALSE));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));

  const GLclampf priorities[2] = {0.25f, 3.0f};
  glPrioritizeTextures(2, names, priorities);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  GLfloat priority = 0;
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &priority);
  EXPECT_EQ(priority, 1.0f);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &priority);
  EXPECT_EQ(priority, 0.25f);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, -1.0f);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &priority);
  EXPECT_EQ(priority, 0.0f);
  GLint resident = 0;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, &resident);
  EXPECT_EQ(resident, GL_TRUE);
  glPrioritizeTextures(-1, names, priorities);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

GLint env_integer(GLenum pname) {
  GLint v = -12345;
  glGetTexEnviv(GL_TEXTURE_ENV, pname, &v);
  return v;
}

TEST_F(GlTexture, CombineStartsAsGLSpecifiesAndKeepsWhatIsSet) {
  EXPECT_EQ(env_integer(GL_COMBINE_RGB), GL_MODULATE);
  EXPECT_EQ(env_integer(GL_COMBINE_ALPHA), GL_MODULATE);
  EXPECT_EQ(env_integer(GL_SOURCE0_RGB), GL_TEXTURE);
  EXPECT_EQ(env_integer(GL_SOURCE1_ALPHA), GL_PREVIOUS);
  EXPECT_EQ(env_integer(GL_SOURCE2_RGB), GL_CONSTANT);
  EXPECT_EQ(env_integer(GL_OPERAND1_RGB), GL_SRC_COLOR);
  EXPECT_EQ(env_integer(GL_OPERAND2_RGB), GL_SRC_ALPHA);
  EXPECT_EQ(env_integer(GL_OPERAND0_ALPHA), GL_SRC_ALPHA);
  EXPECT_EQ(env_integer(GL_RGB_SCALE), 1);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_PRIMARY_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(env_integer(GL_TEXTURE_ENV_MODE), GL_COMBINE);
  EXPECT_EQ(env_integer(GL_COMBINE_RGB), GL_DOT3_RGBA);
  EXPECT_EQ(env_integer(GL_SOURCE2_ALPHA), GL_PRIMARY_COLOR);
  EXPECT_EQ(env_integer(GL_OPERAND1_RGB), GL_ONE_MINUS_SRC_ALPHA);
  GLfloat scale = 0;
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &scale);
  EXPECT_EQ(scale, 4.0f);
  glPushAttrib(GL_TEXTURE_BIT);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_SUBTRACT);
  glPopAttrib();
  EXPECT_EQ(env_integer(GL_COMBINE_ALPHA), GL_MODULATE);
}

TEST_F(GlTexture, CombineValuesAreCheckedAsMesaChecksThem) {
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);  // the dot products are for RGB only
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DECAL);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GLenum(GL_TEXTURE0 + units));  // past the last unit
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GLenum(GL_TEXTURE0 + units - 1));  // another unit: the crossbar
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR);  // alpha takes alphas only
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_SUBTRACT);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(env_integer(GL_RGB_SCALE), 1);
}

// A 1 x 1 texture of `internal` format holding `texel`, drawn over the
// window with the fragment colour `color`: the pixel it gives.
std::array<GLubyte, 4> textured_pixel(GLint internal, const std::array<GLubyte, 4>& texel, GLenum mode,
                                      const std::array<GLfloat, 4>& color) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, internal, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel.data());
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(mode));
  glColor4fv(color.data());
  glRectf(-1, -1, 1, 1);
  std::array<GLubyte, 4> p{};
  glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
  return p;
}

TEST_F(GlTexture, EnvironmentsUseTheComponentsTheBaseFormatHas) {
  const std::array<GLubyte, 4> texel{255, 0, 0, 51};
  const std::array<GLfloat, 4> color{0.2f, 0.4f, 0.6f, 0.8f};
  // An alpha texture leaves the colour alone (GL 1.1 table 3.18).
  EXPECT_EQ(textured_pixel(GL_ALPHA, texel, GL_MODULATE, color), (std::array<GLubyte, 4>{51, 102, 153, 41}));
  EXPECT_EQ(textured_pixel(GL_ALPHA, texel, GL_REPLACE, color), (std::array<GLubyte, 4>{51, 102, 153, 51}));
  // RGB and luminance keep the fragment's alpha under GL_REPLACE.
  EXPECT_EQ(textured_pixel(GL_RGB, texel, GL_REPLACE, color), (std::array<GLubyte, 4>{255, 0, 0, 204}));
  EXPECT_EQ(textured_pixel(GL_LUMINANCE, texel, GL_REPLACE, color), (std::array<GLubyte, 4>{255, 255, 255, 204}));
  // Intensity blends alpha with the environment colour's too: 0.8 (1 - 1) + 0.5 x 1.
  const GLfloat env[] = {0, 0, 1, 0.5f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
  EXPECT_EQ(textured_pixel(GL_INTENSITY, texel, GL_BLEND, color), (std::array<GLubyte, 4>{0, 0, 255, 128}));
  // GL_ADD clamps the colour sum and multiplies alphas.
  EXPECT_EQ(textured_pixel(GL_RGBA, texel, GL_ADD, color), (std::array<GLubyte, 4>{255, 102, 153, 41}));
}

TEST_F(GlTexture, CombineComputesGLsFunctions) {
  const std::array<GLubyte, 4> texel{255, 128, 0, 255};
  const std::array<GLfloat, 4> color{0.5f, 0.5f, 0.5f, 0.5f};
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD_SIGNED);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
  // (t + f - 0.5) x 2, clamped: (2, 1.004, 0) -> (1, 1, 0); alpha the fragment's.
  EXPECT_EQ(textured_pixel(GL_RGBA, texel, GL_COMBINE, color), (std::array<GLubyte, 4>{255, 255, 0, 128}));
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_SUBTRACT);  // t - f: green 128/255 - 0.5 is half a level
  EXPECT_EQ(textured_pixel(GL_RGBA, texel, GL_COMBINE, color), (std::array<GLubyte, 4>{128, 1, 0, 128}));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);  // 4 ((0.5)(0) + (0.002)(0) + (-0.5)(0)) = 0
  EXPECT_EQ(textured_pixel(GL_RGBA, texel, GL_COMBINE, color), (std::array<GLubyte, 4>{0, 0, 0, 0}));
  const std::array<GLfloat, 4> bright{1, 1, 0, 1};
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);  // 4 (0.25 + 0.5 x 0.002 + 0.25) > 1
  EXPECT_EQ(textured_pixel(GL_RGBA, texel, GL_COMBINE, bright), (std::array<GLubyte, 4>{255, 255, 255, 255}));
  const GLfloat constant[] = {0, 0, 1, 0.25f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);  // t a + f (1 - a) with a the constant's alpha
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  EXPECT_EQ(textured_pixel(GL_RGBA, texel, GL_COMBINE, color), (std::array<GLubyte, 4>{159, 128, 96, 128}));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);  // (1 - t) f: green (127/255) 0.5
  EXPECT_EQ(textured_pixel(GL_RGBA, texel, GL_COMBINE, color), (std::array<GLubyte, 4>{0, 63, 128, 128}));
}

}  // namespace
