// A cancellable draw (render::draw with a flag): never set, it draws draw()'s
// bytes; set before the draw, it draws nothing; set while it runs, it stops
// between batches, so every tile of the framebuffer is either the whole
// draw's or as it was, and it returns long before the whole would have.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <glint/geometry/quadrics.h>
#include <glint/render/framebuffer.h>
#include <glint/render/lighting.h>
#include <glint/render/pipeline.h>

#include "../../src/render/stages.h"

namespace glint::render {
namespace {

using Clock = std::chrono::steady_clock;
using geometry::Mesh;
using geometry::Primitive;

std::uint32_t next(std::uint32_t& seed) { return seed = seed * 1664525u + 1013904223u; }
float uniform(std::uint32_t& seed) { return float(next(seed) >> 8) / float(1u << 24); }

DrawState window_space_state(int width, int height) {
  DrawState state;
  state.projection = glm::ortho(0.0f, float(width), 0.0f, float(height), -1.0f, 1.0f);
  state.viewport = {0, 0, width, height};
  return state;
}

// Small random triangles at random depths with random colours over the
// framebuffer: several chunks of set-up (16,384 triangles each) and tiles.
Mesh scattered_triangles(int count, int width, int height) {
  Mesh mesh;
  std::uint32_t seed = 5;
  mesh.begin(Primitive::triangles);
  for (int i = 0; i < count; ++i) {
    const glm::vec3 centre(uniform(seed) * float(width), uniform(seed) * float(height), uniform(seed) * 1.8f - 0.9f);
    const float extent = 1 + uniform(seed) * 12;
    for (int k = 0; k < 3; ++k) {
      mesh.positions.push_back(centre + glm::vec3((uniform(seed) - 0.5f) * extent, (uniform(seed) - 0.5f) * extent, 0));
      mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), 1});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
    }
  }
  mesh.ranges.back().count = std::uint32_t(mesh.indices.size());
  return mesh;
}

// `layers` quads over the whole framebuffer, blended one over the other:
// almost all of the draw's time is rasterization, tile by tile.
Mesh blended_layers(int layers, int width, int height) {
  Mesh mesh;
  std::uint32_t seed = 11;
  mesh.begin(Primitive::quads);
  for (int layer = 0; layer < layers; ++layer) {
    const glm::vec4 color(uniform(seed), uniform(seed), uniform(seed), 0.25f);
    for (const glm::vec2 corner : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)}) {
      mesh.positions.push_back({corner.x * float(width), corner.y * float(height), 0});
      mesh.colors.push_back(color);
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
    }
  }
  mesh.ranges.back().count = std::uint32_t(mesh.indices.size());
  return mesh;
}

DrawState blending_state(int width, int height) {
  DrawState state = window_space_state(width, height);
  state.depth_test = false;
  state.blend = {true, BlendFactor::src_alpha, BlendFactor::one_minus_src_alpha};
  return state;
}

Framebuffer cleared(int width, int height, int samples = 1) {
  auto fb = Framebuffer::create(width, height, samples);
  EXPECT_TRUE(fb);
  fb->clear({0.1f, 0.2f, 0.3f, 1});
  return std::move(*fb);
}

// Every colour and depth byte of the framebuffer.
std::vector<std::uint8_t> planes(const Framebuffer& fb) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(std::size_t(fb.width()) * std::size_t(fb.height()) * 8);
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      const std::uint32_t color = fb.color_at(x, y);
      const float depth = fb.depth_at(x, y);
      std::uint8_t word[8];
      std::memcpy(word, &color, 4);
      std::memcpy(word + 4, &depth, 4);
      bytes.insert(bytes.end(), word, word + 8);
    }
  return bytes;
}

struct Case {
  const char* name;
  DrawState state;
  Mesh mesh;
  int samples = 1;
};

