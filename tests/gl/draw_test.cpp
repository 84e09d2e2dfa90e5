// Drawing through the GL entry points: worked lighting numbers, provoking
// vertices, and the same picture whatever path the geometry takes
// (immediate mode batched or flushed, vertex arrays, display lists).
#include <GL/glu.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

constexpr int size = 48;

class GlDraw : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(size, size)); }
  void TearDown() override { glint::gl::destroy_context(); }

  static std::vector<GLubyte> pixels() {
    std::vector<GLubyte> rgba(std::size_t(size) * size * 4);
    glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return rgba;
  }
  static const GLubyte* at(const std::vector<GLubyte>& p, int x, int y) { return &p[(std::size_t(y) * size + x) * 4]; }
};

// A fan of coloured, lit triangles around the centre, a ring of 12 vertices.
void ring_vertex(int k) {
  const double a = 2 * M_PI * k / 12;
  glColor3f(float(k % 3 == 0), float(k % 3 == 1), float(k % 3 == 2));
  glNormal3f(float(std::cos(a) * 0.3), float(std::sin(a) * 0.3), 1.0f);
  glVertex3f(float(std::cos(a) * 0.9), float(std::sin(a) * 0.9), 0.0f);
}

void setup_lit_scene() {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
}

void immediate_triangles(bool flush_each) {
  for (int k = 0; k < 12; ++k) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glNormal3f(0, 0, 1);
    glVertex3f(0, 0, 0);
    ring_vertex(k);
    ring_vertex(k + 1);
    glEnd();
    if (flush_each) glFlush();
  }
}

TEST_F(GlDraw, DiffuseLightingMatchesTheWorkedNumber) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);  // directional along +z, white
  glBegin(GL_QUADS);
  glNormal3f(0, 0, 1);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glVertex2f(-1, 1);
  glEnd();
  const auto p = pixels();
  // emission 0 + ambient 0.2 x scene 0.2 + diffuse 0.8 x 1 x (N.L = 1) = 0.84 -> 214.
  EXPECT_EQ(at(p, 24, 24)[0], 214);
  EXPECT_EQ(at(p, 3, 40)[1], 214);
}

TEST_F(GlDraw, FlatShadingUsesTheLastVertexOfATriangle) {
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-1, -1);
  glColor3f(0, 1, 0);
  glVertex2f(1, -1);
  glColor3f(0, 0, 1);
  glVertex2f(0, 1);
  glEnd();
  const auto p = pixels();
  EXPECT_EQ(at(p, 24, 20)[0], 0);
  EXPECT_EQ(at(p, 24, 20)[2], 255);
}

TEST_F(GlDraw, BatchedAndFlushedImmediateModeGiveTheSamePicture) {
  setup_lit_scene();
  immediate_triangles(false);
  const auto batched = pixels();
  setup_lit_scene();
  immediate_triangles(true);
  EXPECT_EQ(pixels(), batched);
  // And it drew something: the centre is lit white-ish.
  EXPECT_GT(at(batched, 24, 24)[0], 150);
}

TEST_F(GlDraw, DisplayListReplaysTheSamePicture) {
  setup_lit_scene();
  immediate_triangles(false);
  const auto expected = pixels();
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  immediate_triangles(false);
  glEndList();
  setup_lit_scene();
  EXPECT_EQ(at(pixels(), 24, 24)[0], 0);  // compiling drew nothing
  glCallList(list);
  EXPECT_EQ(pixels(), expected);
}

TEST_F(GlDraw, VertexArraysGiveTheSamePictureAsImmediateMode) {
  setup_lit_scene();
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glNormal3f(0, 0, 1);
  glVertex3f(0, 0, 0);
  for (int k = 0; k <= 12; ++k) ring_vertex(k);
  glEnd();
  const auto expected = pixels();

  std::vector<GLfloat> positions{0, 0, 0}, normals{0, 0, 1}, colors{1, 1, 1};
  for (int k = 0; k <= 12; ++k) {
    const double a = 2 * M_PI * k / 12;
    positions.insert(positions.end(), {float(std::cos(a) * 0.9), float(std::sin(a) * 0.9), 0.0f});
    normals.insert(normals.end(), {float(std::cos(a) * 0.3), float(std::sin(a) * 0.3), 1.0f});
    colors.insert(colors.end(), {float(k % 3 == 0), float(k % 3 == 1), float(k % 3 == 2)});
  }
  std::vector<GLuint> indices(14);
  for (GLuint i = 0; i < 14; ++i) indices[i] = i;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glNormalPointer(GL_FLOAT, 0, normals.data());
  glColorPointer(3, GL_FLOAT, 0, colors.data());
  setup_lit_scene();
  glDrawArrays(GL_TRIANGLE_FAN, 0, 14);
  EXPECT_EQ(pixels(), expected);
  setup_lit_scene();
  glDrawElements(GL_TRIANGLE_FAN, 14, GL_UNSIGNED_INT, indices.data());
  EXPECT_EQ(pixels(), expected);
  // Compiled into a list, the arrays are read at compile time.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawElements(GL_TRIANGLE_FAN, 14, GL_UNSIGNED_INT, indices.data());
  glEndList();
  positions.assign(positions.size(), 0.0f);
  setup_lit_scene();
  glCallList(list);
  EXPECT_EQ(pixels(), expected);
}

