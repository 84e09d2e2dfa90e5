// The rasterizer's fast paths give the pictures of the plain ones: set-up in
// parallel chunks equals the same primitives drawn call by call, per-pixel
// Phong shading by the SIMD kernel equals GL's lighting equation evaluated
// at each pixel's normal, and every instruction set gives the same bytes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/ext/matrix_projection.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <hwy/targets.h>

#include <glint/render/framebuffer.h>
#include <glint/render/lighting.h>
#include <glint/render/pipeline.h>

namespace glint::render {
namespace {

using geometry::Mesh;
using geometry::Primitive;

constexpr int side = 96;

DrawState window_space_state() {
  DrawState state;
  state.projection = glm::ortho(0.0f, float(side), 0.0f, float(side), -1.0f, 1.0f);
  state.viewport = {0, 0, side, side};
  state.depth_test = false;  // the last primitive drawn wins: order shows
  return state;
}

std::uint32_t next(std::uint32_t& seed) { return seed = seed * 1664525u + 1013904223u; }
float uniform(std::uint32_t& seed) { return float(next(seed) >> 8) / float(1u << 24); }

// Ranges of every polygonal type, and lines, of `count` vertices each on a
// random walk (small, overlapping triangles) with random colours; 20,000
// vertices each make chunk boundaries (every 16,384 triangles) fall inside ranges.
Mesh walk_ranges(int count) {
  Mesh mesh;
  std::uint32_t seed = 99;
  glm::vec3 p(side / 2.0f, side / 2.0f, 0);
  auto vertex = [&] {
    p += glm::vec3(uniform(seed) * 8 - 4, uniform(seed) * 8 - 4, 0);
    p = glm::clamp(p, glm::vec3(0), glm::vec3(side, side, 0));
    mesh.positions.push_back(p);
    mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), 1});
    mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
    mesh.ranges.back().count += 1;
  };
  const Primitive types[] = {Primitive::triangles,  Primitive::triangle_strip, Primitive::quads,
                             Primitive::quad_strip, Primitive::triangle_fan,   Primitive::lines};
  for (const Primitive type : types) {
    mesh.begin(type);
    for (int k = 0; k < count; ++k) vertex();
  }
  return mesh;
}

// The same primitives as a sequence of draw calls, each range cut into
// pieces of 15,000 vertices, so that the chunks fall elsewhere.
void draw_piecewise(Framebuffer& fb, const DrawState& state, const Mesh& mesh) {
  for (const geometry::PrimitiveRange& range : mesh.ranges) {
    // Split points that keep each type's decomposition: multiples of 6
    // vertices, with the overlap strips need (and every fan keeps its centre).
    const std::uint32_t piece = 6 * 2500;
    if (range.type == Primitive::triangle_fan || range.type == Primitive::polygon) {
      draw(fb, state, mesh, 1, std::vector<geometry::PrimitiveRange>{range});
      continue;
    }
    const std::uint32_t overlap =
        range.type == Primitive::triangle_strip || range.type == Primitive::quad_strip ? 2 : 0;
    for (std::uint32_t start = 0; start + overlap < range.count; start += piece) {
      geometry::PrimitiveRange sub = range;
      sub.first = range.first + start;
      sub.count = std::min(range.count - start, piece + overlap);
      draw(fb, state, mesh, 1, std::vector<geometry::PrimitiveRange>{sub});
    }
  }
}

TEST(ChunkedSetup, EqualsThePrimitivesDrawnCallByCall) {
  const Mesh mesh = walk_ranges(20000);
  const DrawState state = window_space_state();
  auto reference = Framebuffer::create(side, side);
  ASSERT_TRUE(reference);
  reference->clear({0, 0, 0, 1});
  draw_piecewise(*reference, state, mesh);
  const Image8 expected = reference->resolve(4);
  for (const unsigned threads : {1u, 2u, 7u}) {
    auto fb = Framebuffer::create(side, side);
    ASSERT_TRUE(fb);
    fb->clear({0, 0, 0, 1});
    draw(*fb, state, mesh, threads);
    EXPECT_EQ(fb->resolve(4).samples, expected.samples) << threads << " threads";
  }
}

// On several threads the last chunks of a draw are smaller (down to 2,048
// triangles), so their boundaries fall at other places for each thread
// count. Added up with GL_ONE, GL_ONE in colours of about one unit, each
// pixel counts the fragments that reach it whatever their order: a triangle
// set up twice at a boundary, or lost there, changes the count.
TEST(ChunkedSetup, EveryPrimitiveDrawnOnceWhateverTheThreads) {
  Mesh mesh = walk_ranges(20000);
  for (glm::vec4& color : mesh.colors) color = glm::vec4(glm::vec3(color) * (1.5f / 255), 1);
  DrawState state = window_space_state();
  state.blend.enabled = true;
  state.blend.source = BlendFactor::one;
  state.blend.destination = BlendFactor::one;
  auto reference = Framebuffer::create(side, side);
  ASSERT_TRUE(reference);
  reference->clear({0, 0, 0, 1});
  draw_piecewise(*reference, state, mesh);
  const Image8 expected = reference->resolve(4);
  // Nearly every sum stays below saturation, so that a fragment more or less shows.
  std::size_t saturated = 0, counted = 0;
  for (std::size_t i = 0; i < expected.samples.size(); i += 4) {
    saturated += expected.samples[i] == 255;
    counted += expected.samples[i] > 20 && expected.samples[i] < 255;
  }
  EXPECT_LT(saturated, std::size_t(side * side / 20));
  EXPECT_GT(counted, std::size_t(side * side / 2));
  for (const unsigned threads : {1u, 2u, 3u, 7u}) {
    auto fb = Framebuffer::create(side, side);
    ASSERT_TRUE(fb);
    fb->clear({0, 0, 0, 1});
    draw(*fb, state, mesh, threads);
    EXPECT_EQ(fb->resolve(4).samples, expected.samples) << threads << " threads";
  }
}

