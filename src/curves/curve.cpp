#include <glint/curves/curve.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "curve_text.h"

namespace glint::curves {

Result<std::vector<glm::dvec2>> parse_point_list(std::string_view text, std::size_t max_points) {
  std::vector<glm::dvec2> points;
  std::size_t position = 0;
  while (position < text.size()) {
    const std::size_t start = text.find_first_not_of(" \t\n", position);
    if (start == std::string_view::npos) break;
    std::size_t end = text.find_first_of(" \t\n", start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view token = text.substr(start, end - start);
    position = end;
    const std::size_t comma = token.find(',');
    const auto x = comma == std::string_view::npos ? std::nullopt : detail::parse_double(token.substr(0, comma));
    const auto y = comma == std::string_view::npos ? std::nullopt : detail::parse_double(token.substr(comma + 1));
    if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y))
      return make_error("point " + std::to_string(points.size() + 1) + " '" + std::string(token) +
                        "' is not a pair of finite numbers 'x,y'");
    if (points.size() == max_points)
      return make_error("more than " + std::to_string(max_points) + " points (the limit)");
    points.emplace_back(*x, *y);
  }
  if (points.empty()) return make_error("no points given; expected 'x,y x,y ...'");
  return points;
}

std::size_t segment_count(const Curve& curve) {
  std::size_t count = 0;
  for (const Polyline& polyline : curve.polylines)
    if (!polyline.points.empty()) count += polyline.points.size() - 1;
  return count;
}

std::size_t point_count(const Curve& curve) {
  std::size_t count = 0;
  for (const Polyline& polyline : curve.polylines) count += polyline.points.size();
  return count;
}

double measured_length(const Curve& curve) {
  double total = 0;
  for (const Polyline& polyline : curve.polylines)
    for (std::size_t i = 1; i < polyline.points.size(); ++i)
      total += glm::distance(polyline.points[i - 1], polyline.points[i]);
  return total;
}

Bounds curve_bounds(const Curve& curve) {
  Bounds bounds;
  bool first = true;
  for (const Polyline& polyline : curve.polylines) {
    for (const glm::dvec2& point : polyline.points) {
      if (first) {
        bounds.min = bounds.max = point;
        first = false;
      } else {
        bounds.min = glm::min(bounds.min, point);
        bounds.max = glm::max(bounds.max, point);
      }
    }
  }
  return bounds;
}

}  // namespace glint::curves
