// Feedback mode's rules call by call (the values themselves are compared with
// Mesa's by examples/gl/feedback.c), glGetMap, glPointParameter, the
// colour-index and edge-flag calls an RGBA window accepts, glMultiDraw* and
// glDrawRangeElements.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include <array>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

class GlFeedback : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(20, 10)); }
  void TearDown() override { glint::gl::destroy_context(); }
};

TEST_F(GlFeedback, NeedsABufferAndKeepsItWhileInFeedbackMode) {
  EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  std::array<GLfloat, 8> buffer{};
  glFeedbackBuffer(GLsizei(buffer.size()), GL_4D_COLOR_TEXTURE + 1, buffer.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glFeedbackBuffer(-1, GL_2D, buffer.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFeedbackBuffer(GLsizei(buffer.size()), GL_2D, buffer.data());
  EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
  glFeedbackBuffer(GLsizei(buffer.size()), GL_2D, buffer.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  GLint mode = 0;
  glGetIntegerv(GL_RENDER_MODE, &mode);
  EXPECT_EQ(mode, GL_FEEDBACK);
  EXPECT_EQ(glRenderMode(GL_RENDER), 0);
}

// A point at the centre of a 20 x 10 window, in window coordinates, then a
// pass-through marker; the count is of values, and an overflow is -1.
TEST_F(GlFeedback, WritesWindowCoordinatesAndPassThroughTokens) {
  std::array<GLfloat, 16> buffer{};
  glFeedbackBuffer(GLsizei(buffer.size()), GL_3D, buffer.data());
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glVertex3f(0.0f, 0.0f, 0.5f);
  glVertex3f(2.0f, 0.0f, 0.0f);  // outside the view volume
  glEnd();
  glPassThrough(7.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 6);
  EXPECT_EQ(buffer[0], GLfloat(GL_POINT_TOKEN));
  EXPECT_FLOAT_EQ(buffer[1], 10.0f);
  EXPECT_FLOAT_EQ(buffer[2], 5.0f);
  EXPECT_FLOAT_EQ(buffer[3], 0.75f);
  EXPECT_EQ(buffer[4], GLfloat(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(buffer[5], 7.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  glFeedbackBuffer(3, GL_3D, buffer.data());
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glVertex2f(0.0f, 0.0f);
  glEnd();
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
}

// Feedback draws nothing: the window keeps its clear colour.
TEST_F(GlFeedback, DrawsNoPixels) {
  std::array<GLfloat, 64> buffer{};
  glFeedbackBuffer(GLsizei(buffer.size()), GL_2D, buffer.data());
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(0.0f, 1.0f);
  glEnd();
  EXPECT_EQ(glRenderMode(GL_RENDER), 8);  // GL_POLYGON_TOKEN, 3, three (x, y)
  EXPECT_EQ(buffer[0], GLfloat(GL_POLYGON_TOKEN));
  EXPECT_EQ(buffer[1], 3.0f);
  std::array<GLubyte, 4> pixel{};
  glReadPixels(10, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
  EXPECT_EQ(pixel[0], 0);
}

TEST_F(GlFeedback, GetMapReportsOrderDomainAndControlPoints) {
  const GLfloat points[] = {0, 0, 0, 1, 2, 0, 3, 3, 0};
  glMap1f(GL_MAP1_VERTEX_3, 0.5f, 2.0f, 3, 3, points);
  GLint order = 0;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  EXPECT_EQ(order, 3);
  std::array<GLdouble, 2> domain{};
  glGetMapdv(GL_MAP1_VERTEX_3, GL_DOMAIN, domain.data());
  EXPECT_EQ(domain[0], 0.5);
  EXPECT_EQ(domain[1], 2.0);
  std::array<GLfloat, 9> coefficients{};
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, coefficients.data());
  for (std::size_t i = 0; i < coefficients.size(); ++i) EXPECT_EQ(coefficients[i], points[i]) << i;
  std::array<GLint, 2> orders{};
  glGetMapiv(GL_MAP2_COLOR_4, GL_ORDER, orders.data());  // undefined: GL's initial order 1
  EXPECT_EQ(orders[0], 1);
  EXPECT_EQ(orders[1], 1);
  glGetMapiv(GL_MAP1_VERTEX_3, GL_LINE, &order);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlFeedback, PointParametersCheckTheirArguments) {
  glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  const GLfloat attenuation[] = {1.0f, 0.5f, 0.25f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
  glPointParameterfARB(GL_POINT_SIZE_MAX, 10.0f);
  glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Colour indices and edge flags are accepted without error in an RGBA window, as Mesa accepts them.
TEST_F(GlFeedback, IndexAndEdgeFlagCallsAreAccepted) {
  glIndexi(3);
  glIndexf(2.5f);
  glIndexMask(0xff);
  glClearIndex(1.0f);
  glEdgeFlag(GL_FALSE);
  const GLboolean flags[] = {GL_TRUE, GL_FALSE};
  glEdgeFlagPointer(0, flags);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glEnableClientState(GL_INDEX_ARRAY);
  const GLint indices[] = {1, 2};
  glIndexPointer(GL_INT, 0, indices);
  GLvoid* pointer = nullptr;
  glGetPointerv(GL_EDGE_FLAG_ARRAY_POINTER, &pointer);
  EXPECT_EQ(pointer, flags);
  glIndexPointer(GL_BYTE, 0, indices);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glEdgeFlagPointer(-1, flags);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

// glMultiDrawArrays and glDrawRangeElements draw what the single calls draw (counted in feedback).
TEST_F(GlFeedback, MultiDrawIsOneDrawPerEntry) {
  const GLfloat vertices[] = {-0.5f, -0.5f, 0.5f, -0.5f, 0.0f, 0.5f, -0.25f, 0.0f, 0.25f, 0.0f, 0.0f, 0.25f};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, vertices);
  std::vector<GLfloat> buffer(256);
  glFeedbackBuffer(GLsizei(buffer.size()), GL_2D, buffer.data());
  glRenderMode(GL_FEEDBACK);
  const GLint first[] = {0, 3};
  const GLsizei count[] = {3, 3};
  glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
  EXPECT_EQ(glRenderMode(GL_RENDER), 16);
  const GLushort elements[] = {3, 4, 5};
  const void* lists[] = {elements, elements};
  glRenderMode(GL_FEEDBACK);
  glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, lists, 2);
  glDrawRangeElements(GL_TRIANGLES, 3, 5, 3, GL_UNSIGNED_SHORT, elements);
  EXPECT_EQ(glRenderMode(GL_RENDER), 24);
  glDrawRangeElements(GL_TRIANGLES, 5, 3, 3, GL_UNSIGNED_SHORT, elements);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

}  // namespace