// Random small triangles (boxes of 1 to about 5 pixels a side, most of
// them covering a handful of pixel centres or none) at random depths with
// random vertex colours, some of them back-facing.
Mesh small_triangles(int count) {
  Mesh mesh;
  std::uint32_t seed = 7;
  mesh.begin(Primitive::triangles);
  for (int i = 0; i < count; ++i) {
    const glm::vec3 centre(uniform(seed) * side, uniform(seed) * side, uniform(seed) * 1.8f - 0.9f);
    const float extent = 0.5f + uniform(seed) * 4.5f;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 offset((uniform(seed) - 0.5f) * extent, (uniform(seed) - 0.5f) * extent,
                             (uniform(seed) - 0.5f) * 0.2f);
      mesh.positions.push_back(centre + offset);
      mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), uniform(seed)});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
      mesh.ranges.back().count += 1;
    }
  }
  return mesh;
}

// Small flat and Gouraud triangles are shaded at set-up (their pixels kept
// as fragments until the tile's depth test); blending with GL_ONE, GL_ZERO
// sends the same triangles through the general per-pixel path, which must
// give the same colour and depth bytes, and so must every thread count.
TEST(SmallTriangles, ShadedAtSetUpEqualTheGeneralPath) {
  const Mesh mesh = small_triangles(40000);
  for (const Shading shading : {Shading::gouraud, Shading::flat}) {
    DrawState state = window_space_state();
    state.shading = shading;
    state.depth_test = true;
    DrawState general = state;
    general.blend.enabled = true;
    general.blend.source = BlendFactor::one;
    general.blend.destination = BlendFactor::zero;
    auto reference = Framebuffer::create(side, side);
    ASSERT_TRUE(reference);
    reference->clear({0.1f, 0.2f, 0.3f, 1});
    draw(*reference, general, mesh, 1);
    std::vector<float> reference_depth;
    for (int y = 0; y < side; ++y)
      reference_depth.insert(reference_depth.end(), reference->depth_row(y), reference->depth_row(y) + side);
    const Image8 expected = reference->resolve(4);
    int background = 0;
    for (std::size_t i = 0; i < expected.samples.size(); i += 4) background += expected.samples[i] == 26;
    EXPECT_LT(background, side * side / 10) << "the triangles should cover most of the view";
    for (const unsigned threads : {1u, 2u, 7u}) {
      auto fb = Framebuffer::create(side, side);
      ASSERT_TRUE(fb);
      fb->clear({0.1f, 0.2f, 0.3f, 1});
      draw(*fb, state, mesh, threads);
      EXPECT_EQ(fb->resolve(4).samples, expected.samples) << threads << " threads";
      for (int y = 0; y < side; ++y)
        EXPECT_EQ(0,
                  std::memcmp(fb->depth_row(y), reference_depth.data() + std::size_t(y) * side, side * sizeof(float)))
            << "depth row " << y << ", " << threads << " threads";
    }
  }
}

// Triangles of every size from under a pixel to about 24 pixels a side, so
// that edges of up to 16 pixels (the block kernel's) and longer ones (the
// edge walks') both occur, over a view of three tiles by two with margins
// beyond its edges, given in window coordinates and unprojected through
// `projection` (a perspective one makes q vary over each triangle).
Mesh triangles_of_every_size(int count, int width, int height, const glm::mat4& projection) {
  Mesh mesh;
  std::uint32_t seed = 11;
  mesh.begin(Primitive::triangles);
  const glm::vec4 viewport(0, 0, width, height);
  for (int i = 0; i < count; ++i) {
    const glm::vec3 centre(uniform(seed) * float(width + 20) - 10, uniform(seed) * float(height + 20) - 10,
                           0.2f + uniform(seed) * 0.75f);
    const float extent = i % 4 == 0 ? 16 + uniform(seed) * 8 : 0.5f + uniform(seed) * 16;
    for (int k = 0; k < 3; ++k) {
      glm::vec3 window = centre + glm::vec3((uniform(seed) - 0.5f) * extent, (uniform(seed) - 0.5f) * extent,
                                            (uniform(seed) - 0.5f) * 0.05f);
      // A third on the half-pixel grid, so that edges run through pixel centres (the fill rule decides those).
      if (i % 3 == 1) window = glm::vec3(glm::round(glm::vec2(window) * 2.0f) / 2.0f, window.z);
      mesh.positions.push_back(glm::unProject(window, glm::mat4(1.0f), projection, viewport));
      mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), uniform(seed)});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
      mesh.ranges.back().count += 1;
    }
  }
  return mesh;
}

