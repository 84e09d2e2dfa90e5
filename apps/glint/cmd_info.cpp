// glint info MODEL [--json]: what a model file holds, and what is wrong with it.

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include <glint/core/text.h>
#include <glint/io/model.h>

#include "command.h"
#include "option_checks.h"

namespace glint::cli {
namespace {

struct InfoOptions {
  std::string model;
  bool json = false;
  bool skip_bad = false;
  bool confine = false;
  unsigned threads = 0;
};

// Names and warnings come from the file: escaped, so that none can move the
// cursor or forge a line of this report.
std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + quoted_excerpt(name, 200);
  return out;
}

nlohmann::json to_json(const io::ModelStats& s) {
  nlohmann::json by_degree = nlohmann::json::object();
  for (const auto& [degree, count] : s.faces_by_degree) by_degree[std::to_string(degree)] = count;
  nlohmann::json bounds = nullptr;
  if (s.has_bounds) {
    bounds = {{"min", {s.bounds_min.x, s.bounds_min.y, s.bounds_min.z}},
              {"max", {s.bounds_max.x, s.bounds_max.y, s.bounds_max.z}}};
  }
  return {{"format", s.format},       {"vertices", s.vertices}, {"texcoords", s.texcoords},
          {"normals", s.normals},     {"faces", s.faces},       {"faces_by_degree", by_degree},
          {"triangles", s.triangles}, {"lines", s.lines},       {"line_segments", s.line_segments},
          {"points", s.points},       {"objects", s.objects},   {"groups", s.groups},
          {"materials", s.materials}, {"bounds", bounds},       {"warnings", s.warnings}};
}

std::string to_text(const std::string& file, const io::ModelStats& s) {
  std::ostringstream out;
  auto named = [&](const char* label, const std::vector<std::string>& names) {
    out << label << names.size() << (names.empty() ? "" : ": " + join(names)) << "\n";
  };
  out << "file         " << file << " (" << s.format << ")\n";
  out << "vertices     " << s.vertices << "\n";
  out << "texcoords    " << s.texcoords << "\n";
  out << "normals      " << s.normals << "\n";
  out << "faces        " << s.faces;
  std::string degrees;
  for (const auto& [degree, count] : s.faces_by_degree) {
    const std::string kind = (degree == 3   ? "triangle"
                              : degree == 4 ? "quad"
                                            : std::to_string(degree) + "-gon") +
                             std::string(count == 1 ? "" : "s");
    degrees += (degrees.empty() ? "" : ", ") + std::to_string(count) + " " + kind;
  }
  out << (degrees.empty() ? "" : " (" + degrees + ")") << "\n";
  out << "triangles    " << s.triangles << " after triangulation\n";
  out << "lines        " << s.lines << " (" << s.line_segments << " segments)\n";
  out << "points       " << s.points << "\n";
  named("objects      ", s.objects);
  named("groups       ", s.groups);
  named("materials    ", s.materials);
  if (s.has_bounds) {
    char text[160];
    std::snprintf(text, sizeof text, "bounds       (%g, %g, %g) to (%g, %g, %g)\n", s.bounds_min.x, s.bounds_min.y,
                  s.bounds_min.z, s.bounds_max.x, s.bounds_max.y, s.bounds_max.z);
    out << text;
  } else {
    out << "bounds       none (no vertices)\n";
  }
  out << "warnings     " << s.warnings.size() << "\n";
  for (const std::string& w : s.warnings) out << "  " << quoted_excerpt(w, 1000) << "\n";
  return out.str();
}

const bool registered = register_command({
    "info",
    "Show what a model file (OBJ, or any format Assimp reads) holds, and what is wrong with it",
    [](CLI::App& app) {
      auto options = std::make_shared<InfoOptions>();
      app.add_option("model", options->model, "The model file (.obj, .ply, .stl, .gltf, .fbx, .dae, .3ds, ...)")
          ->required();
      app.add_flag("--json", options->json, "Print one JSON object instead of text");
      app.add_flag(
          "--skip-bad", options->skip_bad,
          "Leave out bad elements (out-of-range indices, malformed numbers) with a warning instead of failing");
      app.add_flag("--confine", options->confine,
                   "Read nothing outside the model's folder: an MTL library, texture or other file the model "
                   "names there is an error (for models from anyone)");
      app.add_option("--threads", options->threads, "Threads for parsing OBJ (0 = all cores)")
          ->check(whole_number(0, 1024));
      app.footer("Memory: about the model file's size (a 1.1 GB OBJ of 4.2 M vertices: 1.1 GB).");
      return [options]() {
        io::LoadOptions load;
        load.obj.threads = options->threads;
        load.obj.on_bad_element = options->skip_bad ? io::BadElementPolicy::skip : io::BadElementPolicy::fail;
        load.confine = options->confine;
        Result<io::LoadedModel> model = io::load_model(options->model, load);
        if (!model) return report(model.error(), exit_bad_input);
        const io::ModelStats& stats = model->stats;
        if (options->json) {
          std::printf("%s\n", to_json(stats).dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
        } else {
          std::printf("%s", to_text(options->model, stats).c_str());
        }
        return exit_ok;
      };
    },
});

}  // namespace
}  // namespace glint::cli
