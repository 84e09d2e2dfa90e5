#pragma once
// Heightfields as landscapes: grid meshes with normals and texture
// coordinates, colours by elevation, and the look (extent, height scale,
// sea level, snow line) that turns a heightfield into a coloured model.

#include <atomic>
#include <vector>

#include <glm/vec4.hpp>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>
#include <glint/terrain/terrain.h>

namespace glint::terrain {

// The heightfield as a grid mesh over [0, extent]^2 in x and y with heights
// z = height_scale * h, smooth vertex normals (averaged over the adjacent
// triangles), texture coordinates over [0, 1]^2 and, when `colors` is not
// empty, one colour per sample.
geometry::Mesh heightfield_mesh(const Heightfield& field, double extent, double height_scale,
                                const std::vector<glm::vec4>& colors = {});

// Colours by elevation as the course suggests: water below `sea_level` in
// blues deepening with depth, then sand, grass, rock and snow above
// `snow_line` (both in height units); steep slopes show rock.
std::vector<glm::vec4> terrain_colors(const Heightfield& field, float sea_level, float snow_line, double extent,
                                      double height_scale);

// How a heightfield becomes a coloured landscape.
struct TerrainLook {
  double extent = 1;          // the mesh spans [-extent/2, extent/2]^2 in x and y
  double height_scale = 0.2;  // z = height_scale * height (heights are in [0, 1] when normalised)
  double sea_level = 0.3;     // the fraction of the terrain under water, in [0, 1)
  double snow_line = 0.9;     // the fraction of the terrain below the snow line, in (0, 1]
};

Status validate_terrain_look(const TerrainLook& look);

struct TerrainModel {
  float sea_height = 0;  // the heights at the two quantiles
  float snow_height = 0;
  std::vector<glm::vec4> colors;  // per sample, as terrain_colors
  geometry::Mesh mesh;            // flooded below sea level, centred, coloured, with texture coordinates
};

TerrainModel terrain_model(const Heightfield& field, const TerrainLook& look);

// The same, stopped once `cancel` is set (from any thread): the rows not yet
// coloured or meshed are left alone and the call returns "cancelled". An
// unset flag gives terrain_model's model, bit for bit.
Result<TerrainModel> terrain_model(const Heightfield& field, const TerrainLook& look,
                                   const std::atomic<bool>& cancel);

}  // namespace glint::terrain
