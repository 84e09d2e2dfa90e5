// Fog, the stencil and accumulation buffers, the logic op, glDepthFunc and
// a drawable without a depth buffer: state, glGet, errors and worked pixels.
#define GL_GLEXT_PROTOTYPES  // glFogCoordfEXT, declared by glext.h as Mesa's
#include <GL/gl.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

constexpr int size = 16;

class GlFragment : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(size, size, {true, true, true})); }
  void TearDown() override { glint::gl::destroy_context(); }
  static GLint integer(GLenum pname) {
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
  }
  static float real(GLenum pname) {
    GLfloat v = -12345;
    glGetFloatv(pname, &v);
    return v;
  }
  static std::vector<GLubyte> pixel(int x, int y) {
    std::vector<GLubyte> rgba(4);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return rgba;
  }
  // A quad over the whole drawable at object depth z (window depth (z + 1) / 2 under the identity).
  static void full_quad(float z) {
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, z);
    glVertex3f(1, -1, z);
    glVertex3f(1, 1, z);
    glVertex3f(-1, 1, z);
    glEnd();
  }
};

TEST_F(GlFragment, BufferBitsFollowTheDrawable) {
  EXPECT_EQ(integer(GL_DEPTH_BITS), 24);
  EXPECT_EQ(integer(GL_STENCIL_BITS), 8);
  EXPECT_EQ(integer(GL_ACCUM_RED_BITS), 16);
  EXPECT_EQ(integer(GL_ACCUM_ALPHA_BITS), 16);
  glint::gl::destroy_context();
  ASSERT_TRUE(glint::gl::create_context(size, size, {false, false, false}));
  EXPECT_EQ(integer(GL_DEPTH_BITS), 0);
  EXPECT_EQ(integer(GL_STENCIL_BITS), 0);
  EXPECT_EQ(integer(GL_ACCUM_GREEN_BITS), 0);
  glAccum(GL_ACCUM, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(GlFragment, FogStateHasGlsDefaultsAndChecksItsArguments) {
  EXPECT_EQ(glIsEnabled(GL_FOG), GLboolean(GL_FALSE));
  EXPECT_EQ(integer(GL_FOG_MODE), GL_EXP);
  EXPECT_FLOAT_EQ(real(GL_FOG_DENSITY), 1.0f);
  EXPECT_FLOAT_EQ(real(GL_FOG_END), 1.0f);
  EXPECT_EQ(integer(GL_FOG_HINT), GL_DONT_CARE);
  EXPECT_EQ(integer(GL_FOG_COORDINATE_SOURCE_EXT), GL_FRAGMENT_DEPTH_EXT);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2.0f);
  const GLfloat color[4] = {0.25f, 0.5f, 2.0f, 1.0f};
  glFogfv(GL_FOG_COLOR, color);
  glHint(GL_FOG_HINT, GL_NICEST);
  EXPECT_EQ(integer(GL_FOG_MODE), GL_LINEAR);
  EXPECT_FLOAT_EQ(real(GL_FOG_START), 2.0f);
  GLfloat got[4];
  glGetFloatv(GL_FOG_COLOR, got);
  EXPECT_FLOAT_EQ(got[2], 1.0f);  // clamped
  EXPECT_EQ(integer(GL_FOG_HINT), GL_NICEST);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glFogi(GL_FOG_MODE, GL_LINE);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glFogf(GL_FOG_DENSITY, -1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glFogCoordfEXT(3.5f);
  EXPECT_FLOAT_EQ(real(GL_CURRENT_FOG_COORDINATE_EXT), 3.5f);
  glFogf(GL_FOG_COLOR, 0.5f);  // one value, as Mesa reads it: (0.5, 0, 0, 0)
  glGetFloatv(GL_FOG_COLOR, got);
  EXPECT_FLOAT_EQ(got[0], 0.5f);
  EXPECT_FLOAT_EQ(got[1], 0.0f);
  EXPECT_FLOAT_EQ(got[3], 0.0f);
}

// Linear fog from start 0 to end 4 under an orthographic camera: a quad at
// eye z = -1 is a quarter of the way in, f = 0.75.
TEST_F(GlFragment, LinearFogMixesByEyeDistance) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -1, 1, 0, 10);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 4.0f);
  const GLfloat white[4] = {1, 1, 1, 1};
  glFogfv(GL_FOG_COLOR, white);
  glColor3f(0, 0, 0);
  full_quad(-1.0f);
  EXPECT_EQ(pixel(8, 8)[0], 64);  // 255 (1 - 0.75)
  // EXP2 at density 0.5 and |z| = 2: f = exp(-1).
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.5f);
  full_quad(-2.0f);
  EXPECT_NEAR(pixel(8, 8)[0], 255 * (1 - std::exp(-1.0)), 1.0);
}

TEST_F(GlFragment, FogCoordinatesReplaceTheDepthWhenAsked) {
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 10.0f);
  const GLfloat white[4] = {1, 1, 1, 1};
  glFogfv(GL_FOG_COLOR, white);
  glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT);
  glColor3f(0, 0, 0);
  glFogCoordfEXT(5.0f);
  full_quad(0.0f);
  EXPECT_NEAR(pixel(8, 8)[0], 128, 1);
}

