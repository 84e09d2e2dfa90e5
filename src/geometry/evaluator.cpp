// OpenGL evaluators. Maps are evaluated by de Casteljau's algorithm in double
// precision on the normalised parameter t = (u − u1) / (u2 − u1); like Mesa,
// automatic normals are the cross product of the derivatives with respect to
// the normalised parameters.
#include <glint/geometry/evaluator.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace glint::geometry {
namespace {

const char* target_name(MapTarget target) {
  switch (target) {
    case MapTarget::vertex3: return "VERTEX_3";
    case MapTarget::vertex4: return "VERTEX_4";
    case MapTarget::index: return "INDEX";
    case MapTarget::color4: return "COLOR_4";
    case MapTarget::normal: return "NORMAL";
    case MapTarget::texture_coord1: return "TEXTURE_COORD_1";
    case MapTarget::texture_coord2: return "TEXTURE_COORD_2";
    case MapTarget::texture_coord3: return "TEXTURE_COORD_3";
    case MapTarget::texture_coord4: return "TEXTURE_COORD_4";
  }
  return "?";
}

GlStatus gl_error(GlError error, std::string message) { return {error, std::move(message)}; }

bool valid_target(MapTarget target) { return int(target) >= 0 && int(target) < map_target_count; }

// de Casteljau on `order` points of `dimension` values, `step` doubles apart:
// the value at t and (when wanted) the derivative with respect to t.
void casteljau(const double* points, int order, int step, int dimension, double t, double* value, double* derivative) {
  constexpr int max_dimension = 4;
  double work[max_eval_order][max_dimension];
  for (int i = 0; i < order; ++i)
    for (int c = 0; c < dimension; ++c) work[i][c] = points[i * step + c];
  const double s = 1.0 - t;
  for (int level = order - 1; level > 0; --level) {
    if (level == 1 && derivative != nullptr)
      for (int c = 0; c < dimension; ++c) derivative[c] = (order - 1) * (work[1][c] - work[0][c]);
    for (int i = 0; i < level; ++i)
      for (int c = 0; c < dimension; ++c) work[i][c] = s * work[i][c] + t * work[i + 1][c];
  }
  if (order == 1 && derivative != nullptr)
    for (int c = 0; c < dimension; ++c) derivative[c] = 0.0;
  for (int c = 0; c < dimension; ++c) value[c] = work[0][c];
}

}  // namespace

int map_dimension(MapTarget target) {
  switch (target) {
    case MapTarget::vertex3: return 3;
    case MapTarget::vertex4: return 4;
    case MapTarget::index: return 1;
    case MapTarget::color4: return 4;
    case MapTarget::normal: return 3;
    case MapTarget::texture_coord1: return 1;
    case MapTarget::texture_coord2: return 2;
    case MapTarget::texture_coord3: return 3;
    case MapTarget::texture_coord4: return 4;
  }
  return 0;
}

GlStatus Evaluators::map1(MapTarget target, double u1, double u2, int stride, int order,
                          std::span<const float> points) {
  // Mesa's order of checks.
  if (u1 == u2) return gl_error(GlError::invalid_value, "glMap1: u1 and u2 are equal");
  if (order < 1 || order > max_eval_order)
    return gl_error(GlError::invalid_value,
                    "glMap1: order " + std::to_string(order) + " is outside 1.." + std::to_string(max_eval_order));
  if (!valid_target(target)) return gl_error(GlError::invalid_enum, "glMap1: not a map target");
  const int k = map_dimension(target);
  if (stride < k)
    return gl_error(GlError::invalid_value, "glMap1: stride " + std::to_string(stride) + " is less than the " +
                                                std::to_string(k) + " values of GL_MAP1_" + target_name(target));
  const std::size_t needed = std::size_t(order - 1) * std::size_t(stride) + std::size_t(k);
  if (points.size() < needed)
    return gl_error(GlError::invalid_value, "glMap1: " + std::to_string(points.size()) + " floats given, " +
                                                std::to_string(needed) + " needed");
  Map& map = map1_[int(target)];
  map = Map{true, order, 1, u1, u2, 0, 1, k, std::vector<double>(std::size_t(order) * k)};
  for (int i = 0; i < order; ++i)
    for (int c = 0; c < k; ++c) map.points[std::size_t(i) * k + c] = points[std::size_t(i) * stride + c];
  return {};
}

