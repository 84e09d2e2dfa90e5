// Mesa's rasterization rules through the GL entry points, as exact pixel
// sets: points and lines on the subpixel grid, the bottom-left fill rule,
// user clip planes, line and polygon stipple, and their state (queries,
// attribute groups, display lists, selection).
#include <GL/glu.h>

#include <array>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

class GlRaster : public testing::Test {
 protected:
  static constexpr int width = 250, height = 200;
  void SetUp() override {
    ASSERT_TRUE(glint::gl::create_context(width, height));
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, width, 0, height);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  void TearDown() override { glint::gl::destroy_context(); }

  // The red channel of every pixel, row 0 at the bottom.
  static std::vector<GLubyte> red() {
    std::vector<GLubyte> rgba(std::size_t(width) * height * 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    std::vector<GLubyte> r(std::size_t(width) * height);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = rgba[i * 4];
    return r;
  }
  static bool lit(const std::vector<GLubyte>& r, int x, int y) { return r[std::size_t(y) * width + x] != 0; }
  // The lit pixels of row y between x0 and x1 as a string of '#' and '.'.
  static std::string row(const std::vector<GLubyte>& r, int y, int x0, int x1) {
    std::string s;
    for (int x = x0; x <= x1; ++x) s += lit(r, x, y) ? '#' : '.';
    return s;
  }
};

TEST_F(GlRaster, OnePointPerPixelCoversEveryPixelOnce) {
  // Additive blending counts the points that land on each pixel.
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glColor3ub(1, 0, 0);
  glBegin(GL_POINTS);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) glVertex2i(x, y);
  glEnd();
  const std::vector<GLubyte> r = red();
  int wrong = 0;
  for (GLubyte count : r) wrong += count != 1;
  EXPECT_EQ(wrong, 0);
}

TEST_F(GlRaster, IntegerPointsAndLinesLandOnTheirPixels) {
  glColor3f(1, 1, 1);
  glBegin(GL_POINTS);
  glVertex2i(10, 20);
  glVertex2f(30.5f, 40.5f);
  glEnd();
  // A vertical line at integer x = 50 falls on the boundary: Mesa draws column 49.
  glBegin(GL_LINES);
  glVertex2i(50, 60);
  glVertex2i(50, 70);
  glEnd();
  const std::vector<GLubyte> r = red();
  EXPECT_TRUE(lit(r, 10, 20));
  EXPECT_FALSE(lit(r, 9, 19));
  EXPECT_TRUE(lit(r, 30, 40));
  for (int y = 60; y < 70; ++y) {
    EXPECT_TRUE(lit(r, 49, y)) << y;
    EXPECT_FALSE(lit(r, 50, y)) << y;
  }
  EXPECT_FALSE(lit(r, 49, 70));  // the last endpoint is left to the next segment
}

TEST_F(GlRaster, EdgesThroughPixelCentresKeepTheBottomAndLeftRows) {
  glColor3f(1, 1, 1);
  glRectf(10.5f, 10.5f, 14.5f, 13.5f);  // centres y = 10.5 .. 13.5 on its edges
  glRecti(20, 10, 24, 13);              // integer corners: exactly 4 x 3 pixels
  const std::vector<GLubyte> r = red();
  EXPECT_EQ(row(r, 9, 9, 15), ".......");
  EXPECT_EQ(row(r, 10, 9, 15), ".####..");  // the bottom edge's row and the left column are in
  EXPECT_EQ(row(r, 12, 9, 15), ".####..");
  EXPECT_EQ(row(r, 13, 9, 15), ".......");  // the top edge's row is out
  EXPECT_EQ(row(r, 9, 19, 25), ".......");
  EXPECT_EQ(row(r, 10, 19, 25), ".####..");
  EXPECT_EQ(row(r, 12, 19, 25), ".####..");
  EXPECT_EQ(row(r, 13, 19, 25), ".......");
}

