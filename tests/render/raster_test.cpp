// Rasterization rules: the fill rule, clipping, supersampling, determinism.
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <glint/render/framebuffer.h>
#include <glint/render/pipeline.h>

namespace glint::render {
namespace {

using geometry::Mesh;
using geometry::Primitive;

// Window coordinates equal object coordinates: ortho over the viewport.
DrawState window_space_state(int width, int height) {
  DrawState state;
  state.projection = glm::ortho(0.0f, float(width), 0.0f, float(height), -1.0f, 1.0f);
  state.viewport = {0, 0, width, height};
  state.depth_test = false;
  return state;
}

// Additive blending of 1/255 per fragment: each pixel's red counts its fragments.
DrawState counting_state(int width, int height) {
  DrawState state = window_space_state(width, height);
  state.blend = {true, BlendFactor::one, BlendFactor::one};
  state.current_color = {1.0f / 255, 0, 0, 1};
  return state;
}

// A grid of (n+1)^2 points over [x0, x1]^2 with interior points moved by a
// deterministic pseudo-random jitter, split into 2 n^2 triangles.
Mesh triangulated_square(int n, float x0, float x1, float jitter) {
  Mesh mesh;
  std::uint32_t state = 12345;
  auto random = [&] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / float(1u << 24) - 0.5f;
  };
  const float step = (x1 - x0) / float(n);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      glm::vec3 p(x0 + step * float(i), x0 + step * float(j), 0);
      if (i > 0 && i < n && j > 0 && j < n) p += glm::vec3(random(), random(), 0) * jitter * step;
      mesh.positions.push_back(p);
    }
  }
  mesh.begin(Primitive::triangles);
  auto at = [&](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      // Alternate the diagonal so that edges run in every direction.
      const bool flip = (i + j) % 2 == 1;
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      const std::uint32_t tris[2][3] = {{a, b, flip ? d : c}, {flip ? b : a, c, d}};
      for (const auto& t : tris) mesh.indices.insert(mesh.indices.end(), {t[0], t[1], t[2]});
    }
  }
  mesh.ranges.back().count = std::uint32_t(mesh.indices.size());
  return mesh;
}

void expect_each_inside_pixel_covered_once(const Framebuffer& fb, float x0, float x1) {
  int errors = 0;
  for (int y = 0; y < fb.height(); ++y) {
    for (int x = 0; x < fb.width(); ++x) {
      const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
      const bool inside = cx > x0 && cx < x1 && cy > x0 && cy < x1;
      const bool outside = cx < x0 || cx > x1 || cy < x0 || cy > x1;
      const unsigned count = fb.color_at(x, y) & 0xffu;
      if ((inside && count != 1) || (outside && count != 0)) {
        if (++errors < 10) ADD_FAILURE() << "pixel (" << x << ", " << y << ") covered " << count << " times";
      }
    }
  }
  EXPECT_EQ(errors, 0);
}

TEST(FillRule, SharedEdgesCoverEachPixelExactlyOnce) {
  auto fb = Framebuffer::create(128, 128);
  ASSERT_TRUE(fb);
  fb->clear({0, 0, 0, 0});
  const Mesh mesh = triangulated_square(24, 4.3f, 121.7f, 0.8f);
  draw(*fb, counting_state(128, 128), mesh, 2);
  expect_each_inside_pixel_covered_once(*fb, 4.3f, 121.7f);
}

TEST(FillRule, EdgesThroughPixelCentresAreOwnedByOneTriangle) {
  // Grid vertices on pixel centres: many edges pass exactly through centres
  // (horizontal, vertical and diagonal), where the fill rule decides.
  auto fb = Framebuffer::create(64, 64);
  ASSERT_TRUE(fb);
  fb->clear({0, 0, 0, 0});
  const Mesh mesh = triangulated_square(15, 4.5f, 4.5f + 15 * 3, 0.0f);
  draw(*fb, counting_state(64, 64), mesh, 1);
  int errors = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
      const bool strictly_inside = cx > 4.5f && cx < 49.5f && cy > 4.5f && cy < 49.5f;
      const unsigned count = fb->color_at(x, y) & 0xffu;
      if (strictly_inside && count != 1) ++errors;
      if (count > 1) ++errors;
    }
  }
  EXPECT_EQ(errors, 0);
}