// Triangles of `count` whose boxes are at most 4 pixels wide and 1 to 17
// tall (the block kernel draws those four rows a vector on 16 lanes), over
// the view and across its tiles' edges, a third on the half-pixel grid.
Mesh narrow_triangles(int count, int width, int height, const glm::mat4& projection) {
  Mesh mesh;
  std::uint32_t seed = 23;
  mesh.begin(Primitive::triangles);
  const glm::vec4 viewport(0, 0, width, height);
  for (int i = 0; i < count; ++i) {
    const glm::vec3 centre(uniform(seed) * float(width + 20) - 10, uniform(seed) * float(height + 20) - 10,
                           0.2f + uniform(seed) * 0.75f);
    const float extent_x = 0.3f + uniform(seed) * 3.3f, extent_y = 0.5f + uniform(seed) * 16.5f;
    // One corner at the bottom, one at the top and one at a side, so that
    // the triangle fills about half its box.
    const glm::vec2 corners[3] = {
        {uniform(seed) - 0.5f, -0.5f}, {uniform(seed) - 0.5f, 0.5f}, {i % 2 == 0 ? -0.5f : 0.5f, uniform(seed) - 0.5f}};
    for (const glm::vec2& corner : corners) {
      glm::vec3 window = centre + glm::vec3(corner.x * extent_x, corner.y * extent_y, (uniform(seed) - 0.5f) * 0.05f);
      if (i % 3 == 1) window = glm::vec3(glm::round(glm::vec2(window) * 2.0f) / 2.0f, window.z);
      mesh.positions.push_back(glm::unProject(window, glm::mat4(1.0f), projection, viewport));
      mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), uniform(seed)});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
      mesh.ranges.back().count += 1;
    }
  }
  return mesh;
}

// Flat and Gouraud triangles with short edges are drawn whole by the block
// kernel (coverage per lane, span_kernels.h); blending with GL_ONE, GL_ZERO
// sends them through the general per-pixel path, which must give the same
// colour and depth bytes: orthographic and perspective, with the depth
// write or colour channels masked, within a scissor box, on every thread
// count and every instruction set.
void expect_block_kernel_equals_general_path(Mesh (*triangles)(int, int, int, const glm::mat4&), int count) {
  constexpr int width = 300, height = 200;  // tiles of 128 pixels: three by two
  const glm::mat4 projections[] = {glm::ortho(0.0f, float(width), 0.0f, float(height), -1.0f, 1.0f),
                                   glm::perspective(0.9f, float(width) / float(height), 1.0f, 6.0f)};
  for (const glm::mat4& projection : projections) {
    const Mesh mesh = triangles(count, width, height, projection);
    for (int variant = 0; variant < 6; ++variant) {
      DrawState state;
      state.projection = projection;
      state.viewport = {0, 0, width, height};
      state.depth_test = true;
      state.shading = variant % 2 == 0 ? Shading::gouraud : Shading::flat;
      if (variant / 2 == 1) {
        state.depth_write = false;
        state.color_write_mask = 0xff00ff00u;
      } else if (variant / 2 == 2) {
        state.scissor_test = true;
        state.scissor = {37, 21, 201, 150};
      }
      DrawState general = state;
      general.blend.enabled = true;
      general.blend.source = BlendFactor::one;
      general.blend.destination = BlendFactor::zero;
      auto render = [&](const DrawState& s, unsigned threads) {
        auto fb = Framebuffer::create(width, height);
        EXPECT_TRUE(fb);
        fb->clear({0.1f, 0.2f, 0.3f, 1});
        draw(*fb, s, mesh, threads);
        std::vector<std::uint8_t> bytes = fb->resolve(4).samples;
        for (int y = 0; y < height; ++y) {
          const auto* depth = reinterpret_cast<const std::uint8_t*>(fb->depth_row(y));
          bytes.insert(bytes.end(), depth, depth + width * sizeof(float));
        }
        return bytes;
      };
      const std::vector<std::uint8_t> expected = render(general, 1);
      if (variant == 0) {
        int background = 0;
        for (std::size_t i = 0; i < std::size_t(width) * height * 4; i += 4) background += expected[i] == 26;
        EXPECT_LT(background, width * height / 2) << "the triangles should cover most of the view";
      }
      const std::string where = "variant " + std::to_string(variant) + (projection[3][3] == 0 ? ", perspective" : "");
      for (const unsigned threads : {1u, 2u}) EXPECT_TRUE(render(state, threads) == expected) << where;
      for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        EXPECT_TRUE(render(state, 1) == expected) << where << ", " << hwy::TargetName(target);
      }
      hwy::SetSupportedTargetsForTest(0);
    }
  }
}

TEST(SmallTriangles, DrawnWholeEqualTheGeneralPath) {
  expect_block_kernel_equals_general_path(triangles_of_every_size, 6000);
}

// Boxes at most 4 wide, which AVX-512 draws four rows a vector: every row of
// the vector must land on its own row of the framebuffer and depth buffer.
TEST(SmallTriangles, NarrowBoxesEqualTheGeneralPath) {
  expect_block_kernel_equals_general_path(narrow_triangles, 12000);
}

// A framebuffer's colour, then its depth (which shows a vertex moved by 1/256 pixel more often).
std::vector<std::uint8_t> color_and_depth_bytes(Framebuffer& fb) {
  std::vector<std::uint8_t> bytes = fb.resolve(4).samples;
  for (int y = 0; y < side; ++y) {
    const auto* depth = reinterpret_cast<const std::uint8_t*>(fb.depth_row(y));
    bytes.insert(bytes.end(), depth, depth + side * sizeof(float));
  }
  return bytes;
}

