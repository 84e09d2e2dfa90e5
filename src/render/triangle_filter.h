#pragma once
// A SIMD pre-pass over a draw's GL_TRIANGLES: most triangles of a fine mesh
// cover no pixel centre, and deciding that a vector of them at a time is
// much cheaper than assembling and setting up each one. The decision is
// exact integer arithmetic on the vertices' fixed-point positions, so it is
// the same on every instruction set, and a triangle it keeps goes through
// the ordinary path, which decides everything again, unless the filter has
// shaded it already (small Gouraud triangles, with add_triangle's arithmetic).

#include <cstdint>

namespace glint::render::detail {

// The vertex records the filter reads, as 32-bit words: vertex v's window x
// and y in 1/256 pixels are words[v * 16 + x] and words[v * 16 + y], its
// clip outcode words[v * 16 + outcode]; x and y are read only where the
// outcode is 0. With `shade`, also its window position (x, y, z, 1 / w:
// 4 floats from word `pos`) and its colour (4 floats from word `color`).
struct FilterVertices {
  const std::int32_t* words = nullptr;
  int x = 0, y = 0, outcode = 0;
  bool shade = false;
  int pos = 0, color = 0;
};

// What the filter found for a block of up to 64 triangles. may_draw: bit t
// is clear only if filling triangle t in a width x height framebuffer draws
// nothing whatever way it faces: it is wholly outside one clip plane, or
// inside them all with a box that holds no pixel centre (in row_mask's
// rows), a zero fixed-point area, or a box of at most 4 x 4 pixel centres
// none of which the rasterizer's edge functions (fill rule included) put
// inside.
//
// With FilterVertices::shade, shaded (a subset of may_draw) marks the small
// Gouraud triangles that add_triangle would shade at set-up (a box of at most
// 4 x 4 pixel centres, 1 to 8 of them covered, a non-zero float area as
// primitive assembly computes it), shaded here with its arithmetic. Triangle
// t's results are at s = slot[t]: the centre (x0[s] + i, y0[s] + j) is
// covered when bit 4 j + i of coverage[s] is set, its depth depth[4 j + i][s]
// and packed colour color[4 j + i][s]. Meant for draws without face culling
// whose one colour per vertex serves both faces.
//
// Also with shade, set_up (a subset of may_draw, none of them shaded) marks
// the other triangles inside the clip volume whose extent is under 16 pixels
// each way, with a non-zero fixed-point and float area: their set-up
// (add_triangle's general path for a Gouraud colour, its arithmetic) is done
// here, 8 or 16 at a time. Those of them that add_triangle would shade into
// fragments (boxes of up to 16 pixel centres) are rasterized instead, which
// gives the same pixels.
// Triangle t's results are at s = set_up_slot[t]: its corners in
// add_triangle's counter-clockwise order, corner_x[k][s] and corner_y[k][s]
// (fixed point); its box box_x0[s] to box_x1[s], box_y0[s] to box_y1[s];
// its planes planes[3 p][s], planes[3 p + 1][s], planes[3 p + 2][s]
// (f0, fx, fy) for p = 0 (window z), 1 (q) and 2 to 5 (the colour's
// channels times q); bit t of counter_clockwise is set when its float area
// (as primitive assembly computes it) is positive.
struct FilterBlock {
  std::uint64_t may_draw = 0, shaded = 0, set_up = 0, counter_clockwise = 0;
  std::uint8_t slot[64];
  std::uint16_t coverage[64];
  std::int32_t x0[64], y0[64];
  float depth[16][64];
  std::uint32_t color[16][64];
  std::uint8_t set_up_slot[64];
  std::int32_t corner_x[3][64], corner_y[3][64];
  std::int32_t box_x0[64], box_y0[64], box_x1[64], box_y1[64];
  float planes[18][64];
};

// Filters `count` (at most 64) triangles, corners indices[3 t],
// indices[3 t + 1] and indices[3 t + 2] (each below 2^27).
// Only triangles whose box meets one of the rows of tiles of tile_size
// pixels that row_mask has (bit r: row r; rows from 31 on are bit 31) may
// draw: a region's (stages.h, RegionSplit); ~0u for all.
inline constexpr int tile_shift = 7;  // log2 of stages.h's tile_size
void filter_triangles(const std::uint32_t* indices, int count, const FilterVertices& vertices, int width, int height,
                      std::uint32_t row_mask, FilterBlock& block);

}  // namespace glint::render::detail
