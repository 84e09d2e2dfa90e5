// The colour figures of the course: the RGB and CMY colour cubes and the
// visible spectrum with its seven bands.
#include <glint/color/spectrum.h>

#include "builtin_types.h"

namespace glint::scene {
namespace {

using geometry::Mesh;
using geometry::Primitive;

enum class ColorModel { rgb, cmy };

// The cube's corners as coordinates in the model, and their names: in RGB
// the corner (1, 0, 0) is red; in CMY it is cyan, and (1, 1, 1) is black.
struct Corner {
  glm::vec3 coordinates;
  const char* rgb_name;
  const char* cmy_name;
};
constexpr Corner corners[8] = {
    {{0, 0, 0}, "K", "W"}, {{1, 0, 0}, "R", "C"}, {{0, 1, 0}, "G", "M"}, {{0, 0, 1}, "B", "Y"},
    {{0, 1, 1}, "C", "R"}, {{1, 0, 1}, "M", "G"}, {{1, 1, 0}, "Y", "B"}, {{1, 1, 1}, "W", "K"},
};

Result<Mesh> color_cube(const ParamValues& v, BuildContext& ctx) {
  const bool cmy = v.choice<ColorModel>("model") == ColorModel::cmy;
  const auto size = float(v.number("size"));
  // A vertex's colour is its coordinates in the model: RGB directly, CMY as (1 - C, 1 - M, 1 - Y).
  auto color_of = [&](const glm::vec3& c) { return cmy ? glm::vec4(1.0f - c, 1) : glm::vec4(c, 1); };
  auto position_of = [&](const glm::vec3& c) { return (c - 0.5f) * size; };
  Mesh mesh;
  mesh.begin(Primitive::quads);
  // Each face: the axis it is perpendicular to, its side, counter-clockwise from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      const glm::vec2 square[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        const glm::vec2 q = side == 1 ? square[k] : square[3 - k];
        glm::vec3 c(0);
        c[axis] = float(side);
        c[u] = q.x;
        c[w] = q.y;
        glm::vec3 normal(0);
        normal[axis] = side == 1 ? 1.0f : -1.0f;
        mesh.add_vertex(position_of(c), normal);
        mesh.colors.push_back(color_of(c));
      }
    }
  }
  if (v.boolean("labels")) {
    for (const Corner& corner : corners) {
      // Just outside the corner, along the diagonal from the centre.
      const glm::vec3 p = position_of(corner.coordinates) * 1.18f;
      ctx.labels.push_back({p, cmy ? corner.cmy_name : corner.rgb_name, {1, 1, 1}});
    }
  }
  return mesh;
}

Result<Mesh> spectrum(const ParamValues& v, BuildContext& ctx) {
  const double from = v.number("from"), to = v.number("to");
  if (!(from < to))
    return make_error("expected from < to, got " + std::to_string(from) + " and " + std::to_string(to), "to");
  const auto length = float(v.number("length")), height = float(v.number("height"));
  auto x_of = [&](double nm) { return float((nm - from) / (to - from) - 0.5) * length; };
  Mesh mesh;
  mesh.begin(Primitive::quad_strip);
  const int steps = int(std::ceil(to - from));
  for (int i = 0; i <= steps; ++i) {
    const double nm = std::min(to, from + i);
    auto color = color::wavelength_to_color(nm);
    if (!color) return color.error();
    const glm::vec4 rgb(float(color->rgb.r), float(color->rgb.g), float(color->rgb.b), 1);
    for (float y : {-height / 2, height / 2}) {
      mesh.add_vertex({x_of(nm), y, 0}, {0, 0, 1});
      mesh.colors.push_back(rgb);
    }
  }
  if (v.boolean("bands")) {
    // A tick at each band boundary, and each band's name under its middle.
    mesh.begin(Primitive::lines);
    const glm::vec4 tick_color(1, 1, 1, 1);
    for (const color::BandRange& band : color::course_bands()) {
      for (double nm : {band.min_nm, band.max_nm}) {
        if (nm < from || nm > to) continue;
        for (float y : {-height / 2 - height * 0.15f, height / 2}) {
          mesh.add_vertex({x_of(nm), y, 0}, {0, 0, 1});
          mesh.colors.push_back(tick_color);
        }
      }
      const double middle = (band.min_nm + band.max_nm) / 2;
      if (middle >= from && middle <= to)
        ctx.labels.push_back({{x_of(middle), -height / 2 - height * 0.45f, 0}, std::string(band.name), {1, 1, 1}});
    }
    for (double nm = std::ceil(from / 100) * 100; nm <= to; nm += 100)
      ctx.labels.push_back({{x_of(nm), height / 2 + height * 0.3f, 0}, std::to_string(int(nm)), {0.8f, 0.8f, 0.8f}});
  }
  return mesh;
}

}  // namespace

void register_color_types(TypeRegistry& registry) {
  ObjectType cube{
      "colorCube",
      "the RGB or CMY colour cube: vertex colours are their coordinates, corners labelled",
      {choice_param<ColorModel>("model", "rgb", {{"rgb", ColorModel::rgb}, {"cmy", ColorModel::cmy}}, "colour model"),
       {"size", ParamKind::number, 1, 0, 1e6, true, {}, {}, "edge length"},
       {"labels", ParamKind::boolean, true, 0, 0, false, {}, {}, "label the eight corners"}},
      color_cube};
  cube.unlit = true;
  registry.add(cube);
  ObjectType strip{"spectrum",
                   "the visible spectrum as a strip along x, with the course's seven bands marked",
                   {{"from", ParamKind::number, 380, 380, 780, false, {}, {}, "shortest wavelength, nm"},
                    {"to", ParamKind::number, 780, 380, 780, false, {}, {}, "longest wavelength, nm"},
                    {"length", ParamKind::number, 2, 0, 1e6, true, {}, {}, "strip length along x"},
                    {"height", ParamKind::number, 0.4, 0, 1e6, true, {}, {}, "strip height along y"},
                    {"bands", ParamKind::boolean, true, 0, 0, false, {}, {}, "mark and name the seven bands"}},
                   spectrum};
  strip.unlit = true;
  registry.add(strip);
}

}  // namespace glint::scene