// Small lit triangles around the view's edges and across the near plane
// (z = -1 in eye space) of clipped_view_state's perspective view, with
// random normals and colours, then one point behind the viewer (it draws
// nothing, but a draw holding it keeps every vertex's full shading).
Mesh triangles_and_a_point() {
  Mesh mesh;
  std::uint32_t seed = 11;
  mesh.begin(Primitive::triangles);
  for (int i = 0; i < 3000; ++i) {
    const glm::vec3 centre(uniform(seed) * 3 - 1.5f, uniform(seed) * 3 - 1.5f, -0.5f - uniform(seed) * 3);
    for (int k = 0; k < 3; ++k) {
      mesh.positions.push_back(centre + glm::vec3(uniform(seed) - 0.5f, uniform(seed) - 0.5f, uniform(seed) - 0.5f));
      mesh.normals.push_back(glm::normalize(glm::vec3(uniform(seed) - 0.5f, uniform(seed) - 0.5f, 1)));
      mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), 1});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
      mesh.ranges.back().count += 1;
    }
  }
  mesh.positions.push_back({0, 0, 5});
  mesh.normals.push_back({0, 0, 1});
  mesh.colors.push_back({1, 1, 1, 1});
  mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
  return mesh;
}

DrawState clipped_view_state() {
  DrawState state;
  state.projection = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 3.0f);
  state.viewport = {0, 0, side, side};
  state.lighting.enabled = true;
  state.color_material = true;
  Light light;
  light.position = {0.3f, 0.5f, 1, 0};
  state.lighting.lights = {light};
  return state;
}

// Colour and depth bytes of `ranges` of `mesh` drawn in one call.
std::vector<std::uint8_t> color_and_depth(const DrawState& state, const Mesh& mesh,
                                          const std::vector<geometry::PrimitiveRange>& ranges, unsigned threads) {
  auto fb = Framebuffer::create(side, side);
  EXPECT_TRUE(fb);
  fb->clear({0, 0, 0, 1});
  draw(*fb, state, mesh, threads, ranges);
  return color_and_depth_bytes(*fb);
}

// Filled Gouraud triangles keep only window-space records per vertex and
// shade the corners of clipped triangles again; a draw that also holds a
// point (which keeps every vertex's shading) must give the same bytes.
TEST(SmallTriangles, ClippedCornersShadedAgainEqualTheKeptShading) {
  const Mesh mesh = triangles_and_a_point();
  const geometry::PrimitiveRange triangles = mesh.ranges[0];
  const geometry::PrimitiveRange point{Primitive::points, triangles.count, 1, 0};
  DrawState state = clipped_view_state();
  auto render = [&](std::vector<geometry::PrimitiveRange> ranges, unsigned threads) {
    return color_and_depth(state, mesh, ranges, threads);
  };
  const auto expected = render({triangles, point}, 1);
  int lit = 0;
  for (std::size_t i = 0; i < std::size_t(side) * side * 4; i += 4)
    lit += expected[i] + expected[i + 1] + expected[i + 2] > 0;
  EXPECT_GT(lit, side * side / 2) << "the triangles should cover most of the view";
  EXPECT_EQ(render({triangles}, 1), expected);
  EXPECT_EQ(render({triangles}, 2), expected);
  // Without the point the vertex stage is the SIMD kernel's (vertex_kernels.h):
  // every instruction set gives the scalar stage's bytes, also where window
  // coordinates are negative (a viewport reaching past the lower left).
  state.viewport = {-side / 3, -side / 4, side, side};
  const auto shifted = render({triangles, point}, 1);
  int tested = 0;
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    state.viewport = {0, 0, side, side};
    EXPECT_EQ(render({triangles}, 1), expected) << hwy::TargetName(target);
    state.viewport = {-side / 3, -side / 4, side, side};
    EXPECT_EQ(render({triangles}, 1), shifted) << hwy::TargetName(target) << ", shifted viewport";
    ++tested;
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(tested, 2);
}

// The SIMD vertex stage lights with the specular term too (powf lane by
// lane): under two directional lights with a shiny material, every
// instruction set gives the scalar stage's bytes (the draw holding the point).
TEST(VertexKernels, SpecularTermEqualsTheScalarStage) {
  const Mesh mesh = triangles_and_a_point();
  const geometry::PrimitiveRange triangles = mesh.ranges[0];
  const geometry::PrimitiveRange point{Primitive::points, triangles.count, 1, 0};
  DrawState state = clipped_view_state();
  Light second;
  // Low in the view's plane: many normals face away from it but towards its halfway vector.
  second.position = {-1, 0.1f, 0.25f, 0};
  second.diffuse = {0.3f, 0.4f, 0.8f, 1};
  second.specular = {0.9f, 0.6f, 0.3f, 1};
  state.lighting.lights.push_back(second);
  state.front_material.specular = {0.7f, 0.5f, 0.6f, 1};
  state.front_material.shininess = 3;
  const auto expected = color_and_depth(state, mesh, {triangles, point}, 1);
  // The highlight must show: some pixels far brighter than the lights' diffuse part alone gives.
  int white = 0;
  for (std::size_t i = 0; i < std::size_t(side) * side * 4; i += 4)
    white += expected[i] > 240 && expected[i + 1] > 200 && expected[i + 2] > 200;
  EXPECT_GT(white, 20) << "the specular highlight should show";
  int tested = 0;
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_EQ(color_and_depth(state, mesh, {triangles}, 1), expected) << hwy::TargetName(target);
    EXPECT_EQ(color_and_depth(state, mesh, {triangles}, 2), expected) << hwy::TargetName(target) << ", 2 threads";
    ++tested;
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(tested, 2);
}

