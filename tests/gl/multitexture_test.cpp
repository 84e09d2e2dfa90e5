// Texture units, 3D textures, cube maps and depth textures call by call:
// each unit's own state, queries and errors, and worked texels drawn
// through them (the pictures themselves are compared with Mesa by the
// examples multitexture, cube_map, texture_3d and shadow_compare).
#include <GL/gl.h>
#include <GL/glu.h>

#include <array>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>
#include <glint/render/texture.h>

namespace {

constexpr int size = 16;

class GlMultitexture : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(size, size)); }
  void TearDown() override { glint::gl::destroy_context(); }

  static std::array<GLubyte, 4> pixel(int x, int y) {
    std::array<GLubyte, 4> p{};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
  }

  // A 1x1 RGBA texture of `texel` bound to the active unit's GL_TEXTURE_2D and enabled.
  static void solid_texture(std::array<GLubyte, 4> texel) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel.data());
    glEnable(GL_TEXTURE_2D);
  }
};

TEST_F(GlMultitexture, UnitsAreCountedAndChosenByName) {
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  EXPECT_EQ(units, 4);
  glActiveTexture(GL_TEXTURE0 + 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glActiveTextureARB(GL_TEXTURE3_ARB);
  GLint active = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  EXPECT_EQ(active, GL_TEXTURE3);
  glClientActiveTexture(GL_TEXTURE2);
  glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &active);
  EXPECT_EQ(active, GL_TEXTURE2);
  glMultiTexCoord2f(GL_TEXTURE0 + 7, 1, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlMultitexture, EachUnitKeepsItsBindingsEnablesEnvironmentAndCoordinates) {
  GLuint names[2];
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glMultiTexCoord3f(GL_TEXTURE1, 0.25f, 0.5f, 0.75f);
  glTexCoord2f(0.125f, 0.375f);  // unit 0's
  GLint bound = 0, mode = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(GLuint(bound), names[1]);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GLboolean(GL_FALSE));
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(mode, GL_ADD);
  std::array<GLfloat, 4> coords{};
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, coords.data());
  EXPECT_EQ(coords, (std::array<GLfloat, 4>{0.25f, 0.5f, 0.75f, 1}));
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(GLuint(bound), names[0]);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GLboolean(GL_TRUE));
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(mode, GL_MODULATE);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, coords.data());
  EXPECT_EQ(coords, (std::array<GLfloat, 4>{0.125f, 0.375f, 0, 1}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlMultitexture, EachUnitHasItsOwnTextureMatrixStack) {
  glMatrixMode(GL_TEXTURE);
  glActiveTexture(GL_TEXTURE1);
  glTranslatef(3, 0, 0);
  glPushMatrix();
  GLint depth = 0;
  glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 2);
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 1);
  std::array<GLfloat, 16> m{};
  glGetFloatv(GL_TEXTURE_MATRIX, m.data());
  EXPECT_EQ(m[12], 0.0f);
  glActiveTexture(GL_TEXTURE1);
  glGetFloatv(GL_TEXTURE_MATRIX, m.data());
  EXPECT_EQ(m[12], 3.0f);
}

TEST_F(GlMultitexture, TheTextureBitSavesEveryUnitAndTheActiveOne) {
  glActiveTexture(GL_TEXTURE2);
  glPushAttrib(GL_TEXTURE_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_3D);
  glPopAttrib();
  GLint active = 0, mode = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  EXPECT_EQ(active, GL_TEXTURE2);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GLboolean(GL_FALSE));
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(mode, GL_MODULATE);
  glActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_3D), GLboolean(GL_FALSE));
}

TEST_F(GlMultitexture, UnitsCombineInOrderWithThePreviousResult) {
  // Unit 0 modulates white by (200, 100, 50); unit 1 adds (20, 40, 60).
  solid_texture({200, 100, 50, 255});
  glActiveTexture(GL_TEXTURE1);
  GLuint name;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  solid_texture({20, 40, 60, 255});
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{220, 140, 110, 255}));
  // GL_COMBINE: REPLACE with GL_PRIMARY_COLOR ignores unit 0; GL_PREVIOUS takes its result.
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
  glColor3f(0, 1, 0);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{0, 255, 0, 255}));
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
  glColor3f(1, 1, 1);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{200, 100, 50, 255}));
  // The unit's own GL_TEXTUREi is its texel; another unit's is that unit's
  // texel (the crossbar, GL 1.4); a unit past the last is refused.
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE1);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{20, 40, 60, 255}));
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{200, 100, 50, 255}));
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0 + glint::render::max_texture_units);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlMultitexture, TextureArraysOfEachUnitFeedTheirUnit) {
  solid_texture({255, 255, 255, 255});
  glActiveTexture(GL_TEXTURE1);
  GLuint name;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  // Two texels, black then white: unit 1's s picks one.
  const GLubyte texels[] = {0, 0, 0, 255, 255, 255, 255, 255};
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glEnable(GL_TEXTURE_2D);
  const GLfloat positions[] = {-1, -1, 1, -1, 1, 1, -1, 1};
  const GLfloat unit1[] = {0.75f, 0, 0.75f, 0, 0.75f, 1, 0.75f, 1};
  glClientActiveTexture(GL_TEXTURE1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, unit1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glDrawArrays(GL_QUADS, 0, 4);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{255, 255, 255, 255}));
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);  // unit 1's current s, 0: the black texel
  glDrawArrays(GL_QUADS, 0, 4);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{0, 0, 0, 255}));
}

