// glint.read_model, glint.mesh and glint.write_mesh: a model's arrays are views
// of the mesh glint built (no copy), kept alive by the Model that owns it.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glint/geometry/export.h>
#include <glint/geometry/mesh.h>
#include <glint/geometry/normals.h>
#include <glint/io/model.h>
#include <glint/scene/params.h>
#include <glint/scene/registry.h>

#include "arrays.h"

namespace glint::python {
namespace {

struct Model {
  geometry::Mesh mesh;
  std::string name;  // the material name `glint mesh` writes: the object type's
  std::vector<std::string> warnings;
};

// A (rows, columns) float32 view of a vector of GLM vectors, owned by `owner`.
template <class Vec>
py::array_t<float> view(const std::vector<Vec>& values, py::handle owner) {
  constexpr py::ssize_t columns = Vec::length();
  return py::array_t<float>({static_cast<py::ssize_t>(values.size()), columns},
                            reinterpret_cast<const float*>(values.data()), owner);
}

const char* primitive_name(geometry::Primitive type) {
  static constexpr const char* names[] = {"points",         "lines",        "line_strip", "line_loop",  "triangles",
                                          "triangle_strip", "triangle_fan", "quads",      "quad_strip", "polygon"};
  return names[static_cast<std::size_t>(type)];
}

py::list parts(const std::vector<geometry::MeshPart>& list) {
  py::list out;
  for (const auto& part : list)
    out.append(py::dict(py::arg("name") = part.name, py::arg("first_range") = part.first_range,
                        py::arg("range_count") = part.range_count));
  return out;
}

py::tuple rgb(const glm::vec3& c) { return py::make_tuple(c.r, c.g, c.b); }

py::list materials(const std::vector<geometry::MeshMaterial>& list) {
  py::list out;
  for (const auto& m : list) {
    py::dict maps;
    for (const auto& [key, map] : m.maps) maps[py::str(key)] = py::make_tuple(map.file, map.options);
    out.append(py::dict(py::arg("name") = m.name, py::arg("ambient") = rgb(m.ambient),
                        py::arg("diffuse") = rgb(m.diffuse), py::arg("specular") = rgb(m.specular),
                        py::arg("emission") = rgb(m.emission), py::arg("shininess") = m.shininess,
                        py::arg("opacity") = m.opacity, py::arg("illum") = m.illum, py::arg("maps") = maps));
  }
  return out;
}

std::shared_ptr<Model> read_model(const std::string& path) {
  Result<io::LoadedModel> loaded = make_error("not read");
  {
    py::gil_scoped_release unlocked;
    loaded = io::load_model(path);
  }
  io::LoadedModel model = take(std::move(loaded));
  return std::make_shared<Model>(Model{std::move(model.mesh), "", std::move(model.stats.warnings)});
}

// `glint mesh TYPE --PARAM VALUE ...` with the parameters as JSON text; errors
// name the parameter as a keyword (slices) where the CLI names a flag (--slices).
std::shared_ptr<Model> build_mesh(const std::string& type_name, const std::string& params_json, unsigned threads) {
  const scene::ObjectType* type = scene::builtin_types().find(type_name);
  if (type == nullptr) {
    std::string known;
    for (const std::string& name : scene::builtin_types().names()) known += (known.empty() ? "" : ", ") + name;
    throw py::value_error("unknown object type \"" + type_name + "\" (known: " + known + ")");
  }
  scene::Json object = scene::Json::parse(params_json);
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (const auto& p : type->params) known = known || p.name == key;
    if (!known) {
      std::string names;
      for (const auto& p : type->params) names += (names.empty() ? "" : ", ") + p.name;
      throw py::value_error(key + ": not a parameter of " + type_name +
                            " (its parameters: " + (names.empty() ? std::string("none") : names) + ")");
    }
  }
  object["type"] = type_name;
  auto params = scene::read_params(*type, object, "mesh", {"type"});
  if (!params) {
    Error error = params.error();
    if (error.where.rfind("mesh.", 0) == 0)
      error.where = error.where.substr(5);
    else if (error.where == "mesh")
      error.where.clear();
    raise(error);
  }
  Result<geometry::Mesh> mesh = make_error("not built");
  {
    py::gil_scoped_release unlocked;
    scene::BuildContext context;
    context.base_dir = ".";
    context.threads = threads;
    mesh = type->build(*params, context);
  }
  if (!mesh) raise(mesh.error());
  if (mesh->positions.size() > scene::max_object_vertices)
    throw py::value_error("the mesh has more than " + std::to_string(scene::max_object_vertices) + " vertices");
  return std::make_shared<Model>(Model{std::move(*mesh), type_name, {}});
}

// As `glint mesh ... -o PATH` writes: .obj (with its .mtl), .ply, .stl or .svg.
void write_mesh(const std::string& path, const Model& model, bool ascii) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".svg")
    throw py::value_error("write_mesh: the path must end in .obj, .ply, .stl or .svg, got \"" + path + "\"");
  py::gil_scoped_release unlocked;
  const geometry::Mesh& mesh = model.mesh;
  if (ext == ".obj") {
    geometry::MeshMaterial material;
    material.name = model.name;
    check(geometry::write_obj(path, mesh, std::filesystem::path(path).stem().string() + ".mtl", material));
  } else if (ext == ".ply") {
    check(geometry::write_ply(path, mesh, ascii ? geometry::PlyFormat::ascii : geometry::PlyFormat::binary));
  } else if (ext == ".stl") {
    check(geometry::write_stl(path, mesh));
  } else {
    const auto lines = geometry::mesh_polylines(mesh);
    if (lines.empty()) throw py::value_error("write_mesh: SVG holds curves; this mesh drew no lines");
    check(geometry::write_svg(path, lines));
  }
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<Model, std::shared_ptr<Model>>(m, "Model",
                                            "A mesh: vertex arrays (views, no copy), faces, groups and materials")
      .def_property_readonly("vertices",
                             [](py::object self) { return view(self.cast<const Model&>().mesh.positions, self); })
      .def_property_readonly("normals",
                             [](py::object self) { return view(self.cast<const Model&>().mesh.normals, self); })
      .def_property_readonly("texcoords",
                             [](py::object self) { return view(self.cast<const Model&>().mesh.texcoords, self); })
      .def_property_readonly("colors",
                             [](py::object self) { return view(self.cast<const Model&>().mesh.colors, self); })
      .def_property_readonly("indices",
                             [](py::object self) {
                               const auto& indices = self.cast<const Model&>().mesh.indices;
                               return py::array_t<std::uint32_t>(static_cast<py::ssize_t>(indices.size()),
                                                                 indices.data(), self);
                             })
      .def_property_readonly(
          "faces",
          [](const Model& model) {
            std::vector<std::uint32_t> triangles = geometry::triangulate_ranges(model.mesh);
            const auto rows = static_cast<py::ssize_t>(triangles.size() / 3);
            return adopt(std::move(triangles), {rows, 3});
          },
          "Every polygon as triangles (M, 3) of vertex numbers (computed, a copy)")
      .def_property_readonly("ranges",
                             [](const Model& model) {
                               py::list out;
                               for (const auto& r : model.mesh.ranges)
                                 out.append(py::make_tuple(primitive_name(r.type), r.first, r.count, r.material));
                               return out;
                             })
      .def_property_readonly("groups", [](const Model& model) { return parts(model.mesh.groups); })
      .def_property_readonly("objects", [](const Model& model) { return parts(model.mesh.objects); })
      .def_property_readonly("materials", [](const Model& model) { return materials(model.mesh.materials); })
      .def_readonly("warnings", &Model::warnings)
      .def("__len__", [](const Model& model) { return model.mesh.positions.size(); });
  m.def("read_model", &read_model, py::arg("path"));
  m.def("_mesh", &build_mesh, py::arg("type"), py::arg("params_json"), py::arg("threads"));
  m.def("_write_mesh", &write_mesh, py::arg("path"), py::arg("model"), py::arg("ascii"));
}

}  // namespace glint::python
