#pragma once
// Part of stage 2: primitive assembly, the triangles of GL's polygonal
// primitive types in the order and with the provoking vertices Mesa uses.

#include <algorithm>
#include <cstdint>

#include <glint/geometry/mesh.h>

namespace glint::render::detail {

using geometry::Primitive;

// Triangles of one range in GL's decomposition, each with its provoking
// vertex, and the polygon it belongs to (for centroid flat shading; a count
// of 0 means the triangle is its own polygon). The
// orders follow Mesa's draw module with the last-vertex convention, so that
// smooth shading of quads interpolates across the same diagonal.
struct AssembledTriangle {
  std::uint32_t a, b, c;  // positions in the range
  std::uint32_t provoking;
  std::uint32_t polygon_first, polygon_count;
  std::uint8_t boundary = 7;  // bits: edges a-b, b-c, c-a that are the polygon's own edges
};

// How far the assembly loop of a polygonal type advances per step (see
// assemble_triangles): a range can be split at any multiple of it.
inline std::uint32_t assembly_step(Primitive type) {
  switch (type) {
    case Primitive::triangles: return 3;
    case Primitive::quads: return 4;
    case Primitive::quad_strip: return 2;
    default: return 1;
  }
}

// Emits the triangles of loop positions i in [begin, end) (begin a multiple
// of assembly_step) of a range of n vertices; [0, n) is the whole range.
template <class Emit>
void assemble_triangles(Primitive type, std::uint32_t n, std::uint32_t begin, std::uint32_t end, Emit&& emit) {
  end = std::min(end, n);
  switch (type) {
    case Primitive::triangles:
      for (std::uint32_t i = begin; i < end && i + 2 < n; i += 3) emit({i, i + 1, i + 2, i + 2, 0, 0});
      break;
    case Primitive::triangle_strip:
      for (std::uint32_t i = begin; i < end && i + 2 < n; ++i) {
        if (i % 2 == 0)
          emit({i, i + 1, i + 2, i + 2, 0, 0});
        else
          emit({i + 1, i, i + 2, i + 2, 0, 0});
      }
      break;
    case Primitive::triangle_fan:
      for (std::uint32_t i = begin; i < end && i + 2 < n; ++i) emit({0, i + 1, i + 2, i + 2, 0, 0});
      break;
    case Primitive::quads:
      for (std::uint32_t i = begin; i < end && i + 3 < n; i += 4) {
        // Mesa (llvmpipe, through GLX and OSMesa alike) splits a quad along
        // its 0-2 diagonal; the provoking vertex stays the fourth (GL's rule).
        emit({i, i + 1, i + 2, i + 3, i, 4, 0b011});
        emit({i, i + 2, i + 3, i + 3, i, 4, 0b110});
      }
      break;
    case Primitive::quad_strip:
      for (std::uint32_t i = begin; i < end && i + 3 < n; i += 2) {
        // Each quad's four edges, as Mesa's render_quad_strip draws an
        // unfilled quad strip (every edge flag set): i+2 -> i, i -> i+1,
        // i+1 -> i+3, i+3 -> i+2.
        emit({i + 2, i, i + 3, i + 3, i, 4, 0b101});
        emit({i, i + 1, i + 3, i + 3, i, 4, 0b011});
      }
      break;
    case Primitive::polygon:
      for (std::uint32_t i = begin; i < end && i + 2 < n; ++i) {
        const std::uint8_t closing = i + 3 == n ? 0b010 : 0;  // edge n-1 -> 0
        const std::uint8_t opening = i == 0 ? 0b100 : 0;      // edge 0 -> 1
        emit({i + 1, i + 2, 0, 0, 0, n, std::uint8_t(0b001 | closing | opening)});
      }
      break;
    default: break;
  }
}

// How many triangles one step of the assembly loop of a polygonal type emits.
inline std::uint32_t triangles_per_step(Primitive type) {
  return type == Primitive::quads || type == Primitive::quad_strip ? 2 : 1;
}

// How many triangles assemble_triangles emits for a whole range of n vertices.
inline std::uint32_t triangle_count(Primitive type, std::uint32_t n) {
  switch (type) {
    case Primitive::triangles: return n / 3;
    case Primitive::triangle_strip:
    case Primitive::triangle_fan:
    case Primitive::polygon: return n < 3 ? 0 : n - 2;
    case Primitive::quads: return n / 4 * 2;
    case Primitive::quad_strip: return n < 4 ? 0 : (n - 2) / 2 * 2;
    default: return 0;
  }
}

// A run of one range's assembly loop positions [begin, end) (see
// assemble_triangles); chunks of consecutive pieces are set up in parallel.
struct Piece {
  std::uint32_t range, begin, end;
};

}  // namespace glint::render::detail
