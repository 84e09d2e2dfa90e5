// A multisample drawable (gl_multisample.h): the queries, the samples drawn
// at their positions or at the centre, and pixel rectangles kept across draws.
#include <GL/gl.h>

#include <array>
#include <cstdint>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

constexpr int size = 16;

class GlMultisample : public testing::Test {
 protected:
  void SetUp() override {
    glint::gl::DrawableBuffers buffers;
    buffers.multisample = true;
    ASSERT_TRUE(glint::gl::create_context(size, size, buffers));
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, size, 0, size, -1, 1);
    glMatrixMode(GL_MODELVIEW);
  }
  void TearDown() override { glint::gl::destroy_context(); }
  static GLint integer(GLenum pname) {
    GLint v = -1;
    glGetIntegerv(pname, &v);
    return v;
  }
  static std::array<GLubyte, 4> pixel(int x, int y) {
    std::array<GLubyte, 4> rgba{};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return rgba;
  }
  // A white rectangle whose left edge lies `offset` pixels into column 4.
  static void rectangle_from(float offset) {
    glColor3f(1, 1, 1);
    glRectf(4.0f + offset, 2.0f, 10.0f, 10.0f);
  }
};

TEST_F(GlMultisample, ReportsFourSamplesAndTheEnableInItsGroup) {
  EXPECT_EQ(integer(GL_SAMPLE_BUFFERS), 1);
  EXPECT_EQ(integer(GL_SAMPLES), glint::gl::multisample_samples);
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE);
  glPushAttrib(GL_MULTISAMPLE_BIT);
  glDisable(GL_MULTISAMPLE);
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_FALSE);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlSingleSample, ReportsNoSamples) {
  ASSERT_TRUE(glint::gl::create_context(4, 4));
  GLint buffers = -1, samples = -1;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &buffers);
  glGetIntegerv(GL_SAMPLES, &samples);
  EXPECT_EQ(buffers, 0);
  EXPECT_EQ(samples, 0);
  glint::gl::destroy_context();
}

// The resolved pixel is sample 0's, at x = 0.375 of the pixel: an edge at
// 0.3 covers it and one at 0.45 does not, with GL_MULTISAMPLE on; off, the
// pixel centre decides, and the edge at 0.45 covers it too.
TEST_F(GlMultisample, AnEdgeCoversThePixelWhereItCoversSampleZero) {
  rectangle_from(0.3f);
  EXPECT_EQ(pixel(4, 5)[0], 255);
  glClear(GL_COLOR_BUFFER_BIT);
  rectangle_from(0.45f);
  EXPECT_EQ(pixel(4, 5)[0], 0);
  EXPECT_EQ(pixel(5, 5)[0], 255);
  glDisable(GL_MULTISAMPLE);
  glClear(GL_COLOR_BUFFER_BIT);
  rectangle_from(0.45f);
  EXPECT_EQ(pixel(4, 5)[0], 255);
  glClear(GL_COLOR_BUFFER_BIT);
  rectangle_from(0.55f);
  EXPECT_EQ(pixel(4, 5)[0], 0);
}

// Each sample keeps its own depth: a nearer rectangle drawn first, whose
// edge covers sample 0 but not the pixel centre, keeps a farther one out of
// sample 0 only.
TEST_F(GlMultisample, DepthIsTestedPerSample) {
  glEnable(GL_DEPTH_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRectf(4.3f, 2.0f, 10.0f, 10.0f);  // z 0, covering sample 0 of column 4
  glColor3f(0, 1, 0);
  glBegin(GL_QUADS);
  glVertex3f(0, 0, -0.5f);  // behind
  glVertex3f(size, 0, -0.5f);
  glVertex3f(size, size, -0.5f);
  glVertex3f(0, size, -0.5f);
  glEnd();
  EXPECT_EQ(pixel(4, 5)[0], 255);
  EXPECT_EQ(pixel(4, 5)[1], 0);
  EXPECT_EQ(pixel(3, 5)[1], 255);
}

// glDrawPixels writes the resolved picture; a later primitive elsewhere keeps it.
TEST_F(GlMultisample, PixelRectanglesSurviveTheNextDraw) {
  const std::array<GLubyte, 4 * 4> red{255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
  glRasterPos2i(12, 12);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, red.data());
  rectangle_from(0.0f);
  EXPECT_EQ(pixel(12, 12)[0], 255);
  EXPECT_EQ(pixel(13, 13)[1], 0);
  EXPECT_EQ(pixel(6, 6)[1], 255);
  // Cleared with the samples, after being read.
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(pixel(12, 12)[0], 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