GlStatus Evaluators::map2(MapTarget target, double u1, double u2, int ustride, int uorder, double v1, double v2,
                          int vstride, int vorder, std::span<const float> points) {
  if (u1 == u2) return gl_error(GlError::invalid_value, "glMap2: u1 and u2 are equal");
  if (uorder < 1 || uorder > max_eval_order)
    return gl_error(GlError::invalid_value,
                    "glMap2: uorder " + std::to_string(uorder) + " is outside 1.." + std::to_string(max_eval_order));
  if (v1 == v2) return gl_error(GlError::invalid_value, "glMap2: v1 and v2 are equal");
  if (vorder < 1 || vorder > max_eval_order)
    return gl_error(GlError::invalid_value,
                    "glMap2: vorder " + std::to_string(vorder) + " is outside 1.." + std::to_string(max_eval_order));
  if (!valid_target(target)) return gl_error(GlError::invalid_enum, "glMap2: not a map target");
  const int k = map_dimension(target);
  if (ustride < k)
    return gl_error(GlError::invalid_value,
                    "glMap2: ustride " + std::to_string(ustride) + " is less than " + std::to_string(k));
  if (vstride < k)
    return gl_error(GlError::invalid_value,
                    "glMap2: vstride " + std::to_string(vstride) + " is less than " + std::to_string(k));
  const std::size_t needed =
      std::size_t(uorder - 1) * std::size_t(ustride) + std::size_t(vorder - 1) * std::size_t(vstride) + std::size_t(k);
  if (points.size() < needed)
    return gl_error(GlError::invalid_value, "glMap2: " + std::to_string(points.size()) + " floats given, " +
                                                std::to_string(needed) + " needed");
  Map& map = map2_[int(target)];
  map = Map{true, uorder, vorder, u1, u2, v1, v2, k, std::vector<double>(std::size_t(uorder) * vorder * k)};
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c)
        map.points[(std::size_t(i) * vorder + j) * k + c] =
            points[std::size_t(i) * ustride + std::size_t(j) * vstride + c];
  return {};
}

GlStatus Evaluators::map_grid1(int un, double u1, double u2) {
  if (un < 1) return gl_error(GlError::invalid_value, "glMapGrid1: un " + std::to_string(un) + " is below 1");
  grid1_n_ = un;
  grid1_u1_ = u1;
  grid1_u2_ = u2;
  return {};
}

GlStatus Evaluators::map_grid2(int un, double u1, double u2, int vn, double v1, double v2) {
  if (un < 1) return gl_error(GlError::invalid_value, "glMapGrid2: un " + std::to_string(un) + " is below 1");
  if (vn < 1) return gl_error(GlError::invalid_value, "glMapGrid2: vn " + std::to_string(vn) + " is below 1");
  grid2_un_ = un;
  grid2_vn_ = vn;
  grid2_u1_ = u1;
  grid2_u2_ = u2;
  grid2_v1_ = v1;
  grid2_v2_ = v2;
  return {};
}

double Evaluators::grid_u1(int i) const {
  return i == grid1_n_ ? grid1_u2_ : grid1_u1_ + i * ((grid1_u2_ - grid1_u1_) / grid1_n_);
}
double Evaluators::grid_u2(int i) const {
  return i == grid2_un_ ? grid2_u2_ : grid2_u1_ + i * ((grid2_u2_ - grid2_u1_) / grid2_un_);
}
double Evaluators::grid_v2(int j) const {
  return j == grid2_vn_ ? grid2_v2_ : grid2_v1_ + j * ((grid2_v2_ - grid2_v1_) / grid2_vn_);
}