// Colour and depth bytes of `ranges` of `mesh` drawn in one call, or
// (`unfiltered`) in calls of fewer triangles than the SIMD triangle filter
// takes (one per 8 pixels of the view), so that none of them is filtered.
std::vector<std::uint8_t> filter_render(const DrawState& state, const Mesh& mesh,
                                        const std::vector<geometry::PrimitiveRange>& ranges, bool unfiltered,
                                        unsigned threads = 1) {
  auto fb = Framebuffer::create(side, side);
  EXPECT_TRUE(fb);
  fb->clear({0.1f, 0.2f, 0.3f, 1});
  if (!unfiltered) {
    draw(*fb, state, mesh, threads, ranges);
  } else {
    const std::size_t per_call = side * side / 8 - 1;  // ranges of one triangle each
    for (std::size_t first = 0; first < ranges.size(); first += per_call) {
      const std::size_t end = std::min(ranges.size(), first + per_call);
      draw(*fb, state, mesh, threads,
           std::vector<geometry::PrimitiveRange>(ranges.begin() + long(first), ranges.begin() + long(end)));
    }
  }
  return color_and_depth_bytes(*fb);
}

// GL_TRIANGLES are filtered in SIMD before set-up, and the small Gouraud
// ones shaded there (triangle_filter.h); the same triangles as one-triangle
// fans (assembled in the same vertex order), drawn a few at a time so that
// they are neither filtered nor shaded by the filter, must give the same
// colour and depth bytes on every instruction set: small ones covering a
// few pixel centres or none, degenerate ones, large ones and ones across
// the view's edges.
TEST(TriangleFilter, DropsOnlyTrianglesThatDrawNothing) {
  Mesh mesh = small_triangles(30000);
  std::uint32_t seed = 5;
  for (int i = 0; i < 3000; ++i) {
    const glm::vec3 a(uniform(seed) * 1.4f * side - 0.2f * side, uniform(seed) * 1.4f * side - 0.2f * side, 0);
    const float extent = i % 3 == 0 ? 40.0f : 1.5f;
    glm::vec3 b = a + glm::vec3((uniform(seed) - 0.5f) * extent, (uniform(seed) - 0.5f) * extent, 0.5f);
    glm::vec3 c = a + glm::vec3((uniform(seed) - 0.5f) * extent, (uniform(seed) - 0.5f) * extent, -0.5f);
    if (i % 7 == 0) c = a + 2.0f * (b - a);  // collinear
    for (const glm::vec3& p : {a, b, c}) {
      mesh.positions.push_back(p);
      mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), 1});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
      mesh.ranges.back().count += 1;
    }
  }
  std::vector<geometry::PrimitiveRange> fans;
  for (std::uint32_t first = 0; first + 3 <= mesh.ranges[0].count; first += 3)
    fans.push_back({Primitive::triangle_fan, first, 3, 0});
  DrawState state = window_space_state();
  state.depth_test = true;
  const std::vector<std::uint8_t> expected = filter_render(state, mesh, fans, true);
  int tested = 0;
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_TRUE(filter_render(state, mesh, mesh.ranges, false) == expected) << hwy::TargetName(target);
    ++tested;
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(tested, 2);
}

// The corners of each triangle GL's decomposition of `range` makes, in the
// order primitive assembly hands them to set-up (Mesa's draw module's, with
// the last-vertex convention), as positions in mesh.indices.
void decompose(const geometry::PrimitiveRange& range, std::vector<std::uint32_t>& corners) {
  const std::uint32_t f = range.first, n = range.count;
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    corners.insert(corners.end(), {f + a, f + b, f + c});
  };
  switch (range.type) {
    case Primitive::triangle_strip:
      for (std::uint32_t i = 0; i + 2 < n; ++i) i % 2 == 0 ? add(i, i + 1, i + 2) : add(i + 1, i, i + 2);
      break;
    case Primitive::triangle_fan:
      for (std::uint32_t i = 0; i + 2 < n; ++i) add(0, i + 1, i + 2);
      break;
    case Primitive::quads:
      for (std::uint32_t i = 0; i + 3 < n; i += 4) {
        add(i, i + 1, i + 2);
        add(i, i + 2, i + 3);
      }
      break;
    case Primitive::quad_strip:
      for (std::uint32_t i = 0; i + 3 < n; i += 2) {
        add(i + 2, i, i + 3);
        add(i, i + 1, i + 3);
      }
      break;
    case Primitive::polygon:
      for (std::uint32_t i = 0; i + 2 < n; ++i) add(i + 1, i + 2, 0);
      break;
    default: break;
  }
}