TEST_F(GlRaster, ClipPlanesAreKeptInEyeSpaceAndClipEveryPrimitive) {
  GLint planes = 0;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &planes);
  EXPECT_EQ(planes, 8);  // Mesa's
  // x >= 100, given under a translation by 20: in eye space x >= 120.
  const GLdouble keep_right[4] = {1, 0, 0, -100};
  glPushMatrix();
  glTranslatef(20, 0, 0);
  glClipPlane(GL_CLIP_PLANE2, keep_right);
  glPopMatrix();
  GLdouble eye[4] = {0, 0, 0, 0};
  glGetClipPlane(GL_CLIP_PLANE2, eye);
  EXPECT_DOUBLE_EQ(eye[0], 1);
  EXPECT_DOUBLE_EQ(eye[3], -120);
  glEnable(GL_CLIP_PLANE2);
  EXPECT_EQ(glIsEnabled(GL_CLIP_PLANE2), GLboolean(GL_TRUE));
  glColor3f(1, 1, 1);
  glRectf(100, 10, 140, 20);
  glBegin(GL_LINES);
  glVertex2f(100, 30.5f);
  glVertex2f(140, 30.5f);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(119.5f, 40.5f);
  glVertex2f(120.5f, 40.5f);
  glEnd();
  const std::vector<GLubyte> r = red();
  EXPECT_EQ(row(r, 15, 117, 123), "...####");
  EXPECT_EQ(row(r, 30, 117, 123), "...####");
  EXPECT_EQ(row(r, 40, 117, 123), "...#...");
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glClipPlane(GL_CLIP_PLANE0 + 8, keep_right);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlRaster, ClipPlanesInterpolateTheColourAtTheCut) {
  const GLdouble keep_left[4] = {-1, 0, 0, 50};  // x <= 50
  glClipPlane(GL_CLIP_PLANE0, keep_left);
  glEnable(GL_CLIP_PLANE0);
  glBegin(GL_QUADS);
  glColor3f(0, 0, 0);
  glVertex2f(0, 0);
  glColor3f(1, 0, 0);
  glVertex2f(100, 0);
  glVertex2f(100, 10);
  glColor3f(0, 0, 0);
  glVertex2f(0, 10);
  glEnd();
  const std::vector<GLubyte> r = red();
  EXPECT_NEAR(int(r[5 * width + 49]), 126, 2);  // half way along the quad: half red
  EXPECT_EQ(int(r[5 * width + 50]), 0);         // beyond the plane: nothing drawn
}

TEST_F(GlRaster, TransformBitSavesThePlanesAndTheirEnables) {
  const GLdouble a[4] = {1, 2, 3, 4}, b[4] = {0, 1, 0, 0};
  glClipPlane(GL_CLIP_PLANE5, a);
  glEnable(GL_CLIP_PLANE5);
  glPushAttrib(GL_TRANSFORM_BIT);
  glClipPlane(GL_CLIP_PLANE5, b);
  glDisable(GL_CLIP_PLANE5);
  glPopAttrib();
  GLdouble back[4];
  glGetClipPlane(GL_CLIP_PLANE5, back);
  EXPECT_DOUBLE_EQ(back[1], 2);
  EXPECT_DOUBLE_EQ(back[3], 4);
  EXPECT_EQ(glIsEnabled(GL_CLIP_PLANE5), GLboolean(GL_TRUE));
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_CLIP_PLANE5);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_CLIP_PLANE5), GLboolean(GL_TRUE));
}

TEST_F(GlRaster, SelectionHonoursClipPlanesAndReportsMesasDepths) {
  std::array<GLuint, 64> buffer{};
  glSelectBuffer(GLsizei(buffer.size()), buffer.data());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, 1, 3);
  glMatrixMode(GL_MODELVIEW);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  auto triangle = [](float z) {
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, z);
    glVertex3f(0.5f, -0.5f, z);
    glVertex3f(0, 0.5f, z);
    glEnd();
  };
  triangle(-3);  // on the far plane: depth 1, which Mesa reports as 0
  glLoadName(2);
  triangle(-2);  // depth 0.5
  glLoadName(3);
  const GLdouble keep_above[4] = {0, 1, 0, -0.6};  // y >= 0.6: none of the triangle
  glClipPlane(GL_CLIP_PLANE1, keep_above);
  glEnable(GL_CLIP_PLANE1);
  triangle(-2);
  glDisable(GL_CLIP_PLANE1);
  ASSERT_EQ(glRenderMode(GL_RENDER), 2);
  EXPECT_EQ(buffer[0], 1u);
  EXPECT_EQ(buffer[1], 0u);
  EXPECT_EQ(buffer[2], 0u);
  EXPECT_EQ(buffer[3], 1u);
  EXPECT_EQ(buffer[5], 2147483648u);
  EXPECT_EQ(buffer[6], 2147483648u);
  EXPECT_EQ(buffer[7], 2u);
}

TEST_F(GlRaster, LineStippleRunsOnAlongAStripAndRestartsPerSegment) {
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x0F0F);  // 8 on, 8 off
  glColor3f(1, 1, 1);
  // Segments of 11.8 and 18.1 pixels (12 and 19 fragments counted), from
  // points off the pixel boundaries so that each piece's ends are plain.
  glBegin(GL_LINE_STRIP);
  glVertex2f(10.3f, 50.5f);
  glVertex2f(22.1f, 50.5f);
  glVertex2f(40.2f, 50.5f);
  glEnd();
  glBegin(GL_LINES);
  glVertex2f(10.3f, 60.5f);
  glVertex2f(22.1f, 60.5f);
  glVertex2f(22.1f, 60.5f);
  glVertex2f(40.2f, 60.5f);
  glEnd();
  const std::vector<GLubyte> r = red();
  EXPECT_EQ(row(r, 50, 10, 39), "########........########......");
  EXPECT_EQ(row(r, 60, 10, 39), "########....########........##");
  GLint factor = 0, pattern = 0;
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &factor);
  glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &pattern);
  EXPECT_EQ(factor, 2);
  EXPECT_EQ(pattern, 0x0F0F);
  glLineStipple(1000, 0x1234);
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &factor);
  EXPECT_EQ(factor, 256);  // clamped, as GL says
}

