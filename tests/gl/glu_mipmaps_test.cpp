// GLU 1.3's 1D mipmaps, chosen mipmap levels and gluUnProject4: the levels
// read back with glGetTexImage are the box averages of the level above, and
// gluUnProject4 inverts what gluProject does, without dividing by w.
#include <GL/glu.h>

#include <array>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

class GluMipmaps : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(8, 8)); }
  void TearDown() override { glint::gl::destroy_context(); }
};

std::vector<GLubyte> level_texels(GLenum target, GLint level, int count) {
  std::vector<GLubyte> texels(std::size_t(count) * 4, 0xAB);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  return texels;
}

GLint level_width(GLenum target, GLint level) {
  GLint width = -1;
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &width);
  return width;
}

TEST_F(GluMipmaps, Build1DMipmapsAveragesPairsDownToOneTexel) {
  const std::array<GLubyte, 16> row{0, 0, 0, 255, 100, 50, 10, 255, 200, 0, 20, 255, 40, 250, 30, 255};
  ASSERT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, row.data()), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(level_width(GL_TEXTURE_1D, 0), 4);
  EXPECT_EQ(level_width(GL_TEXTURE_1D, 1), 2);
  EXPECT_EQ(level_width(GL_TEXTURE_1D, 2), 1);
  EXPECT_EQ(level_texels(GL_TEXTURE_1D, 0, 4), std::vector<GLubyte>(row.begin(), row.end()));
  EXPECT_EQ(level_texels(GL_TEXTURE_1D, 1, 2), (std::vector<GLubyte>{50, 25, 5, 255, 120, 125, 25, 255}));
  EXPECT_EQ(level_texels(GL_TEXTURE_1D, 2, 1), (std::vector<GLubyte>{85, 75, 15, 255}));
}

TEST_F(GluMipmaps, Build1DMipmapsScalesToThePowerOfTwoNearest) {
  const std::vector<GLubyte> row(5 * 4, 200);
  ASSERT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 5, GL_RGBA, GL_UNSIGNED_BYTE, row.data()), 0);
  EXPECT_EQ(level_width(GL_TEXTURE_1D, 0), 4);
  EXPECT_EQ(level_texels(GL_TEXTURE_1D, 0, 4), std::vector<GLubyte>(16, 200));
  EXPECT_EQ(gluBuild1DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, row.data()), GLU_INVALID_ENUM);
  EXPECT_EQ(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 0, GL_RGBA, GL_UNSIGNED_BYTE, row.data()), GLU_INVALID_VALUE);
}

TEST_F(GluMipmaps, Build2DMipmapLevelsUploadsOnlyTheChosenLevels) {
  // Texel (x, y) channel c: 40 (x odd) + 20 (y odd) + 10 c + 8 (its 2 x 2 block's number), so that each
  // block's average is exact: 30 + 10 c + 8 block.
  std::vector<GLubyte> image(4 * 4 * 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c)
        image[std::size_t((y * 4 + x) * 4 + c)] =
            GLubyte(c == 3 ? 255 : 40 * (x % 2) + 20 * (y % 2) + 10 * c + 8 * (x / 2 + 2 * (y / 2)));
  // The image is level 1 of its chain (levels 1, 2, 3); only 2 and 3 are given to GL.
  ASSERT_EQ(gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 1, 2, 3, image.data()), 0);
  EXPECT_EQ(level_width(GL_TEXTURE_2D, 1), 0);
  EXPECT_EQ(level_width(GL_TEXTURE_2D, 2), 2);
  EXPECT_EQ(level_width(GL_TEXTURE_2D, 3), 1);
  // Level 2's texels average the image's 2 x 2 blocks.
  EXPECT_EQ(level_texels(GL_TEXTURE_2D, 2, 4),
            (std::vector<GLubyte>{30, 40, 50, 255, 38, 48, 58, 255, 46, 56, 66, 255, 54, 64, 74, 255}));
}

TEST_F(GluMipmaps, MipmapLevelsRefuseWhatGluRefuses) {
  const std::vector<GLubyte> image(6 * 4 * 4, 0);
  // Not a power of two.
  EXPECT_EQ(gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 6, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 2, image.data()),
            GLU_INVALID_VALUE);
  // Base below the image's own level, max past the chain's end, max below base.
  EXPECT_EQ(gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 1, 0, 2, image.data()),
            GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 3, image.data()),
            GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 2, 1, image.data()),
            GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 2, image.data()), 0);
  EXPECT_EQ(level_width(GL_TEXTURE_1D, 2), 1);
}

TEST(GluUnProject4, InvertsGluProjectKeepingW) {
  const std::array<GLdouble, 16> model{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, -1, -6, 1};
  std::array<GLdouble, 16> proj{};
  // glFrustum(-1, 1, -1, 1, 1, 10)
  proj[0] = 1;
  proj[5] = 1;
  proj[10] = -11.0 / 9.0;
  proj[11] = -1;
  proj[14] = -20.0 / 9.0;
  const std::array<GLint, 4> view{10, 20, 200, 100};
  GLdouble wx = 0, wy = 0, wz = 0;
  ASSERT_EQ(gluProject(0.25, 0.75, -1.5, model.data(), proj.data(), view.data(), &wx, &wy, &wz), GL_TRUE);
  // GLU multiplies (x, y, z, clipW) in normalised device coordinates by the
  // inverse: with clipW 1 that is the object point over the point's clip w,
  // here -(eye z) = 7.5, and w is 1 / 7.5.
  GLdouble x = 0, y = 0, z = 0, w = 0;
  ASSERT_EQ(gluUnProject4(wx, wy, wz, 1, model.data(), proj.data(), view.data(), 0, 1, &x, &y, &z, &w), GL_TRUE);
  EXPECT_NEAR(x / w, 0.25, 1e-9);
  EXPECT_NEAR(y / w, 0.75, 1e-9);
  EXPECT_NEAR(z / w, -1.5, 1e-9);
  EXPECT_NEAR(w, 1 / 7.5, 1e-9);
  // A depth range of [0.5, 1] maps the same window depth elsewhere; the same range undoes it.
  ASSERT_EQ(gluUnProject4(wx, wy, 0.5 + wz / 2, 1, model.data(), proj.data(), view.data(), 0.5, 1, &x, &y, &z, &w),
            GL_TRUE);
  EXPECT_NEAR(z / w, -1.5, 1e-9);
  const std::array<GLdouble, 16> singular{};
  EXPECT_EQ(gluUnProject4(wx, wy, wz, 1, singular.data(), proj.data(), view.data(), 0, 1, &x, &y, &z, &w), GL_FALSE);
}

}  // namespace
