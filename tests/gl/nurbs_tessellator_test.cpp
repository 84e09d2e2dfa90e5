// GLU_NURBS_TESSELLATOR mode: gluNurbsProperty(GLU_NURBS_MODE) hands the
// tessellated curves and surfaces to the GLU_NURBS_BEGIN / VERTEX / NORMAL /
// END callbacks (or their *_DATA forms) instead of drawing them.
#include <GL/glu.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace {

struct Stream {
  std::vector<GLenum> begins;
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::array<float, 3>> normals;
  int ends = 0;
  int data_calls = 0;
  std::vector<GLenum> errors;
};
Stream* stream = nullptr;

void GLAPIENTRY on_begin(GLenum type) { stream->begins.push_back(type); }
void GLAPIENTRY on_vertex(GLfloat* v) { stream->vertices.push_back({v[0], v[1], v[2]}); }
void GLAPIENTRY on_normal(GLfloat* n) { stream->normals.push_back({n[0], n[1], n[2]}); }
void GLAPIENTRY on_end() { ++stream->ends; }
void GLAPIENTRY on_error(GLenum code) { stream->errors.push_back(code); }
void GLAPIENTRY on_begin_data(GLenum type, void* data) {
  stream->data_calls += data == stream ? 1 : 0;
  on_begin(type);
}
void GLAPIENTRY on_vertex_data(GLfloat* v, void* data) {
  stream->data_calls += data == stream ? 1 : 0;
  on_vertex(v);
}
void GLAPIENTRY on_end_data(void* data) {
  stream->data_calls += data == stream ? 1 : 0;
  on_end();
}

class NurbsTessellator : public testing::Test {
 protected:
  void SetUp() override {
    stream = &record;
    nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nurb, GLU_U_STEP, 4);
    gluNurbsProperty(nurb, GLU_V_STEP, 4);
    gluNurbsCallback(nurb, GLU_NURBS_ERROR, reinterpret_cast<_GLUfuncptr>(on_error));
  }
  void TearDown() override {
    gluDeleteNurbsRenderer(nurb);
    stream = nullptr;
  }

  // A flat bicubic patch over the unit square in z = 0.
  void flat_patch() {
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat control[4][4][3];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        control[i][j][0] = float(i) / 3;
        control[i][j][1] = float(j) / 3;
        control[i][j][2] = 0;
      }
    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &control[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nurb);
  }

  Stream record;
  GLUnurbs* nurb = nullptr;
};

TEST_F(NurbsTessellator, SurfaceComesThroughTheCallbacks) {
  GLfloat mode = 0;
  gluGetNurbsProperty(nurb, GLU_NURBS_MODE, &mode);
  EXPECT_EQ(mode, float(GLU_NURBS_TESSELLATOR));
  gluNurbsCallback(nurb, GLU_NURBS_BEGIN, reinterpret_cast<_GLUfuncptr>(on_begin));
  gluNurbsCallback(nurb, GLU_NURBS_VERTEX, reinterpret_cast<_GLUfuncptr>(on_vertex));
  gluNurbsCallback(nurb, GLU_NURBS_NORMAL, reinterpret_cast<_GLUfuncptr>(on_normal));
  gluNurbsCallback(nurb, GLU_NURBS_END, reinterpret_cast<_GLUfuncptr>(on_end));
  flat_patch();
  EXPECT_TRUE(record.errors.empty());
  ASSERT_FALSE(record.begins.empty());
  EXPECT_EQ(record.ends, static_cast<int>(record.begins.size()));
  for (GLenum type : record.begins) EXPECT_TRUE(type == GL_TRIANGLES || type == GL_TRIANGLE_STRIP || type == GL_QUAD_STRIP);
  ASSERT_EQ(record.normals.size(), record.vertices.size());
  float min_x = 1, max_x = 0;
  for (const auto& v : record.vertices) {
    EXPECT_FLOAT_EQ(v[2], 0.0f);
    EXPECT_GE(v[0], -1e-6f);
    EXPECT_LE(v[0], 1 + 1e-6f);
    min_x = std::min(min_x, v[0]);
    max_x = std::max(max_x, v[0]);
  }
  EXPECT_NEAR(min_x, 0.0f, 1e-6f);  // the whole patch, corner to corner
  EXPECT_NEAR(max_x, 1.0f, 1e-6f);
  for (const auto& n : record.normals) {
    EXPECT_NEAR(std::fabs(n[2]), 1.0f, 1e-5f);
    EXPECT_NEAR(std::hypot(n[0], n[1]), 0.0f, 1e-5f);
  }
  // Four steps each way over the square: at least 4 x 4 cells of two triangles.
  EXPECT_GE(record.vertices.size(), 25u);
}