TEST_F(GlRaster, LineBitAndDisplayListsCarryTheStipple) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glLineStipple(3, 0xAAAA);
  glEnable(GL_LINE_STIPPLE);
  glEndList();
  glPushAttrib(GL_LINE_BIT);
  glCallList(list);
  GLint factor = 0;
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &factor);
  EXPECT_EQ(factor, 3);
  EXPECT_EQ(glIsEnabled(GL_LINE_STIPPLE), GLboolean(GL_TRUE));
  glPopAttrib();
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &factor);
  EXPECT_EQ(factor, 1);
  EXPECT_EQ(glIsEnabled(GL_LINE_STIPPLE), GLboolean(GL_FALSE));
  glDeleteLists(list, 1);
}

TEST_F(GlRaster, PolygonStippleIsAlignedToTheWindow) {
  std::array<GLubyte, 128> pattern{};
  for (int y = 0; y < 32; ++y) {
    // Row y: its leftmost y % 8 + 1 pixels of each byte.
    for (int b = 0; b < 4; ++b) pattern[std::size_t(y * 4 + b)] = GLubyte(0xFF00 >> (y % 8 + 1));
  }
  glPolygonStipple(pattern.data());
  glEnable(GL_POLYGON_STIPPLE);
  glColor3f(1, 1, 1);
  glRecti(3, 32, 19, 36);  // starts 3 pixels into the pattern's row, rows 0 .. 3
  const std::vector<GLubyte> r = red();
  EXPECT_EQ(row(r, 32, 0, 18), "........#.......#..");
  EXPECT_EQ(row(r, 33, 0, 18), "........##......##.");
  EXPECT_EQ(row(r, 35, 0, 18), "...#....####....###");
  std::array<GLubyte, 128> back{};
  glGetPolygonStipple(back.data());
  EXPECT_EQ(back, pattern);
}

TEST_F(GlRaster, PolygonStippleBitSavesThePattern) {
  std::array<GLubyte, 128> zeros{}, back{};
  glPushAttrib(GL_POLYGON_STIPPLE_BIT);
  glPolygonStipple(zeros.data());
  glPopAttrib();
  glGetPolygonStipple(back.data());
  for (GLubyte b : back) ASSERT_EQ(b, 0xFF);  // GL's initial pattern: every bit set
  glPushAttrib(GL_POLYGON_BIT);
  glEnable(GL_POLYGON_STIPPLE);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_POLYGON_STIPPLE), GLboolean(GL_FALSE));
}

TEST_F(GlRaster, LineWidthAndPointSizeLimitsAreLlvmpipes) {
  GLfloat range[2] = {0, 0}, granularity = 0;
  glGetFloatv(GL_LINE_WIDTH_RANGE, range);
  glGetFloatv(GL_LINE_WIDTH_GRANULARITY, &granularity);
  EXPECT_EQ(range[0], 1.0f);
  EXPECT_EQ(range[1], 255.0f);
  EXPECT_FLOAT_EQ(granularity, 0.1f);
  glGetFloatv(GL_POINT_SIZE_RANGE, range);
  EXPECT_EQ(range[1], 255.0f);
}

TEST_F(GlRaster, DrawElementsQuadsSplitAlongTheOtherDiagonal) {
  // One quad, red at corner 1 only. Split along 0-2 (glBegin, glDrawArrays)
  // corner 1 reaches a pixel with its weight in triangle 0 1 2; split along
  // 1-3 (glDrawElements, as Mesa) with its weight in triangle 0 1 3 or 1 2 3.
  const GLfloat corners[] = {0, 0, 100, 0, 100, 100, 0, 100};
  const GLfloat colors[] = {0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0};
  const GLubyte indices[] = {0, 1, 2, 3};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, corners);
  glColorPointer(3, GL_FLOAT, 0, colors);
  glDrawArrays(GL_QUADS, 0, 4);
  std::vector<GLubyte> r = red();
  EXPECT_NEAR(int(r[50 * width + 75]), 64, 2);  // (75.5, 50.5): weight 0.25
  EXPECT_NEAR(int(r[25 * width + 50]), 64, 2);  // (50.5, 25.5): weight 0.25
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, indices);
  r = red();
  EXPECT_NEAR(int(r[50 * width + 75]), 126, 2);  // in 1 2 3: weight 1 - y / 100
  EXPECT_NEAR(int(r[25 * width + 50]), 129, 2);  // in 0 1 3: weight x / 100
}

}  // namespace
