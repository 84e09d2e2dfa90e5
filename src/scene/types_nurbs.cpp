// NURBS object types, with GLU's conventions (gluNurbsCurve, gluNurbsSurface,
// gluPwlCurve trimming): knots validated as GLU validates them, homogeneous
// control points, tessellation by GLU's sampling methods measured in object units.
#include <string>

#include <glint/geometry/nurbs.h>

#include "builtin_types.h"
#include "types_geometry_json.h"

namespace glint::scene {
namespace {

using geometry::NurbsCurve;
using geometry::NurbsSurface;
using geometry::Sampling;
using geometry::SamplingMethod;

constexpr std::size_t max_points = 4096;  // control points per curve, or per side of a surface
constexpr std::size_t max_trim_points = 100000;

std::vector<ParamSpec> sampling_params() {
  return {
      choice_param<SamplingMethod>("sampling", "parametricError",
                                   {{"parametricError", SamplingMethod::parametric_error},
                                    {"pathLength", SamplingMethod::path_length},
                                    {"domainDistance", SamplingMethod::domain_distance}},
                                   "GLU_PARAMETRIC_ERROR, GLU_PATH_LENGTH or GLU_DOMAIN_DISTANCE"),
      {"tolerance",
       ParamKind::number,
       0.005,
       1e-9,
       1e12,
       false,
       {},
       {},
       "largest distance (parametricError) or edge length (pathLength), in object units"},
      {"steps", ParamKind::number, 100, 1e-9, 1e9, false, {}, {}, "samples per unit of parameter (domainDistance)"}};
}

Sampling sampling_of(const ParamValues& v) {
  Sampling s;
  s.method = v.choice<SamplingMethod>("sampling");
  s.tolerance = v.number("tolerance");
  s.u_step = s.v_step = v.number("steps");
  return s;
}

// The key a sampling limit's error names: the one the chosen method reads.
const char* sampling_key(const ParamValues& v) {
  return v.choice<SamplingMethod>("sampling") == SamplingMethod::domain_distance ? "steps" : "tolerance";
}

// Knot errors name the knots key; sampling limits name sampling_key's.
Error knot_error(const Error& e, const std::string& key) { return make_error(e.what, key); }

Result<geometry::Mesh> build_curve(const ParamValues& v, BuildContext&) {
  int dimension = 0;
  NurbsCurve curve;
  curve.order = int(v.integer("order"));
  auto points =
      geometry_json::points(v.json("controlPoints"), "controlPoints", 1, max_points, dimension, "control points");
  if (!points) return points.error();
  curve.points = std::move(*points);
  auto knots = geometry_json::numbers(v.json("knots"), "knots", max_points + geometry::glu_max_nurbs_order);
  if (!knots) return knots.error();
  curve.knots = std::move(*knots);
  if (Status valid = geometry::validate(curve); !valid) return knot_error(valid.error(), "knots");
  auto mesh = geometry::tessellate(curve, sampling_of(v));
  if (!mesh) return make_error(mesh.error().what, sampling_key(v));
  return mesh;
}

Result<std::vector<geometry::TrimLoop>> read_trim(const Json& value) {
  if (!value.is_array() || value.size() > 1000)
    return make_error("expected an array of trimming loops [[[u, v], ...], ...], got " + describe_json(value), "trim");
  std::vector<geometry::TrimLoop> loops;
  std::size_t total = 0;
  for (std::size_t k = 0; k < value.size(); ++k) {
    const std::string path = "trim[" + std::to_string(k) + "]";
    const Json& loop = value[k];
    if (!loop.is_array() || loop.size() < 4 || (total += loop.size()) > max_trim_points)
      return make_error("expected a closed loop of at least 4 points [u, v] (the last repeating the first), got " +
                            describe_json(loop),
                        path);
    geometry::TrimLoop out;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::string point_path = path + "[" + std::to_string(i) + "]";
      if (!loop[i].is_array() || loop[i].size() != 2)
        return make_error("expected a point [u, v], got " + describe_json(loop[i]), point_path);
      auto u = geometry_json::finite_number(loop[i][0], point_path + "[0]");
      if (!u) return u.error();
      auto w = geometry_json::finite_number(loop[i][1], point_path + "[1]");
      if (!w) return w.error();
      out.points.push_back({*u, *w});
    }
    loops.push_back(std::move(out));
  }
  if (Status valid = geometry::validate_trim(loops); !valid) return make_error(valid.error().what, "trim");
  return loops;
}

Result<geometry::Mesh> build_surface(const ParamValues& v, BuildContext&) {
  int dimension = 0;
  auto grid = geometry_json::grid(v.json("controlPoints"), "controlPoints", max_points, dimension);
  if (!grid) return grid.error();
  if (std::size_t(grid->rows) * std::size_t(grid->columns) > std::size_t{1} << 20)
    return make_error("at most 2^20 control points", "controlPoints");
  NurbsSurface s;
  s.order_u = int(v.integer("orderU"));
  s.order_v = int(v.integer("orderV"));
  s.count_u = grid->rows;
  s.count_v = grid->columns;
  s.points = std::move(grid->points);
  auto knots_u = geometry_json::numbers(v.json("knotsU"), "knotsU", max_points + geometry::glu_max_nurbs_order);
  if (!knots_u) return knots_u.error();
  auto knots_v = geometry_json::numbers(v.json("knotsV"), "knotsV", max_points + geometry::glu_max_nurbs_order);
  if (!knots_v) return knots_v.error();
  s.knots_u = std::move(*knots_u);
  s.knots_v = std::move(*knots_v);
  if (Status k = geometry::validate_knots(s.order_u, s.knots_u, std::size_t(s.count_u)); !k)
    return knot_error(k.error(), "knotsU");
  if (Status k = geometry::validate_knots(s.order_v, s.knots_v, std::size_t(s.count_v)); !k)
    return knot_error(k.error(), "knotsV");
  auto trim = read_trim(v.json("trim"));
  if (!trim) return trim.error();
  auto mesh = geometry::tessellate(s, sampling_of(v), *trim, v.choice<geometry::SurfaceStyle>("style"));
  if (!mesh) return make_error(mesh.error().what, sampling_key(v));
  return mesh;
}

}  // namespace