TEST_F(NurbsTessellator, DataCallbacksGetTheUserDataAndWin) {
  gluNurbsCallback(nurb, GLU_NURBS_BEGIN, reinterpret_cast<_GLUfuncptr>(on_begin));
  gluNurbsCallback(nurb, GLU_NURBS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(on_begin_data));
  gluNurbsCallback(nurb, GLU_NURBS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(on_vertex_data));
  gluNurbsCallback(nurb, GLU_NURBS_END_DATA, reinterpret_cast<_GLUfuncptr>(on_end_data));
  gluNurbsCallbackData(nurb, &record);
  flat_patch();
  ASSERT_FALSE(record.begins.empty());
  EXPECT_EQ(record.data_calls, static_cast<int>(2 * record.begins.size() + record.vertices.size()));
}

TEST_F(NurbsTessellator, CurveIsALineStripOnTheCurve) {
  gluNurbsCallback(nurb, GLU_NURBS_BEGIN, reinterpret_cast<_GLUfuncptr>(on_begin));
  gluNurbsCallback(nurb, GLU_NURBS_VERTEX, reinterpret_cast<_GLUfuncptr>(on_vertex));
  gluNurbsCallback(nurb, GLU_NURBS_NORMAL, reinterpret_cast<_GLUfuncptr>(on_normal));
  gluNurbsCallback(nurb, GLU_NURBS_END, reinterpret_cast<_GLUfuncptr>(on_end));
  // The quadratic Bezier (0,0) (1,2) (2,0): y = 4 t (1 - t) where x = 2 t.
  GLfloat knots[6] = {0, 0, 0, 1, 1, 1};
  GLfloat control[3][3] = {{0, 0, 0}, {1, 2, 0}, {2, 0, 0}};
  gluBeginCurve(nurb);
  gluNurbsCurve(nurb, 6, knots, 3, &control[0][0], 3, GL_MAP1_VERTEX_3);
  gluEndCurve(nurb);
  EXPECT_EQ(record.begins, std::vector<GLenum>{GL_LINE_STRIP});
  EXPECT_EQ(record.ends, 1);
  EXPECT_TRUE(record.normals.empty());
  ASSERT_GE(record.vertices.size(), 3u);
  EXPECT_FLOAT_EQ(record.vertices.front()[0], 0.0f);
  EXPECT_FLOAT_EQ(record.vertices.back()[0], 2.0f);
  for (const auto& v : record.vertices) {
    const float t = v[0] / 2;
    EXPECT_NEAR(v[1], 4 * t * (1 - t), 1e-5f);
  }
}

TEST_F(NurbsTessellator, UnknownModeAndCallbackAreErrors) {
  gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_FILL);
  GLfloat value = 0;
  gluGetNurbsProperty(nurb, GLU_NURBS_MODE, &value);
  EXPECT_EQ(value, float(GLU_NURBS_TESSELLATOR));
  gluNurbsCallback(nurb, GLU_TESS_BEGIN, nullptr);
  EXPECT_EQ(record.errors.size(), 2u);
  // Back to renderer mode: nothing comes through the callbacks.
  gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_RENDERER);
  gluNurbsCallback(nurb, GLU_NURBS_BEGIN, reinterpret_cast<_GLUfuncptr>(on_begin));
  flat_patch();
  EXPECT_TRUE(record.begins.empty());
}

}  // namespace
