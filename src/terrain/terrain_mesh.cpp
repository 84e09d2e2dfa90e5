// Heightfields as meshes and colour maps.
#include <glint/terrain/terrain_mesh.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include <glint/core/parallel.h>

namespace glint::terrain {
namespace {

glm::vec3 mix(const glm::vec3& a, const glm::vec3& b, float t) { return a + (b - a) * std::clamp(t, 0.0f, 1.0f); }

// Unit normal of the triangle abc, counter-clockwise seen from its front.
glm::vec3 unit_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float length = glm::length(n);
  return length > 0 ? n / length : glm::vec3(0);
}

bool stopped(const std::atomic<bool>* cancel) { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }

// heightfield_mesh; once *cancel is set the rows not yet started are left alone.
geometry::Mesh grid_mesh(const Heightfield& field, double extent, double height_scale,
                         const std::vector<glm::vec4>& colors, const std::atomic<bool>* cancel) {
  geometry::Mesh mesh;
  const int w = field.width, h = field.height;
  if (w < 2 || h < 2) return mesh;
  const std::size_t count = std::size_t(w) * std::size_t(h);
  mesh.positions.resize(count);
  mesh.normals.resize(count);
  mesh.texcoords.resize(count);
  const float dx = float(extent / (w - 1)), dy = float(extent / (h - 1));
  // Row 0 is the north edge (largest y), so the mesh seen from above looks
  // like the heightmap image.
  auto position = [&](int x, int y) {
    return glm::vec3(float(x) * dx, float(extent) - float(y) * dy, float(height_scale) * field.at(x, y));
  };
  parallel_for(std::size_t(h), 0, [&](std::size_t row) {
    if (stopped(cancel)) return;
    const int y = int(row);
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      mesh.positions[i] = position(x, y);
      mesh.texcoords[i] = {float(x) / float(w - 1), 1.0f - float(y) / float(h - 1)};
      // The average of the (up to six) adjacent triangles' unit normals; each
      // grid square is split along its (+1, +1) diagonal in sample steps.
      glm::vec3 sum(0);
      const glm::vec3 p = position(x, y);
      if (x > 0 && y > 0) {
        sum += unit_normal(position(x - 1, y - 1), position(x - 1, y), p);
        sum += unit_normal(position(x - 1, y - 1), p, position(x, y - 1));
      }
      if (x + 1 < w && y + 1 < h) {
        sum += unit_normal(p, position(x, y + 1), position(x + 1, y + 1));
        sum += unit_normal(p, position(x + 1, y + 1), position(x + 1, y));
      }
      if (x > 0 && y + 1 < h) sum += unit_normal(position(x - 1, y), position(x, y + 1), p);
      if (x + 1 < w && y > 0) sum += unit_normal(position(x, y - 1), p, position(x + 1, y));
      const float length = glm::length(sum);
      mesh.normals[i] = length > 0 ? sum / length : glm::vec3(0, 0, 1);
    }
  });
  if (colors.size() == count) mesh.colors = colors;
  mesh.indices.resize(std::size_t(w - 1) * std::size_t(h - 1) * 6);
  parallel_for(std::size_t(h - 1), 0, [&](std::size_t row) {
    if (stopped(cancel)) return;
    std::uint32_t* out = mesh.indices.data() + row * std::size_t(w - 1) * 6;
    for (int x = 0; x + 1 < w; ++x) {
      const auto a = std::uint32_t(row * std::size_t(w) + std::size_t(x));
      const std::uint32_t b = a + 1, d = a + std::uint32_t(w), c = d + 1;
      const std::uint32_t triangle_pair[6] = {a, d, c, a, c, b};
      std::copy(triangle_pair, triangle_pair + 6, out + std::size_t(x) * 6);
    }
  });
  mesh.ranges.push_back({geometry::Primitive::triangles, 0, std::uint32_t(mesh.indices.size()), 0});
  return mesh;
}

