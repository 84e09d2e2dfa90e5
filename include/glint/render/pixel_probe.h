#pragma once
// What one draw call put at one pixel, for explaining a picture rather than
// drawing it: the filled triangle seen at a pixel centre (GL's
// decomposition of the primitive types, its facing and culling, the depth
// test GL_LESS), and the colour shading gave it there, from the lighting
// code the pipeline runs (lighting.h's illumination_terms, illuminate's own
// evaluation). Lines and points are not probed.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glint/geometry/mesh.h>
#include <glint/render/lighting.h>
#include <glint/render/pipeline.h>
#include <glint/render/state.h>

namespace glint::render {

struct TriangleAtPixel {
  std::size_t range = 0;                    // index into the ranges probed
  std::uint32_t triangle = 0;               // the triangle's number within its range
  std::array<std::uint32_t, 3> vertices{};  // mesh vertex indices, in the triangle's order
  std::uint32_t provoking = 0;              // mesh vertex index
  // The polygon it belongs to (flat shading at the centroid): mesh vertex
  // indices of its corners (the triangle's own three for a triangle type).
  std::vector<std::uint32_t> polygon;
  std::array<float, 3> weights{};  // perspective-correct barycentric weights at the pixel centre (sum 1)
  float depth = 0;                 // window z, in the depth range
  bool back_facing = false;
};

// The nearest filled triangle of `ranges` of `mesh`, drawn with `state` on a
// framebuffer of one sample per pixel, that covers window point (x, y) (GL
// window coordinates: y up, the pixel centre of column i at i + 1/2). A
// point on an edge belongs to either neighbour. Only triangles nearer than
// `nearer_than` count (the depth already at the pixel; 1 for none).
std::optional<TriangleAtPixel> triangle_at_pixel(const DrawState& state, const MeshView& mesh,
                                                 std::span<const geometry::PrimitiveRange> ranges, float x, float y,
                                                 float nearer_than = 1.0f);

// One corner of the triangle as the vertex stage shades it.
struct ShadedCorner {
  std::uint32_t vertex = 0;        // mesh vertex index
  glm::vec3 eye_position{0.0f};    // eye space
  glm::vec3 normal{0.0f};          // eye space, unit (not flipped for a back face)
  glm::vec4 vertex_color{0.0f};    // the vertex's colour (or the current colour)
  std::optional<IlluminationTerms> terms;  // lit: the illumination of the face's side
  glm::vec4 color{0.0f};           // what is interpolated: the lit colour, or vertex_color unlit
};

// How the triangle's colour at the pixel came about.
struct PixelShade {
  Shading shading = Shading::gouraud;
  bool lit = false;
  bool two_sided_back = false;  // the back material and -N lit a back face (two-sided lighting)
  std::array<ShadedCorner, 3> corners;
  // Phong (lit): the equation at the pixel with the interpolated position and
  // normal; flat (lit): the face's colour, at the provoking vertex or, with
  // FlatPoint::centroid, at the polygon's centre.
  std::optional<IlluminationTerms> terms;
  glm::vec4 color{0.0f};  // the fragment's colour before texturing, fog and conversion to 8 bits
};

PixelShade shade_at_pixel(const DrawState& state, const MeshView& mesh, const TriangleAtPixel& hit);

}  // namespace glint::render