// Strips, fans, quads, quad strips and polygons (most of what immediate
// mode sends) are assembled a block at a time and filtered as GL_TRIANGLES
// are: drawn in one call, they must give the bytes of their triangles as
// one-triangle fans in assembly's corner order, drawn unfiltered, on every
// instruction set and thread count, with the view's border clipping some.
TEST(TriangleFilter, AssembledBlocksEqualTheirTrianglesUnfiltered) {
  const Mesh walk = walk_ranges(6000);
  Mesh mesh = walk;
  mesh.ranges.clear();
  mesh.indices.clear();
  // Random depths, so that each triangle's depth plane shows which corner set-up started from.
  std::uint32_t seed = 3;
  for (glm::vec3& p : mesh.positions) p.z = uniform(seed) * 1.8f - 0.9f;
  for (const geometry::PrimitiveRange& range : walk.ranges) {
    if (range.type == Primitive::triangles || range.type == Primitive::lines) continue;
    mesh.ranges.push_back({range.type, std::uint32_t(mesh.indices.size()), range.count, 0});
    mesh.indices.insert(mesh.indices.end(), walk.indices.begin() + range.first,
                        walk.indices.begin() + range.first + range.count);
  }
  // A polygon of many small sides, and one of a single triangle.
  for (const std::uint32_t count : {200u, 3u}) {
    mesh.ranges.push_back({Primitive::polygon, std::uint32_t(mesh.indices.size()), count, 0});
    for (std::uint32_t k = 0; k < count; ++k) {
      const float angle = 6.2831853f * float(k) / float(count);
      mesh.positions.push_back({side / 2.0f + 30 * std::cos(angle), side / 2.0f + 30 * std::sin(angle), 0.3f});
      mesh.colors.push_back({float(k % 7) / 7, float(k % 5) / 5, 0.5f, 1});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
    }
  }
  std::vector<std::uint32_t> corners;
  for (const geometry::PrimitiveRange& range : mesh.ranges) decompose(range, corners);
  Mesh fans_mesh = mesh;
  fans_mesh.indices.clear();
  for (const std::uint32_t at : corners) fans_mesh.indices.push_back(mesh.indices[at]);
  std::vector<geometry::PrimitiveRange> fans;
  for (std::uint32_t first = 0; first < corners.size(); first += 3)
    fans.push_back({Primitive::triangle_fan, first, 3, 0});
  ASSERT_GT(fans.size(), std::size_t(side * side / 8));

  DrawState state = window_space_state();
  state.depth_test = true;
  // The walk reaches the view's edges: a margin of 3 pixels puts them outside it.
  state.projection = glm::ortho(3.0f, float(side) - 3, 3.0f, float(side) - 3, -1.0f, 1.0f);
  const std::vector<std::uint8_t> expected = filter_render(state, fans_mesh, fans, true);
  int tested = 0;
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    for (const unsigned threads : {1u, 2u})
      EXPECT_TRUE(filter_render(state, mesh, mesh.ranges, false, threads) == expected)
          << hwy::TargetName(target) << ", " << threads << " threads";
    ++tested;
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(tested, 2);
}

// Triangles of 1 to 20 pixels a side (so that boxes fall either side of the
// filter's set-up limits: more than 16 pixel centres, under 16 pixels each
// way) at window positions (x, y) and eye depths d: with `perspective`,
// placed in eye space so that frustum_state's view puts them at (x, y) with
// q = 1/d varying over each triangle; otherwise at window z, a third of
// them on the half-pixel grid so that edges run through pixel centres.
Mesh set_up_triangles(int count, bool perspective) {
  Mesh mesh;
  std::uint32_t seed = 11;
  mesh.begin(Primitive::triangles);
  for (int i = 0; i < count; ++i) {
    const float cx = uniform(seed) * 1.2f * side - 0.1f * side, cy = uniform(seed) * 1.2f * side - 0.1f * side;
    const float extent = 1.0f + uniform(seed) * 19.0f;
    for (int k = 0; k < 3; ++k) {
      float x = cx + (uniform(seed) - 0.5f) * extent, y = cy + (uniform(seed) - 0.5f) * extent;
      if (!perspective && i % 3 == 0) {
        x = std::round(x * 2) / 2;
        y = std::round(y * 2) / 2;
      }
      const float d = 1.5f + uniform(seed) * 2.5f;
      mesh.positions.push_back(perspective ? glm::vec3((x / side * 2 - 1) * d, (y / side * 2 - 1) * d, -d)
                                           : glm::vec3(x, y, d / 2 - 1.4f));
      mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), uniform(seed)});
      mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
      mesh.ranges.back().count += 1;
    }
  }
  return mesh;
}

// The triangle filter sets up the mid-sized Gouraud triangles 8 or 16 at a
// time (triangle_filter.h): drawn in one call, as GL_TRIANGLES and as a
// strip of the same corners, they must give the bytes of the same triangles
// as one-triangle fans drawn unfiltered (add_triangle), on every instruction
// set and thread count, in perspective and orthographic views and with
// either winding counted as front-facing.
TEST(TriangleFilter, SetUpInBlocksEqualsTheScalarSetUp) {
  for (const bool perspective : {true, false}) {
    const Mesh mesh = set_up_triangles(3000, perspective);
    std::vector<geometry::PrimitiveRange> fans;
    for (std::uint32_t first = 0; first + 3 <= mesh.ranges[0].count; first += 3)
      fans.push_back({Primitive::triangle_fan, first, 3, 0});
    Mesh strip = mesh;
    strip.ranges = {{Primitive::triangle_strip, 0, mesh.ranges[0].count, 0}};
    std::vector<std::uint32_t> corners;
    decompose(strip.ranges[0], corners);
    Mesh strip_fans = mesh;
    strip_fans.indices.clear();
    for (const std::uint32_t at : corners) strip_fans.indices.push_back(mesh.indices[at]);
    std::vector<geometry::PrimitiveRange> strip_fan_ranges;
    for (std::uint32_t first = 0; first < corners.size(); first += 3)
      strip_fan_ranges.push_back({Primitive::triangle_fan, first, 3, 0});

    DrawState state = window_space_state();
    state.depth_test = true;
    if (perspective) state.projection = glm::frustum(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 10.0f);
    for (const Winding front : {Winding::ccw, Winding::cw}) {
      state.front_face = front;
      const std::vector<std::uint8_t> expected = filter_render(state, mesh, fans, true);
      const std::vector<std::uint8_t> expected_strip = filter_render(state, strip_fans, strip_fan_ranges, true);
      int tested = 0;
      for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        for (const unsigned threads : {1u, 2u}) {
          EXPECT_TRUE(filter_render(state, mesh, mesh.ranges, false, threads) == expected)
              << hwy::TargetName(target) << ", " << threads << " threads, perspective " << perspective;
          EXPECT_TRUE(filter_render(state, strip, strip.ranges, false, threads) == expected_strip)
              << "strip, " << hwy::TargetName(target) << ", " << threads << " threads, perspective " << perspective;
        }
        ++tested;
      }
      hwy::SetSupportedTargetsForTest(0);
      EXPECT_GE(tested, 2);
    }
  }
}