void Evaluators::evaluate(const Map& map, double u, double v, std::span<double> value, std::span<double> du,
                          std::span<double> dv, bool derivatives) {
  const int k = map.dimension;
  const double tu = (u - map.u1) / (map.u2 - map.u1);
  if (map.order_v == 1 && !derivatives) {
    casteljau(map.points.data(), map.order_u, k, k, tu, value.data(), nullptr);
    return;
  }
  const double tv = (v - map.v1) / (map.v2 - map.v1);
  // Along v in every row, then along u over the row results.
  double rows[max_eval_order][4], row_dv[max_eval_order][4];
  for (int i = 0; i < map.order_u; ++i)
    casteljau(map.points.data() + std::size_t(i) * map.order_v * k, map.order_v, k, k, tv, rows[i],
              derivatives ? row_dv[i] : nullptr);
  casteljau(&rows[0][0], map.order_u, 4, k, tu, value.data(), derivatives ? du.data() : nullptr);
  if (derivatives) casteljau(&row_dv[0][0], map.order_u, 4, k, tu, dv.data(), nullptr);
}

std::optional<EvaluatedVertex> Evaluators::eval(bool two_d, double u, double v) const {
  const auto& maps = two_d ? map2_ : map1_;
  const auto& enabled = two_d ? enabled2_ : enabled1_;
  auto on = [&](MapTarget t) { return enabled[int(t)] && maps[int(t)].defined; };
  const bool vertex4 = on(MapTarget::vertex4);
  if (!vertex4 && !on(MapTarget::vertex3)) return std::nullopt;

  EvaluatedVertex out = current_;
  out.has_color = out.has_texcoord = false;
  double value[4] = {0, 0, 0, 1}, du[4] = {0, 0, 0, 0}, dv[4] = {0, 0, 0, 0};
  if (on(MapTarget::color4)) {
    evaluate(maps[int(MapTarget::color4)], u, v, value, du, dv, false);
    out.color = {value[0], value[1], value[2], value[3]};
    out.has_color = true;
  }
  if (on(MapTarget::normal)) {
    evaluate(maps[int(MapTarget::normal)], u, v, value, du, dv, false);
    out.normal = {value[0], value[1], value[2]};
  }
  // The highest-dimensional texture map wins, as in Mesa.
  for (MapTarget t :
       {MapTarget::texture_coord4, MapTarget::texture_coord3, MapTarget::texture_coord2, MapTarget::texture_coord1}) {
    if (!on(t)) continue;
    double tex[4] = {0, 0, 0, 1};
    evaluate(maps[int(t)], u, v, tex, du, dv, false);
    out.texcoord = {tex[0], tex[1], tex[2], tex[3]};
    out.has_texcoord = true;
    break;
  }
  const Map& vertex_map = maps[int(vertex4 ? MapTarget::vertex4 : MapTarget::vertex3)];
  const bool normals = two_d && auto_normal_;
  double p[4] = {0, 0, 0, 1};
  evaluate(vertex_map, u, v, p, du, dv, normals);
  out.position = {p[0], p[1], p[2], vertex4 ? p[3] : 1.0};
  if (normals) {
    glm::dvec3 a(du[0], du[1], du[2]), b(dv[0], dv[1], dv[2]);
    if (vertex4) {
      // The derivatives of the projected surface, up to the common factor 1 / w².
      a = a * p[3] - glm::dvec3(p[0], p[1], p[2]) * du[3];
      b = b * p[3] - glm::dvec3(p[0], p[1], p[2]) * dv[3];
    }
    const glm::dvec3 n = glm::cross(a, b);
    const double length = glm::length(n);
    // Like Mesa, a zero-length normal is left as it is.
    out.normal = length > 0 ? n / length : n;
  }
  return out;
}

