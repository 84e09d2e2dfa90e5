// glint terrain --method M --dimension D --size N --seed S -o view.png
//   [--heightmap h.png] [--mesh t.obj|t.ply] [--texture colour.png]
// glint terrain --size N --tiles CxR -o DIR [--no-mesh] [--resume] (terrain_tiles.h)
// Generates a fractal heightfield once and writes any of: a lit, coloured
// view (through the scene renderer), a 16-bit heightmap, a mesh, a colour map.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>

#include <glint/cluster/session.h>
#include <glint/core/png.h>
#include <glint/core/text.h>
#include <glint/geometry/export.h>
#include <glint/scene/generated_views.h>
#include <glint/terrain/terrain.h>
#include <glint/terrain/terrain_mesh.h>

#include "command.h"
#include "file_names.h"
#include "image_size.h"
#include "option_checks.h"
#include "terrain_tiles.h"

namespace glint::cli {
namespace {

struct TerrainArgs {
  std::string method = "fbm";
  // --dimension, --size, --seed, --amplitude, --frequency, --lacunarity and
  // --octaves, with the library's defaults; checked by validate_terrain_options.
  terrain::TerrainOptions options;
  std::string shape = "none";
  double shape_height = 0.5;
  std::string tile;
  std::string tiles;  // CxR: a grid of tiles into the folder -o names
  bool no_mesh = false, resume = false;
  bool raw = false;
  double sea_level = 0.3;
  double snow_line = 0.9;
  double height_scale = 0.2;
  std::string output, heightmap, mesh, texture;
  std::string image_size = "960x540";
  int samples = 2;
  unsigned threads = 0;
};

// A greyscale image as control heights in [0, peak] (white highest).
Result<terrain::TerrainShape> image_shape(const std::string& path, double peak) {
  // The header first: a small file may claim a huge image.
  auto header = read_png_header(path);
  if (!header) return header.error();
  const int width = header->width, height = header->height;
  if (std::size_t(width) * std::size_t(height) > terrain::max_shape_controls)
    return make_error("a shape image holds control heights, at most " + std::to_string(terrain::max_shape_controls) +
                          " of them (256 x 256), got " + std::to_string(width) + " x " + std::to_string(height),
                      path);
  auto image = read_png(path, terrain::max_shape_controls);
  if (!image) return image.error();
  terrain::TerrainShape shape;
  std::visit(
      [&](const auto& img) {
        const double full = sizeof(img.samples[0]) == 1 ? 255.0 : 65535.0;
        shape.columns = img.width;
        shape.rows = img.height;
        for (int y = 0; y < img.height; ++y)
          for (int x = 0; x < img.width; ++x) {
            const auto* p = img.pixel(x, y);
            const int color_channels = img.channels >= 3 ? 3 : 1;
            double sum = 0;
            for (int c = 0; c < color_channels; ++c) sum += p[c];
            shape.controls.push_back(peak * sum / color_channels / full);
          }
      },
      *image);
  return shape;
}

// "0,1,0;1,3,1;0,1,0": rows of control heights separated by semicolons.
Result<terrain::TerrainShape> parse_controls(const std::string& text) {
  terrain::TerrainShape shape;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string row = text.substr(start, end - start);
    int columns = 0;
    std::size_t at = 0;
    while (at <= row.size()) {
      const std::size_t comma = std::min(row.find(',', at), row.size());
      try {
        std::size_t used = 0;
        const std::string cell = row.substr(at, comma - at);
        shape.controls.push_back(std::stod(cell, &used));
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        return make_error("expected rows of numbers such as 0,1,0;1,3,1;0,1,0, got \"" + text + "\"", "--shape");
      }
      ++columns;
      at = comma + 1;
    }
    if (shape.rows > 0 && columns != shape.columns)
      return make_error("every row of control heights needs the same number of values", "--shape");
    shape.columns = columns;
    ++shape.rows;
    start = end + 1;
  }
  return shape;
}

Status parse_tile(const std::string& text, terrain::TerrainOptions& options) {
  const auto comma = text.find(',');
  try {
    std::size_t used = 0, used_y = 0;
    if (comma == std::string::npos) throw std::invalid_argument(text);
    options.tile_x = std::stoi(text.substr(0, comma), &used);
    options.tile_y = std::stoi(text.substr(comma + 1), &used_y);
    if (used != comma || used_y != text.size() - comma - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    return make_error("expected two whole numbers X,Y such as 1,0, got \"" + text + "\"", "--tile");
  }
  options.tiled = true;
  return {};
}

Result<Image8> render_view(const TerrainArgs& args, const terrain::TerrainLook& look, geometry::Mesh mesh) {
  int width = 0, height = 0;
  GLINT_TRY(parse_image_size(args.image_size, "--image-size", width, height));
  return scene::render_terrain_view(std::move(mesh), look, width, height, args.samples, args.threads);
}

Image8 color_map(const terrain::Heightfield& field, const std::vector<glm::vec4>& colors) {
  Image8 image(field.width, field.height, 3);
  for (std::size_t i = 0; i < colors.size(); ++i)
    for (int c = 0; c < 3; ++c) image.samples[i * 3 + std::size_t(c)] = to_unorm8(colors[i][c]);
  return image;
}

// What terrain_model gives but the mesh, for runs that write no view or
// mesh: the mesh takes about 200 bytes per sample (13 GB at 8193^2).
terrain::TerrainModel levels_and_colors(const terrain::Heightfield& field, const terrain::TerrainLook& look,
                                        bool with_colors) {
  terrain::TerrainModel model;
  model.sea_height = look.sea_level > 0 ? terrain::height_quantile(field, look.sea_level)
                                        : *std::min_element(field.heights.begin(), field.heights.end());
  model.snow_height = std::max(terrain::height_quantile(field, look.snow_line), model.sea_height);
  if (with_colors)
    model.colors = terrain::terrain_colors(field, model.sea_height, model.snow_height, look.extent, look.height_scale);
  return model;
}

// --tiles CxR -o DIR, over the ranks of an MPI run (terrain_tiles.h).
int run_terrain_tiles(const cluster::Session& session, const TerrainArgs& args,
                      const terrain::TerrainOptions& options) {
  TerrainTileJob job;
  job.options = options;
  auto grid = glint::parse_image_size(args.tiles, max_tile_grid_side);
  if (!grid) return report(with_location(grid.error(), "--tiles"), exit_bad_input);
  job.columns = grid->width;
  job.rows = grid->height;
  job.folder = args.output;
  job.mesh = !args.no_mesh;
  job.height_scale = args.height_scale;
  job.resume = args.resume;
  job.threads = args.threads;
  job.progress = session.is_root() && isatty(STDERR_FILENO) != 0;
  TileTally tally;
  if (Status written = write_terrain_tiles(session, job, tally); !written) return report(written.error(), exit_failure);
  if (session.is_root())
    std::printf(
        "terrain: %s, D = %.3f, %d x %d tiles of %d x %d samples, seed %llu; heightmaps: 0 is height %.6g, "
        "65535 is %.6g (clamped)\n",
        args.method.c_str(), options.dimension, job.columns, job.rows, options.size, options.size,
        static_cast<unsigned long long>(options.seed), double(tile_height_low(options)),
        double(tile_height_high(options)));
  if (args.resume && session.is_root())
    std::fprintf(stderr, "glint: terrain: %d tiles made, %d already written\n", tally.made, tally.skipped);
  return exit_ok;
}

int run_terrain(const TerrainArgs& args) {
  // Under mpirun every rank runs this command (--tiles shares the work out);
  // the root alone prints.
  const cluster::Session session;
  if (!session.is_root()) silence_reports();
  const bool tiles = !args.tiles.empty();
  if (tiles && (!args.tile.empty() || !args.heightmap.empty() || !args.mesh.empty() || !args.texture.empty()))
    return report(
        "--tiles: writes heightmaps and meshes into the folder -o names; not with --tile, --heightmap, "
        "--mesh or --texture",
        exit_bad_input);
  if (tiles && args.output.empty()) return report("--tiles: give -o FOLDER for the tiles", exit_bad_input);
  if (!tiles && (args.no_mesh || args.resume)) return report("--no-mesh and --resume go with --tiles", exit_bad_input);
  if (!tiles && args.output.empty() && args.heightmap.empty() && args.mesh.empty() && args.texture.empty())
    return report("nothing to write: give -o VIEW.png, --heightmap, --mesh or --texture", exit_bad_input);
  const std::string view = tiles ? "" : args.output;  // with --tiles, -o names a folder
  for (const std::string* png : {&view, &args.heightmap, &args.texture})
    if (!png->empty() && *png != "-" && extension_of(*png) != ".png")
      return report("\"" + *png + "\": pictures are written as .png (or - for standard output)", exit_bad_input);
  const std::string mesh_ext = extension_of(args.mesh);
  if (!args.mesh.empty() && mesh_ext != ".obj" && mesh_ext != ".ply")
    return report("--mesh: the mesh must end in .obj or .ply, got \"" + args.mesh + "\"", exit_bad_input);
  if (!args.output.empty() && !tiles) {
    int width = 0, height = 0;
    if (Status s = parse_image_size(args.image_size, "--image-size", width, height); !s)
      return report(s.error(), exit_bad_input);
  }

  terrain::TerrainOptions options = args.options;
  auto method = terrain::parse_terrain_method(args.method);
  if (!method) return report(with_location(method.error(), "--method"), exit_bad_input);
  options.method = *method;
  options.normalize = !args.raw;
  if (auto named = terrain::named_shape(args.shape, args.shape_height)) {
    options.shape = std::move(*named);
  } else if (args.shape.find(',') != std::string::npos) {
    auto shape = parse_controls(args.shape);
    if (!shape) return report(shape.error(), exit_bad_input);
    options.shape = std::move(*shape);
  } else {
    auto shape = image_shape(args.shape, args.shape_height);
    if (!shape) return report(with_location(shape.error(), "--shape"), exit_bad_input);
    options.shape = std::move(*shape);
  }
  if (!args.tile.empty())
    if (Status s = parse_tile(args.tile, options); !s) return report(s.error(), exit_bad_input);
  options.tiled = options.tiled || tiles;
  if (Status s = terrain::validate_terrain_options(options); !s) {
    Error error = s.error();
    if (tiles && error.where == "tile") error.where = "tiles";
    return report(as_flag_error(error), exit_bad_input);
  }
  // A mesh (for the view or the file) holds every sample as a vertex.
  constexpr int max_mesh_size = 4097;
  const bool meshes = tiles ? !args.no_mesh : !args.output.empty() || !args.mesh.empty();
  if (meshes && options.size > max_mesh_size)
    return report("--size: a view or mesh of " + std::to_string(options.size) + "^2 vertices is over the limit of " +
                      std::to_string(max_mesh_size) + "^2 (heightmaps and colour maps alone go to " +
                      std::to_string(terrain::max_terrain_size) + ")",
                  exit_bad_input);
  terrain::TerrainLook look;
  look.height_scale = args.height_scale;
  look.sea_level = args.sea_level;
  look.snow_line = args.snow_line;
  if (Status s = terrain::validate_terrain_look(look); !s) return report(as_flag_error(s.error()), exit_bad_input);

  if (tiles) return run_terrain_tiles(session, args, options);

  OutputSet outputs;
  if (Status s = reserve_outputs(outputs, {args.output, args.heightmap, args.texture, args.mesh,
                                           mesh_ext == ".obj" ? mtl_beside(args.mesh) : ""});
      !s)
    return report(s.error(), exit_failure);
  auto field = terrain::generate_terrain(options, int(args.threads));
  if (!field) return report(field.error(), exit_failure);
  const bool needs_mesh = !args.output.empty() || !args.mesh.empty();
  terrain::TerrainModel model =
      needs_mesh ? terrain::terrain_model(*field, look) : levels_and_colors(*field, look, !args.texture.empty());
  std::FILE* summary = summary_stream({args.output, args.heightmap, args.texture, args.mesh});
  std::fprintf(summary, "terrain: %s, D = %.3f, %d x %d samples, seed %llu; sea level at %.4g, snow line at %.4g\n",
               args.method.c_str(), options.dimension, field->width, field->height,
               static_cast<unsigned long long>(options.seed), double(model.sea_height), double(model.snow_height));

  if (!args.heightmap.empty()) {
    // Normalised heights fill the samples' range; raw ones (tiles among them)
    // use one fixed range, so that tiles' heightmaps join.
    const bool fixed = args.raw || options.tiled;
    const auto [lowest, highest] = std::minmax_element(field->heights.begin(), field->heights.end());
    const float low = fixed ? float(-4 * options.amplitude) : *lowest;
    const float high = fixed ? float(4 * options.amplitude) : *highest;
    if (fixed)
      std::fprintf(summary, "heightmap: 0 is height %.6g, 65535 is %.6g (clamped)\n", double(low), double(high));
    if (Status s = write_png(args.heightmap, terrain::heightmap_image(*field, low, high)); !s)
      return report(s.error(), exit_failure);
  }
  if (!args.texture.empty())
    if (Status s = write_png(args.texture, color_map(*field, model.colors)); !s) return report(s.error(), exit_failure);
  if (!args.mesh.empty()) {
    Status written;
    if (mesh_ext == ".ply") {
      written = geometry::write_ply(args.mesh, model.mesh, geometry::PlyFormat::binary);
    } else {
      // The colour map, when written, is the material's diffuse texture.
      geometry::MeshMaterial material;
      material.name = "terrain";
      material.diffuse = glm::vec3(1);
      if (!args.texture.empty())
        material.maps["map_Kd"] = {std::filesystem::relative(std::filesystem::absolute(args.texture),
                                                             std::filesystem::absolute(args.mesh).parent_path())
                                       .string(),
                                   ""};
      written = geometry::write_obj(args.mesh, model.mesh, std::filesystem::path(args.mesh).stem().string() + ".mtl",
                                    material);
    }
    if (!written) return report(written.error(), exit_failure);
  }
  if (!args.output.empty()) {
    auto image = render_view(args, look, std::move(model.mesh));
    if (!image) return report(image.error(), exit_failure);
    if (Status s = write_png(args.output, *image); !s) return report(s.error(), exit_failure);
  }
  if (Status committed = outputs.commit(); !committed) return report(committed.error(), exit_failure);
  return exit_ok;
}

const bool registered = register_command({
    "terrain",
    "Generate a fractal terrain of a given dimension: a rendered view, a 16-bit heightmap, a mesh, a colour map",
    [](CLI::App& app) -> std::function<int()> {
      auto a = std::make_shared<TerrainArgs>();
      app.add_option("--method", a->method,
                     "fbm (default), spectral, midpoint, diamond-square or triangles (the course's)");
      app.add_option("--dimension", a->options.dimension,
                     "The surface's fractal dimension D in (2, 3); H = 3 - D (default 2.15)")
          ->check(finite_number());
      app.add_option("--size", a->options.size,
                     "Samples per side (default 513; 2^k + 1 for midpoint and diamond-square)")
          ->check(whole_number(2, 1u << 30));
      app.add_option("--seed", a->options.seed, "Random seed (default 1)")->check(whole_number(0, UINT64_MAX));
      app.add_option("--amplitude", a->options.amplitude,
                     "Std. deviation of increments across the width, before normalising (0.25)")
          ->check(finite_number());
      app.add_option("--frequency", a->options.frequency,
                     "fbm: the first octave's cycles per terrain width (default 1)")
          ->check(finite_number());
      app.add_option("--lacunarity", a->options.lacunarity,
                     "fbm: frequency ratio between octaves (default 2); gain = lacunarity^-H")
          ->check(finite_number());
      app.add_option("--octaves", a->options.octaves, "fbm: octaves (default 0: down to a wavelength of one sample)");
      app.add_option("--shape", a->shape,
                     "The coarse shape refined: none, cone, ridge, control heights as rows (0,1,0;1,3,1;0,1,0, "
                     "the first row at y = 0), or a greyscale PNG of control heights");
      app.add_option("--shape-height", a->shape_height, "The shape's peak, in the fractal's units (default 0.5)")
          ->check(finite_number());
      app.add_option("--tile", a->tile, "X,Y: tile (X, Y) of a larger terrain, joining its neighbours (fbm, midpoint)");
      app.add_option("--tiles", a->tiles,
                     "CxR: a grid of C x R tiles (fbm, midpoint) of --size samples each, written into the folder "
                     "-o names (height-X-Y.png, mesh-X-Y.obj, tiles.json); shared out over the ranks under mpirun");
      app.add_flag("--no-mesh", a->no_mesh, "With --tiles: heightmaps only");
      app.add_flag("--resume", a->resume,
                   "With --tiles: skip the tiles whose files all exist (those of a stopped run)");
      app.add_flag("--raw", a->raw, "Keep the generator's heights instead of mapping them onto [0, 1]");
      app.add_option("--sea-level", a->sea_level, "The fraction of the terrain under water (default 0.3)")
          ->check(finite_number());
      app.add_option("--snow-line", a->snow_line, "The fraction of the terrain below the snow line (default 0.9)")
          ->check(finite_number());
      app.add_option("--height-scale", a->height_scale,
                     "The view's and mesh's height of the highest point (default 0.2)")
          ->check(finite_number());
      app.add_option("-o,--output", a->output, "The rendered view (.png); with --tiles, the tiles' folder");
      app.add_option("--heightmap", a->heightmap,
                     "A 16-bit greyscale heightmap (.png): lowest 0, highest 65535 (--raw, tiles: +-4 amplitude)");
      app.add_option("--mesh", a->mesh, "The landscape mesh (.obj with .mtl, or binary .ply), water flat at sea level");
      app.add_option("--texture", a->texture, "The colour map (.png), one pixel per sample; the .obj's texture");
      app.add_option("--image-size", a->image_size, "The view's size WxH (default 960x540)")->check(non_empty());
      app.add_option("--samples", a->samples, "Supersampling per side for the view (default 2)")
          ->check(CLI::Range(1, 8));
      app.add_option("--threads", a->threads, "Threads to use (0 = all cores)")->check(CLI::Range(0, 1024));
      app.footer(
          "Memory: about 8 bytes per sample for a heightmap alone (8193^2: 0.5 GB), 25 with a colour map, "
          "200 with a view or a .ply mesh and 500 with an .obj, which hold every sample as a vertex "
          "(4097^2: 3.4 and 8.4 GB)\n"
          "Example: glint terrain --method fbm --dimension 2.15 --size 1025 --seed 7 -o terrain.png "
          "--heightmap h.png --mesh t.obj --texture colour.png\n"
          "Tiles: mpirun -n 4 glint terrain --size 1025 --tiles 8x8 --threads 2 -o tiles");
      return [a] { return run_terrain(*a); };
    },
});

}  // namespace
}  // namespace glint::cli
