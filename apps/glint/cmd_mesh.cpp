// glint mesh TYPE [--PARAM VALUE ...] -o OUT.{obj,ply,stl,svg} [--ascii] [--crease DEGREES] [--weighting W]
//   [--confine]
// Builds any scene object type with its parameters given as flags named like
// the scene keys, and writes the mesh exactly as the renderer would draw it.
#include <cctype>
#include <filesystem>
#include <memory>

#include <glint/geometry/export.h>
#include <glint/geometry/normals.h>
#include <glint/scene/registry.h>

#include "command.h"
#include "file_names.h"

namespace glint::cli {
namespace {

struct MeshArgs {
  std::string type;
  std::string output;
  bool ascii = false;
  double crease = -1;  // < 0: keep the type's own normals
  std::string weighting = "uniform";
  bool confine = false;
};

// "mesh.slices" (a parameter's path) -> "--slices".
Error as_flag_error(Error error) {
  const std::string prefix = "mesh.";
  if (error.where.rfind(prefix, 0) == 0)
    error.where = "--" + error.where.substr(prefix.size());
  else if (error.where == "mesh")
    error.where.clear();
  return error;
}

std::string types_footer() {
  std::string text = "\nTypes and their parameters (flags named like the scene keys):\n";
  for (const std::string& name : scene::builtin_types().names()) {
    const scene::ObjectType* type = scene::builtin_types().find(name);
    text += "  " + name + ":";
    for (const scene::ParamSpec& spec : type->params) text += " --" + spec.name;
    text += "\n";
  }
  return text;
}

int run_mesh(const MeshArgs& args, const std::vector<std::string>& extras) {
  const scene::ObjectType* type = scene::builtin_types().find(args.type);
  if (type == nullptr) {
    std::string known;
    for (const std::string& name : scene::builtin_types().names()) known += (known.empty() ? "" : ", ") + name;
    return report("unknown object type \"" + args.type + "\" (known: " + known + ")", exit_bad_input);
  }
  const std::string ext = extension_of(args.output);
  if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".svg")
    return report("-o: the output must end in .obj, .ply, .stl or .svg, got \"" + args.output + "\"", exit_bad_input);

  scene::Json object = {{"type", args.type}};
  for (std::size_t i = 0; i < extras.size(); ++i) {
    std::string flag = extras[i], value;
    if (flag.rfind("--", 0) != 0 || flag.size() < 3)
      return report("unexpected argument \"" + flag + "\"; parameters are given as --NAME VALUE", exit_bad_input);
    flag = flag.substr(2);
    if (const auto eq = flag.find('='); eq != std::string::npos) {
      value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
    } else if (i + 1 < extras.size()) {
      value = extras[++i];
    } else {
      return report("--" + flag + ": needs a value", exit_bad_input);
    }
    const scene::ParamSpec* spec = nullptr;
    for (const auto& p : type->params)
      if (p.name == flag) spec = &p;
    if (spec == nullptr) {
      std::string known;
      for (const auto& p : type->params) known += (known.empty() ? "--" : ", --") + p.name;
      return report("--" + flag + ": not a parameter of " + args.type +
                        " (its parameters: " + (known.empty() ? std::string("none") : known) + ")",
                    exit_bad_input);
    }
    if (object.contains(flag)) return report("--" + flag + ": given twice", exit_bad_input);
    auto json = scene::param_from_text(*spec, value);
    if (!json) return report(as_flag_error(json.error()), exit_bad_input);
    object[flag] = *json;
  }
  auto params = scene::read_params(*type, object, "mesh", {"type"});
  if (!params) return report(as_flag_error(params.error()), exit_bad_input);
  OutputSet outputs;
  if (Status s = reserve_outputs(outputs, {args.output, ext == ".obj" ? mtl_beside(args.output) : ""}); !s)
    return report(s.error(), exit_failure);
  scene::BuildContext context;
  context.base_dir = ".";
  // A model (the mesh type's --file) may read only what lies in its own folder.
  if (args.confine && args.type == "mesh") {
    const std::string folder = std::filesystem::path(params->string("file")).parent_path().string();
    context.confine_to = folder.empty() ? "." : folder;
  }
  auto mesh = type->build(*params, context);
  if (!mesh) {
    Error error = mesh.error();
    if (!error.where.empty()) error.where = "--" + error.where;
    return report(error, exit_bad_input);
  }
  if (mesh->positions.size() > scene::max_object_vertices)
    return report("the mesh has more than " + std::to_string(scene::max_object_vertices) + " vertices", exit_bad_input);

  geometry::Mesh out = std::move(*mesh);
  if (args.crease >= 0) {
    geometry::NormalOptions options;
    options.crease_angle_degrees = args.crease;
    options.weighting = args.weighting == "area"    ? geometry::NormalWeighting::area
                        : args.weighting == "angle" ? geometry::NormalWeighting::angle
                                                    : geometry::NormalWeighting::uniform;
    out = geometry::smooth_normals(out, options);
  }

  Status written;
  if (ext == ".obj") {
    geometry::MeshMaterial material;
    material.name = args.type;
    const std::string mtl = std::filesystem::path(args.output).stem().string() + ".mtl";
    written = geometry::write_obj(args.output, out, mtl, material);
  } else if (ext == ".ply") {
    written =
        geometry::write_ply(args.output, out, args.ascii ? geometry::PlyFormat::ascii : geometry::PlyFormat::binary);
  } else if (ext == ".stl") {
    written = geometry::write_stl(args.output, out);
    if (!written && written.error().what.find("no filled polygons") != std::string::npos)
      return report(written.error(), exit_bad_input);
  } else {
    const auto lines = geometry::mesh_polylines(out);
    if (lines.empty()) return report("-o: SVG holds curves; " + args.type + " drew no lines", exit_bad_input);
    written = geometry::write_svg(args.output, lines);
  }
  if (!written) return report(written.error(), exit_failure);
  if (Status committed = outputs.commit(); !committed) return report(committed.error(), exit_failure);
  return exit_ok;
}

const bool registered = register_command(
    {"mesh", "Build a shape (any scene object type) and write it as OBJ, PLY, STL or SVG",
     [](CLI::App& app) -> std::function<int()> {
       auto args = std::make_shared<MeshArgs>();
       app.add_option("type", args->type, "Object type, as in scene files (sphere, teapot, bezierSurface, ...)")
           ->required();
       app.add_option("-o,--output", args->output, "Output file: .obj (with .mtl), .ply, .stl or .svg")->required();
       app.add_flag("--ascii", args->ascii, "Write PLY as ASCII instead of binary");
       app.add_option("--crease", args->crease,
                      "Recompute vertex normals, smoothing across edges sharper than DEGREES (180: all smooth)")
           ->check(CLI::Range(0.0, 180.0));
       app.add_option("--weighting", args->weighting, "Recomputed normals: uniform, area or angle weighted")
           ->check(CLI::IsMember({"uniform", "area", "angle"}));
       app.add_flag("--confine", args->confine,
                    "With a model (mesh --file): read nothing outside the model's folder; a material library or "
                    "texture it names there is an error (for models from anyone)");
       app.allow_extras();
       app.footer(
           "Memory: about 160 bytes per vertex for .ply, .stl and .svg, 450 for .obj (terrain --size 2049, 4.2 M "
           "vertices: 0.7 and 1.9 GB; the 2^24-vertex limit: 2.7 and 7.5 GB)\n" +
           types_footer());
       CLI::App* self = &app;
       return [args, self] { return run_mesh(*args, self->remaining()); };
     }});

}  // namespace
}  // namespace glint::cli
