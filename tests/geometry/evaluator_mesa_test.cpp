// glint's evaluators against Mesa's, vertex for vertex: the same glMap /
// glMapGrid / glEvalMesh calls run through OSMesa in feedback mode
// (glRenderMode(GL_FEEDBACK)), which hands back every vertex the evaluators
// produced. Normals are read back as texture coordinates generated with
// GL_NORMAL_MAP (the eye-space normal; the modelview is the identity).
#include <memory>
#include <random>
#include <vector>

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <glint/geometry/evaluator.h>

namespace glint::geometry {
namespace {

constexpr double tolerance = 1e-5;

struct FeedbackVertex {
  glm::dvec4 position;  // window x, y, z and clip w
  glm::dvec4 color;
  glm::dvec4 texcoord;
};

class MesaContext {
 public:
  MesaContext() : context_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr)), buffer_(4 * 4 * 4) {
    if (context_ != nullptr) OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 4, 4);
    // A 2 x 2 viewport: window x = ndc x + 1, y = ndc y + 1, z = (ndc z + 1) / 2.
    glViewport(0, 0, 2, 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
  }
  ~MesaContext() {
    if (context_ != nullptr) OSMesaDestroyContext(context_);
  }
  MesaContext(const MesaContext&) = delete;
  MesaContext& operator=(const MesaContext&) = delete;
  [[nodiscard]] bool ok() const { return context_ != nullptr; }

  // Normals come back as the texture coordinates (s, t, r).
  void read_normals_as_texcoords() {
    static const GLubyte texel[4] = {255, 255, 255, 255};
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    for (GLenum coord : {GL_S, GL_T, GL_R}) glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    for (GLenum gen : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R}) glEnable(gen);
  }

  // Runs `draw` in feedback mode and returns the points it produced.
  template <class Draw>
  std::vector<FeedbackVertex> feedback(Draw draw) {
    std::vector<GLfloat> buffer(1 << 20);
    glFeedbackBuffer(GLsizei(buffer.size()), GL_4D_COLOR_TEXTURE, buffer.data());
    glRenderMode(GL_FEEDBACK);
    draw();
    const GLint n = glRenderMode(GL_RENDER);
    std::vector<FeedbackVertex> out;
    for (GLint k = 0; k < n;) {
      const auto token = GLenum(buffer[k++]);
      EXPECT_EQ(token, GLenum(GL_POINT_TOKEN));
      if (token != GL_POINT_TOKEN) break;
      const GLfloat* v = &buffer[k];
      out.push_back({{v[0], v[1], v[2], v[3]}, {v[4], v[5], v[6], v[7]}, {v[8], v[9], v[10], v[11]}});
      k += 12;
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return out;
  }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> buffer_;
};

std::vector<float> random_points(std::size_t count, int dimension, unsigned seed, bool rational) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-0.8f, 0.8f), weight(0.5f, 2.0f);
  std::vector<float> out;
  for (std::size_t i = 0; i < count; ++i) {
    const float w = rational ? weight(rng) : 1.0f;
    for (int c = 0; c < 3; ++c) out.push_back(coordinate(rng) * w);
    if (dimension == 4) out.push_back(w);
  }
  return out;
}

std::vector<float> random_colors(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> out(count * 4);
  for (float& x : out) x = unit(rng);
  return out;
}

// glint's point (x/w, y/w, z/w) against the feedback's window coordinates.
void expect_same_position(const glm::vec3& ours, const FeedbackVertex& mesa) {
  EXPECT_NEAR(ours.x, mesa.position.x - 1, tolerance);
  EXPECT_NEAR(ours.y, mesa.position.y - 1, tolerance);
  EXPECT_NEAR(ours.z, 2 * mesa.position.z - 1, tolerance);
}

class CurveOrder : public ::testing::TestWithParam<int> {};

