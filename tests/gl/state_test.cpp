// OpenGL state and error semantics, call by call, on a small headless context.
#include <GL/glu.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

std::vector<std::string> messages;
void collect(const std::string& message) { messages.push_back(message); }

class GlState : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(glint::gl::create_context(32, 32));
    messages.clear();
    glint::gl::set_diagnostic_sink(collect);
  }
  void TearDown() override {
    glint::gl::set_diagnostic_sink(nullptr);
    glint::gl::destroy_context();
  }
  static GLint integer(GLenum pname) {
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
  }
};

TEST_F(GlState, OnlyTheFirstErrorIsKeptUntilGlGetError) {
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glEnable(0x1234);
  glLineWidth(-1.0f);  // a second error, of another kind
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlState, InvalidEnumsAreRefusedWithoutChangingState) {
  glShadeModel(GL_LINE);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(integer(GL_SHADE_MODEL), GL_SMOOTH);
  glMatrixMode(GL_LIGHTING);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(integer(GL_MATRIX_MODE), GL_MODELVIEW);
  glCullFace(GL_CCW);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glFrontFace(GL_BACK);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glPolygonMode(GL_FRONT, GL_SMOOTH);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glBegin(GL_POLYGON + 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glMaterialf(GL_FRONT, GL_DIFFUSE, 1.0f);  // not a scalar parameter
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  GLfloat f;
  glGetFloatv(0x9999, &f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlState, InvalidValuesAreRefused) {
  glLineWidth(0.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glPointSize(-2.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glViewport(0, 0, -1, 10);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0f);  // 0..90 or 180
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glMaterialf(GL_FRONT, GL_SHININESS, 200.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFrustum(-1, 1, -1, 1, 0, 10);  // near must be positive
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glOrtho(0, 0, -1, 1, -1, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glClear(0x80000000u);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glNewList(0, GL_COMPILE);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGenLists(-1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glDrawArrays(GL_TRIANGLES, 0, -3);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glVertexPointer(5, GL_FLOAT, 0, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_FLOAT_EQ(
      [] {
        GLfloat w;
        glGetFloatv(GL_LINE_WIDTH, &w);
        return w;
      }(),
      1.0f);
}

TEST_F(GlState, BeginEndNestingAndCallsInsideBeginAreInvalidOperations) {
  glBegin(GL_TRIANGLES);
  glBegin(GL_LINES);  // nested
  glVertex2f(0, 0);
  glEnable(GL_LIGHTING);  // not allowed between glBegin and glEnd
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GLboolean(GL_FALSE));
  glEnd();  // no glBegin open
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glBegin(GL_POINTS);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));  // glGetError itself, inside glBegin
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glEndList();  // no list open
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(GlState, MatrixStacksOverflowAndUnderflowAtTheirDepths) {
  EXPECT_EQ(integer(GL_MAX_MODELVIEW_STACK_DEPTH), 32);
  glPopMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  for (int i = 1; i < 32; ++i) glPushMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(integer(GL_MODELVIEW_STACK_DEPTH), 32);
  glTranslatef(1, 2, 3);
  glPushMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
  EXPECT_EQ(integer(GL_MODELVIEW_STACK_DEPTH), 32);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[12], 1);  // the overflowing push changed nothing
  EXPECT_FLOAT_EQ(m[14], 3);
  for (int i = 1; i < 32; ++i) glPopMatrix();
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[12], 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  glMatrixMode(GL_TEXTURE);
  for (int i = 1; i < 10; ++i) glPushMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPushMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
  EXPECT_EQ(integer(GL_TEXTURE_STACK_DEPTH), 10);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
}

TEST_F(GlState, AttributeStackRestoresOnlyTheSavedGroups) {
  glPopAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  glPushAttrib(GL_ENABLE_BIT | GL_LINE_BIT);
  glEnable(GL_DEPTH_TEST);
  glLineWidth(3.0f);
  glShadeModel(GL_FLAT);  // GL_LIGHTING_BIT, not saved
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GLboolean(GL_FALSE));
  GLfloat width;
  glGetFloatv(GL_LINE_WIDTH, &width);
  EXPECT_FLOAT_EQ(width, 1.0f);
  EXPECT_EQ(integer(GL_SHADE_MODEL), GL_FLAT);
  for (int i = 0; i < 16; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPushAttrib(GL_CURRENT_BIT);
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
}

TEST_F(GlState, InitialStateIsOpenGLs) {
  EXPECT_EQ(integer(GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_EQ(integer(GL_DEPTH_FUNC), GL_LESS);
  EXPECT_EQ(integer(GL_FRONT_FACE), GL_CCW);
  EXPECT_EQ(integer(GL_CULL_FACE_MODE), GL_BACK);
  EXPECT_EQ(integer(GL_MAX_LIGHTS), 8);
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[2], 32);
  EXPECT_EQ(viewport[3], 32);
  GLfloat diffuse0[4], diffuse1[4], ambient[4], material[4];
  glGetLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse0);
  glGetLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse1);
  EXPECT_FLOAT_EQ(diffuse0[0], 1.0f);
  EXPECT_FLOAT_EQ(diffuse1[0], 0.0f);
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, ambient);
  EXPECT_FLOAT_EQ(ambient[0], 0.2f);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, material);
  EXPECT_FLOAT_EQ(material[1], 0.8f);
  GLboolean mask;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
  EXPECT_EQ(mask, GLboolean(GL_TRUE));
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "glint");
}