// A lit 70 x 70 grid (4,900 vertices, 9,522 triangles: large enough for
// glint's in-place array path) with per-vertex colours, a wavy surface.
struct Grid {
  static constexpr int n = 70;
  std::vector<GLfloat> positions, normals, colors;
  std::vector<GLuint> indices;
  Grid(std::size_t padding) : positions(3 * padding), normals(3 * padding), colors(4 * padding) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const float x = -0.95f + 1.9f * float(i) / (n - 1), y = -0.95f + 1.9f * float(j) / (n - 1);
        positions.insert(positions.end(), {x, y, 0.3f * std::sin(7 * x) * std::cos(5 * y)});
        normals.insert(normals.end(), {std::cos(3 * x) * 0.4f, std::sin(4 * y) * 0.4f, 1.0f});
        colors.insert(colors.end(), {float(i) / n, float(j) / n, 0.5f, 1.0f});
      }
    }
    for (int j = 0; j + 1 < n; ++j) {
      for (int i = 0; i + 1 < n; ++i) {
        const auto k = GLuint(padding + std::size_t(j) * n + std::size_t(i));
        indices.insert(indices.end(), {k, k + 1, k + n + 1, k, k + n + 1, k + n});
      }
    }
  }
  void enable() const {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    glColorPointer(4, GL_FLOAT, 0, colors.data());
  }
};

// Large float arrays are drawn in place (not copied into glint's batch);
// the picture is the one of the same vertices sent one by one, including
// what was sent in immediate mode before the draw, which must come first.
TEST_F(GlDraw, LargeArraysDrawnInPlaceGiveTheSamePictureAsImmediateMode) {
  const Grid grid(0), padded(300);
  auto scene = [&](auto&& draw) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glDisable(GL_DEPTH_TEST);
    glColor3f(1, 0, 0);
    glRectf(-1, -1, 1, 1);  // pending in the batch when the arrays are drawn
    glEnable(GL_DEPTH_TEST);
    draw();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    return pixels();
  };
  const auto expected = scene([&] {
    grid.enable();
    glBegin(GL_TRIANGLES);
    for (const GLuint i : grid.indices) glArrayElement(GLint(i));
    glEnd();
  });
  int background = 0;
  for (int y = 0; y < size; ++y) background += at(expected, size / 2, y)[0] == 255 && at(expected, size / 2, y)[1] == 0;
  EXPECT_LT(background, 3) << "the grid should cover the rectangle";
  EXPECT_EQ(scene([&] {
              grid.enable();
              glDrawElements(GL_TRIANGLES, GLsizei(grid.indices.size()), GL_UNSIGNED_INT, grid.indices.data());
            }),
            expected);
  // Indices that start at 300, in 16 bits: rebased to the referenced span.
  std::vector<GLushort> short_indices(padded.indices.begin(), padded.indices.end());
  EXPECT_EQ(scene([&] {
              padded.enable();
              glDrawElements(GL_TRIANGLES, GLsizei(short_indices.size()), GL_UNSIGNED_SHORT, short_indices.data());
            }),
            expected);
  // glDrawArrays over the triangles unrolled.
  Grid unrolled(0);
  std::vector<GLfloat> positions, normals, colors;
  for (const GLuint i : grid.indices) {
    positions.insert(positions.end(), &grid.positions[3 * i], &grid.positions[3 * i] + 3);
    normals.insert(normals.end(), &grid.normals[3 * i], &grid.normals[3 * i] + 3);
    colors.insert(colors.end(), &grid.colors[4 * i], &grid.colors[4 * i] + 4);
  }
  unrolled.positions = positions;
  unrolled.normals = normals;
  unrolled.colors = colors;
  EXPECT_EQ(scene([&] {
              unrolled.enable();
              glDrawArrays(GL_TRIANGLES, 0, GLsizei(grid.indices.size()));
            }),
            expected);
}

