// Fine meshes drawn on several threads go through stages 2 to 5 by regions
// of tile rows (src/render/stages.h, RegionSplit): every region's thread
// goes through all of the draw's primitives and keeps, sets up and
// rasterizes those that meet its rows. The pictures must be those of one
// thread, which sets up in chunks instead.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <hwy/targets.h>

#include <glint/geometry/glut_shapes.h>
#include <glint/render/framebuffer.h>
#include <glint/render/lighting.h>
#include <glint/render/pipeline.h>

#include "../../src/render/stages.h"

namespace glint::render {
namespace {

using geometry::Mesh;
using geometry::Primitive;

// Eight rows of tiles: two threads to four split the draw by regions.
constexpr int width = 200, height = 8 * detail::tile_size;

std::uint32_t next(std::uint32_t& seed) { return seed = seed * 1664525u + 1013904223u; }
float uniform(std::uint32_t& seed) { return float(next(seed) >> 8) / float(1u << 24); }

MeshView view_of(const Mesh& mesh) {
  return {mesh.positions, mesh.normals, mesh.texcoords, mesh.colors, mesh.indices, {}, {}};
}

// How many regions a draw of all of `mesh` on `threads` threads takes.
unsigned regions_for(const Framebuffer& fb, const DrawState& state, const Mesh& mesh, unsigned threads) {
  const detail::DrawPlan plan = detail::plan_draw(fb, state, view_of(mesh), mesh.ranges);
  return detail::region_count(plan, threads);
}

// Ranges of every polygonal type, lines and points, of `count` vertices each:
// x a random walk, y sweeping up and down the framebuffer eight times, so
// that small triangles cross every boundary between rows of tiles, with
// random colours of about one unit in 8 bits.
Mesh sweeping_ranges(int count) {
  Mesh mesh;
  std::uint32_t seed = 7;
  float x = width / 2.0f;
  const Primitive types[] = {Primitive::triangles,  Primitive::triangle_strip, Primitive::quads,
                             Primitive::quad_strip, Primitive::triangle_fan,   Primitive::polygon,
                             Primitive::lines,      Primitive::points};
  for (const Primitive type : types) {
    mesh.begin(type);
    for (int k = 0; k < count; ++k) {
      x = std::clamp(x + uniform(seed) * 8 - 4, 0.0f, float(width));
      const float sweep = std::sin(2 * std::numbers::pi_v<float> * 8 * float(k) / float(count));
      const float y = height / 2.0f + (height / 2.0f - 4) * sweep + uniform(seed) * 6 - 3;
      mesh.positions.push_back({x, y, 0});
      mesh.colors.push_back({uniform(seed) * 1.5f / 255, uniform(seed) * 1.5f / 255, uniform(seed) * 1.5f / 255, 1});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
      mesh.ranges.back().count += 1;
    }
  }
  return mesh;
}

// Added up with GL_ONE, GL_ONE, each pixel counts the fragments that reach
// it whatever their order: a primitive that straddles two regions and is
// drawn by both, or by neither, changes a count. With 8,000 vertices a range
// the SIMD triangle filter takes the triangles (one per 5 pixels); with
// 5,000 (one per 8.5) the general path does.
TEST(RegionSplit, EveryPrimitiveDrawnOnceWhateverTheRegions) {
  DrawState state;
  state.projection = glm::ortho(0.0f, float(width), 0.0f, float(height), -1.0f, 1.0f);
  state.viewport = {0, 0, width, height};
  state.blend.enabled = true;
  state.blend.source = BlendFactor::one;
  state.blend.destination = BlendFactor::one;
  auto probe = Framebuffer::create(width, height);
  ASSERT_TRUE(probe);
  for (const int count : {8000, 5000}) {
    const Mesh mesh = sweeping_ranges(count);
    auto draw_on = [&](unsigned threads) {
      auto fb = Framebuffer::create(width, height);
      EXPECT_TRUE(fb);
      fb->clear({0, 0, 0, 1});
      draw(*fb, state, mesh, threads);
      return fb->resolve(4).samples;
    };
    const bool filtered = detail::plan_draw(*probe, state, view_of(mesh), mesh.ranges).filter_triangles;
    EXPECT_EQ(filtered, count == 8000) << count << " vertices a range";
    EXPECT_EQ(regions_for(*probe, state, mesh, 1), 0u);
    for (unsigned threads = 2; threads <= 4; ++threads)
      EXPECT_EQ(regions_for(*probe, state, mesh, threads), threads) << count << " vertices a range";
    EXPECT_EQ(regions_for(*probe, state, mesh, 5), 0u) << "five regions need ten rows of tiles";

    const std::vector<std::uint8_t> expected = draw_on(1);
    std::size_t counted = 0;
    for (std::size_t i = 0; i < expected.size(); i += 4) counted += expected[i] > 0 && expected[i] < 255;
    EXPECT_GT(counted, std::size_t(width * height / 4));
    for (const unsigned threads : {2u, 3u, 4u, 5u})
      EXPECT_EQ(draw_on(threads), expected) << threads << " threads, " << count << " vertices a range";
  }
}

// A lit, depth-tested sphere of 32,768 triangles, cleared first by the draw
// itself, across the lower edge of the framebuffer and the near plane.
TEST(RegionSplit, LitSphereColourAndDepthAsOnOneThread) {
  auto sphere = geometry::glut_sphere(1.0, 128, 128, geometry::GlutStyle::solid);
  ASSERT_TRUE(sphere);
  DrawState state;
  state.projection = glm::perspective(glm::radians(40.0f), float(width) / float(height), 2.2f, 10.0f);
  state.modelview = glm::translate(glm::mat4(1), glm::vec3(0.1f, -0.5f, -3.1f));
  state.viewport = {0, 0, width, height};
  state.depth_test = true;
  state.clear_first = true;
  state.clear_color = {0.1f, 0.2f, 0.3f, 1};
  state.lighting.enabled = true;
  Light light;
  light.position = {0.3f, 0.5f, 1, 0};
  state.lighting.lights = {light};
  auto draw_on = [&](unsigned threads) {
    auto fb = Framebuffer::create(width, height);
    EXPECT_TRUE(fb);
    fb->clear({0, 0, 0, 0});
    draw(*fb, state, *sphere, threads);
    std::vector<std::uint8_t> bytes = fb->resolve(4).samples;
    for (int y = 0; y < height; ++y) {
      const auto* depth = reinterpret_cast<const std::uint8_t*>(fb->depth_row(y));
      bytes.insert(bytes.end(), depth, depth + width * sizeof(float));
    }
    return bytes;
  };
  auto probe = Framebuffer::create(width, height);
  ASSERT_TRUE(probe);
  EXPECT_EQ(regions_for(*probe, state, *sphere, 2), 2u);
  const std::vector<std::uint8_t> expected = draw_on(1);
  std::size_t cleared = 0, drawn = 0;
  for (std::size_t i = 0; i < std::size_t(width) * height * 4; i += 4) {
    cleared += expected[i] == 26 && expected[i + 1] == 51 && expected[i + 2] == 77;
    drawn += expected[i + 3] == 255 && expected[i] != 26;
  }
  EXPECT_GT(cleared, std::size_t(width * height / 10)) << "the clear should show around the sphere";
  EXPECT_GT(drawn, std::size_t(width * height / 4)) << "the sphere should cover much of the view";
  for (const unsigned threads : {2u, 3u}) EXPECT_EQ(draw_on(threads), expected) << threads << " threads";
  // The SIMD filter's test of a triangle's rows, on every instruction set.
  int tested = 0;
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_EQ(draw_on(2), expected) << hwy::TargetName(target);
    ++tested;
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(tested, 2);
}

}  // namespace
}  // namespace glint::render