TEST_F(GlState, LightModelColorControlIsKeptInTheLightingGroup) {
  EXPECT_EQ(integer(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SINGLE_COLOR);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  EXPECT_EQ(integer(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SEPARATE_SPECULAR_COLOR);
  EXPECT_TRUE(messages.empty()) << messages.front();  // drawn as Mesa draws it: no diagnostic
  glPushAttrib(GL_LIGHTING_BIT);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  EXPECT_EQ(integer(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SINGLE_COLOR);
  glPopAttrib();
  EXPECT_EQ(integer(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SEPARATE_SPECULAR_COLOR);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_LINE);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(integer(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SEPARATE_SPECULAR_COLOR);
}

TEST_F(GlState, LightPositionIsStoredInEyeCoordinates) {
  glTranslatef(0, 0, -5);
  glRotatef(90, 0, 1, 0);
  const GLfloat position[] = {1, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLoadIdentity();  // later changes do not move the light
  GLfloat eye[4];
  glGetLightfv(GL_LIGHT0, GL_POSITION, eye);
  // Rotating (1, 0, 0) by 90 degrees about y gives (0, 0, -1); then z - 5.
  EXPECT_NEAR(eye[0], 0, 1e-6);
  EXPECT_NEAR(eye[2], -6, 1e-6);
  EXPECT_FLOAT_EQ(eye[3], 1);
}

TEST_F(GlState, MatrixOperationsComposeAsGLDoes) {
  glMatrixMode(GL_PROJECTION);
  gluPerspective(90.0, 2.0, 1.0, 3.0);
  GLdouble p[16];
  glGetDoublev(GL_PROJECTION_MATRIX, p);
  EXPECT_NEAR(p[0], 0.5, 1e-6);  // cot(45 degrees) / aspect
  EXPECT_NEAR(p[5], 1.0, 1e-6);
  EXPECT_NEAR(p[10], -2.0, 1e-6);  // -(far + near) / (far - near)
  EXPECT_NEAR(p[14], -3.0, 1e-6);  // -2 far near / (far - near)
  EXPECT_NEAR(p[11], -1.0, 1e-6);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
  GLdouble m[16];
  glGetDoublev(GL_MODELVIEW_MATRIX, m);
  EXPECT_NEAR(m[14], -5.0, 1e-6);
  GLint view[4] = {0, 0, 32, 32};
  GLdouble wx, wy, wz, ox, oy, oz;
  ASSERT_EQ(gluProject(0.5, -0.25, 1.0, m, p, view, &wx, &wy, &wz), GL_TRUE);
  ASSERT_EQ(gluUnProject(wx, wy, wz, m, p, view, &ox, &oy, &oz), GL_TRUE);
  EXPECT_NEAR(ox, 0.5, 1e-9);
  EXPECT_NEAR(oy, -0.25, 1e-9);
  EXPECT_NEAR(oz, 1.0, 1e-9);
}

TEST_F(GlState, TextureObjectsKeepTheirTargetAndParameters) {
  GLuint names[2];
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_1D, names[0]);
  EXPECT_EQ(integer(GL_TEXTURE_BINDING_1D), GLint(names[0]));
  EXPECT_EQ(integer(GL_TEXTURE_BINDING_2D), 0);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_TRUE);
  GLint value = 0;
  glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, &value);
  EXPECT_EQ(value, GL_CLAMP);  // kept as set, though a 1D texture has no t
  glGetTexParameteriv(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, &value);
  EXPECT_EQ(value, GL_TRUE);
  glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, &value);
  EXPECT_EQ(value, GL_NEAREST_MIPMAP_LINEAR);  // GL's default
  GLfloat border[4] = {-1, -1, -1, -1};
  glGetTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, border);
  EXPECT_EQ(border[3], 0.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindTexture(GL_TEXTURE_2D, names[0]);  // a 1D texture cannot become 2D
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glGetTexParameteriv(GL_TEXTURE_2D, 0x1234, &value);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glEnable(GL_TEXTURE_1D);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_1D), GLboolean(GL_TRUE));
  EXPECT_TRUE(messages.empty());
}

