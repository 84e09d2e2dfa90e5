// A display list keeps its consecutive glNormal and glVertex calls as one
// command (VertexRun, gl_context.h): replayed, it must draw what the calls
// drew one by one and leave the same current normal, whatever commands,
// nested lists or compile modes lie between the runs.
#include <GL/gl.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <glint/core/random.h>
#include <glint/gl/context.h>

namespace {

constexpr int size = 64;

class ListVertexRuns : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(glint::gl::create_context(size, size)); }
  void TearDown() override { glint::gl::destroy_context(); }
};

std::vector<GLubyte> pixels() {
  std::vector<GLubyte> rgba(std::size_t(size) * size * 4);
  glReadPixels(0, 0, size, size, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  return rgba;
}

void clear_lit() {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
}

// Strips of vertices, each with its own normal (every third vertex keeps the
// previous one), a colour change and a normal given outside glBegin/glEnd
// between them, and a last normal after the last glEnd.
struct Strips {
  std::vector<GLfloat> position, normal;
};

Strips random_strips(std::uint64_t seed) {
  glint::Random random(seed);
  Strips s;
  for (int v = 0; v < 4 * 40; ++v) {
    for (int k = 0; k < 3; ++k) s.position.push_back(float(random.uniform(-1, 1)));
    for (int k = 0; k < 3; ++k) s.normal.push_back(float(random.uniform(-1, 1)));
  }
  return s;
}

void send_strips(const Strips& s) {
  for (int strip = 0; strip < 4; ++strip) {
    glNormal3f(0.2f * float(strip), 0, 1);
    glColor3f(1, 0.5f, 0.25f * float(strip));
    glBegin(GL_TRIANGLE_STRIP);
    for (int v = strip * 40; v < strip * 40 + 40; ++v) {
      if (v % 3 != 0) glNormal3fv(&s.normal[std::size_t(v) * 3]);
      glVertex3fv(&s.position[std::size_t(v) * 3]);
    }
    glEnd();
  }
  glNormal3f(0.25f, -0.5f, 0.75f);
}

// The same strips with what the batch's plain path (Context::append_run)
// leaves to the general one: the first strip's vertices with w = 2 (plain,
// positions divided by w; its first ten take the normal given before
// glBegin), the second's edge flags off and the third's on
// again (the batch keeps every vertex's flag from then on), the last with a
// first-unit q of 2 (the batch keeps every unit's coordinates); drawn filled
// or as lines, where the edge flags show.
void send_general_strips(const Strips& s) {
  for (int strip = 0; strip < 4; ++strip) {
    glNormal3f(0.3f, 0.4f, 0.5f + 0.1f * float(strip));  // GL_LIGHT0 shines along z: z shows
    if (strip == 1) glEdgeFlag(GL_FALSE);
    if (strip == 2) glEdgeFlag(GL_TRUE);
    if (strip == 3) glTexCoord4f(0.5f, 0.25f, 0, 2);
    glBegin(GL_TRIANGLE_STRIP);
    for (int v = strip * 40; v < strip * 40 + 40; ++v) {
      if (v % 3 != 0 && v >= 10) glNormal3fv(&s.normal[std::size_t(v) * 3]);
      const GLfloat* p = &s.position[std::size_t(v) * 3];
      if (strip == 0)
        glVertex4f(2 * p[0], 2 * p[1], 2 * p[2], 2);
      else
        glVertex3fv(p);
    }
    glEnd();
  }
}

std::vector<GLfloat> current_normal() {
  std::vector<GLfloat> n(3);
  glGetFloatv(GL_CURRENT_NORMAL, n.data());
  return n;
}

TEST_F(ListVertexRuns, ReplayDrawsWhatTheCallsDrew) {
  const Strips strips = random_strips(23);
  clear_lit();
  send_strips(strips);
  const std::vector<GLubyte> expected = pixels();
  const std::vector<GLfloat> expected_normal = current_normal();
  ASSERT_NE(expected, std::vector<GLubyte>(expected.size(), 0));

  const GLuint list = glGenLists(3);
  glNormal3f(1, 0, 0);
  glNewList(list, GL_COMPILE);
  send_strips(strips);
  glEndList();
  EXPECT_EQ(current_normal(), (std::vector<GLfloat>{1, 0, 0})) << "GL_COMPILE changed the current normal";
  clear_lit();
  glCallList(list);
  EXPECT_EQ(pixels(), expected);
  EXPECT_EQ(current_normal(), expected_normal);

  // Compiled and executed: drawn while compiled, and again when called.
  clear_lit();
  glNewList(list + 1, GL_COMPILE_AND_EXECUTE);
  send_strips(strips);
  glEndList();
  EXPECT_EQ(pixels(), expected);
  EXPECT_EQ(current_normal(), expected_normal);
  clear_lit();
  glCallList(list + 1);
  EXPECT_EQ(pixels(), expected);

  // A list calling the first between two runs of its own: the runs stay apart, in order.
  glNewList(list + 2, GL_COMPILE);
  glNormal3f(0, 1, 0);
  glCallList(list);
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 0, 1);
  glVertex3f(-1, -1, -0.5f);
  glVertex3f(-0.5f, -1, -0.5f);
  glVertex3f(-1, -0.5f, -0.5f);
  glEnd();
  glEndList();
  clear_lit();
  send_strips(strips);
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 0, 1);
  glVertex3f(-1, -1, -0.5f);
  glVertex3f(-0.5f, -1, -0.5f);
  glVertex3f(-1, -0.5f, -0.5f);
  glEnd();
  const std::vector<GLubyte> nested = pixels();
  clear_lit();
  glCallList(list + 2);
  EXPECT_EQ(pixels(), nested);
  EXPECT_EQ(current_normal(), (std::vector<GLfloat>{0, 0, 1}));
}

TEST_F(ListVertexRuns, ReplayTakesTheGeneralPathWhereTheBatchNeedsIt) {
  const Strips strips = random_strips(29);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  send_general_strips(strips);
  glEndList();
  for (const GLenum mode : {GL_FILL, GL_LINE}) {
    glPolygonMode(GL_FRONT_AND_BACK, mode);
    glEdgeFlag(GL_TRUE);
    glTexCoord4f(0, 0, 0, 1);
    clear_lit();
    send_general_strips(strips);
    const std::vector<GLubyte> expected = pixels();
    const std::vector<GLfloat> expected_normal = current_normal();
    ASSERT_NE(expected, std::vector<GLubyte>(expected.size(), 0));
    glEdgeFlag(GL_TRUE);
    glTexCoord4f(0, 0, 0, 1);
    clear_lit();
    glCallList(list);
    EXPECT_EQ(pixels(), expected) << (mode == GL_FILL ? "filled" : "as lines");
    EXPECT_EQ(current_normal(), expected_normal);
  }
}

}  // namespace
