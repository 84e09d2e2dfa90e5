#pragma once
// Reading the JSON-valued parameters of the Bézier and NURBS object types:
// control-point arrays, knot vectors and trimming loops. Errors name the
// offending element (e.g. "controlPoints[2][1]") relative to the object.

#include <cmath>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <glint/core/result.h>
#include <glint/scene/params.h>

namespace glint::scene::geometry_json {

// Largest magnitude accepted for a coordinate, knot or weight.
inline constexpr double max_coordinate = 1e12;

inline Result<double> finite_number(const Json& value, const std::string& path) {
  if (!value.is_number() || !std::isfinite(value.get<double>()) || std::abs(value.get<double>()) > max_coordinate)
    return make_error("expected a finite number of magnitude at most 1e12, got " + describe_json(value), path);
  return value.get<double>();
}

// One point of 2, 3 or 4 numbers: [x, y] (z = 0), [x, y, z], or homogeneous
// [x, y, z, w] as OpenGL's VERTEX_4 maps take it (the point is (x/w, y/w, z/w)),
// with w > 0. `dimension` is set by the first point; the others must match.
inline Result<glm::dvec4> point(const Json& value, const std::string& path, int& dimension) {
  if (!value.is_array() || value.size() < 2 || value.size() > 4)
    return make_error("expected a point [x, y], [x, y, z] or [x, y, z, w], got " + describe_json(value), path);
  if (dimension != 0 && int(value.size()) != dimension)
    return make_error(
        "expected " + std::to_string(dimension) + " numbers like the first point, got " + std::to_string(value.size()),
        path);
  dimension = int(value.size());
  glm::dvec4 p(0, 0, 0, 1);
  for (std::size_t c = 0; c < value.size(); ++c) {
    auto x = finite_number(value[c], path + "[" + std::to_string(c) + "]");
    if (!x) return x.error();
    p[int(c)] = *x;
  }
  if (p.w <= 0) return make_error("expected a weight w > 0, got " + describe_json(value[3]), path + "[3]");
  return p;
}

inline Result<std::vector<glm::dvec4>> points(const Json& value, const std::string& path, std::size_t min_count,
                                              std::size_t max_count, int& dimension, const std::string& what) {
  if (!value.is_array() || value.size() < min_count || value.size() > max_count)
    return make_error("expected " + std::to_string(min_count) + " to " + std::to_string(max_count) + " " + what +
                          ", got " + describe_json(value),
                      path);
  std::vector<glm::dvec4> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    auto p = point(value[i], path + "[" + std::to_string(i) + "]", dimension);
    if (!p) return p.error();
    out.push_back(*p);
  }
  return out;
}

// A rectangular grid [[p00, p01, ...], [p10, ...], ...]: row i along u.
struct Grid {
  int rows = 0, columns = 0;
  std::vector<glm::dvec4> points;  // row after row
};
inline Result<Grid> grid(const Json& value, const std::string& path, std::size_t max_side, int& dimension) {
  if (!value.is_array() || value.empty() || value.size() > max_side)
    return make_error(
        "expected 1 to " + std::to_string(max_side) + " rows of control points, got " + describe_json(value), path);
  Grid g;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string row_path = path + "[" + std::to_string(i) + "]";
    const std::size_t expected = i == 0 ? 1 : std::size_t(g.columns);
    auto row = points(value[i], row_path, expected, i == 0 ? max_side : expected, dimension, "control points");
    if (!row) return row.error();
    if (i == 0) g.columns = int(row->size());
    g.points.insert(g.points.end(), row->begin(), row->end());
  }
  g.rows = int(value.size());
  return g;
}

inline Result<std::vector<double>> numbers(const Json& value, const std::string& path, std::size_t max_count) {
  if (!value.is_array() || value.size() > max_count)
    return make_error(
        "expected an array of at most " + std::to_string(max_count) + " numbers, got " + describe_json(value), path);
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    auto x = finite_number(value[i], path + "[" + std::to_string(i) + "]");
    if (!x) return x.error();
    out.push_back(*x);
  }
  return out;
}

}  // namespace glint::scene::geometry_json