TEST_F(GlState, TexSubImageNeedsAnImageToReplaceAPartOf) {
  const GLubyte texels[4 * 4 * 4] = {};
  glBindTexture(GL_TEXTURE_2D, 0);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

TEST_F(GlState, InterleavedArraysEnableTheirFormatsArrays) {
  static const GLfloat vertices[2][10] = {};
  glEnableClientState(GL_NORMAL_ARRAY);
  glInterleavedArrays(GL_T2F_C4UB_V3F, 0, vertices);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), GLboolean(GL_TRUE));
  EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), GLboolean(GL_TRUE));
  EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), GLboolean(GL_FALSE));
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GLboolean(GL_TRUE));
  glInterleavedArrays(GL_RGBA, 0, vertices);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlState, IntegerGettersOfLightsAndMaterialsMapColorsOntoTheIntegers) {
  const GLfloat diffuse[4] = {0.5f, 1.0f, 0.0f, -1.0f};
  glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 44.6f);
  GLint values[4] = {0, 0, 0, 0};
  glGetLightiv(GL_LIGHT1, GL_DIFFUSE, values);
  EXPECT_EQ(values[0], 1073741824);  // 0.5 * (2^31 - 1), rounded
  EXPECT_EQ(values[1], 2147483647);
  EXPECT_EQ(values[2], 0);
  EXPECT_EQ(values[3], -2147483647);
  glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF, values);
  EXPECT_EQ(values[0], 45);
  glMaterialf(GL_FRONT, GL_SHININESS, 12.4f);
  glGetMaterialiv(GL_FRONT, GL_SHININESS, values);
  EXPECT_EQ(values[0], 12);
  glGetMaterialiv(GL_FRONT, GL_DIFFUSE, values);
  EXPECT_EQ(values[0], 1717986943);  // the default diffuse 0.8f (0.800000012) * (2^31 - 1)
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  values[0] = 7;
  glGetMaterialiv(GL_FRONT_AND_BACK, GL_DIFFUSE, values);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(values[0], 7);
}