// terrain_colors; once *cancel is set the rows not yet started are left alone.
std::vector<glm::vec4> elevation_colors(const Heightfield& field, float sea_level, float snow_line, double extent,
                                        double height_scale, const std::atomic<bool>* cancel) {
  const glm::vec3 shallow(0.16f, 0.44f, 0.68f), deep(0.02f, 0.09f, 0.32f);
  const glm::vec3 sand(0.78f, 0.72f, 0.52f), grass(0.27f, 0.52f, 0.19f), forest(0.13f, 0.33f, 0.12f);
  const glm::vec3 rock(0.46f, 0.41f, 0.36f), snow(0.94f, 0.95f, 0.97f);
  const int w = field.width, h = field.height;
  std::vector<glm::vec4> colors(std::size_t(w) * std::size_t(h));
  if (w < 2 || h < 2) return colors;
  const float lowest = *std::min_element(field.heights.begin(), field.heights.end());
  const float depth_range = std::max(sea_level - lowest, 1e-12f);
  const float land_range = std::max(snow_line - sea_level, 1e-12f);
  const double spacing = extent / (w - 1);
  parallel_for(std::size_t(h), 0, [&](std::size_t row) {
    if (stopped(cancel)) return;
    const int y = int(row);
    for (int x = 0; x < w; ++x) {
      const float height = field.at(x, y);
      glm::vec3 color;
      if (height < sea_level) {
        color = mix(shallow, deep, (sea_level - height) / depth_range * 1.5f);
      } else {
        const float t = (height - sea_level) / land_range;
        color = t < 0.03f  ? sand
                : t < 0.4f ? mix(grass, forest, (t - 0.03f) / 0.37f)
                : t < 1.0f ? mix(forest, rock, (t - 0.4f) / 0.3f)
                           : mix(rock, snow, (t - 1.0f) / 0.05f);
        // Steep slopes are bare rock (below the snow line).
        const float gx = float(height_scale) * (field.at(std::min(x + 1, w - 1), y) - field.at(std::max(x - 1, 0), y));
        const float gy = float(height_scale) * (field.at(x, std::min(y + 1, h - 1)) - field.at(x, std::max(y - 1, 0)));
        const float slope = std::sqrt(gx * gx + gy * gy) / float(2 * spacing);
        if (t >= 0.03f && t < 1.0f) color = mix(color, rock, (slope - 1.0f) / 0.5f);
      }
      colors[std::size_t(y) * std::size_t(w) + std::size_t(x)] = glm::vec4(color, 1);
    }
  });
  return colors;
}

// terrain_model; once *cancel is set its stages and rows not yet started are left undone.
TerrainModel landscape(const Heightfield& field, const TerrainLook& look, const std::atomic<bool>* cancel) {
  TerrainModel model;
  model.sea_height = look.sea_level > 0 ? height_quantile(field, look.sea_level)
                                        : *std::min_element(field.heights.begin(), field.heights.end());
  model.snow_height = std::max(height_quantile(field, look.snow_line), model.sea_height);
  if (stopped(cancel)) return model;
  model.colors = elevation_colors(field, model.sea_height, model.snow_height, look.extent, look.height_scale, cancel);
  if (stopped(cancel)) return model;
  model.mesh = grid_mesh(look.sea_level > 0 ? flooded(field, model.sea_height) : field, look.extent,
                         look.height_scale, model.colors, cancel);
  const float half = float(look.extent / 2);
  for (glm::vec3& p : model.mesh.positions) p -= glm::vec3(half, half, 0);
  return model;
}

}  // namespace

geometry::Mesh heightfield_mesh(const Heightfield& field, double extent, double height_scale,
                                const std::vector<glm::vec4>& colors) {
  return grid_mesh(field, extent, height_scale, colors, nullptr);
}

std::vector<glm::vec4> terrain_colors(const Heightfield& field, float sea_level, float snow_line, double extent,
                                      double height_scale) {
  return elevation_colors(field, sea_level, snow_line, extent, height_scale, nullptr);
}

Status validate_terrain_look(const TerrainLook& look) {
  if (!(look.extent > 0) || look.extent > 1e9) return make_error("must be in (0, 1e9]", "extent");
  if (!(look.height_scale >= 0) || look.height_scale > 1e9) return make_error("must be in [0, 1e9]", "heightScale");
  if (!(look.sea_level >= 0 && look.sea_level < 1))
    return make_error("must be in [0, 1) (the fraction of the terrain under water)", "seaLevel");
  if (!(look.snow_line > 0 && look.snow_line <= 1))
    return make_error("must be in (0, 1] (the fraction of the terrain below the snow line)", "snowLine");
  return {};
}

TerrainModel terrain_model(const Heightfield& field, const TerrainLook& look) {
  return landscape(field, look, nullptr);
}

Result<TerrainModel> terrain_model(const Heightfield& field, const TerrainLook& look,
                                   const std::atomic<bool>& cancel) {
  TerrainModel model = landscape(field, look, &cancel);
  if (cancel.load()) return make_error("cancelled");
  return model;
}

}  // namespace glint::terrain