// glClear of colour and depth is done by the next draw, tile by tile; what
// reads the framebuffer before any draw, or clears only one buffer, sees it done.
TEST_F(GlDraw, ClearWaitingForTheNextDrawIsSeenByEveryReader) {
  glClearColor(0.2f, 0.4f, 0.6f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const auto cleared = pixels();
  EXPECT_EQ(at(cleared, 0, 0)[0], 51);
  EXPECT_EQ(at(cleared, size - 1, size - 1)[2], 153);
  // A depth-only clear after a pending full clear: the colour clear still happens.
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT);
  GLfloat depth = 0;
  glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 0.5f);
  EXPECT_EQ(at(pixels(), 3, 3)[1], 255);
  // A draw after a clear: cleared around a small triangle, drawn inside it, and
  // its window depth (z = 0.2 maps to 0.6) written over the cleared 1.
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0, 1, 0);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, 0.2f);
  glVertex3f(0.5f, -0.5f, 0.2f);
  glVertex3f(0, 0.5f, 0.2f);
  glEnd();
  const auto drawn = pixels();
  EXPECT_EQ(at(drawn, size / 2, size / 2)[1], 255);
  EXPECT_EQ(at(drawn, 1, size - 2)[1], 0);
  glReadPixels(size / 2, size / 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 0.6f);
  glReadPixels(1, size - 2, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  EXPECT_FLOAT_EQ(depth, 1.0f);
  glDisable(GL_DEPTH_TEST);
}

TEST_F(GlDraw, DepthTestKeepsTheNearerSurface) {
  glEnable(GL_DEPTH_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 1, 1);  // z = 0
  glColor3f(0, 1, 0);
  glBegin(GL_QUADS);  // z = 0.5: window depth 0.75, behind the red square's 0.5
  glVertex3f(-0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, 0.5f, 0.5f);
  glVertex3f(-0.5f, 0.5f, 0.5f);
  glEnd();
  auto p = pixels();
  EXPECT_EQ(at(p, 24, 24)[0], 255);
  EXPECT_EQ(at(p, 24, 24)[1], 0);
  glDisable(GL_DEPTH_TEST);
  glRectf(-0.25f, -0.25f, 0.25f, 0.25f);
  p = pixels();
  EXPECT_EQ(at(p, 24, 24)[1], 255);
}

TEST_F(GlDraw, BitmapDrawsAtTheRasterPositionAndAdvancesIt) {
  glMatrixMode(GL_PROJECTION);
  gluOrtho2D(0, size, 0, size);
  glColor3f(1, 1, 0);
  glRasterPos2i(10, 20);
  const GLubyte bits[] = {0x80, 0x00, 0x00, 0x00, 0x41, 0x00, 0x00, 0x00};  // rows of 8 bits, 4-byte aligned
  glBitmap(8, 2, 0, 0, 8, 0, bits);
  auto p = pixels();
  EXPECT_EQ(at(p, 10, 20)[0], 255);  // row 0, bit 0
  EXPECT_EQ(at(p, 11, 20)[0], 0);
  EXPECT_EQ(at(p, 11, 21)[1], 255);  // row 1: 0x41 = bits 1 and 7
  EXPECT_EQ(at(p, 17, 21)[1], 255);
  GLfloat raster[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, raster);
  EXPECT_FLOAT_EQ(raster[0], 18.0f);
}

TEST_F(GlDraw, GluSphereCoversItsDisk) {
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -1, 1, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  GLUquadric* q = gluNewQuadric();
  gluSphere(q, 0.5, 48, 24);
  gluDeleteQuadric(q);
  const auto p = pixels();
  int covered = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) covered += at(p, x, y)[0] > 0;
  // A disk of radius 12 pixels: pi r^2 = 452.4, within the polygon's shortfall.
  EXPECT_NEAR(covered, M_PI * 12 * 12, 12);
}

// Lit with no light and no scene ambient, a vertex's colour is its
// material's emission: which material each vertex took shows exactly.
void emission_only_lighting() {
  const GLfloat none[] = {0, 0, 0, 1};
  glEnable(GL_LIGHTING);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
}

void emission(GLfloat r, GLfloat g, GLfloat b) {
  const GLfloat e[] = {r, g, b, 1};
  glMaterialfv(GL_FRONT, GL_EMISSION, e);
}

// Two flat-shaded triangles in one glBegin, a material change before each
// one's last (provoking) vertex and another before the first's second vertex.
void flat_triangles_with_materials() {
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  emission(1, 0, 0);
  glVertex2f(-1, -1);
  emission(0, 0, 1);  // replaced before the next vertex by the two calls below, which make one material
  emission(0, 1, 0);
  glMaterialf(GL_FRONT, GL_SHININESS, 10);
  glVertex2f(0, -1);
  emission(1, 1, 0);
  glVertex2f(-1, 0);
  glVertex2f(1, 1);
  glVertex2f(0, 1);
  emission(0, 1, 1);
  glVertex2f(1, 0);
  emission(1, 0, 1);  // an incomplete last triangle: dropped, its material change kept
  glVertex2f(0, 0);
  glEnd();
}