// The filter's set-up triangles of a smooth-shaded draw are kept in their
// own small record (SmallSetup), whose edge functions start at the box's
// first pixel and are moved to the first pixel of each tile's part of it:
// on a view of 3 x 2 tiles, in perspective and orthographic views, with the
// depth write and colour channels masked or within a scissor box (which
// moves the first pixel too), they must give the bytes of the same triangles
// as one-triangle fans drawn unfiltered, on every instruction set and 1 and 2
// threads.
TEST(TriangleFilter, SetUpAcrossTilesEqualsTheScalarSetUp) {
  constexpr int width = 300, height = 200;
  constexpr int count = width * height / 8 + 500;  // enough for the filter in one call
  const glm::mat4 projections[] = {glm::ortho(0.0f, float(width), 0.0f, float(height), -1.0f, 1.0f),
                                   glm::frustum(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 10.0f)};
  for (const glm::mat4& projection : projections) {
    const bool perspective = projection[3][3] == 0;
    Mesh mesh;
    std::uint32_t seed = 17;
    mesh.begin(Primitive::triangles);
    for (int i = 0; i < count; ++i) {
      // Boxes of 2 to 15 pixels, so that most take the filter's set-up, many across tile borders.
      const float cx = uniform(seed) * width, cy = uniform(seed) * height;
      const float extent = 2.0f + uniform(seed) * 13.0f;
      for (int k = 0; k < 3; ++k) {
        const float x = cx + (uniform(seed) - 0.5f) * extent, y = cy + (uniform(seed) - 0.5f) * extent;
        const float d = 1.5f + uniform(seed) * 2.5f;
        mesh.positions.push_back(perspective
                                     ? glm::vec3((x / width * 2 - 1) * d, (y / height * 2 - 1) * d, -d)
                                     : glm::vec3(x, y, d / 2 - 1.4f));
        mesh.colors.push_back({uniform(seed), uniform(seed), uniform(seed), uniform(seed)});
        mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
        mesh.ranges.back().count += 1;
      }
    }
    std::vector<geometry::PrimitiveRange> fans;
    for (std::uint32_t first = 0; first + 3 <= mesh.ranges[0].count; first += 3)
      fans.push_back({Primitive::triangle_fan, first, 3, 0});
    for (int variant = 0; variant < 3; ++variant) {
      DrawState state;
      state.projection = projection;
      state.viewport = {0, 0, width, height};
      state.depth_test = true;
      if (variant == 1) {
        state.depth_write = false;
        state.color_write_mask = 0xff00ff00u;
      } else if (variant == 2) {
        state.scissor_test = true;
        state.scissor = {37, 21, 201, 150};
      }
      auto render = [&](const std::vector<geometry::PrimitiveRange>& ranges, bool unfiltered, unsigned threads) {
        auto fb = Framebuffer::create(width, height);
        EXPECT_TRUE(fb);
        fb->clear({0.1f, 0.2f, 0.3f, 1});
        // Unfiltered: calls of fewer triangles than the filter takes.
        const std::size_t per_call = unfiltered ? std::size_t(width) * height / 8 - 1 : ranges.size();
        for (std::size_t first = 0; first < ranges.size(); first += per_call) {
          const std::size_t end = std::min(ranges.size(), first + per_call);
          draw(*fb, state, mesh, threads,
               std::vector<geometry::PrimitiveRange>(ranges.begin() + long(first), ranges.begin() + long(end)));
        }
        std::vector<std::uint8_t> bytes = fb->resolve(4).samples;
        for (int y = 0; y < height; ++y) {
          const auto* depth = reinterpret_cast<const std::uint8_t*>(fb->depth_row(y));
          bytes.insert(bytes.end(), depth, depth + width * sizeof(float));
        }
        return bytes;
      };
      const std::vector<std::uint8_t> expected = render(fans, true, 1);
      int tested = 0;
      for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        for (const unsigned threads : {1u, 2u})
          EXPECT_TRUE(render(mesh.ranges, false, threads) == expected)
              << hwy::TargetName(target) << ", " << threads << " threads, variant " << variant << ", perspective "
              << perspective;
        ++tested;
      }
      hwy::SetSupportedTargetsForTest(0);
      EXPECT_GE(tested, 2);
    }
  }
}

