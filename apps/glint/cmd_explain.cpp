// glint explain SCENE.json --pixel X,Y [--size WxH] [--shading flat|gouraud|phong] [--json] [--confine]
//   [--orbit YAW,PITCH] [--dolly F] [--pan X,Y] [--shininess N] [--light N --light-position X,Y,Z]
//   The illumination equation's terms at one pixel of the scene's picture.
#include <array>
#include <cstdio>
#include <string>

#include <glint/scene/explain.h>
#include <glint/scene/loader.h>

#include "command.h"
#include "image_size.h"
#include "option_checks.h"
#include "view_options.h"

namespace glint::cli {
namespace {

struct ExplainArgs {
  std::string scene;
  std::string pixel;
  std::string size;
  std::string shading;
  bool json = false;
  bool confine = false;
  ViewOptions view;
};

// "X,Y": two whole numbers; the picture's bounds are checked by explain_pixel.
Status parse_pixel(const std::string& text, int& x, int& y) {
  const Error error = make_error("expected X,Y (column and row from the top-left corner, e.g. 320,240), got \"" +
                                     text + "\"",
                                 "--pixel");
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) return error;
  auto number = [](const std::string& part, int& out) {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoi(part);
    return true;
  };
  if (!number(text.substr(0, comma), x) || !number(text.substr(comma + 1), y)) return error;
  return {};
}

std::string vec(const glm::vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", double(v.x), double(v.y), double(v.z));
  return text;
}
std::string rgba(const glm::vec4& c) {
  char text[128];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g, %.6g)", double(c.r), double(c.g), double(c.b), double(c.a));
  return text;
}
std::string rgb8(const std::array<std::uint8_t, 3>& c) {
  char text[32];
  std::snprintf(text, sizeof text, "(%d, %d, %d)", c[0], c[1], c[2]);
  return text;
}

void print_terms(const render::IlluminationTerms& t, const char* indent) {
  std::printf("%sposition %s (eye space)\n", indent, vec(t.position).c_str());
  std::printf("%sN %s  V %s\n", indent, vec(t.normal).c_str(), vec(t.to_viewer).c_str());
  std::printf("%semission %s\n", indent, vec(t.emission).c_str());
  std::printf("%sglobal ambient %s\n", indent, vec(t.global_ambient).c_str());
  for (std::size_t i = 0; i < t.lights.size(); ++i) {
    const render::LightTerms& l = t.lights[i];
    std::printf("%slight %zu: L %s  N.L %.6g", indent, i, vec(l.to_light).c_str(), double(l.n_dot_l));
    if (l.halfway != glm::vec3(0)) std::printf("  H %s  N.H %.6g", vec(l.halfway).c_str(), double(l.highlight));
    if (l.reflected != glm::vec3(0)) std::printf("  R %s  R.V %.6g", vec(l.reflected).c_str(), double(l.highlight));
    std::printf("\n%s  distance %.6g  attenuation %.6g  spot %.6g\n", indent, double(l.distance),
                double(l.attenuation), double(l.spot));
    std::printf("%s  ambient %s  diffuse %s  specular %s\n", indent, vec(l.ambient).c_str(), vec(l.diffuse).c_str(),
                vec(l.specular).c_str());
    std::printf("%s  attenuation x spot x sum %s\n", indent, vec(l.total).c_str());
  }
  std::printf("%sbefore clamping %s\n", indent, rgba(t.unclamped).c_str());
  std::printf("%safter clamping  %s\n", indent, rgba(t.color).c_str());
}

