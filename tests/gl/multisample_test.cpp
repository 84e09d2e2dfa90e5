// A multisample drawable (gl_multisample.h): the queries, the samples drawn
// at their positions or at the centre, pixel rectangles kept across draws,
// and the multisample fragment operations (sample coverage, alpha to
// coverage and to one).
#define GL_GLEXT_PROTOTYPES  // glSampleCoverageARB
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
  static std::array<GLubyte, 3> rgb(int x, int y) {
    const std::array<GLubyte, 4> p = pixel(x, y);
    return {p[0], p[1], p[2]};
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

TEST_F(GlMultisample, SampleCoverageStateIsKeptInItsGroups) {
  GLfloat value = -1;
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 1.0f);
  EXPECT_EQ(integer(GL_SAMPLE_COVERAGE_INVERT), GL_FALSE);
  for (GLenum cap : {GL_SAMPLE_COVERAGE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE})
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE) << cap;
  glPushAttrib(GL_MULTISAMPLE_BIT);
  glSampleCoverageARB(2.5f, GL_TRUE);  // clamped to [0, 1]
  glEnable(GL_SAMPLE_COVERAGE);
  glEnable(GL_SAMPLE_ALPHA_TO_ONE);
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 1.0f);
  EXPECT_EQ(integer(GL_SAMPLE_COVERAGE_INVERT), GL_TRUE);
  glSampleCoverage(-1.0f, GL_FALSE);
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 0.0f);
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_SAMPLE_COVERAGE);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_COVERAGE), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE), GL_FALSE);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_COVERAGE), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE), GL_FALSE);
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 1.0f);
  // Compiled into display lists; refused between glBegin and glEnd.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glSampleCoverage(0.5f, GL_TRUE);
  glEndList();
  EXPECT_EQ(integer(GL_SAMPLE_COVERAGE_INVERT), GL_FALSE);
  glCallList(list);
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
  EXPECT_EQ(value, 0.5f);
  EXPECT_EQ(integer(GL_SAMPLE_COVERAGE_INVERT), GL_TRUE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBegin(GL_TRIANGLES);
  glSampleCoverage(1.0f, GL_FALSE);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

// The mask is the first floor(4 value) samples (Mesa's), and the resolved
// pixel is sample 0's: drawn from a value of 0.25, or below it inverted.
TEST_F(GlMultisample, SampleCoverageShowsWhereItsMaskHoldsSampleZero) {
  glEnable(GL_SAMPLE_COVERAGE);
  const struct {
    float value;
    GLboolean invert;
    bool drawn;
  } cases[] = {{0.0f, GL_FALSE, false}, {0.249f, GL_FALSE, false}, {0.25f, GL_FALSE, true}, {0.6f, GL_FALSE, true},
               {0.2f, GL_TRUE, true},   {0.25f, GL_TRUE, false},   {1.0f, GL_TRUE, false}};
  for (const auto& c : cases) {
    glClear(GL_COLOR_BUFFER_BIT);
    glSampleCoverage(c.value, c.invert);
    rectangle_from(0.0f);
    EXPECT_EQ(pixel(6, 6)[0], c.drawn ? 255 : 0) << c.value << " inverted " << int(c.invert);
    // Pixel rectangles write the resolved picture under sample 0's rule too.
    const std::array<GLubyte, 4> red{255, 0, 0, 255};
    glRasterPos2i(12, 12);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, red.data());
    EXPECT_EQ(pixel(12, 12)[0], c.drawn ? 255 : 0) << c.value << " inverted " << int(c.invert);
  }
  // No mask without GL_MULTISAMPLE.
  glSampleCoverage(0.0f, GL_FALSE);
  glDisable(GL_MULTISAMPLE);
  glClear(GL_COLOR_BUFFER_BIT);
  rectangle_from(0.0f);
  EXPECT_EQ(pixel(6, 6)[0], 255);
}

// Sample s keeps a fragment whose alpha exceeds s / 4: sample 0 all but
// alpha 0. Alpha to one then blends the fragment as opaque.
TEST_F(GlMultisample, AlphaToCoverageDropsAlphaZeroAndAlphaToOneMakesOpaque) {
  glEnable(GL_DEPTH_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glColor4f(1, 1, 1, 0);
  glRectf(2, 2, 8, 8);  // dropped: neither colour nor depth
  glColor4f(0, 1, 0, 1.0f / 255);
  glRectf(8, 2, 14, 8);  // kept by sample 0
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glColor4f(0, 0, 1, 1);
  glBegin(GL_QUADS);  // behind both
  glVertex3f(0, 0, -0.5f);
  glVertex3f(size, 0, -0.5f);
  glVertex3f(size, size, -0.5f);
  glVertex3f(0, size, -0.5f);
  glEnd();
  EXPECT_EQ(rgb(4, 4), (std::array<GLubyte, 3>{0, 0, 255}));
  EXPECT_EQ(pixel(10, 4)[1], 255);
  EXPECT_EQ(pixel(10, 4)[2], 0);

  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1, 0, 0, 0.25f);
  glRectf(2, 10, 8, 14);
  EXPECT_EQ(rgb(4, 12), (std::array<GLubyte, 3>{64, 0, 191}));
  glEnable(GL_SAMPLE_ALPHA_TO_ONE);
  glRectf(2, 10, 8, 14);
  EXPECT_EQ(rgb(4, 12), (std::array<GLubyte, 3>{255, 0, 0}));
  // Neither without GL_MULTISAMPLE.
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glDisable(GL_MULTISAMPLE);
  glColor4f(0, 1, 0, 0.25f);
  glRectf(2, 10, 8, 14);
  EXPECT_EQ(rgb(4, 12), (std::array<GLubyte, 3>{191, 64, 0}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// In a window without samples the multisample operations change nothing.
TEST(GlSingleSample, IgnoresSampleCoverageAndAlphaToCoverage) {
  ASSERT_TRUE(glint::gl::create_context(4, 4));
  glEnable(GL_SAMPLE_COVERAGE);
  glSampleCoverage(0.0f, GL_FALSE);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glColor4f(1, 1, 1, 0);
  glRectf(-1, -1, 1, 1);
  std::array<GLubyte, 4> rgba{};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  EXPECT_EQ(rgba[0], 255);  // drawn, though its alpha is 0 and the coverage value 0
  EXPECT_EQ(rgba[2], 255);
  glint::gl::destroy_context();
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