TEST(FillRule, BottomAndLeftEdgesThroughPixelCentresAreIn) {
  // Mesa's rule in GL's y-up window: a square with its edges on pixel
  // centres keeps its bottom row and left column, drops the top and right.
  auto fb = Framebuffer::create(16, 16);
  ASSERT_TRUE(fb);
  fb->clear({0, 0, 0, 0});
  Mesh mesh;
  mesh.begin(Primitive::quads);
  for (glm::vec3 p :
       {glm::vec3(2.5f, 3.5f, 0), glm::vec3(7.5f, 3.5f, 0), glm::vec3(7.5f, 9.5f, 0), glm::vec3(2.5f, 9.5f, 0)})
    mesh.add_vertex(p, {0, 0, 1});
  draw(*fb, counting_state(16, 16), mesh, 1);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const unsigned expected = x >= 2 && x < 7 && y >= 3 && y < 9 ? 1 : 0;
      EXPECT_EQ(fb->color_at(x, y) & 0xffu, expected) << x << "," << y;
    }
  }
}

TEST(FillRule, FansAndStripsShareEdgesToo) {
  auto fb = Framebuffer::create(96, 96);
  ASSERT_TRUE(fb);
  fb->clear({0, 0, 0, 0});
  Mesh mesh;
  mesh.begin(Primitive::triangle_fan);
  mesh.positions.push_back({48.3f, 47.9f, 0});
  mesh.indices.push_back(0);
  const int spokes = 37;
  for (int i = 0; i <= spokes; ++i) {
    const double angle = 2 * 3.14159265358979 * (i % spokes) / spokes;
    mesh.positions.push_back({48.3f + 40 * float(std::cos(angle)), 47.9f + 40 * float(std::sin(angle)), 0});
    mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
  }
  mesh.ranges.back().count = std::uint32_t(mesh.indices.size());
  draw(*fb, counting_state(96, 96), mesh, 2);
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      ASSERT_LE(fb->color_at(x, y) & 0xffu, 1u) << x << "," << y;
    }
  }
  EXPECT_EQ(fb->color_at(48, 47) & 0xffu, 1u);
}

TEST(Clipping, NothingBehindTheEyeIsDrawn) {
  auto fb = Framebuffer::create(64, 64);
  ASSERT_TRUE(fb);
  fb->clear({0, 0, 0, 1});
  DrawState state;
  state.projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 10.0f);
  state.viewport = {0, 0, 64, 64};
  state.current_color = {1, 1, 1, 1};
  Mesh mesh;
  mesh.begin(Primitive::triangles);
  // Entirely behind the eye (z > 0 in eye space): a naive projection would flip it on screen.
  for (glm::vec3 p : {glm::vec3(-1, -1, 2), glm::vec3(1, -1, 2), glm::vec3(0, 1, 2)}) mesh.add_vertex(p, {0, 0, 1});
  draw(*fb, state, mesh, 1);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(fb->color_at(x, y), pack_rgba8({0, 0, 0, 1}));
    }
  }

  // Crossing the eye plane: only the part in front, which lies in the lower half.
  Mesh crossing;
  crossing.begin(Primitive::triangles);
  for (glm::vec3 p : {glm::vec3(-3, -1, 3), glm::vec3(3, -1, 3), glm::vec3(0, -1, -6)})
    crossing.add_vertex(p, {0, 0, 1});
  draw(*fb, state, crossing, 1);
  int lit_below = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool lit = fb->color_at(x, y) != pack_rgba8({0, 0, 0, 1});
      if (y >= 32) {
        ASSERT_FALSE(lit) << "fragment above the horizon at " << x << "," << y;
      }
      lit_below += lit;
    }
  }
  EXPECT_GT(lit_below, 200);
}