TEST_F(GlFragment, StencilStateAndErrors) {
  EXPECT_EQ(integer(GL_STENCIL_FUNC), GL_ALWAYS);
  EXPECT_EQ(integer(GL_STENCIL_VALUE_MASK), 255);  // Mesa's values
  EXPECT_EQ(integer(GL_STENCIL_WRITEMASK), 255);
  EXPECT_EQ(integer(GL_STENCIL_FAIL), GL_KEEP);
  glStencilFunc(GL_GEQUAL, 300, 0x0f);
  glStencilOp(GL_ZERO, GL_INCR, GL_INVERT);
  glStencilMask(0x3);
  glClearStencil(7);
  EXPECT_EQ(integer(GL_STENCIL_FUNC), GL_GEQUAL);
  EXPECT_EQ(integer(GL_STENCIL_REF), 255);  // clamped to the 8 bits, as Mesa reports it
  EXPECT_EQ(integer(GL_STENCIL_VALUE_MASK), 0x0f);
  EXPECT_EQ(integer(GL_STENCIL_PASS_DEPTH_FAIL), GL_INCR);
  EXPECT_EQ(integer(GL_STENCIL_PASS_DEPTH_PASS), GL_INVERT);
  EXPECT_EQ(integer(GL_STENCIL_WRITEMASK), 3);
  EXPECT_EQ(integer(GL_STENCIL_CLEAR_VALUE), 7);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glStencilFunc(GL_KEEP, 0, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glStencilOp(GL_KEEP, GL_LESS, GL_KEEP);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glPushAttrib(GL_STENCIL_BUFFER_BIT);
  glStencilFunc(GL_NEVER, 1, 1);
  glEnable(GL_STENCIL_TEST);
  glPopAttrib();
  EXPECT_EQ(integer(GL_STENCIL_FUNC), GL_GEQUAL);
  EXPECT_EQ(glIsEnabled(GL_STENCIL_TEST), GLboolean(GL_FALSE));
}

// A mask drawn into the stencil buffer, then a quad only where it is 1; a
// second quad behind the first counts its depth failures with GL_INCR.
TEST_F(GlFragment, StencilTestMasksAndCounts) {
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glRectf(-1, -1, 0, 1);  // the left half
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glColor3f(1, 0, 0);
  full_quad(0.0f);
  EXPECT_EQ(pixel(4, 8)[0], 255);
  EXPECT_EQ(pixel(12, 8)[0], 0);

  glEnable(GL_DEPTH_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_INCR, GL_KEEP);
  full_quad(-0.5f);  // in front: depth 0.25, passes
  full_quad(0.5f);   // behind: fails the depth test, stencil + 1
  full_quad(0.5f);
  glStencilFunc(GL_EQUAL, 3, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glDisable(GL_DEPTH_TEST);
  glColor3f(0, 1, 0);
  full_quad(0.0f);
  EXPECT_EQ(pixel(4, 8)[1], 255);  // 1 + 2 failures
  EXPECT_EQ(pixel(12, 8)[1], 0);   // 0 + 2
}

TEST_F(GlFragment, NoStencilBufferSkipsTheTest) {
  glint::gl::destroy_context();
  ASSERT_TRUE(glint::gl::create_context(size, size));
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 0, 0xff);
  glColor3f(1, 1, 1);
  full_quad(0.0f);
  EXPECT_EQ(pixel(8, 8)[0], 255);
}

TEST_F(GlFragment, NoDepthBufferSkipsTheDepthTest) {
  glint::gl::destroy_context();
  ASSERT_TRUE(glint::gl::create_context(size, size, {false, false, false}));
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 0, 0);
  full_quad(-0.5f);
  glColor3f(0, 0, 1);
  full_quad(0.5f);  // behind, drawn later: covers
  EXPECT_EQ(pixel(8, 8)[2], 255);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GLboolean(GL_TRUE));
}

