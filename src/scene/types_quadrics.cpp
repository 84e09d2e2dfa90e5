// The GLU quadric object types: sphere, cylinder, disk, partialDisk.
#include <string>

#include <glint/geometry/quadrics.h>

#include "builtin_types.h"

namespace glint::scene {
namespace {

using geometry::DrawStyle;
using geometry::NormalMode;
using geometry::Orientation;
using geometry::QuadricStyle;

// Accepted tessellation counts; GLU itself draws at most 239 slices.
constexpr double max_count = 100000;

std::vector<ParamSpec> with_style(std::vector<ParamSpec> params) {
  params.push_back(choice_param<DrawStyle>("style", "fill",
                                           {{"fill", DrawStyle::fill},
                                            {"line", DrawStyle::line},
                                            {"point", DrawStyle::point},
                                            {"silhouette", DrawStyle::silhouette}},
                                           "gluQuadricDrawStyle"));
  params.push_back(choice_param<NormalMode>(
      "normals", "smooth", {{"smooth", NormalMode::smooth}, {"flat", NormalMode::flat}, {"none", NormalMode::none}},
      "gluQuadricNormals"));
  params.push_back(choice_param<Orientation>("orientation", "outside",
                                             {{"outside", Orientation::outside}, {"inside", Orientation::inside}},
                                             "gluQuadricOrientation"));
  params.push_back({"texture", ParamKind::boolean, false, 0, 0, false, {}, {}, "gluQuadricTexture"});
  return params;
}

QuadricStyle style_of(const ParamValues& v) {
  QuadricStyle style;
  style.draw = v.choice<DrawStyle>("style");
  style.normals = v.choice<NormalMode>("normals");
  style.orientation = v.choice<Orientation>("orientation");
  style.texture = v.boolean("texture");
  return style;
}

ParamSpec count(const std::string& name, double default_value, double min, const std::string& help) {
  return {name, ParamKind::integer, default_value, min, max_count, false, {}, {}, help};
}
ParamSpec length(const std::string& name, double default_value, const std::string& help, bool positive = false) {
  return {name, ParamKind::number, default_value, 0, 1e12, positive, {}, {}, help};
}

Status check_budget(std::size_t vertices, const std::string& key) {
  if (vertices > max_object_vertices)
    return make_error("would generate " + std::to_string(vertices) + " vertices, over the limit of " +
                          std::to_string(max_object_vertices),
                      key);
  return {};
}

int glu_slices(std::int64_t slices) { return int(std::min<std::int64_t>(slices, geometry::glu_max_slices)); }

}  // namespace

void register_quadric_types(TypeRegistry& registry) {
  registry.add({"sphere", "gluSphere: a sphere around the z axis",
                with_style({length("radius", 1, "radius"), count("slices", 32, 2, "subdivisions around the z axis"),
                            count("stacks", 16, 1, "subdivisions along the z axis")}),
                [](const ParamValues& v, BuildContext& ctx) -> Result<geometry::Mesh> {
                  return geometry::glu_sphere(v.number("radius"), glu_slices(v.integer("slices")),
                                              glu_slices(v.integer("stacks")), style_of(v), ctx.current_normal);
                }});
  registry.add({"cylinder", "gluCylinder: a tapered tube along +z from the base to the top",
                with_style({length("baseRadius", 1, "radius at z = 0"), length("topRadius", 1, "radius at z = height"),
                            length("height", 1, "length along z"), count("slices", 32, 2, "subdivisions around z"),
                            count("stacks", 1, 1, "subdivisions along z")}),
                [](const ParamValues& v, BuildContext& ctx) -> Result<geometry::Mesh> {
                  const auto slices = std::size_t(glu_slices(v.integer("slices")));
                  const auto stacks = std::size_t(v.integer("stacks"));
                  GLINT_TRY(check_budget((slices + 1) * (stacks + 1) * 2, "stacks"));
                  if (v.number("baseRadius") == v.number("topRadius") && v.number("height") == 0)
                    return make_error("a cylinder of height 0 with equal radii is empty (GLU refuses it)", "height");
                  return geometry::glu_cylinder(v.number("baseRadius"), v.number("topRadius"), v.number("height"),
                                                int(slices), int(stacks), style_of(v), ctx.current_normal);
                }});
  auto disk_params = [](bool partial) {
    std::vector<ParamSpec> p = {
        length("innerRadius", 0, "radius of the hole"), length("outerRadius", 1, "outer radius", true),
        count("slices", 32, 2, "subdivisions around z"), count("loops", 1, 1, "concentric rings")};
    if (partial) {
      p.push_back({"startAngle", ParamKind::number, 0, -1e6, 1e6, false, {}, {}, "degrees clockwise from +y"});
      p.push_back({"sweepAngle", ParamKind::number, 90, -1e6, 1e6, false, {}, {}, "degrees swept"});
    }
    return with_style(p);
  };
  auto build_disk = [](bool partial) {
    return [partial](const ParamValues& v, BuildContext& ctx) -> Result<geometry::Mesh> {
      const auto slices = std::size_t(glu_slices(v.integer("slices")));
      const auto loops = std::size_t(v.integer("loops"));
      GLINT_TRY(check_budget((slices + 2) * (loops + 1) * 2, "loops"));
      if (v.number("innerRadius") > v.number("outerRadius"))
        return make_error("innerRadius must not exceed outerRadius", "innerRadius");
      return geometry::glu_partial_disk(v.number("innerRadius"), v.number("outerRadius"), int(slices), int(loops),
                                        partial ? v.number("startAngle") : 0.0,
                                        partial ? v.number("sweepAngle") : 360.0, style_of(v), ctx.current_normal);
    };
  };
  registry.add({"disk", "gluDisk: a flat ring in the z = 0 plane", disk_params(false), build_disk(false)});
  registry.add(
      {"partialDisk", "gluPartialDisk: a sector of a ring in the z = 0 plane", disk_params(true), build_disk(true)});
}

}  // namespace glint::scene
