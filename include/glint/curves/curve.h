#pragma once
// Plane curves as glint's fractal code builds, draws and measures them.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include <glint/core/result.h>

namespace glint::curves {

// An open or closed polyline; a closed one repeats its first point at the end,
// so it has points.size() - 1 segments either way.
struct Polyline {
  std::vector<glm::dvec2> points;
};

// One or more polylines: a branching L-system draws several strokes.
struct Curve {
  std::vector<Polyline> polylines;
};

struct Bounds {
  glm::dvec2 min{0, 0};
  glm::dvec2 max{0, 0};
};

std::size_t segment_count(const Curve& curve);
std::size_t point_count(const Curve& curve);
// Sum of the segments' Euclidean lengths.
double measured_length(const Curve& curve);
// The smallest axis-aligned box holding every point ({0,0},{0,0} if none).
Bounds curve_bounds(const Curve& curve);

// Parses "x,y x,y ..." (points separated by white space, coordinates by a
// comma); at most max_points points, every coordinate finite.
Result<std::vector<glm::dvec2>> parse_point_list(std::string_view text, std::size_t max_points = 100000);

// A similarity dimension and how it was obtained ("log 5 / log 3").
struct SimilarityDimension {
  double value = 0;
  std::string formula;
};

// A curve together with what theory says about it.
struct BuiltCurve {
  Curve curve;
  std::uint64_t segments = 0;                    // predicted before building; equals segment_count(curve)
  double exact_length = 0;                       // from the construction's formula, not by summing
  std::optional<SimilarityDimension> dimension;  // absent where theory gives none
  std::string description;                       // "koch: square initiator, square-bump generator, depth 2"
};

// Limits every curve builder checks before doing any work.
inline constexpr std::uint64_t max_curve_segments = std::uint64_t{1} << 22;  // 4,194,304
inline constexpr int max_curve_generations = 30;

}  // namespace glint::curves