TEST_P(CurveOrder, Map1EqualsMesa) {
  const int order = GetParam();
  MesaContext mesa;
  ASSERT_TRUE(mesa.ok());
  for (bool rational : {false, true}) {
    const int k = rational ? 4 : 3;
    const GLenum target = rational ? GL_MAP1_VERTEX_4 : GL_MAP1_VERTEX_3;
    const std::vector<float> points = random_points(std::size_t(order), k, unsigned(order) * 7 + k, rational);
    const std::vector<float> colors = random_colors(std::size_t(order), unsigned(order));
    const float u1 = -0.5f, u2 = 2.0f;
    const int grid = 17;

    auto expected = mesa.feedback([&] {
      glMap1f(target, u1, u2, k, order, points.data());
      glMap1f(GL_MAP1_COLOR_4, u1, u2, 4, order, colors.data());
      glEnable(target);
      glEnable(GL_MAP1_COLOR_4);
      glMapGrid1f(grid, u1, u2);
      glEvalMesh1(GL_POINT, 0, grid);
      glBegin(GL_POINTS);
      glEvalCoord1f(0.3f);
      glEvalPoint1(5);
      glEnd();
      glDisable(target);
      glDisable(GL_MAP1_COLOR_4);
    });

    Evaluators gl;
    const MapTarget ours = rational ? MapTarget::vertex4 : MapTarget::vertex3;
    ASSERT_TRUE(gl.map1(ours, u1, u2, k, order, points));
    ASSERT_TRUE(gl.map1(MapTarget::color4, u1, u2, 4, order, colors));
    gl.enable_map1(ours, true);
    gl.enable_map1(MapTarget::color4, true);
    ASSERT_TRUE(gl.map_grid1(grid, u1, u2));
    Mesh mesh;
    ASSERT_TRUE(gl.eval_mesh1(EvalMeshMode::point, 0, grid, mesh));
    mesh.begin(Primitive::points);
    gl.append_vertex(*gl.eval_coord1(0.3f), mesh);
    gl.append_vertex(*gl.eval_point1(5), mesh);

    ASSERT_EQ(expected.size(), mesh.positions.size()) << "order " << order;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      expect_same_position(mesh.positions[i], expected[i]);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(mesh.colors[i][c], expected[i].color[c], tolerance);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Orders2To12, CurveOrder, ::testing::Range(2, 13));

struct SurfaceCase {
  int uorder, vorder;
};

class SurfaceOrder : public ::testing::TestWithParam<SurfaceCase> {};

TEST_P(SurfaceOrder, Map2EqualsMesaWithAndWithoutAutoNormals) {
  const auto [uorder, vorder] = GetParam();
  MesaContext mesa;
  ASSERT_TRUE(mesa.ok());
  mesa.read_normals_as_texcoords();
  for (bool rational : {false, true})
    for (bool auto_normal : {false, true}) {
      const int k = rational ? 4 : 3;
      const GLenum target = rational ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3;
      const auto count = std::size_t(uorder * vorder);
      const unsigned seed = unsigned(uorder * 31 + vorder) + (rational ? 1000u : 0u);
      const std::vector<float> points = random_points(count, k, seed, rational);
      // Without automatic normals, a normal map supplies them.
      const std::vector<float> normals = random_points(count, 3, seed + 1, false);
      const float u1 = 0.0f, u2 = 1.0f, v1 = -1.0f, v2 = 2.0f;
      const int nu = 6, nv = 5;
      const int ustride = vorder * k, vstride = k;

      auto expected = mesa.feedback([&] {
        glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points.data());
        glMap2f(GL_MAP2_NORMAL, u1, u2, vorder * 3, uorder, v1, v2, 3, vorder, normals.data());
        glEnable(target);
        glEnable(GL_MAP2_NORMAL);
        if (auto_normal) glEnable(GL_AUTO_NORMAL);
        glMapGrid2f(nu, u1, u2, nv, v1, v2);
        glEvalMesh2(GL_POINT, 0, nu, 0, nv);
        glDisable(GL_AUTO_NORMAL);
        glDisable(GL_MAP2_NORMAL);
        glDisable(target);
      });

      Evaluators gl;
      const MapTarget ours = rational ? MapTarget::vertex4 : MapTarget::vertex3;
      ASSERT_TRUE(gl.map2(ours, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points));
      ASSERT_TRUE(gl.map2(MapTarget::normal, u1, u2, vorder * 3, uorder, v1, v2, 3, vorder, normals));
      gl.enable_map2(ours, true);
      gl.enable_map2(MapTarget::normal, true);
      gl.set_auto_normal(auto_normal);
      ASSERT_TRUE(gl.map_grid2(nu, u1, u2, nv, v1, v2));
      Mesh mesh;
      ASSERT_TRUE(gl.eval_mesh2(EvalMeshMode::point, 0, nu, 0, nv, mesh));

      ASSERT_EQ(expected.size(), mesh.positions.size());
      for (std::size_t i = 0; i < expected.size(); ++i) {
        expect_same_position(mesh.positions[i], expected[i]);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(mesh.normals[i][c], expected[i].texcoord[c], tolerance)
              << "vertex " << i << (auto_normal ? " auto" : " mapped") << (rational ? " rational" : "");
      }
    }
}

std::vector<SurfaceCase> surface_cases() {
  std::vector<SurfaceCase> cases;
  for (int n = 2; n <= 12; ++n) cases.push_back({n, n});
  cases.push_back({2, 7});
  cases.push_back({12, 3});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Orders2To12, SurfaceOrder, ::testing::ValuesIn(surface_cases()), [](const auto& param_info) {
  return std::to_string(param_info.param.uorder) + "x" + std::to_string(param_info.param.vorder);
});

}  // namespace
}  // namespace glint::geometry
