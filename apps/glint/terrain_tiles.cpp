#include "terrain_tiles.h"

#include <cstdio>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include <glint/core/file.h>
#include <glint/core/png.h>
#include <glint/geometry/export.h>
#include <glint/terrain/terrain_mesh.h>

#include "file_names.h"
#include "frame_sequence.h"

namespace glint::cli {
namespace {

std::string tile_file(const std::string& folder, const char* kind, int x, int y, const char* extension) {
  return (std::filesystem::path(folder) /
          (std::string(kind) + "-" + std::to_string(x) + "-" + std::to_string(y) + extension))
      .string();
}

// A tile's files: heightmap, then mesh and material when meshes are written.
std::vector<std::string> tile_files(const TerrainTileJob& job, int x, int y) {
  std::vector<std::string> files{tile_file(job.folder, "height", x, y, ".png")};
  if (job.mesh) {
    files.push_back(tile_file(job.folder, "mesh", x, y, ".obj"));
    files.push_back(mtl_beside(files.back()));
  }
  return files;
}

Status write_tile(const TerrainTileJob& job, int x, int y) {
  const std::vector<std::string> files = tile_files(job, x, y);
  OutputSet outputs;
  GLINT_TRY(reserve_outputs(outputs, files));
  terrain::TerrainOptions options = job.options;
  options.tiled = true;
  options.tile_x = x;
  options.tile_y = y;
  auto field = terrain::generate_terrain(options, static_cast<int>(job.threads));
  if (!field) return field.error();
  GLINT_TRY(write_png(files[0], terrain::heightmap_image(*field, tile_height_low(options), tile_height_high(options))));
  if (job.mesh) {
    geometry::MeshMaterial material;
    material.name = "terrain";
    material.diffuse = glm::vec3(1);
    GLINT_TRY(geometry::write_obj(files[1], tile_mesh(*field, x, y, job.rows, job.height_scale),
                                  std::filesystem::path(files[2]).filename().string(), material));
  }
  return outputs.commit();
}

// The index: the grid, how its tiles were made, and how to read their files.
std::string index_text(const TerrainTileJob& job) {
  const terrain::TerrainOptions& o = job.options;
  nlohmann::ordered_json index;
  index["generator"] = "glint terrain --tiles";
  index["columns"] = job.columns;
  index["rows"] = job.rows;
  index["samples_per_side"] = o.size;
  index["tile_covers"] = "tile (x, y) covers [x, x + 1] x [y, y + 1]; its row 0 lies at y, its column 0 at x";
  index["shared_edges"] = "neighbouring tiles share their edge samples exactly";
  index["method"] = terrain::terrain_method_name(o.method);
  index["dimension"] = o.dimension;
  index["seed"] = o.seed;
  index["amplitude"] = o.amplitude;
  if (o.method == terrain::TerrainMethod::fbm) {
    index["frequency"] = o.frequency;
    index["lacunarity"] = o.lacunarity;
    index["octaves"] = o.octaves;
  }
  index["heightmap"] = {{"file", "height-{x}-{y}.png"},
                        {"bits", 16},
                        {"height_at_0", tile_height_low(o)},
                        {"height_at_65535", tile_height_high(o)}};
  if (job.mesh)
    index["mesh"] = {{"file", "mesh-{x}-{y}.obj"},
                     {"frame", "tile (x, y) spans x in [x, x + 1], y in [rows - y - 1, rows - y]"},
                     {"height_scale", job.height_scale}};
  return index.dump(2) + "\n";
}

}  // namespace

geometry::Mesh tile_mesh(const terrain::Heightfield& field, int tile_x, int tile_y, int rows, double height_scale) {
  geometry::Mesh mesh = terrain::heightfield_mesh(field, 1.0, height_scale);
  // Positions from the sample's index in the whole grid, so that an edge's
  // vertices are computed from the same integers in both of its tiles.
  const double steps_x = field.width - 1, steps_y = field.height - 1;
  const double top = double(rows) * steps_y;
  for (int y = 0; y < field.height; ++y)
    for (int x = 0; x < field.width; ++x) {
      glm::vec3& p = mesh.positions[std::size_t(y) * std::size_t(field.width) + std::size_t(x)];
      p.x = float((double(tile_x) * steps_x + x) / steps_x);
      p.y = float((top - (double(tile_y) * steps_y + y)) / steps_y);
    }
  return mesh;
}

Status write_terrain_tiles(const cluster::Session& session, const TerrainTileJob& job, TileTally& tally) {
  const std::string index = (std::filesystem::path(job.folder) / "tiles.json").string();
  Status folder;
  if (session.is_root()) {
    // An earlier run's index goes first: while tiles are being written, none says the grid is complete.
    std::error_code error;
    std::filesystem::create_directories(job.folder, error);
    if (!error) std::filesystem::remove(index, error);
    if (error) folder = make_error("cannot create the folder or remove its old index: " + error.message(), job.folder);
  }
  GLINT_TRY(session.broadcast(folder));
  const std::size_t count = std::size_t(job.columns) * std::size_t(job.rows);
  auto position = [&](std::size_t tile) {
    return std::pair<int, int>{int(tile % std::size_t(job.columns)), int(tile / std::size_t(job.columns))};
  };
  const std::vector<std::size_t> tiles = items_left(
      session, count, job.resume,
      [&](std::size_t tile) {
        const auto [x, y] = position(tile);
        return tile_files(job, x, y);
      },
      tally.skipped);
  // Tiles cost the same: handed out in order, row by row.
  GLINT_TRY(cluster::share_work(
      session, tiles,
      [&](std::size_t tile) {
        const auto [x, y] = position(tile);
        return write_tile(job, x, y);
      },
      [&](const cluster::WorkProgress& done) {
        tally.made = static_cast<int>(done.done);
        if (job.progress) std::fprintf(stderr, "\rterrain tiles %zu/%zu ", done.done, done.total);
      }));
  if (job.progress && !tiles.empty()) std::fputc('\n', stderr);
  return session.broadcast(session.is_root() ? write_text_file(index, index_text(job)) : Status{});
}

}  // namespace glint::cli