std::optional<EvaluatedVertex> Evaluators::eval_coord1(double u) const { return eval(false, u, 0.0); }
std::optional<EvaluatedVertex> Evaluators::eval_coord2(double u, double v) const { return eval(true, u, v); }
std::optional<EvaluatedVertex> Evaluators::eval_point1(int i) const { return eval_coord1(grid_u1(i)); }
std::optional<EvaluatedVertex> Evaluators::eval_point2(int i, int j) const {
  return eval_coord2(grid_u2(i), grid_v2(j));
}

void Evaluators::append_vertex(const EvaluatedVertex& vertex, Mesh& out) const {
  const double w = vertex.position.w;
  out.positions.push_back(glm::vec3(glm::dvec3(vertex.position) / w));
  out.normals.push_back(glm::vec3(vertex.normal));
  const std::size_t before = out.positions.size() - 1;
  if (vertex.has_color && out.colors.size() < before) out.colors.resize(before, glm::vec4(current_.color));
  if (vertex.has_color || !out.colors.empty())
    out.colors.push_back(glm::vec4(vertex.has_color ? vertex.color : current_.color));
  if (vertex.has_texcoord && out.texcoords.size() < before) out.texcoords.resize(before, glm::vec2(current_.texcoord));
  if (vertex.has_texcoord || !out.texcoords.empty())
    out.texcoords.push_back(glm::vec2(vertex.has_texcoord ? vertex.texcoord : current_.texcoord));
  out.indices.push_back(static_cast<std::uint32_t>(before));
  out.ranges.back().count += 1;
}

GlStatus Evaluators::eval_mesh1(EvalMeshMode mode, int i1, int i2, Mesh& out) const {
  if (mode != EvalMeshMode::point && mode != EvalMeshMode::line)
    return gl_error(GlError::invalid_enum, "glEvalMesh1: the mode must be GL_POINT or GL_LINE");
  if (!eval_coord1(grid_u1(i1)) || i2 < i1) return {};
  out.begin(mode == EvalMeshMode::point ? Primitive::points : Primitive::line_strip);
  for (int i = i1; i <= i2; ++i) append_vertex(*eval_coord1(grid_u1(i)), out);
  return {};
}

GlStatus Evaluators::eval_mesh2(EvalMeshMode mode, int i1, int i2, int j1, int j2, Mesh& out) const {
  if (mode != EvalMeshMode::point && mode != EvalMeshMode::line && mode != EvalMeshMode::fill)
    return gl_error(GlError::invalid_enum, "glEvalMesh2: the mode must be GL_POINT, GL_LINE or GL_FILL");
  if (!eval_coord2(grid_u2(i1), grid_v2(j1)) || i2 < i1 || j2 < j1) return {};
  auto emit = [&](int i, int j) { append_vertex(*eval_coord2(grid_u2(i), grid_v2(j)), out); };
  switch (mode) {
    case EvalMeshMode::point:
      out.begin(Primitive::points);
      for (int j = j1; j <= j2; ++j)
        for (int i = i1; i <= i2; ++i) emit(i, j);
      break;
    case EvalMeshMode::line:
      for (int j = j1; j <= j2; ++j) {
        out.begin(Primitive::line_strip);
        for (int i = i1; i <= i2; ++i) emit(i, j);
      }
      for (int i = i1; i <= i2; ++i) {
        out.begin(Primitive::line_strip);
        for (int j = j1; j <= j2; ++j) emit(i, j);
      }
      break;
    case EvalMeshMode::fill:
      // Mesa draws each row as a triangle strip (the GL spec says a quad strip).
      for (int j = j1; j < j2; ++j) {
        out.begin(Primitive::triangle_strip);
        for (int i = i1; i <= i2; ++i) {
          emit(i, j);
          emit(i, j + 1);
        }
      }
      break;
  }
  return {};
}

}  // namespace glint::geometry