std::vector<Case> cases() {
  constexpr int width = 300, height = 200;
  std::vector<Case> all;
  DrawState gouraud = window_space_state(width, height);
  gouraud.depth_test = true;
  all.push_back({"gouraud", gouraud, scattered_triangles(20000, width, height)});
  DrawState flat = gouraud;
  flat.shading = Shading::flat;
  all.push_back({"flat, 2x2 samples", flat, scattered_triangles(20000, width, height), 2});
  all.push_back({"blended layers", blending_state(width, height), blended_layers(6, width, height)});
  // A lit sphere in perspective under per-pixel Phong shading, and as lines.
  DrawState lit;
  lit.projection = glm::perspective(glm::radians(50.0f), float(width) / float(height), 1.0f, 10.0f);
  lit.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -4));
  lit.viewport = {0, 0, width, height};
  lit.lighting.enabled = true;
  Light light;
  light.position = {0.4f, 0.6f, 1, 0};
  lit.lighting.lights = {light};
  lit.front_material.shininess = 40;
  lit.front_material.specular = {0.8f, 0.8f, 0.8f, 1};
  lit.shading = Shading::phong;
  glm::vec3 normal(0, 0, 1);
  auto sphere = geometry::glu_sphere(1.4, 64, 48, {}, normal);
  EXPECT_TRUE(sphere);
  all.push_back({"phong sphere", lit, *sphere});
  DrawState lines = lit;
  lines.shading = Shading::gouraud;
  lines.polygon_front = lines.polygon_back = PolygonMode::line;
  all.push_back({"gouraud sphere as lines", lines, *sphere});
  return all;
}

TEST(DrawCancel, AFlagNeverSetChangesNoByte) {
  const std::atomic<bool> never{false};
  for (const Case& c : cases()) {
    for (const unsigned threads : {1u, 2u}) {
      Framebuffer plain = cleared(300, 200, c.samples);
      draw(plain, c.state, c.mesh, threads);
      Framebuffer watched = cleared(300, 200, c.samples);
      const Status drawn = draw(watched, c.state, c.mesh, threads, c.mesh.ranges, never);
      EXPECT_TRUE(drawn.ok()) << c.name;
      EXPECT_EQ(planes(watched), planes(plain)) << c.name << ", " << threads << " threads";
    }
  }
}

TEST(DrawCancel, AFlagSetBeforeTheDrawDrawsNothing) {
  const std::atomic<bool> set{true};
  for (const Case& c : cases()) {
    Framebuffer fb = cleared(300, 200, c.samples);
    const std::vector<std::uint8_t> before = planes(fb);
    const Status drawn = draw(fb, c.state, c.mesh, 2, c.mesh.ranges, set);
    ASSERT_FALSE(drawn.ok()) << c.name;
    EXPECT_EQ(drawn.error().message(), "cancelled");
    EXPECT_EQ(planes(fb), before) << c.name;
  }
}

constexpr int tile = 128;  // the raster stage's tiles (src/render/stages.h)

// Whether tile (tx, ty) of `fb` equals the same tile of `reference`.
bool same_tile(const Framebuffer& fb, const Framebuffer& reference, int tx, int ty) {
  for (int y = ty * tile; y < std::min(fb.height(), (ty + 1) * tile); ++y)
    for (int x = tx * tile; x < std::min(fb.width(), (tx + 1) * tile); ++x)
      if (fb.color_at(x, y) != reference.color_at(x, y) || fb.depth_at(x, y) != reference.depth_at(x, y))
        return false;
  return true;
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// How long `mesh` takes to draw whole on two threads.
double draw_seconds(const DrawState& state, const Mesh& mesh, int width, int height) {
  Framebuffer fb = cleared(width, height);
  const Clock::time_point start = Clock::now();
  draw(fb, state, mesh, 2);
  return seconds_since(start);
}

// Draws `mesh` whole, then again with the flag set a quarter of
// `whole_seconds` in: the draw must stop long before the whole, every tile
// either drawn whole or left as it was, and its buffers as a draw that ran
// to its end would leave them.
void expect_stops_between_tiles(const DrawState& state, const Mesh& mesh, int width, int height, double whole_seconds) {
  Framebuffer whole = cleared(width, height);
  draw(whole, state, mesh, 2);
  const Framebuffer untouched = cleared(width, height);

  Framebuffer fb = cleared(width, height);
  std::atomic<bool> cancel{false};
  std::atomic<bool> started{false};
  std::thread canceller([&] {
    while (!started.load()) std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::duration<double>(whole_seconds / 4));
    cancel.store(true);
  });
  const Clock::time_point start = Clock::now();
  started.store(true);
  const Status drawn = draw(fb, state, mesh, 2, mesh.ranges, cancel);
  const double seconds = seconds_since(start);
  canceller.join();

  ASSERT_FALSE(drawn.ok()) << "the draw ended before the flag was set";
  EXPECT_EQ(drawn.error().message(), "cancelled");
  EXPECT_LT(seconds, 0.6 * whole_seconds) << "the whole draw took " << whole_seconds << " s";
  int drawn_tiles = 0, left_tiles = 0;
  for (int ty = 0; ty < height / tile; ++ty)
    for (int tx = 0; tx < width / tile; ++tx) {
      if (same_tile(fb, whole, tx, ty))
        ++drawn_tiles;
      else if (same_tile(fb, untouched, tx, ty))
        ++left_tiles;
      else
        ADD_FAILURE() << "tile (" << tx << ", " << ty << ") is neither drawn whole nor left as it was";
    }
  EXPECT_GT(left_tiles, 0) << drawn_tiles << " tiles drawn";

  // The draw left its buffers as a draw that ran to its end would: the next draws match the plain one's.
  Framebuffer again = cleared(width, height);
  const std::atomic<bool> never{false};
  EXPECT_TRUE(draw(again, state, mesh, 2, mesh.ranges, never).ok());
  EXPECT_EQ(planes(again), planes(whole));
}