TEST(CubeCoordinates, TheMajorAxisPicksTheFaceAsGLsTable) {
  using glint::render::cube_coordinates;
  // +X: s = -z, t = -y; -Y: s = x, t = -z; +Z: s = x, t = -y (over the major axis, to [0, 1]).
  auto px = cube_coordinates({2, 1, -1});
  EXPECT_EQ(px.face, 0);
  EXPECT_FLOAT_EQ(px.st.x, 0.75f);
  EXPECT_FLOAT_EQ(px.st.y, 0.25f);
  auto ny = cube_coordinates({0.5f, -1, 0.5f});
  EXPECT_EQ(ny.face, 3);
  EXPECT_FLOAT_EQ(ny.st.x, 0.75f);
  EXPECT_FLOAT_EQ(ny.st.y, 0.25f);
  auto nz = cube_coordinates({0.5f, 0, -1});
  EXPECT_EQ(nz.face, 5);
  EXPECT_FLOAT_EQ(nz.st.x, 0.25f);
  // Ties go to z, then y (llvmpipe's order).
  EXPECT_EQ(cube_coordinates({1, 1, 1}).face, 4);
  EXPECT_EQ(cube_coordinates({1, -1, 0}).face, 3);
}

TEST_F(GlMultitexture, CubeMapFacesAreSampledByDirection) {
  GLuint name;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_CUBE_MAP, name);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  for (int f = 0; f < 6; ++f) {
    const GLubyte texel[] = {GLubyte(40 * f), GLubyte(255 - 40 * f), 7, 255};
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  }
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));  // faces are square
  glEnable(GL_TEXTURE_CUBE_MAP);
  glBegin(GL_QUADS);
  glTexCoord3f(0.1f, -0.9f, 0.2f);  // -Y
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glVertex2f(-1, 1);
  glEnd();
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{120, 135, 7, 255}));
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &bound);
  EXPECT_EQ(GLuint(bound), name);
}

TEST_F(GlMultitexture, VolumeLevelsKeepTheirDepthAndSlices) {
  // 2 x 1 x 2: slice 0 red and green, slice 1 blue and white.
  const GLubyte texels[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 2, 1, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  GLint depth = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &depth);
  EXPECT_EQ(depth, 2);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  GLint wrap = 0;
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &wrap);
  EXPECT_EQ(wrap, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_3D);
  glTexCoord3f(0.75f, 0.5f, 0.75f);  // slice 1's second texel
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{255, 255, 255, 255}));
  const GLubyte yellow[] = {255, 255, 0};
  glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 0, 1, 1, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, yellow);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{255, 255, 0, 255}));
  glTexCoord3f(0.25f, 0.5f, 0.25f);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{255, 0, 0, 255}));
  glTexImage3D(GL_TEXTURE_2D, 0, GL_RGB, 2, 1, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlMultitexture, Build3DMipmapsMakesTheWholeChain) {
  std::vector<GLubyte> texels(4 * 4 * 2 * 4, 200);
  EXPECT_EQ(gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels.data()), 0);
  GLint width = 0, depth = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 2, GL_TEXTURE_WIDTH, &width);
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 2, GL_TEXTURE_DEPTH, &depth);
  EXPECT_EQ(width, 1);
  EXPECT_EQ(depth, 1);
  EXPECT_EQ(gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 3, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 2, texels.data()),
            GLU_INVALID_VALUE);  // not a power of two
}

TEST_F(GlMultitexture, DepthTexturesCompareRWithTheStoredDepth) {
  // Depth 0.5 everywhere; r = 0.25 passes GL_LEQUAL (white), r = 0.75 fails (black).
  const GLfloat depths[] = {0.5f, 0.5f, 0.5f, 0.5f};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_RGBA, GL_FLOAT, depths);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));  // a depth format takes depth pixels
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  GLint value = 0;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &value);
  EXPECT_EQ(value, GL_LEQUAL);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &value);
  EXPECT_EQ(value, GL_LUMINANCE);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &value);
  EXPECT_EQ(value, 24);
  glEnable(GL_TEXTURE_2D);
  glTexCoord3f(0.5f, 0.5f, 0.25f);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{255, 255, 255, 255}));
  glTexCoord3f(0.5f, 0.5f, 0.75f);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{0, 0, 0, 255}));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{255, 255, 255, 255}));
  // GL_ALPHA mode: the result is alpha only, the colour stays the fragment's.
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{255, 0, 0, 255}));
  // Without the comparison the depth itself is the luminance.
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  glColor3f(1, 1, 1);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(pixel(8, 8), (std::array<GLubyte, 4>{128, 128, 128, 255}));
}

TEST_F(GlMultitexture, CopyTexImageOfDepthReadsTheDepthBuffer) {
  glClearDepth(0.25);
  glClear(GL_DEPTH_BUFFER_BIT);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0);
  std::array<GLfloat, 16> depths{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths.data());
  EXPECT_NEAR(depths[5], 0.25f, 1e-6f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