TEST_F(GlFragment, DepthFunctionsCompareAsNamed) {
  glEnable(GL_DEPTH_TEST);
  const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  // Drawn at the stored depth (0.5), then in front of it (0.25).
  const bool at_equal[8] = {false, false, true, true, false, false, true, true};
  const bool in_front[8] = {false, true, false, true, false, true, false, true};
  for (int i = 0; i < 8; ++i) {
    for (int pass = 0; pass < 2; ++pass) {
      glDepthFunc(GL_LESS);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glColor3f(0, 0, 0);
      full_quad(0.0f);
      glDepthFunc(funcs[i]);
      glColor3f(1, 1, 1);
      full_quad(pass == 0 ? 0.0f : -0.5f);
      EXPECT_EQ(pixel(8, 8)[0] == 255, pass == 0 ? at_equal[i] : in_front[i]) << i << " pass " << pass;
    }
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Every operation in turn, with the pixels Mesa's llvmpipe gives for the
// same calls in a GLUT window (its accumulation buffer holds linear values
// of the sRGB-encoded colour buffer, 16 bits signed).
TEST_F(GlFragment, AccumulationMatchesMesasPixels) {
  auto expect = [](const char* what, int r, int g, int b) {
    const auto p = pixel(5, 5);
    EXPECT_EQ(p[0], r) << what;
    EXPECT_EQ(p[1], g) << what;
    EXPECT_EQ(p[2], b) << what;
  };
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClearAccum(0, 0, 0, 0);
  glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  expect("clear", 26, 26, 38);
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_RETURN, 1.0f);
  expect("load 1, return 1", 26, 26, 38);
  glAccum(GL_MULT, 0.5f);
  glAccum(GL_RETURN, 1.0f);
  expect("mult 0.5", 16, 16, 25);
  glAccum(GL_ADD, 0.1f);
  glAccum(GL_RETURN, 1.0f);
  expect("add 0.1", 91, 91, 93);
  glAccum(GL_RETURN, 2.0f);
  expect("return 2", 126, 126, 129);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_ACCUM, 0.5f);
  glAccum(GL_RETURN, 1.0f);
  expect("accum 0.5", 93, 93, 97);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, 1.2f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  expect("masked return 1.2", 102, 93, 106);

  glAccum(GL_ADD + 1, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glClearAccum(2.0f, -0.5f, 0, 0);
  GLfloat clear[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, clear);
  EXPECT_FLOAT_EQ(clear[0], 1.0f);
  EXPECT_FLOAT_EQ(clear[1], -0.5f);
}

TEST_F(GlFragment, LogicOpsCombineThePackedValues) {
  EXPECT_EQ(integer(GL_LOGIC_OP_MODE), GL_COPY);
  glClearColor(0.0f, 1.0f, 0.2f, 1.0f);  // (0, 255, 51)
  glEnable(GL_COLOR_LOGIC_OP);
  EXPECT_EQ(glIsEnabled(GL_COLOR_LOGIC_OP), GLboolean(GL_TRUE));
  struct Case {
    GLenum op;
    GLubyte red, green, blue;
  };
  // Source (255, 0, 102) = glColor3f(1, 0, 0.4) over the clear colour.
  const Case cases[] = {{GL_XOR, 255, 255, 51 ^ 102}, {GL_AND, 0, 0, 51 & 102}, {GL_OR, 255, 255, 51 | 102},
                        {GL_NOOP, 0, 255, 51},        {GL_INVERT, 255, 0, 255 - 51}, {GL_SET, 255, 255, 255},
                        {GL_COPY_INVERTED, 0, 255, 255 - 102}};
  for (const Case& c : cases) {
    glClear(GL_COLOR_BUFFER_BIT);
    glLogicOp(c.op);
    glColor3f(1.0f, 0.0f, 0.4f);
    full_quad(0.0f);
    const auto p = pixel(8, 8);
    EXPECT_EQ(p[0], c.red) << c.op;
    EXPECT_EQ(p[1], c.green) << c.op;
    EXPECT_EQ(p[2], c.blue) << c.op;
  }
  glLogicOp(GL_SET + 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlFragment, SourceAlphaSaturateIsAccepted) {
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(integer(GL_BLEND_SRC), GL_SRC_ALPHA_SATURATE);
  glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);  // a source factor in GL 1.1, which Mesa takes for either
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(integer(GL_BLEND_DST), GL_SRC_ALPHA_SATURATE);
  // Destination alpha 0.75, source alpha 0.5: f = min(0.5, 0.25).
  glClearColor(0, 0, 0, 0.75f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  glColor4f(1, 1, 1, 0.5f);
  full_quad(0.0f);
  EXPECT_EQ(pixel(8, 8)[0], 64);
}

TEST_F(GlFragment, DisplayListsRecordTheFragmentCalls) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glStencilFunc(GL_LESS, 2, 0xff);
  glLogicOp(GL_XOR);
  glClearAccum(0.5f, 0, 0, 0);
  glEndList();
  EXPECT_EQ(integer(GL_FOG_MODE), GL_EXP);
  glCallList(list);
  EXPECT_EQ(glIsEnabled(GL_FOG), GLboolean(GL_TRUE));
  EXPECT_EQ(integer(GL_FOG_MODE), GL_LINEAR);
  EXPECT_EQ(integer(GL_STENCIL_FUNC), GL_LESS);
  EXPECT_EQ(integer(GL_LOGIC_OP_MODE), GL_XOR);
  GLfloat clear[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, clear);
  EXPECT_FLOAT_EQ(clear[0], 0.5f);
}

TEST_F(GlFragment, PushAttribSavesFogAccumAndLogicOp) {
  glPushAttrib(GL_FOG_BIT | GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogf(GL_FOG_DENSITY, 0.5f);
  glClearAccum(0.25f, 0, 0, 0);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_AND);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_FOG), GLboolean(GL_FALSE));
  EXPECT_FLOAT_EQ(real(GL_FOG_DENSITY), 1.0f);
  GLfloat clear[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, clear);
  EXPECT_FLOAT_EQ(clear[0], 0.0f);
  EXPECT_EQ(glIsEnabled(GL_COLOR_LOGIC_OP), GLboolean(GL_FALSE));
  EXPECT_EQ(integer(GL_LOGIC_OP_MODE), GL_COPY);
}

}  // namespace