TEST(Supersampling, EqualsABoxFilteredLargerRender) {
  Mesh mesh;
  mesh.begin(Primitive::triangles);
  for (glm::vec3 p : {glm::vec3(3.2f, 2.7f, 0), glm::vec3(29.1f, 9.3f, 0), glm::vec3(11.6f, 30.4f, 0)})
    mesh.add_vertex(p, {0, 0, 1});
  DrawState state = window_space_state(32, 32);
  state.current_color = {1, 0.5f, 0.25f, 1};

  auto small = Framebuffer::create(32, 32, 3);
  ASSERT_TRUE(small);
  small->clear({0, 0, 0, 1});
  draw(*small, state, mesh, 1);
  const Image8 resolved = small->resolve(3);

  auto large = Framebuffer::create(96, 96, 1);
  ASSERT_TRUE(large);
  large->clear({0, 0, 0, 1});
  DrawState large_state = state;
  large_state.viewport = {0, 0, 96, 96};
  draw(*large, large_state, mesh, 1);
  const Image8 big = large->resolve(3);
  int partial = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      for (int c = 0; c < 3; ++c) {
        unsigned sum = 0;
        for (int sy = 0; sy < 3; ++sy)
          for (int sx = 0; sx < 3; ++sx) sum += big.pixel(3 * x + sx, 3 * y + sy)[c];
        ASSERT_EQ(resolved.pixel(x, y)[c], (sum + 4) / 9) << x << "," << y;
      }
      const std::uint8_t r = resolved.pixel(x, y)[0];
      partial += r > 0 && r < 255;
    }
  }
  EXPECT_GT(partial, 20);  // the edges really are anti-aliased
}

TEST(Determinism, SameBytesForAnyThreadCount) {
  const Mesh mesh = triangulated_square(30, 1.5f, 250.5f, 0.9f);
  DrawState state = window_space_state(256, 256);
  state.depth_test = true;
  Image8 images[3];
  const unsigned threads[3] = {1, 2, 7};
  for (int k = 0; k < 3; ++k) {
    auto fb = Framebuffer::create(256, 256);
    ASSERT_TRUE(fb);
    fb->clear({0, 0, 0, 1});
    Mesh colored = mesh;
    for (std::size_t i = 0; i < colored.positions.size(); ++i)
      colored.colors.push_back({float(i % 7) / 7, float(i % 11) / 11, float(i % 13) / 13, 1});
    draw(*fb, state, colored, threads[k]);
    images[k] = fb->resolve(3);
  }
  EXPECT_EQ(images[0].samples, images[1].samples);
  EXPECT_EQ(images[0].samples, images[2].samples);
}

TEST(Lines, DiamondExitDrawsHalfOpenSegments) {
  auto fb = Framebuffer::create(16, 16);
  ASSERT_TRUE(fb);
  fb->clear({0, 0, 0, 0});
  Mesh mesh;
  mesh.begin(Primitive::line_strip);
  // A horizontal strip of two segments along y = 4.5 from x = 2.5 to 12.5: pixels 2..12, the shared
  // vertex drawn once and the last endpoint not at all.
  for (float x : {2.5f, 7.5f, 12.5f}) mesh.add_vertex({x, 4.5f, 0}, {0, 0, 1});
  draw(*fb, counting_state(16, 16), mesh, 1);
  for (int x = 0; x < 16; ++x) {
    const unsigned expected = (x >= 2 && x < 12) ? 1u : 0u;
    EXPECT_EQ(fb->color_at(x, 4) & 0xffu, expected) << x;
  }
}

TEST(Framebuffer, RefusesHostileSizes) {
  EXPECT_FALSE(Framebuffer::create(1000000, 1000000));
  EXPECT_FALSE(Framebuffer::create(0, 10));
  EXPECT_FALSE(Framebuffer::create(16384, 16384, 8));
  EXPECT_FALSE(Framebuffer::create(100, 100, 0));
  EXPECT_TRUE(Framebuffer::create(100, 100, 8));
}

}  // namespace
}  // namespace glint::render