TEST_F(GlDraw, MaterialBetweenBeginAndEndLightsTheVerticesThatFollow) {
  emission_only_lighting();
  emission(0.5f, 0.5f, 0.5f);
  glBegin(GL_QUADS);  // an earlier primitive of the same batch keeps its material
  glVertex2f(0.5f, -1), glVertex2f(1, -1), glVertex2f(1, -0.5f), glVertex2f(0.5f, -0.5f);
  glEnd();
  flat_triangles_with_materials();
  const auto p = pixels();
  const GLubyte* first = at(p, 6, 6);
  EXPECT_EQ(first[0], 255);  // its provoking vertex's yellow
  EXPECT_EQ(first[1], 255);
  EXPECT_EQ(first[2], 0);
  const GLubyte* second = at(p, 40, 40);
  EXPECT_EQ(second[0], 0);  // cyan
  EXPECT_EQ(second[1], 255);
  EXPECT_EQ(second[2], 255);
  const GLubyte* earlier = at(p, 42, 6);
  EXPECT_NEAR(earlier[0], 128, 1);  // 0.5 grey
  EXPECT_NEAR(earlier[2], 128, 1);
  // After glEnd the last change stays.
  GLfloat e[4], shininess = 0;
  glGetMaterialfv(GL_FRONT, GL_EMISSION, e);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
  EXPECT_EQ(e[0], 1);
  EXPECT_EQ(e[1], 0);
  EXPECT_EQ(e[2], 1);
  EXPECT_EQ(shininess, 10);
}

TEST_F(GlDraw, MaterialsBetweenBeginAndEndBlendAlongASmoothTriangle) {
  emission_only_lighting();
  glBegin(GL_TRIANGLES);
  emission(1, 0, 0);
  glVertex2f(-1, -1);
  emission(0, 1, 0);
  glVertex2f(1, -1);
  emission(0, 0, 1);
  glVertex2f(-1, 1);
  glEnd();
  const auto p = pixels();
  // Near the first corner mostly red, and a mixture of the three inside.
  EXPECT_GT(at(p, 0, 0)[0], 240);
  EXPECT_LT(at(p, 0, 0)[1], 10);
  const GLubyte* inside = at(p, 16, 16);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(inside[c], 255 / 3.0, 8) << c;
}

TEST_F(GlDraw, MaterialsBetweenBeginAndEndReplayFromADisplayList) {
  emission_only_lighting();
  flat_triangles_with_materials();
  const auto immediate = pixels();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  emission(0, 0, 0);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  flat_triangles_with_materials();
  glEndList();
  glCallList(list);
  EXPECT_EQ(pixels(), immediate);
  glDeleteLists(list, 1);
}

TEST_F(GlDraw, BackMaterialBetweenBeginAndEndChangesOnItsOwn) {
  // GL's rule; Mesa 22's llvmpipe reads a back material given alone
  // between glBegin and glEnd wrongly (docs/opengl.md), so this is checked
  // against the closed form, not against Mesa.
  emission_only_lighting();
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glShadeModel(GL_FLAT);
  const GLfloat front[] = {0.2f, 0.2f, 0.2f, 1}, back_first[] = {1, 0, 0, 1}, back_last[] = {0, 0, 1, 1};
  glMaterialfv(GL_FRONT, GL_EMISSION, front);
  glBegin(GL_TRIANGLES);
  glMaterialfv(GL_BACK, GL_EMISSION, back_first);
  glVertex2f(-1, -1), glVertex2f(-1, 0), glVertex2f(0, -1);  // clockwise: its back is seen
  glMaterialfv(GL_BACK, GL_EMISSION, back_last);
  glVertex2f(1, 1), glVertex2f(1, 0), glVertex2f(0, 1);           // clockwise
  glVertex2f(-1, 1), glVertex2f(-1, 0.5f), glVertex2f(-0.5f, 1);  // counter-clockwise: its front
  glEnd();
  const auto p = pixels();
  EXPECT_EQ(at(p, 6, 6)[0], 255);
  EXPECT_EQ(at(p, 6, 6)[2], 0);
  EXPECT_EQ(at(p, 40, 40)[0], 0);
  EXPECT_EQ(at(p, 40, 40)[2], 255);
  EXPECT_NEAR(at(p, 3, 44)[1], 51, 1);
}

}  // namespace
