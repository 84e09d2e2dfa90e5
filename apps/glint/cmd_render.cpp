// glint render SCENE.json -o OUT.png [--size WxH] [--samples N] [--shading flat|gouraud|phong] [--threads N]
//   [--confine] [--orbit YAW,PITCH] [--dolly F] [--pan X,Y] [--wireframe] [--shininess N]
//   [--light N --light-position X,Y,Z]
#include <glint/core/file.h>
#include <glint/core/png.h>
#include <glint/render/framebuffer.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

#include "command.h"
#include "image_size.h"
#include "option_checks.h"
#include "view_options.h"

namespace glint::cli {
namespace {

struct RenderArgs {
  std::string scene;
  std::string output;
  std::string size;
  int samples = 0;
  std::string shading;
  unsigned threads = 0;
  bool confine = false;
  ViewOptions view;
};

int run_render(const RenderArgs& args) {
  scene::RenderOptions options;
  options.threads = args.threads;
  options.confine = args.confine;
  if (!args.size.empty()) {
    int width = 0, height = 0;
    if (Status s = parse_image_size(args.size, "--size", width, height); !s) return report(s.error(), exit_bad_input);
    options.width = width;
    options.height = height;
  }
  if (args.samples != 0) options.samples = args.samples;
  for (const auto& [name, shading] : scene::shading_choices())
    if (name == args.shading) options.shading = shading;
  if (Status s = apply_view_options(args.view, options); !s) return report(s.error(), exit_bad_input);
  auto scene = scene::load_scene(args.scene);
  if (!scene) return report(scene.error(), exit_bad_input);
  OutputSet outputs;
  if (Status s = outputs.add(args.output); !s) return report(s.error(), exit_failure);
  std::vector<std::string> warnings;
  options.warnings = &warnings;
  auto image = scene::render_scene(*scene, options);
  if (!image) return report(image.error(), exit_bad_input);
  for (const std::string& warning : warnings) report("warning: " + warning, exit_ok);
  if (Status written = write_png(args.output, *image); !written) return report(written.error(), exit_failure);
  if (Status committed = outputs.commit(); !committed) return report(committed.error(), exit_failure);
  return exit_ok;
}

const bool registered = register_command(
    {"render", "Render a scene file to a PNG image", [](CLI::App& app) -> std::function<int()> {
       auto args = std::make_shared<RenderArgs>();
       app.add_option("scene", args->scene, "Scene file (JSON, see docs/scene-format.md)")->required();
       app.add_option("-o,--output", args->output, "Output PNG file")->required();
       app.add_option("--size", args->size, "Image size WIDTHxHEIGHT, overriding the scene's")->check(non_empty());
       app.add_option("--samples", args->samples, "N x N supersampling per pixel (1 = none)")
           ->check(CLI::Range(1, render::max_samples_per_side));
       std::vector<std::string> shadings;
       for (const auto& choice : scene::shading_choices()) shadings.push_back(choice.first);
       app.add_option("--shading", args->shading, "Shading for every object: " + scene::join_choices(shadings))
           ->check(CLI::IsMember(shadings));
       add_view_options(app, args->view);
       app.add_option("--threads", args->threads, "Threads to use (0 = all cores)")->check(CLI::Range(0, 1024));
       app.add_flag("--confine", args->confine,
                    "Read nothing outside the scene file's folder: a model or texture the scene names there, or "
                    "a material library or texture such a model names, is an error (for scenes from anyone)");
       app.footer(
           "Memory: about 9 bytes per pixel and subsample, colour and depth (1920x1080 with --samples 4: "
           "300 MB), plus the scene's meshes and textures");
       return [args] { return run_render(*args); };
     }});

}  // namespace
}  // namespace glint::cli