void register_nurbs_types(TypeRegistry& registry) {
  std::vector<ParamSpec> curve_params = {
      {"order", ParamKind::integer, 4, 1, geometry::glu_max_nurbs_order, false, {}, {}, "degree + 1 (GLU: 1 to 24)"},
      {"knots", ParamKind::json, Json(), 0, 0, false, {}, {}, "non-decreasing knots: control points + order of them"},
      {"controlPoints", ParamKind::json, Json(), 0, 0, false, {}, {}, "[[x, y, z] or homogeneous [x, y, z, w], ...]"}};
  for (auto& p : sampling_params()) curve_params.push_back(p);
  ObjectType curve{"nurbsCurve", "a NURBS curve (gluNurbsCurve), tessellated by GLU's sampling methods",
                   std::move(curve_params), build_curve};
  curve.unlit = true;
  registry.add(std::move(curve));

  std::vector<ParamSpec> surface_params = {
      {"orderU", ParamKind::integer, 4, 1, geometry::glu_max_nurbs_order, false, {}, {}, "order along u"},
      {"orderV", ParamKind::integer, 4, 1, geometry::glu_max_nurbs_order, false, {}, {}, "order along v"},
      {"knotsU", ParamKind::json, Json(), 0, 0, false, {}, {}, "knots along u: rows + orderU of them"},
      {"knotsV", ParamKind::json, Json(), 0, 0, false, {}, {}, "knots along v: columns + orderV of them"},
      {"controlPoints",
       ParamKind::json,
       Json(),
       0,
       0,
       false,
       {},
       {},
       "[[P00, P01, ...], [P10, ...], ...]: row i along u"},
      {"trim",
       ParamKind::json,
       Json::array(),
       0,
       0,
       false,
       {},
       {},
       "closed [u, v] polylines: outer loops counter-clockwise, holes clockwise"},
      choice_param<geometry::SurfaceStyle>(
          "style", "fill", {{"fill", geometry::SurfaceStyle::fill}, {"line", geometry::SurfaceStyle::outline}},
          "GLU_FILL or GLU_OUTLINE_POLYGON")};
  for (auto& p : sampling_params()) surface_params.push_back(p);
  registry.add({"nurbsSurface", "a NURBS surface (gluNurbsSurface), optionally trimmed", std::move(surface_params),
                build_surface});
}

}  // namespace glint::scene
