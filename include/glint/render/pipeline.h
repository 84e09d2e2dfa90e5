#pragma once
// The OpenGL 1.x fixed-function pipeline in software: vertex transform and
// lighting, primitive assembly with GL's provoking vertices, clipping in
// homogeneous clip space against the six frustum planes, viewport mapping,
// and rasterization with GL's rules (pixel centres at half-integers, a
// bottom-left fill rule (Mesa's) on 1/256-pixel fixed-point vertices, perspective-correct
// attributes, GL_LESS depth test, diamond-exit lines).

#include <array>
#include <atomic>
#include <cstdint>
#include <span>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>
#include <glint/render/framebuffer.h>
#include <glint/render/state.h>

namespace glint::render {

// Draws every primitive range of `mesh` as the equivalent glBegin/glEnd calls
// would, into `framebuffer`. The state's viewport is in output pixels; on a
// supersampled framebuffer it, the line width and the point size are scaled
// by the samples per side. Work is split over `threads` (0 = all cores) by
// rows; the image is identical for any thread count.
void draw(Framebuffer& framebuffer, const DrawState& state, const geometry::Mesh& mesh, unsigned threads = 0);

// The same, drawing only `ranges` (runs over the mesh's index list) instead
// of the mesh's own ranges: for meshes whose parts have different materials.
void draw(Framebuffer& framebuffer, const DrawState& state, const geometry::Mesh& mesh, unsigned threads,
          std::span<const geometry::PrimitiveRange> ranges);

// Vertex data drawn in place (an OpenGL program's client arrays), without
// copying it into a Mesh. Attribute spans are empty (the state's current
// normal, colour or texture coordinates) or as long as `positions`;
// every index is below positions.size().
struct MeshView {
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;
  std::span<const glm::vec2> texcoords;  // the first unit's s and t (r 0, q 1)
  std::span<const glm::vec4> colors;
  std::span<const std::uint32_t> indices;
  std::span<const float> fog_coords;  // glFogCoord per vertex, for fog from GL_FOG_COORDINATE
  // Each unit's (s, t, r, q) where a draw has them (multitexture, or r and
  // q); a unit's span, where not empty, takes the place of `texcoords`.
  std::array<std::span<const glm::vec4>, max_texture_units> unit_texcoords{};
  // glEdgeFlag per vertex (0: false), where a draw has any false: drawn as
  // lines or points (glPolygonMode), a polygonal primitive leaves out each
  // edge, and each vertex, whose edge starts at a vertex flagged false
  // (strips and fans too, as Mesa's draw module). Empty: every edge is drawn.
  std::span<const std::uint8_t> edge_flags{};
  // Materials per vertex, as glMaterial between glBegin and glEnd gives
  // them: where material_of is not empty (as long as the positions), vertex
  // i is lit with materials[material_of[i]] in place of the state's front
  // and back materials (GL_COLOR_MATERIAL still tracks the colour over
  // them). The colours lit at the vertices take them, as flat and Gouraud
  // shading use; Phong shading's lighting per pixel uses the state's.
  std::span<const FaceMaterials> materials{};
  std::span<const std::uint32_t> material_of{};
};

// The same as the Mesh overloads, for vertex data viewed in place.
void draw(Framebuffer& framebuffer, const DrawState& state, const MeshView& mesh, unsigned threads,
          std::span<const geometry::PrimitiveRange> ranges);

// A draw that another thread can stop (a server's request superseded while
// one big mesh is drawn): `cancel` is looked at before each batch, a chunk
// of 4,096 vertices transformed, of about 16,384 primitives set up, or a
// tile of 128 x 128 framebuffer pixels rasterized, never per primitive.
// Once it is set the batches not yet begun are left out and the draw
// returns the error "cancelled"; the framebuffer then holds whole tiles of
// the picture beside tiles as they were (nothing at all when it stopped
// before rasterizing), so the caller discards it. Never set, the picture
// is draw()'s, byte for byte.
Status draw(Framebuffer& framebuffer, const DrawState& state, const geometry::Mesh& mesh, unsigned threads,
            std::span<const geometry::PrimitiveRange> ranges, const std::atomic<bool>& cancel);
Status draw(Framebuffer& framebuffer, const DrawState& state, const MeshView& mesh, unsigned threads,
            std::span<const geometry::PrimitiveRange> ranges, const std::atomic<bool>& cancel);

// Phong shading's normal at a pixel: the weighted sum of the vertices'
// normals, renormalised (a zero sum stays zero).
glm::vec3 interpolate_normal(const glm::vec3* normals, const float* weights, int count);

// The eye-space normal matrix: the inverse transpose of the modelview's upper 3x3.
glm::mat3 normal_matrix(const glm::mat4& modelview);

}  // namespace glint::render