TEST_F(GlState, ClientAttributesPushAndPopByGroup) {
  static const GLfloat a[3] = {}, b[3] = {};
  glVertexPointer(3, GL_FLOAT, 0, a);
  glEnableClientState(GL_VERTEX_ARRAY);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  EXPECT_EQ(integer(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
  glVertexPointer(2, GL_FLOAT, 0, b);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPopClientAttrib();
  GLvoid* pointer = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &pointer);
  EXPECT_EQ(pointer, static_cast<const GLvoid*>(a));
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GLboolean(GL_TRUE));
  EXPECT_EQ(integer(GL_UNPACK_ALIGNMENT), 8);  // not in the saved group
  glPopClientAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  for (int i = 0; i < 16; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
}

TEST_F(GlState, GluScaleImageAveragesWhatEachOutputPixelCovers) {
  // 4 x 1 grey ramp -> 2 x 1: each output pixel is the mean of two inputs
  // (computed on 16-bit values, v * 257, and shifted back down: GLU's way).
  const GLubyte ramp[4] = {0, 100, 200, 255};
  GLubyte halved[2] = {1, 1};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  EXPECT_EQ(gluScaleImage(GL_LUMINANCE, 4, 1, GL_UNSIGNED_BYTE, ramp, 2, 1, GL_UNSIGNED_BYTE, halved), 0);
  EXPECT_EQ(halved[0], 50);
  EXPECT_EQ(halved[1], 228);  // (51400 + 65535) / 2 = 58467.5 -> 58468 -> >> 8
  GLfloat as_float[2] = {0, 0};
  EXPECT_EQ(gluScaleImage(GL_LUMINANCE, 4, 1, GL_UNSIGNED_BYTE, ramp, 2, 1, GL_FLOAT, as_float), 0);
  EXPECT_NEAR(as_float[0], 50.0 / 255.0, 1.0 / 65535.0);
  EXPECT_EQ(gluScaleImage(GL_LUMINANCE, -1, 1, GL_UNSIGNED_BYTE, ramp, 2, 1, GL_UNSIGNED_BYTE, halved),
            GLint(GLU_INVALID_VALUE));
  EXPECT_EQ(gluScaleImage(0x1234, 4, 1, GL_UNSIGNED_BYTE, ramp, 2, 1, GL_UNSIGNED_BYTE, halved),
            GLint(GLU_INVALID_ENUM));
  EXPECT_EQ(gluScaleImage(GL_LUMINANCE, 4, 1, GL_UNSIGNED_BYTE, ramp, 2, 1, GL_DOUBLE, halved),
            GLint(GLU_INVALID_ENUM));
}

TEST_F(GlState, SelectionRecordsTheNamesAndDepthsOfWhatReachesTheViewVolume) {
  GLuint buffer[32] = {};
  glSelectBuffer(32, buffer);
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  EXPECT_EQ(integer(GL_RENDER_MODE), GL_SELECT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);  // window depth = (1 - z) / 2
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLoadName(1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));  // the stack is empty
  glInitNames();
  glPushName(7);
  glBegin(GL_TRIANGLES);  // wholly inside, at z 0.5 and 0: depths 0.25 .. 0.5
  glVertex3f(-0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, -0.5f, 0.0f);
  glVertex3f(0.0f, 0.5f, 0.5f);
  glEnd();
  glLoadName(8);
  glBegin(GL_POINTS);  // outside: no hit, so no record
  glVertex3f(2.0f, 0.0f, 0.0f);
  glEnd();
  glLoadName(9);
  glPushName(10);
  glBegin(GL_LINES);  // from z -0.5 inside to z -3 outside: clipped at z = -1 (depth 1)
  glVertex3f(0.0f, 0.0f, -0.5f);
  glVertex3f(0.0f, 0.0f, -3.0f);
  glEnd();
  EXPECT_EQ(integer(GL_NAME_STACK_DEPTH), 2);
  EXPECT_EQ(glRenderMode(GL_RENDER), 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  // Mesa's scaling, in single precision: (GLuint)((float)0xffffffff * z),
  // where the float is 2^32, so depth 1 (the far plane) wraps to 0.
  const auto depth = [](double z) { return GLuint(std::uint64_t(float(4294967295.0) * float(z)) & 0xffffffffu); };
  EXPECT_EQ(buffer[0], 1u);
  EXPECT_EQ(buffer[1], depth(0.25));
  EXPECT_EQ(buffer[2], depth(0.5));
  EXPECT_EQ(buffer[3], 7u);
  EXPECT_EQ(buffer[4], 2u);
  EXPECT_EQ(buffer[5], depth(0.75));
  EXPECT_EQ(buffer[6], depth(1.0));
  EXPECT_EQ(buffer[7], 9u);
  EXPECT_EQ(buffer[8], 10u);
  // Too small a buffer: glRenderMode answers -1.
  glSelectBuffer(2, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  glPushName(3);  // outside selection mode the name stack is not used
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(integer(GL_NAME_STACK_DEPTH), 0);
}

// GL_INDEX_LOGIC_OP: a colour-index capability, which an RGBA drawable never uses.
TEST_F(GlState, UnsupportedCapabilitiesAreNamedOnce) {
  glEnable(GL_INDEX_LOGIC_OP);
  glEnable(GL_INDEX_LOGIC_OP);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GLboolean(GL_TRUE));
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("GL_INDEX_LOGIC_OP"), std::string::npos) << messages[0];
}

