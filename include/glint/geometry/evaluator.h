#pragma once
// OpenGL's evaluators (glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint,
// glEvalMesh, GL_AUTO_NORMAL) as a C++ object, with OpenGL 1.x semantics:
//  - map1/map2 take control points as glMap1f/glMap2f do (u1, u2, stride and
//    order, strides counted in floats) and refuse what GL refuses, with the
//    error GL would raise (the call then has no effect);
//  - an evaluated vertex takes evaluated attributes from the enabled maps and
//    the current ones (set_current_*) otherwise; evaluation never changes the
//    current values;
//  - GL_MAP*_VERTEX_4 takes precedence over _VERTEX_3; with auto normals on,
//    a 2D map's normal is normalise(∂P/∂u × ∂P/∂v) (for 4D points, computed
//    from the projected surface's derivatives), replacing any normal map;
//  - grid point i = n of a grid lands exactly on u2 (and j = n on v2).
// evalMesh1/evalMesh2 append the primitives GL would draw to a Mesh, in
// Mesa's order (GL_FILL as one triangle strip per row of the grid, as Mesa
// issues it, so flat shading picks Mesa's provoking vertices).

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glint/geometry/mesh.h>

namespace glint::geometry {

// Mesa's GL_MAX_EVAL_ORDER.
inline constexpr int max_eval_order = 30;

enum class GlError { none, invalid_enum, invalid_value, invalid_operation };

// The outcome of a GL call: `error` as glGetError would report it, and why.
struct GlStatus {
  GlError error = GlError::none;
  std::string message;
  explicit operator bool() const { return error == GlError::none; }
};

// GL_MAP1_* / GL_MAP2_* targets.
enum class MapTarget {
  vertex3,
  vertex4,
  index,
  color4,
  normal,
  texture_coord1,
  texture_coord2,
  texture_coord3,
  texture_coord4,
};
inline constexpr int map_target_count = 9;

// The number of values per control point of a target (GL's k).
int map_dimension(MapTarget target);

enum class EvalMeshMode { point, line, fill };  // GL_POINT, GL_LINE, GL_FILL (fill: evalMesh2 only)

// What one glEvalCoord sends to the pipeline.
struct EvaluatedVertex {
  glm::dvec4 position{0, 0, 0, 1};  // homogeneous; w = 1 from a VERTEX_3 map
  glm::dvec3 normal{0, 0, 1};
  glm::dvec4 color{1, 1, 1, 1};
  glm::dvec4 texcoord{0, 0, 0, 1};
  bool has_color = false;     // a colour map produced `color`
  bool has_texcoord = false;  // a texture-coordinate map produced `texcoord`
};

class Evaluators {
 public:
  // glMap1f(target, u1, u2, stride, order, points): `points` must hold
  // (order − 1) × stride + k floats.
  GlStatus map1(MapTarget target, double u1, double u2, int stride, int order, std::span<const float> points);
  // glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points).
  GlStatus map2(MapTarget target, double u1, double u2, int ustride, int uorder, double v1, double v2, int vstride,
                int vorder, std::span<const float> points);
  // glEnable / glDisable of GL_MAP1_* and GL_MAP2_* (all disabled initially).
  void enable_map1(MapTarget target, bool enabled) { enabled1_[int(target)] = enabled; }
  void enable_map2(MapTarget target, bool enabled) { enabled2_[int(target)] = enabled; }
  void set_auto_normal(bool enabled) { auto_normal_ = enabled; }  // GL_AUTO_NORMAL

  // glNormal, glColor, glTexCoord: the values used where no map is enabled.
  void set_current_normal(const glm::dvec3& n) { current_.normal = n; }
  void set_current_color(const glm::dvec4& c) { current_.color = c; }
  void set_current_texcoord(const glm::dvec4& t) { current_.texcoord = t; }

  // glMapGrid1f / glMapGrid2f: n >= 1 steps from u1 to u2 (and v1 to v2).
  GlStatus map_grid1(int un, double u1, double u2);
  GlStatus map_grid2(int un, double u1, double u2, int vn, double v1, double v2);

  // glEvalCoord1 / glEvalCoord2: nothing when no vertex map is enabled.
  [[nodiscard]] std::optional<EvaluatedVertex> eval_coord1(double u) const;
  [[nodiscard]] std::optional<EvaluatedVertex> eval_coord2(double u, double v) const;
  // glEvalPoint1 / glEvalPoint2: the grid's point i (and j).
  [[nodiscard]] std::optional<EvaluatedVertex> eval_point1(int i) const;
  [[nodiscard]] std::optional<EvaluatedVertex> eval_point2(int i, int j) const;
  // The grid's parameters: u_i = u1 + i (u2 − u1) / n, exactly u2 for i = n.
  [[nodiscard]] double grid_u1(int i) const;
  [[nodiscard]] double grid_u2(int i) const;
  [[nodiscard]] double grid_v2(int j) const;

  // glEvalMesh1(mode, i1, i2) (point or line) and glEvalMesh2(mode, i1, i2, j1, j2):
  // appends the primitives to `out` (see append_vertex). An invalid mode is GL_INVALID_ENUM.
  GlStatus eval_mesh1(EvalMeshMode mode, int i1, int i2, Mesh& out) const;
  GlStatus eval_mesh2(EvalMeshMode mode, int i1, int i2, int j1, int j2, Mesh& out) const;

  // What glGetMap reports of a map: its orders, domain and control points
  // (order_u × order_v × k values, row i along u after row i − 1); false while it is undefined.
  struct MapQuery {
    int order_u = 0, order_v = 0;
    double u1 = 0, u2 = 1, v1 = 0, v2 = 1;
    std::span<const double> points;
  };
  [[nodiscard]] std::optional<MapQuery> query(bool two_d, MapTarget target) const {
    const Map& m = two_d ? map2_[int(target)] : map1_[int(target)];
    if (!m.defined) return std::nullopt;
    return MapQuery{m.order_u, m.order_v, m.u1, m.u2, m.v1, m.v2, m.points};
  }

  // Adds a vertex to the current range of `out`: its position divided by w,
  // its normal, and a colour and texture coordinate (s, t) when any vertex of
  // `out` has one (vertices without take the current values).
  void append_vertex(const EvaluatedVertex& vertex, Mesh& out) const;

 private:
  struct Map {
    bool defined = false;
    int order_u = 0, order_v = 0;  // order_v = 1 for a 1D map
    double u1 = 0, u2 = 1, v1 = 0, v2 = 1;
    int dimension = 0;
    std::vector<double> points;  // order_u × order_v × dimension, row i (along u) after row i − 1
  };
  static void evaluate(const Map& map, double u, double v, std::span<double> value, std::span<double> du,
                       std::span<double> dv, bool derivatives);
  [[nodiscard]] std::optional<EvaluatedVertex> eval(bool two_d, double u, double v) const;

  std::array<Map, map_target_count> map1_, map2_;
  std::array<bool, map_target_count> enabled1_{}, enabled2_{};
  bool auto_normal_ = false;
  EvaluatedVertex current_;
  int grid1_n_ = 1;
  double grid1_u1_ = 0, grid1_u2_ = 1;
  int grid2_un_ = 1, grid2_vn_ = 1;
  double grid2_u1_ = 0, grid2_u2_ = 1, grid2_v1_ = 0, grid2_v2_ = 1;
};

}  // namespace glint::geometry