// A quad over the view whose corner normals lean outwards (a cap), so that
// normals vary over every pixel, under three coloured directional lights.
Mesh cap_quad(bool back_facing) {
  Mesh mesh;
  mesh.begin(Primitive::quads);
  const float corners[4][2] = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  for (int k = 0; k < 4; ++k) {
    const int c = back_facing ? 3 - k : k;
    const float x = corners[c][0], y = corners[c][1];
    mesh.add_vertex({x, y, 0}, glm::normalize(glm::vec3(x / side - 0.5f, y / side - 0.5f, 0.8f)));
  }
  return mesh;
}

DrawState phong_state(bool local_viewer, SpecularModel model, bool two_sided) {
  DrawState state = window_space_state();
  state.shading = Shading::phong;
  state.lighting.enabled = true;
  state.lighting.model.local_viewer = local_viewer;
  state.lighting.model.specular = model;
  state.lighting.model.two_sided = two_sided;
  Light a, b, c;
  a.position = {0.3f, 0.4f, 1, 0};
  b.position = {-1, 0.2f, 0.5f, 0};
  b.diffuse = {0.3f, 0.4f, 0.8f, 1};
  b.ambient = {0.05f, 0.02f, 0, 1};
  c.position = {0.1f, -1, 0.4f, 0};
  c.diffuse = {0.6f, 0.3f, 0.1f, 1};
  c.specular = {0.5f, 0.5f, 0.2f, 1};
  state.lighting.lights = {a, b, c};
  state.front_material.diffuse = {0.6f, 0.5f, 0.3f, 0.8f};
  state.front_material.specular = {0.7f, 0.7f, 0.7f, 1};
  state.front_material.shininess = 40;
  state.back_material.diffuse = {0.2f, 0.6f, 0.3f, 1};
  state.back_material.specular = {0.4f, 0.4f, 0.4f, 1};
  state.back_material.shininess = 90;
  // A local viewer needs the eye off the surface: move the quad back.
  state.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -0.5f));
  return state;
}

// GL's lighting equation (render::illuminate) at each pixel centre, with the
// normal interpolated linearly (an orthographic view) and renormalised.
void expect_phong_matches_the_equation(const DrawState& state, bool back_facing) {
  const Mesh mesh = cap_quad(back_facing);
  auto fb = Framebuffer::create(side, side);
  ASSERT_TRUE(fb);
  fb->clear({0, 0, 0, 0});
  draw(*fb, state, mesh, 2);
  const bool back = back_facing && state.lighting.model.two_sided;
  const Material& material = back ? state.back_material : state.front_material;
  int worst = 0;
  for (int y = 0; y < side; y += 5) {
    for (int x = 0; x < side; x += 5) {
      const float u = (float(x) + 0.5f) / side, v = (float(y) + 0.5f) / side;
      glm::vec3 n = glm::normalize(glm::vec3(u - 0.5f, v - 0.5f, 0.8f));
      if (back) n = -n;
      // Eye space: object x and y are window coordinates, z = -0.5 from the modelview.
      const glm::vec3 eye(float(x) + 0.5f, float(y) + 0.5f, -0.5f);
      const glm::vec4 expected = illuminate(state.lighting, material, eye, n);
      const std::uint32_t got = fb->color_at(x, y);
      for (int k = 0; k < 4; ++k) {
        const int difference = std::abs(int((got >> (8 * k)) & 0xffu) - int(to_unorm8(expected[k])));
        worst = std::max(worst, difference);
      }
    }
  }
  EXPECT_LE(worst, 1);
}

TEST(PhongKernel, MatchesTheLightingEquationPerPixel) {
  expect_phong_matches_the_equation(phong_state(false, SpecularModel::halfway, false), false);
}

TEST(PhongKernel, LocalViewerReflectionModelAndTwoSidedBackFaces) {
  expect_phong_matches_the_equation(phong_state(true, SpecularModel::halfway, false), false);
  expect_phong_matches_the_equation(phong_state(false, SpecularModel::reflection, false), false);
  expect_phong_matches_the_equation(phong_state(true, SpecularModel::reflection, true), true);
  expect_phong_matches_the_equation(phong_state(false, SpecularModel::halfway, false), true);
}

// Every instruction set Highway built the span kernels for, and this CPU
// runs, draws the same bytes: Gouraud, flat and Phong spans.
TEST(SpanKernels, EveryInstructionSetGivesTheSameBytes) {
  const Mesh phong_mesh = cap_quad(false);
  const Mesh smooth_mesh = walk_ranges(3000);
  auto render_all = [&] {
    std::vector<std::uint8_t> bytes;
    for (int pass = 0; pass < 3; ++pass) {
      auto fb = Framebuffer::create(side, side);
      fb->clear({0, 0, 0, 1});
      if (pass == 0) draw(*fb, phong_state(true, SpecularModel::halfway, false), phong_mesh, 1);
      DrawState state = window_space_state();
      state.shading = pass == 2 ? Shading::flat : Shading::gouraud;
      if (pass > 0) draw(*fb, state, smooth_mesh, 1);
      const Image8 image = fb->resolve(4);
      bytes.insert(bytes.end(), image.samples.begin(), image.samples.end());
    }
    return bytes;
  };
  const std::vector<std::uint8_t> reference = render_all();
  int tested = 0;
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_TRUE(render_all() == reference) << hwy::TargetName(target);
    ++tested;
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GE(tested, 2);
}

}  // namespace
}  // namespace glint::render
