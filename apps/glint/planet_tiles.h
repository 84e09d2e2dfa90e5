#pragma once
// glint planet --tiles N -o DIR: a planet's surface as tiles, shared out
// over the ranks of an MPI run (or made in one process). Each of the
// icosahedron's 20 faces is split into N x N triangular tiles (N a power of
// two, at most 2^subdivisions): tile T is triangle T of the icosphere of
// level log2 N, subdivided to the planet's level on its own
// (terrain::make_icosphere_patch), so its vertices are the whole planet's
// floats and neighbouring tiles share their edge vertices exactly.
//
// The sea level, lowest and highest elevations (which set every height and
// colour) are chosen from the whole surface without any rank holding it:
// each rank samples its share of the tiles (tile T on rank T mod R) and the
// choice is made from reduced integer sums (terrain::planet_levels), the
// same bits as `glint planet --mesh` computes in one process. Then the
// tiles are handed out over the ranks, each computed again and written as
// DIR/tile-F-S.obj with tile-F-S.mtl (face F, its tile S of N^2; tile
// T = F N^2 + S): the land and water of the single-process mesh, vertex
// colours as `glint planet --mesh X.obj` writes them. Once every tile is
// written, DIR/planet.json, the manifest.
//
// Memory on each rank: its share of the surface's sample (20 bytes a
// triangle, 40 a vertex) while the levels are chosen, then one tile at a
// time (about 160 bytes a vertex). The elevations are computed twice, once
// per phase.

#include <string>

#include <glint/cluster/session.h>
#include <glint/core/result.h>
#include <glint/terrain/planet.h>

#include "terrain_tiles.h"

namespace glint::cli {

struct PlanetTileJob {
  terrain::PlanetOptions options;
  int tiles_per_edge = 1;  // N: a face's edge split in N; a power of two up to 2^options.subdivisions
  std::string folder;
  bool resume = false;  // skip the tiles whose every file exists
  unsigned threads = 0;
  bool progress = false;  // a progress bar on the root
};

// Checks tiles_per_edge against the options' level; the error's place is "--tiles".
Status check_planet_tiles(const terrain::PlanetOptions& options, int tiles_per_edge);

// Writes the tiles and the manifest; every rank returns the same status.
Status write_planet_tiles(const cluster::Session& session, const PlanetTileJob& job, TileTally& tally);

}  // namespace glint::cli
