// Bézier object types, drawn through glint's OpenGL evaluators exactly as
// the equivalent glMap / glMapGrid / glEvalMesh program would:
//  - bezierCurve: glMap1f(GL_MAP1_VERTEX_3 or _4, 0, 1, ...), glMapGrid1f(grid, 0, 1),
//    glEvalMesh1(GL_LINE or GL_POINT, 0, grid), drawn unlit;
//  - bezierSurface: glMap2f(GL_MAP2_VERTEX_3 or _4, 0, 1, ..., 0, 1, ...) with
//    GL_AUTO_NORMAL, glMapGrid2f(nu, 0, 1, nv, 0, 1), glEvalMesh2(mode, 0, nu, 0, nv).
#include <cmath>
#include <string>

#include <glint/geometry/evaluator.h>

#include "builtin_types.h"
#include "types_geometry_json.h"

namespace glint::scene {
namespace {

using geometry::EvalMeshMode;
using geometry::Evaluators;
using geometry::MapTarget;

constexpr double max_grid = 100000;

Status check_vertices(double vertices, const std::string& key) {
  if (vertices > double(max_object_vertices))
    return make_error("would generate " + std::to_string(static_cast<long long>(vertices)) +
                          " vertices, over the limit of " + std::to_string(max_object_vertices),
                      key);
  return {};
}

Result<geometry::Mesh> build_curve(const ParamValues& v, BuildContext&) {
  int dimension = 0;
  auto points = geometry_json::points(v.json("controlPoints"), "controlPoints", 1, geometry::max_eval_order, dimension,
                                      "control points (the curve's order, GL's limit 30)");
  if (!points) return points.error();
  const int k = dimension == 4 ? 4 : 3;
  std::vector<float> data;
  for (const auto& p : *points)
    for (int c = 0; c < k; ++c) data.push_back(float(p[c]));
  Evaluators gl;
  const MapTarget target = k == 4 ? MapTarget::vertex4 : MapTarget::vertex3;
  if (auto s = gl.map1(target, 0, 1, k, int(points->size()), data); !s) return make_error(s.message, "controlPoints");
  gl.enable_map1(target, true);
  const int grid = int(v.integer("grid"));
  (void)gl.map_grid1(grid, 0, 1);
  geometry::Mesh mesh;
  (void)gl.eval_mesh1(v.choice<EvalMeshMode>("style"), 0, grid, mesh);
  return mesh;
}

Result<geometry::Mesh> build_surface(const ParamValues& v, BuildContext&) {
  int dimension = 0;
  auto grid = geometry_json::grid(v.json("controlPoints"), "controlPoints", geometry::max_eval_order, dimension);
  if (!grid) return grid.error();
  const std::vector<double>& steps = v.vector("grid");
  for (int c = 0; c < 2; ++c)
    if (std::floor(steps[c]) != steps[c] || steps[c] < 1 || steps[c] > max_grid)
      return make_error("expected a whole number of steps in [1, 100000], got " + std::to_string(steps[c]),
                        "grid[" + std::to_string(c) + "]");
  const int nu = int(steps[0]), nv = int(steps[1]);
  GLINT_TRY(check_vertices(2.0 * (nu + 1.0) * (nv + 1.0), "grid"));
  const int k = dimension == 4 ? 4 : 3;
  std::vector<float> data;
  for (const auto& p : grid->points)
    for (int c = 0; c < k; ++c) data.push_back(float(p[c]));
  Evaluators gl;
  const MapTarget target = k == 4 ? MapTarget::vertex4 : MapTarget::vertex3;
  // controlPoints[i][j] is P_ij, i along u: u advances by a whole row.
  if (auto s = gl.map2(target, 0, 1, k * grid->columns, grid->rows, 0, 1, k, grid->columns, data); !s)
    return make_error(s.message, "controlPoints");
  gl.enable_map2(target, true);
  gl.set_auto_normal(true);
  (void)gl.map_grid2(nu, 0, 1, nv, 0, 1);
  geometry::Mesh mesh;
  (void)gl.eval_mesh2(v.choice<EvalMeshMode>("style"), 0, nu, 0, nv, mesh);
  return mesh;
}

}  // namespace

void register_bezier_types(TypeRegistry& registry) {
  ObjectType curve{
      "bezierCurve",
      "a Bezier curve of any order through OpenGL's evaluators (glMap1f, glMapGrid1f, glEvalMesh1)",
      {{"controlPoints",
        ParamKind::json,
        Json(),
        0,
        0,
        false,
        {},
        {},
        "[[x, y, z] or [x, y, z, w], ...]: 1 to 30 points; order = their number"},
       {"grid", ParamKind::integer, 32, 1, max_grid, false, {}, {}, "steps (grid + 1 points)"},
       choice_param<EvalMeshMode>("style", "line", {{"line", EvalMeshMode::line}, {"point", EvalMeshMode::point}},
                                  "glEvalMesh1 mode")},
      build_curve};
  curve.unlit = true;
  registry.add(std::move(curve));
  ObjectType surface{"bezierSurface",
                     "a Bezier patch through OpenGL's evaluators (glMap2f, glMapGrid2f, glEvalMesh2, GL_AUTO_NORMAL)",
                     {{"controlPoints",
                       ParamKind::json,
                       Json(),
                       0,
                       0,
                       false,
                       {},
                       {},
                       "[[P00, P01, ...], [P10, ...], ...]: row i along u, up to 30 x 30"},
                      {"grid", ParamKind::vector, Json::array({16, 16}), 1, max_grid, false, {}, {2}, "[nu, nv] steps"},
                      choice_param<EvalMeshMode>(
                          "style", "fill",
                          {{"fill", EvalMeshMode::fill}, {"line", EvalMeshMode::line}, {"point", EvalMeshMode::point}},
                          "glEvalMesh2 mode")},
                     build_surface};
  // glEvalMesh2's quad strips pair (u, v + dv) with (u, v) along u: they wind
  // clockwise around dP/du x dP/dv, the side this type calls the front.
  surface.clockwise = true;
  registry.add(std::move(surface));
}

}  // namespace glint::scene