TEST_F(GlState, ErrorStringsAreGLUs) {
  EXPECT_STREQ(reinterpret_cast<const char*>(gluErrorString(GL_INVALID_ENUM)), "invalid enumerant");
  EXPECT_STREQ(reinterpret_cast<const char*>(gluErrorString(GL_STACK_OVERFLOW)), "stack overflow");
  EXPECT_STREQ(reinterpret_cast<const char*>(gluErrorString(GLU_INVALID_VALUE)), "invalid value");
}

TEST_F(GlState, DisplayListsRecordAndReplay) {
  const GLuint base = glGenLists(2);
  ASSERT_NE(base, 0u);
  EXPECT_EQ(glIsList(base), GLboolean(GL_TRUE));
  glNewList(base, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glLineWidth(4.0f);
  glEndList();
  GLfloat m[16], width;
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[12], 0);  // GL_COMPILE does not execute
  glCallList(base);
  glCallList(base);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  glGetFloatv(GL_LINE_WIDTH, &width);
  EXPECT_FLOAT_EQ(m[12], 2);
  EXPECT_FLOAT_EQ(width, 4);
  glNewList(base + 1, GL_COMPILE_AND_EXECUTE);
  glCallList(base);  // executes once now, and once per replay
  glEndList();
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[12], 3);
  glCallList(base + 1);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_FLOAT_EQ(m[12], 4);
  glNewList(base, GL_COMPILE);
  glNewList(base + 1, GL_COMPILE);  // nested glNewList
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glEndList();
  glDeleteLists(base, 2);
  EXPECT_EQ(glIsList(base), GLboolean(GL_FALSE));
}

