// The `mesh` object type: a model file (OBJ through glint's reader, other
// formats through Assimp), optionally fitted into the unit cube.
#include <algorithm>
#include <filesystem>

#include <glm/common.hpp>

#include <glint/core/input_file.h>
#include <glint/core/text.h>
#include <glint/io/model.h>

#include "builtin_types.h"

namespace glint::scene {

void register_mesh_types(TypeRegistry& registry) {
  registry.add({"mesh",
                "a model file (Wavefront OBJ, or any format Assimp reads), relative to the scene",
                {{"file", ParamKind::string, nullptr, 0, 0, false, {}, {}, "the model file"},
                 {"fit",
                  ParamKind::boolean,
                  false,
                  0,
                  0,
                  false,
                  {},
                  {},
                  "scale and centre the model into the unit cube [-0.5, 0.5]^3"}},
                [](const ParamValues& v, BuildContext& ctx) -> Result<geometry::Mesh> {
                  const std::filesystem::path file(v.string("file"));
                  const std::filesystem::path path =
                      file.is_absolute() ? file : std::filesystem::path(ctx.base_dir) / file;
                  if (!ctx.confine_to.empty() && !is_inside_folder(path.string(), ctx.confine_to))
                    return make_error(double_quoted_excerpt(file.string(), 1000) + " " +
                                          outside_confinement(ctx.confine_to, ctx.base_dir, "the scene's folder"),
                                      "file");
                  io::LoadOptions load;
                  load.confine = !ctx.confine_to.empty();
                  load.confine_root = ctx.confine_to;
                  auto model = io::load_model(path.string(), load);
                  if (!model) return with_location(model.error(), "file");
                  geometry::Mesh mesh = std::move(model->mesh);
                  if (mesh.positions.size() > max_object_vertices)
                    return make_error("the model has " + std::to_string(mesh.positions.size()) +
                                          " vertices, over the limit of " + std::to_string(max_object_vertices),
                                      "file");
                  if (v.boolean("fit") && !mesh.positions.empty()) {
                    glm::vec3 low = mesh.positions[0], high = mesh.positions[0];
                    for (const glm::vec3& p : mesh.positions) {
                      low = glm::min(low, p);
                      high = glm::max(high, p);
                    }
                    const glm::vec3 extent = high - low;
                    const float largest = std::max({extent.x, extent.y, extent.z});
                    const float scale = largest > 0 ? 1.0f / largest : 1.0f;
                    const glm::vec3 centre = (low + high) * 0.5f;
                    for (glm::vec3& p : mesh.positions) p = (p - centre) * scale;
                  }
                  return mesh;
                }});
}

}  // namespace glint::scene
