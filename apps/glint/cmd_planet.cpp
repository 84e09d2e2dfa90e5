// glint planet [--seed N] [--ocean F] [--dimension D] [--clouds F] [--no-atmosphere] -o planet.png
//              [--mesh planet.ply|planet.obj] [--size WxH] [--samples N] [--threads N]
// glint planet ... --tiles N -o DIR [--resume]   (the surface as tiles, over MPI ranks: planet_tiles.h)
// Renders a fractal planet (docs/planets.md) through the scene renderer: the
// planet at the origin, seen from a little above its equator, lit by a sun
// from the left, on black. --mesh writes its surface (land and water).
#include <cctype>
#include <filesystem>
#include <memory>

#include <unistd.h>

#include <glint/core/png.h>
#include <glint/core/text.h>
#include <glint/geometry/export.h>
#include <glint/render/framebuffer.h>
#include <glint/scene/generated_views.h>
#include <glint/scene/render.h>
#include <glint/terrain/planet.h>

#include "command.h"
#include "file_names.h"
#include "image_size.h"
#include "option_checks.h"
#include "planet_tiles.h"

namespace glint::cli {
namespace {

struct PlanetArgs {
  terrain::PlanetOptions planet;
  std::int64_t seed = 1;
  bool no_atmosphere = false;
  std::string output;
  std::string mesh;
  std::string size = "800x800";
  int samples = 2;
  unsigned threads = 0;
  int tiles = 0;  // N: the surface as 20 N^2 tiles into the folder -o names
  bool resume = false;
};

// The option fields' names as flags: "snowLine" -> "--snow-line".
std::string flag_of(const std::string& field) {
  std::string flag = "--";
  for (char c : field) {
    if (std::isupper(static_cast<unsigned char>(c))) {
      flag += '-';
      flag += char(std::tolower(static_cast<unsigned char>(c)));
    } else {
      flag += c;
    }
  }
  return flag;
}

// --tiles N -o DIR, over the ranks of an MPI run (planet_tiles.h); the options are checked.
int run_planet_tiles(const PlanetArgs& args) {
  // Under mpirun every rank runs this command; the root alone prints.
  const cluster::Session session;
  if (!session.is_root()) silence_reports();
  if (!args.mesh.empty()) return report("--tiles: writes the tiles' meshes into the folder -o names; not with --mesh",
                                        exit_bad_input);
  if (Status s = check_planet_tiles(args.planet, args.tiles); !s) return report(s.error(), exit_bad_input);
  PlanetTileJob job;
  job.options = args.planet;
  job.tiles_per_edge = args.tiles;
  job.folder = args.output;
  job.resume = args.resume;
  job.threads = args.threads;
  job.progress = session.is_root() && isatty(STDERR_FILENO) != 0;
  TileTally tally;
  if (Status written = write_planet_tiles(session, job, tally); !written) return report(written.error(), exit_failure);
  if (session.is_root())
    std::printf("planet: seed %u, %d tiles (%d per face edge) at subdivision level %d into %s\n", job.options.seed,
                20 * job.tiles_per_edge * job.tiles_per_edge, job.tiles_per_edge, job.options.subdivisions,
                job.folder.c_str());
  if (args.resume && session.is_root())
    std::fprintf(stderr, "glint: planet: %d tiles made, %d already written\n", tally.made, tally.skipped);
  return exit_ok;
}

int run_planet(PlanetArgs args) {
  terrain::PlanetOptions& options = args.planet;
  if (args.seed < 0 || args.seed > 4294967295)
    return report("--seed: expected an integer in [0, 4294967295], got " + std::to_string(args.seed), exit_bad_input);
  options.seed = std::uint32_t(args.seed);
  options.atmosphere = !args.no_atmosphere;
  if (Status valid = terrain::validate_planet_options(options); !valid) {
    Error error = valid.error();
    error.where = flag_of(error.where);
    return report(error, exit_bad_input);
  }
  if (args.tiles > 0) return run_planet_tiles(args);
  if (args.resume) return report("--resume goes with --tiles", exit_bad_input);
  int width = 0, height = 0;
  if (Status s = parse_image_size(args.size, "--size", width, height); !s) return report(s.error(), exit_bad_input);
  if (file_extension(args.output) != ".png")
    return report("-o: the picture must be a .png file, got \"" + args.output + "\"", exit_bad_input);
  const std::string mesh_ext = file_extension(args.mesh);
  if (!args.mesh.empty() && mesh_ext != ".ply" && mesh_ext != ".obj")
    return report("--mesh: the mesh must be a .ply or .obj file, got \"" + args.mesh + "\"", exit_bad_input);

  OutputSet outputs;
  if (Status s = reserve_outputs(outputs, {args.output, args.mesh, mesh_ext == ".obj" ? mtl_beside(args.mesh) : ""});
      !s)
    return report(s.error(), exit_failure);
  scene::RenderOptions render_options;
  render_options.threads = args.threads;
  auto image = scene::render_scene(scene::planet_scene(options, width, height, args.samples), render_options);
  if (!image) return report(image.error(), exit_bad_input);
  // Everything is computed before anything is written.
  std::optional<geometry::Mesh> surface;
  if (!args.mesh.empty()) {
    auto planet = terrain::build_planet(options, {}, args.threads, {false, false});
    if (!planet) return report(planet.error(), exit_bad_input);
    surface = std::move(planet->mesh);
  }
  if (Status written = write_png(args.output, *image); !written) return report(written.error(), exit_failure);
  if (surface) {
    const Status written =
        mesh_ext == ".ply"
            ? geometry::write_ply(args.mesh, *surface, geometry::PlyFormat::binary)
            : geometry::write_obj(args.mesh, *surface, std::filesystem::path(args.mesh).stem().string() + ".mtl");
    if (!written) return report(written.error(), exit_failure);
  }
  if (Status committed = outputs.commit(); !committed) return report(committed.error(), exit_failure);
  return exit_ok;
}

const bool registered = register_command(
    {"planet", "Render a fractal planet (fBm on a sphere, oceans, snow, clouds) to PNG, optionally its mesh",
     [](CLI::App& app) -> std::function<int()> {
       auto args = std::make_shared<PlanetArgs>();
       terrain::PlanetOptions& o = args->planet;
       app.add_option("-o,--output", args->output, "Output PNG file; with --tiles, the tiles' folder")->required();
       app.add_option("--tiles", args->tiles,
                      "N: the surface (land and water) as 20 N^2 tiles, N a power of two up to 2^subdivisions, "
                      "written into the folder -o names (tile-F-S.obj, planet.json); shared out over the ranks "
                      "under mpirun")
           ->check(CLI::Range(1, 1 << 30));
       app.add_flag("--resume", args->resume, "With --tiles: skip the tiles whose files all exist (a stopped run's)");
       app.add_option("--mesh", args->mesh, "Also write the surface (land and water) as .ply or .obj");
       app.add_option("--seed", args->seed, "Random seed, 0 .. 4294967295 (default 1)")
           ->check(whole_number(0, 4294967295u));
       app.add_option("--ocean", o.ocean, "Share of the surface area under water, 0 .. 1 (default 0.7)")
           ->check(finite_number());
       app.add_option("--dimension", o.dimension, "Surface fractal dimension D, 2 < D < 3 (default 2.2)")
           ->check(finite_number());
       app.add_option("--clouds", o.clouds, "Share of the sky covered by clouds, 0 (none) .. 1 (default 0.4)")
           ->check(finite_number());
       app.add_flag("--no-atmosphere", args->no_atmosphere, "Leave out the limb glow");
       app.add_option("--relief", o.relief, "Highest peak's height as a share of the radius, 0 .. 0.5 (default 0.03)")
           ->check(finite_number());
       app.add_option("--snow-line", o.snow_line,
                      "Snow line at the equator as a share of the highest peak, 0 .. 1 (default 0.75)")
           ->check(finite_number());
       app.add_option("--subdivisions", o.subdivisions,
                      "Icosphere level, 0 .. " + std::to_string(terrain::max_planet_subdivisions) + " (default 7)")
           ->check(whole_number(0, 1u << 30));
       app.add_option("--size", args->size, "Image size WIDTHxHEIGHT (default 800x800)")->check(non_empty());
       app.add_option("--samples", args->samples, "N x N supersampling per pixel (default 2)")
           ->check(CLI::Range(1, render::max_samples_per_side));
       app.add_option("--threads", args->threads, "Threads to use (0 = all cores)")->check(CLI::Range(0, 1024));
       app.footer(
           "Memory: about 8 bytes per pixel and subsample, colour and depth (2000x2000 with --samples 4: 0.5 GB), "
           "plus about 160 bytes per vertex of the sphere, 10 x 4^L + 2 at --subdivisions L (the default 7: 0.1 GB "
           "in all at 800x800; 9: 0.5 GB). Tiles: mpirun -n 4 glint planet --subdivisions 9 --tiles 4 -o tiles");
       return [args] { return run_planet(*args); };
     }});

}  // namespace
}  // namespace glint::cli
