// The `terrain` object type: a fractal heightfield (include/glint/terrain/terrain.h)
// as a coloured landscape mesh with water, lit by the scene's lights.
#include <glint/terrain/terrain.h>
#include <glint/terrain/terrain_mesh.h>

#include "builtin_types.h"

namespace glint::scene {
namespace {

enum class ShapeKind { none, cone, ridge };

ParamSpec number(const std::string& name, double default_value, double min, double max, const std::string& help,
                 bool min_exclusive = false) {
  return {name, ParamKind::number, default_value, min, max, min_exclusive, {}, {}, help};
}

Result<terrain::TerrainOptions> terrain_options(const ParamValues& v) {
  terrain::TerrainOptions options;
  options.method = v.choice<terrain::TerrainMethod>("method");
  options.dimension = v.number("dimension");
  options.size = int(v.integer("size"));
  options.seed = std::uint64_t(v.integer("seed"));
  options.frequency = v.number("frequency");
  options.lacunarity = v.number("lacunarity");
  options.octaves = int(v.integer("octaves"));
  const auto shape = v.choice<ShapeKind>("shape");
  if (shape == ShapeKind::cone) options.shape = terrain::cone_shape(v.number("shapeHeight"));
  if (shape == ShapeKind::ridge) options.shape = terrain::ridge_shape(v.number("shapeHeight"));
  const Json& controls = v.json("controls");
  if (!(controls.is_array() && controls.empty())) {
    if (shape != ShapeKind::none) return make_error("give either a shape or control heights, not both", "controls");
    // Rows of control heights, the first row at y = 0.
    auto bad = [] {
      return make_error("expected rows of numbers of equal length, e.g. [[0, 1, 0], [1, 3, 1], [0, 1, 0]]", "controls");
    };
    if (!controls.is_array() || controls.size() < 2) return bad();
    for (const Json& row : controls) {
      if (!row.is_array() || row.size() != controls.front().size() || row.size() < 2) return bad();
      for (const Json& value : row) {
        if (!value.is_number()) return bad();
        options.shape.controls.push_back(value.get<double>());
      }
    }
    options.shape.rows = int(controls.size());
    options.shape.columns = int(controls.front().size());
  }
  return options;
}

}  // namespace

void register_terrain_types(TypeRegistry& registry) {
  Choices<terrain::TerrainMethod> methods;
  for (auto method : {terrain::TerrainMethod::fbm, terrain::TerrainMethod::spectral, terrain::TerrainMethod::midpoint,
                      terrain::TerrainMethod::diamond_square, terrain::TerrainMethod::triangles})
    methods.emplace_back(terrain::terrain_method_name(method), method);
  registry.add(
      {"terrain",
       "a fractal landscape of dimension D (2 < D < 3) over [-extent/2, extent/2]^2, z up, with water and snow",
       {choice_param<terrain::TerrainMethod>("method", "fbm", methods, "the generator"),
        number("dimension", 2.15, 2, 3, "the surface's fractal dimension D = 3 - H", true),
        {"size",
         ParamKind::integer,
         257,
         2,
         4097,
         false,
         {},
         {},
         "samples per side (2^k + 1 for the displacement methods)"},
        {"seed", ParamKind::integer, 1, 0, 9007199254740992.0, false, {}, {}, "the random seed"},
        number("frequency", 1, 0, 1e6, "fbm: the first octave's cycles per terrain width", true),
        number("lacunarity", 2, 1, 16, "fbm: the frequency ratio of successive octaves", true),
        {"octaves",
         ParamKind::integer,
         0,
         0,
         30,
         false,
         {},
         {},
         "fbm: octaves (0: down to a wavelength of one sample)"},
        choice_param<ShapeKind>("shape", "none",
                                {{"none", ShapeKind::none}, {"cone", ShapeKind::cone}, {"ridge", ShapeKind::ridge}},
                                "the coarse shape the fractal detail refines"),
        number("shapeHeight", 0.5, 0, 1e6, "the shape's peak, in the fractal's units (amplitude 0.25)"),
        {"controls",
         ParamKind::json,
         Json::array(),
         0,
         0,
         false,
         {},
         {},
         "control heights as rows of numbers (the first row at y = 0), refined by the fractal"},
        number("extent", 1, 0, 1e9, "the side of the square the terrain covers", true),
        number("heightScale", 0.2, 0, 1e9, "z of the highest point (heights are normalised to [0, 1])"),
        number("seaLevel", 0.3, 0, 0.999, "the fraction of the terrain under water"),
        number("snowLine", 0.9, 0, 1, "the fraction of the terrain below the snow line", true)},
       [](const ParamValues& v, BuildContext& context) -> Result<geometry::Mesh> {
         auto options = terrain_options(v);
         if (!options) return options.error();
         terrain::TerrainLook look;
         look.extent = v.number("extent");
         look.height_scale = v.number("heightScale");
         look.sea_level = v.number("seaLevel");
         look.snow_line = v.number("snowLine");
         GLINT_TRY(terrain::validate_terrain_look(look));
         auto field = terrain::generate_terrain(*options, int(context.threads), context.cancel);
         if (!field) return field.error();
         if (context.cancel == nullptr) return std::move(terrain::terrain_model(*field, look).mesh);
         auto model = terrain::terrain_model(*field, look, *context.cancel);
         if (!model) return model.error();
         return std::move(model->mesh);
       }});
}

}  // namespace glint::scene
