#pragma once
// glint terrain --tiles CxR -o DIR: a terrain of C x R tiles, larger than
// one machine's memory may hold, shared out over the ranks of an MPI run (or
// made in one process). Each tile (X, Y) is TerrainOptions' tile (X, Y),
// covering [X, X + 1] x [Y, Y + 1]; its neighbours share its edge samples
// exactly. Written into DIR, per tile: a 16-bit heightmap
// (height-X-Y.png, the bytes of `glint terrain --tile X,Y --heightmap`) and,
// unless asked otherwise, a mesh (mesh-X-Y.obj with mesh-X-Y.mtl) placed in
// one frame for the whole grid, so that the meshes join; then, once every
// tile is written, DIR/tiles.json, the index that describes the grid.
//
// Memory on each rank: one tile at a time (8 bytes a sample for its
// heightmap, about 500 with its mesh); nothing gathers the grid.

#include <string>

#include <glint/cluster/session.h>
#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/geometry/mesh.h>
#include <glint/terrain/terrain.h>

namespace glint::cli {

// The heights of tiles' heightmaps, which must join: 0 is -4 amplitude,
// 65535 is +4 amplitude.
inline float tile_height_low(const terrain::TerrainOptions& options) { return float(-4 * options.amplitude); }
inline float tile_height_high(const terrain::TerrainOptions& options) { return float(4 * options.amplitude); }

// Tile (tile_x, tile_y) of a grid of `rows` rows as a grid mesh (smooth
// normals, texture coordinates over the tile) in the grid's frame: x from
// tile_x to tile_x + 1, y from rows - tile_y - 1 to rows - tile_y (row 0,
// the tile's y = tile_y edge, on top, as the heightmaps lie side by side in
// an image), z = height_scale * height. Vertices on a shared edge are the
// same floats in both tiles; the normals there average the one tile's
// triangles only.
geometry::Mesh tile_mesh(const terrain::Heightfield& field, int tile_x, int tile_y, int rows, double height_scale);

struct TerrainTileJob {
  terrain::TerrainOptions options;  // the tiles' method, size, seed, ...: every tile's but its position
  int columns = 1, rows = 1;
  std::string folder;
  bool mesh = true;
  double height_scale = 0.2;
  bool resume = false;  // skip the tiles whose every file exists
  unsigned threads = 0;
  bool progress = false;  // a progress bar on the root
};

struct TileTally {
  int made = 0, skipped = 0;  // the root's
};

// The largest side of a grid, in tiles.
inline constexpr int max_tile_grid_side = 1 << 16;

// Writes the tiles and the index; every rank returns the same status.
Status write_terrain_tiles(const cluster::Session& session, const TerrainTileJob& job, TileTally& tally);

}  // namespace glint::cli