TEST_F(GlState, ScissorBoxLimitsClearsAndDrawsAndIsSavedWithItsBit) {
  GLint box[4];
  glGetIntegerv(GL_SCISSOR_BOX, box);  // the window's size at first
  EXPECT_EQ(box[0], 0);
  EXPECT_EQ(box[2], 32);
  EXPECT_EQ(box[3], 32);
  EXPECT_EQ(glIsEnabled(GL_SCISSOR_TEST), GLboolean(GL_FALSE));
  glScissor(0, 0, -1, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(4, 2, 8, 6);  // pixels 4..11 x 2..7
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushAttrib(GL_SCISSOR_BIT);
  glScissor(20, 20, 4, 4);
  glColor3f(0.0f, 1.0f, 0.0f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);  // the whole window, inside the box only
  glPopAttrib();
  glGetIntegerv(GL_SCISSOR_BOX, box);
  EXPECT_EQ(box[0], 4);
  EXPECT_EQ(box[3], 6);
  EXPECT_EQ(glIsEnabled(GL_SCISSOR_TEST), GLboolean(GL_TRUE));
  auto pixel = [](int x, int y) {
    GLubyte rgb[3];
    glReadPixels(x, y, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    return (rgb[0] > 128 ? 4 : 0) | (rgb[1] > 128 ? 2 : 0) | (rgb[2] > 128 ? 1 : 0);
  };
  EXPECT_EQ(pixel(4, 2), 4);  // cleared red
  EXPECT_EQ(pixel(11, 7), 4);
  EXPECT_EQ(pixel(12, 7), 1);  // outside: blue
  EXPECT_EQ(pixel(3, 2), 1);
  EXPECT_EQ(pixel(20, 20), 2);  // drawn green
  EXPECT_EQ(pixel(23, 23), 2);
  EXPECT_EQ(pixel(24, 23), 1);
  EXPECT_EQ(pixel(19, 21), 1);
  EXPECT_TRUE(messages.empty());
  // A clear of the whole window, then a scissored draw: the clear stays whole.
  glDisable(GL_SCISSOR_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
  EXPECT_EQ(pixel(30, 30), 4);
  EXPECT_EQ(pixel(5, 3), 2);
}

TEST_F(GlState, ColorAndDepthMasksHoldForDrawingAndClearing) {
  GLboolean write[4];
  glGetBooleanv(GL_COLOR_WRITEMASK, write);
  EXPECT_TRUE(write[0] && write[1] && write[2] && write[3]);
  auto pixel = [](int x, int y) {
    GLubyte rgb[3];
    glReadPixels(x, y, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    return (rgb[0] > 128 ? 4 : 0) | (rgb[1] > 128 ? 2 : 0) | (rgb[2] > 128 ? 1 : 0);
  };
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  // Red writes only, with the colour buffer state saved and restored.
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
  glGetBooleanv(GL_COLOR_WRITEMASK, write);
  EXPECT_TRUE(write[0] && !write[1] && !write[2] && write[3]);
  glColor3f(1.0f, 1.0f, 0.0f);
  glRectf(-1.0f, -1.0f, 0.0f, 1.0f);  // the left half: red added to the blue
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(24, 0, 8, 32);
  glClear(GL_COLOR_BUFFER_BIT);  // the right quarter: red set, blue kept
  glDisable(GL_SCISSOR_TEST);
  glPopAttrib();
  glGetBooleanv(GL_COLOR_WRITEMASK, write);
  EXPECT_TRUE(write[0] && write[1] && write[2] && write[3]);
  EXPECT_EQ(pixel(4, 16), 5);
  EXPECT_EQ(pixel(20, 16), 1);
  EXPECT_EQ(pixel(28, 16), 5);
  // A masked whole-window clear leaves the unmasked channels.
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  EXPECT_EQ(pixel(4, 16), 7);
  EXPECT_EQ(pixel(20, 16), 3);
  // Without depth writes neither drawing nor glClear changes the depth buffer.
  glDepthMask(GL_FALSE);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);  // depth 1 everywhere
  glDepthMask(GL_FALSE);
  glColor3f(1.0f, 0.0f, 0.0f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);  // at depth 0.5, not stored
  glClearDepth(0.0);
  glClear(GL_DEPTH_BUFFER_BIT);  // not done
  glDepthMask(GL_TRUE);
  GLfloat depth = -1;
  glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 1.0f);
  EXPECT_EQ(pixel(5, 5), 4);
  // Recorded in a display list like any state call.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
  glEndList();
  glGetBooleanv(GL_COLOR_WRITEMASK, write);
  EXPECT_TRUE(write[0]);
  glCallList(list);
  glGetBooleanv(GL_COLOR_WRITEMASK, write);
  EXPECT_TRUE(!write[0] && !write[1] && write[2] && !write[3]);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearDepth(1.0);
  glDisable(GL_DEPTH_TEST);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(messages.empty());
}

TEST_F(GlState, AlphaTestDiscardsFragmentsAndIsSavedWithTheColorBits) {
  GLint func = 0;
  GLfloat reference = -1;
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &func);
  glGetFloatv(GL_ALPHA_TEST_REF, &reference);
  EXPECT_EQ(func, GL_ALWAYS);
  EXPECT_EQ(reference, 0.0f);
  glAlphaFunc(GL_ZERO, 0.5f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glAlphaFunc(GL_GREATER, 1.5f);  // clamped to 1
  glGetFloatv(GL_ALPHA_TEST_REF, &reference);
  EXPECT_EQ(reference, 1.0f);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glColor4f(1.0f, 0.0f, 0.0f, 0.4f);
  glRectf(-1.0f, -1.0f, 0.0f, 1.0f);  // fails: neither colour nor depth written
  glColor4f(0.0f, 1.0f, 0.0f, 0.6f);
  glRectf(0.0f, -1.0f, 1.0f, 1.0f);  // passes
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_ALPHA_TEST), GLboolean(GL_FALSE));
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &func);
  EXPECT_EQ(func, GL_GREATER);  // as set before the push
  auto pixel = [](int x, int y) {
    GLubyte rgb[3];
    glReadPixels(x, y, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    return (rgb[0] > 128 ? 4 : 0) | (rgb[1] > 128 ? 2 : 0) | (rgb[2] > 128 ? 1 : 0);
  };
  EXPECT_EQ(pixel(8, 16), 1);
  EXPECT_EQ(pixel(24, 16), 2);
  GLfloat depth = -1;
  glReadPixels(8, 16, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 1.0f);
  glReadPixels(24, 16, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 0.5f);
  glAlphaFunc(GL_ALWAYS, 0.0f);
  glDisable(GL_DEPTH_TEST);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(messages.empty());  // implemented: no "not implemented" line
}