void print_text(const scene::PixelExplanation& e) {
  const render::PixelShade& shade = e.shade;
  std::printf("pixel %d,%d of %dx%d: %s (%s)", e.x, e.y, e.width, e.height, e.object_path.c_str(),
              e.object_type.c_str());
  if (e.material) std::printf(", material %u \"%s\"", *e.material, e.material_name.c_str());
  std::printf("\ntriangle %u of range %zu, vertices %u %u %u (provoking %u), %s face, depth %.6g\n",
              e.triangle.triangle, e.triangle.range, e.triangle.vertices[0], e.triangle.vertices[1],
              e.triangle.vertices[2], e.triangle.provoking, e.triangle.back_facing ? "back" : "front",
              double(e.triangle.depth));
  std::string shading;
  for (const auto& [name, value] : scene::shading_choices())
    if (value == shade.shading) shading = name;
  std::printf("shading %s, %s%s\n", shading.c_str(), shade.lit ? "lit" : "unlit",
              shade.two_sided_back ? " (back material, -N: two-sided lighting)" : "");
  if (shade.terms) {
    std::printf(shade.shading == render::Shading::phong ? "at the pixel:\n" : "the face's colour:\n");
    print_terms(*shade.terms, "  ");
  } else {
    for (std::size_t k = 0; k < 3; ++k) {
      const render::ShadedCorner& c = shade.corners[k];
      std::printf("vertex %u: weight %.6g, colour %s\n", c.vertex, double(e.triangle.weights[k]),
                  rgba(c.color).c_str());
      if (c.terms) print_terms(*c.terms, "  ");
    }
    std::printf("interpolated %s\n", rgba(shade.color).c_str());
  }
  std::printf("colour %s, in 8 bits %s; rendered %s%s\n", rgba(shade.color).c_str(), rgb8(e.explained).c_str(),
              rgb8(e.rendered).c_str(),
              e.textured  ? " (textured: the texture modulates the colour explained)"
              : e.blended ? " (translucent: blended over what lies behind)"
                          : "");
}

int run_explain(const ExplainArgs& args) {
  int x = 0, y = 0;
  if (Status s = parse_pixel(args.pixel, x, y); !s) return report(s.error(), exit_bad_input);
  scene::RenderOptions options;
  if (!args.size.empty()) {
    int width = 0, height = 0;
    if (Status s = parse_image_size(args.size, "--size", width, height); !s) return report(s.error(), exit_bad_input);
    options.width = width;
    options.height = height;
  }
  for (const auto& [name, shading] : scene::shading_choices())
    if (name == args.shading) options.shading = shading;
  if (Status s = apply_view_options(args.view, options); !s) return report(s.error(), exit_bad_input);
  auto scene = scene::load_scene(args.scene);
  if (!scene) return report(scene.error(), exit_bad_input);
  scene::PrepareOptions prepare;
  prepare.confine = args.confine;
  auto prepared = scene::prepare_scene(std::move(*scene), prepare);
  if (!prepared) return report(prepared.error(), exit_bad_input);
  auto explanation = scene::explain_pixel(*prepared, x, y, options);
  if (!explanation) return report(explanation.error(), exit_bad_input);
  if (args.json)
    std::printf("%s\n", scene::explanation_json(*explanation).c_str());
  else
    print_text(*explanation);
  return exit_ok;
}

const bool registered = register_command(
    {"explain", "Explain one pixel of a scene: the illumination equation's terms there",
     [](CLI::App& app) -> std::function<int()> {
       auto args = std::make_shared<ExplainArgs>();
       app.add_option("scene", args->scene, "Scene file (JSON, see docs/scene-format.md)")->required();
       app.add_option("--pixel", args->pixel, "The pixel X,Y: column and row from the top-left corner")->required();
       app.add_option("--size", args->size, "Image size WIDTHxHEIGHT, overriding the scene's")->check(non_empty());
       std::vector<std::string> shadings;
       for (const auto& choice : scene::shading_choices()) shadings.push_back(choice.first);
       app.add_option("--shading", args->shading, "Shading for every object: " + scene::join_choices(shadings))
           ->check(CLI::IsMember(shadings));
       add_view_options(app, args->view);
       app.add_flag("--json", args->json, "Print one JSON object instead of text");
       app.add_flag("--confine", args->confine, "Read nothing outside the scene file's folder (as glint render's)");
       app.footer(
           "The picture is drawn as glint render draws it, without supersampling; the explained colour and the "
           "pixel written are both printed. See docs/explain.md.\n"
           "Memory: about 9 bytes per pixel, colour and depth of one sample (1920x1080: 19 MB), plus the scene's "
           "meshes and textures");
       return [args] { return run_explain(*args); };
     }});

}  // namespace
}  // namespace glint::cli
