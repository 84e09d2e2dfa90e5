#include "planet_tiles.h"

#include <bit>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include <glint/core/file.h>
#include <glint/geometry/export.h>

#include "file_names.h"
#include "frame_sequence.h"

namespace glint::cli {
namespace {

int patch_level(const PlanetTileJob& job) { return std::countr_zero(unsigned(job.tiles_per_edge)); }

std::size_t tile_count(const PlanetTileJob& job) {
  return 20 * std::size_t(job.tiles_per_edge) * std::size_t(job.tiles_per_edge);
}

// Tile T's mesh and material: tile-F-S.obj and tile-F-S.mtl.
std::vector<std::string> tile_files(const PlanetTileJob& job, std::size_t tile) {
  const std::size_t per_face = std::size_t(job.tiles_per_edge) * std::size_t(job.tiles_per_edge);
  const std::string obj = (std::filesystem::path(job.folder) / ("tile-" + std::to_string(tile / per_face) + "-" +
                                                                std::to_string(tile % per_face) + ".obj"))
                              .string();
  return {obj, mtl_beside(obj)};
}

struct Patch {
  terrain::Icosphere sphere;
  std::vector<float> elevation;
};

Patch make_patch(const PlanetTileJob& job, std::size_t tile) {
  Patch patch{terrain::make_icosphere_patch(job.options.subdivisions, patch_level(job), tile), {}};
  patch.elevation.resize(patch.sphere.vertices.size());
  terrain::planet_elevations(job.options, patch.sphere.vertices, patch.elevation, job.threads);
  return patch;
}

// The levels from every rank's share of the tiles (tile T on rank T mod R).
terrain::PlanetLevels shared_levels(const cluster::Session& session, const PlanetTileJob& job) {
  terrain::SurfaceSample part;
  for (std::size_t tile = std::size_t(session.rank()); tile < tile_count(job); tile += std::size_t(session.size())) {
    const Patch patch = make_patch(job, tile);
    terrain::append_surface_sample(part, patch.sphere, patch.elevation);
  }
  const terrain::SurfaceReduce reduce{[&](std::span<std::uint64_t> v) { session.sum(v); },
                                      [&](std::span<std::uint32_t> v) { session.min(v); }};
  return terrain::planet_levels(part, job.options.ocean, reduce, job.threads);
}

Status write_tile(const PlanetTileJob& job, const terrain::PlanetLevels& levels, std::size_t tile) {
  const std::vector<std::string> files = tile_files(job, tile);
  OutputSet outputs;
  GLINT_TRY(reserve_outputs(outputs, files));
  const Patch patch = make_patch(job, tile);
  GLINT_TRY(geometry::write_obj(files[0], terrain::planet_surface(job.options, patch.sphere, patch.elevation, levels),
                                std::filesystem::path(files[1]).filename().string()));
  return outputs.commit();
}

// Floats as the shortest decimal that reads back as the same float.
std::string float_text(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", double(value));
  return text;
}

// The manifest: the planet, its levels, the tiles and how to read their files.
std::string manifest_text(const PlanetTileJob& job, const terrain::PlanetLevels& levels) {
  const terrain::PlanetOptions& o = job.options;
  nlohmann::ordered_json manifest;
  manifest["generator"] = "glint planet --tiles";
  manifest["seed"] = o.seed;
  manifest["radius"] = o.radius;
  manifest["dimension"] = o.dimension;
  manifest["ocean"] = o.ocean;
  manifest["relief"] = o.relief;
  manifest["snow_line"] = o.snow_line;
  manifest["subdivisions"] = o.subdivisions;
  manifest["octaves"] = o.octaves;
  manifest["frequency"] = o.frequency;
  // As text: the exact floats every height and colour was computed from.
  manifest["sea_level"] = float_text(levels.sea_level);
  manifest["lowest"] = float_text(levels.lowest);
  manifest["highest"] = float_text(levels.highest);
  manifest["tiles_per_edge"] = job.tiles_per_edge;
  manifest["tiles"] = tile_count(job);
  manifest["tile_covers"] =
      "tile-F-S is triangle F * tiles_per_edge^2 + S of the icosphere of level log2(tiles_per_edge) (face F of the "
      "icosahedron, its sub-triangle S), subdivided to the planet's level";
  manifest["shared_edges"] = "neighbouring tiles share their edge vertices exactly (the same floats)";
  manifest["mesh"] = {{"file", "tile-{face}-{sub}.obj"},
                      {"material", "tile-{face}-{sub}.mtl"},
                      {"groups", "land, ocean (a tile without one leaves it out)"},
                      {"vertex_colors", "land and water colours, as glint planet --mesh writes them"}};
  return manifest.dump(2) + "\n";
}

}  // namespace

Status check_planet_tiles(const terrain::PlanetOptions& options, int tiles_per_edge) {
  if (tiles_per_edge < 1 || !std::has_single_bit(unsigned(tiles_per_edge)) ||
      std::countr_zero(unsigned(tiles_per_edge)) > options.subdivisions)
    return make_error("expected a power of two from 1 to 2^subdivisions (" + std::to_string(1 << options.subdivisions) +
                          " at --subdivisions " + std::to_string(options.subdivisions) +
                          "): tiles are the icosphere's triangles of a coarser level, got " +
                          std::to_string(tiles_per_edge),
                      "--tiles");
  return {};
}

Status write_planet_tiles(const cluster::Session& session, const PlanetTileJob& job, TileTally& tally) {
  const std::string manifest = (std::filesystem::path(job.folder) / "planet.json").string();
  Status folder;
  if (session.is_root()) {
    // An earlier run's manifest goes first: while tiles are being written, none says the planet is complete.
    std::error_code error;
    std::filesystem::create_directories(job.folder, error);
    if (!error) std::filesystem::remove(manifest, error);
    if (error)
      folder = make_error("cannot create the folder or remove its old manifest: " + error.message(), job.folder);
  }
  GLINT_TRY(session.broadcast(folder));
  const terrain::PlanetLevels levels = shared_levels(session, job);
  const std::vector<std::size_t> tiles = items_left(
      session, tile_count(job), job.resume, [&](std::size_t tile) { return tile_files(job, tile); }, tally.skipped);
  // Tiles cost the same: handed out in order.
  GLINT_TRY(cluster::share_work(
      session, tiles, [&](std::size_t tile) { return write_tile(job, levels, tile); },
      [&](const cluster::WorkProgress& done) {
        tally.made = static_cast<int>(done.done);
        if (job.progress) std::fprintf(stderr, "\rplanet tiles %zu/%zu ", done.done, done.total);
      }));
  if (job.progress && !tiles.empty()) std::fputc('\n', stderr);
  return session.broadcast(session.is_root() ? write_text_file(manifest, manifest_text(job, levels)) : Status{});
}

}  // namespace glint::cli