TEST_F(GlState, PolygonOffsetMovesFilledPolygonsAndIsSavedWithThePolygonBits) {
  auto red_at = [](int x, int y) {
    GLubyte rgb[3];
    glReadPixels(x, y, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    return rgb[0] > 128 && rgb[1] < 128;
  };
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.0f, 1.0f, 0.0f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
  glColor3f(1.0f, 0.0f, 0.0f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);  // the same depth: GL_LESS keeps the green
  EXPECT_FALSE(red_at(16, 16));
  glPushAttrib(GL_POLYGON_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(0.0f, -4.0f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);  // pulled forward by 4 units: drawn
  GLfloat value = 0;
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, &value);
  EXPECT_EQ(value, -4.0f);
  glPopAttrib();
  EXPECT_TRUE(red_at(16, 16));
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_FILL), GLboolean(GL_FALSE));
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, &value);
  EXPECT_EQ(value, 0.0f);
  GLfloat depth = -1;
  glReadPixels(16, 16, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 0.5f - 4.0f * 0x1p-24f);
  glDisable(GL_DEPTH_TEST);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(messages.empty());
}

// A point-mode quad's vertex at window (16, 16), coplanar with a filled one:
// only GL_POLYGON_OFFSET_POINT (not _LINE) pulls it in front.
TEST_F(GlState, PolygonOffsetOfLinesAndPointsFollowsThePolygonMode) {
  auto red_at = [](int x, int y) {
    GLubyte rgb[3];
    glReadPixels(x, y, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    return rgb[0] > 128 && rgb[1] < 128;
  };
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.0f, 1.0f, 0.0f);
  glRectf(0.0f, 0.0f, 1.0f, 1.0f);
  glPushAttrib(GL_ENABLE_BIT | GL_POLYGON_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPolygonOffset(0.0f, -4.0f);
  glColor3f(1.0f, 0.0f, 0.0f);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glRectf(0.0f, 0.0f, 1.0f, 1.0f);  // points: the line offset does not apply, GL_LESS keeps the green
  EXPECT_FALSE(red_at(16, 16));
  glEnable(GL_POLYGON_OFFSET_POINT);
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_POINT), GLboolean(GL_TRUE));
  glRectf(0.0f, 0.0f, 1.0f, 1.0f);
  EXPECT_TRUE(red_at(16, 16));
  GLfloat depth = -1;
  glReadPixels(16, 16, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 0.5f - 4.0f * 0x1p-24f);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_LINE), GLboolean(GL_FALSE));
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_POINT), GLboolean(GL_FALSE));
  glDisable(GL_DEPTH_TEST);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(messages.empty());  // implemented: no "not implemented" line
}

TEST_F(GlState, ReadPixelsHonoursFormatAndPackAlignment) {
  glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  std::vector<GLubyte> rgb(3 * 3 * 4, 7);  // 3x3 RGB rows padded to 12 bytes (alignment 4)
  glReadPixels(0, 0, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 128);
  EXPECT_EQ(rgb[2], 0);
  EXPECT_EQ(rgb[9], 7);     // padding untouched
  EXPECT_EQ(rgb[12], 255);  // the second row starts at byte 12
  GLfloat depth = -1;
  glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 1.0f);
  // GL_BITMAP goes only with the index formats (every other type is read: pixels_test.cpp).
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_BITMAP, rgb.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

}  // namespace