// Layers of full-screen quads, enough for the whole draw to take about half
// a second on this build and machine; the flag is set a quarter of the way
// through, while tiles are being rasterized.
TEST(DrawCancel, AFlagSetDuringTheDrawStopsItBetweenTiles) {
  constexpr int width = 512, height = 512;
  const DrawState state = blending_state(width, height);
  int layers = 1;
  double whole_seconds = 0;
  for (;;) {
    whole_seconds = draw_seconds(state, blended_layers(layers, width, height), width, height);
    if (whole_seconds >= 0.5 || layers >= 4096) break;
    layers = std::min(4096, int(layers * std::clamp(0.6 / std::max(whole_seconds, 1e-3), 2.0, 16.0)));
  }
  expect_stops_between_tiles(state, blended_layers(layers, width, height), width, height, whole_seconds);
}

// 8,192 blended bands across the framebuffer at random heights (16,384
// triangles of 4 pixels or more each): on two threads the draw runs by
// regions of tile rows (src/render/stages.h), each region's thread looking
// at the flag once a piece of its set-up and once a tile. The bands are
// made taller until the whole draw takes half a second.
Mesh blended_bands(int bands, int band_height, int width, int height) {
  Mesh mesh;
  std::uint32_t seed = 13;
  mesh.begin(Primitive::quads);
  for (int band = 0; band < bands; ++band) {
    const glm::vec4 color(uniform(seed), uniform(seed), uniform(seed), 0.25f);
    const float bottom = uniform(seed) * float(height - band_height);
    for (const glm::vec2 corner : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)}) {
      mesh.positions.push_back({corner.x * float(width), bottom + corner.y * float(band_height), 0});
      mesh.colors.push_back(color);
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
    }
  }
  mesh.ranges.back().count = std::uint32_t(mesh.indices.size());
  return mesh;
}

TEST(DrawCancel, ARegionDrawStopsBetweenTilesToo) {
  constexpr int width = 512, height = 512, bands = 8192;
  const DrawState state = blending_state(width, height);
  int band_height = 8;
  double whole_seconds = 0;
  for (;;) {
    whole_seconds = draw_seconds(state, blended_bands(bands, band_height, width, height), width, height);
    if (whole_seconds >= 0.5 || band_height >= height) break;
    band_height = std::min(height, band_height * 2);
  }
  const Mesh mesh = blended_bands(bands, band_height, width, height);
  const Framebuffer probe = cleared(width, height);
  const MeshView view{mesh.positions, mesh.normals, mesh.texcoords, mesh.colors, mesh.indices, {}, {}};
  ASSERT_EQ(detail::region_count(detail::plan_draw(probe, state, view, mesh.ranges), 2), 2u);
  expect_stops_between_tiles(state, mesh, width, height, whole_seconds);
}

}  // namespace
}  // namespace glint::render
