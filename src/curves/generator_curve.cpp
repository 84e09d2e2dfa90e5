#include <glint/curves/generator_curve.h>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include <glint/curves/dimension.h>

#include "curve_text.h"

namespace glint::curves {
namespace {

constexpr double endpoint_tolerance = 1e-9;
constexpr std::size_t max_generator_points = 1000;

std::uint64_t saturating_multiply(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

std::string limits_text() {
  return "the limits are " + std::to_string(max_curve_segments) + " segments and " +
         std::to_string(max_curve_generations) + " generations";
}

// Twice the signed area (positive when counter-clockwise) of a closed polyline.
double twice_signed_area(const std::vector<glm::dvec2>& points) {
  double sum = 0;
  for (std::size_t i = 1; i < points.size(); ++i) sum += points[i - 1].x * points[i].y - points[i].x * points[i - 1].y;
  return sum;
}

bool is_closed(const std::vector<glm::dvec2>& points) { return points.size() > 2 && points.front() == points.back(); }

std::string initiator_phrase(const Initiator& initiator) {
  return initiator.name.empty() ? "custom initiator" : initiator.name + " initiator";
}
std::string generator_phrase(const Generator& generator) {
  return generator.name.empty() ? "custom generator" : generator.name + " generator";
}

}  // namespace

std::vector<std::string> builtin_generator_names() {
  return {"square-bump", "koch", "quadratic-koch", "levy", "dragon"};
}

Result<Generator> parse_generator(std::string_view text) {
  const double third = 1.0 / 3;
  const double sixth_root3 = std::sqrt(3.0) / 6;
  if (text == "square-bump")
    return Generator{
        "square-bump", {{0, 0}, {third, 0}, {third, third}, {2 * third, third}, {2 * third, 0}, {1, 0}}, {}};
  if (text == "koch") return Generator{"koch", {{0, 0}, {third, 0}, {0.5, sixth_root3}, {2 * third, 0}, {1, 0}}, {}};
  if (text == "quadratic-koch")
    return Generator{
        "quadratic-koch",
        {{0, 0}, {0.25, 0}, {0.25, 0.25}, {0.5, 0.25}, {0.5, 0}, {0.5, -0.25}, {0.75, -0.25}, {0.75, 0}, {1, 0}},
        {}};
  if (text == "levy") return Generator{"levy", {{0, 0}, {0.5, 0.5}, {1, 0}}, {}};
  if (text == "dragon") return Generator{"dragon", {{0, 0}, {0.5, 0.5}, {1, 0}}, {false, true}};
  auto points = parse_point_list(text, max_generator_points);
  if (!points) {
    std::string names;
    for (const std::string& name : builtin_generator_names()) names += (names.empty() ? "" : ", ") + name;
    return make_error("generator: " + points.error().what + " (or one of " + names + ")");
  }
  Generator generator{"", std::move(*points), {}};
  GLINT_TRY(validate_generator(generator));
  // Snap the endpoints, checked to be within the tolerance, onto (0, 0) and (1, 0).
  generator.points.front() = {0, 0};
  generator.points.back() = {1, 0};
  return generator;
}

Status validate_generator(const Generator& generator) {
  const auto& points = generator.points;
  if (points.size() < 3)
    return make_error("generator: needs at least 3 points (2 pieces); got " + std::to_string(points.size()));
  if (points.size() > max_generator_points)
    return make_error("generator: more than " + std::to_string(max_generator_points) + " points (the limit)");
  if (glm::length(points.front()) > endpoint_tolerance)
    return make_error("generator: must start at (0, 0); starts at (" + detail::significant_text(points.front().x, 6) +
                      ", " + detail::significant_text(points.front().y, 6) + ")");
  if (glm::distance(points.back(), glm::dvec2(1, 0)) > endpoint_tolerance)
    return make_error("generator: must end at (1, 0); ends at (" + detail::significant_text(points.back().x, 6) + ", " +
                      detail::significant_text(points.back().y, 6) + ")");
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double length = glm::distance(points[i - 1], points[i]);
    if (!(length > 1e-12)) return make_error("generator: piece " + std::to_string(i) + " has length 0");
    if (length >= 1 - 1e-12)
      return make_error("generator: piece " + std::to_string(i) + " has length " + detail::significant_text(length, 6) +
                        "; every piece must be shorter than the generator's span of 1");
  }
  if (!generator.reversed_pieces.empty() && generator.reversed_pieces.size() != points.size() - 1)
    return make_error("generator: reversed_pieces must have one flag per piece");
  return {};
}

std::vector<std::string> builtin_initiator_names() { return {"segment", "triangle", "square"}; }

Result<Initiator> parse_initiator(std::string_view text) {
  if (text == "segment") return Initiator{"segment", {{0, 0}, {1, 0}}};
  if (text == "triangle") return Initiator{"triangle", {{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}, {0, 0}}};
  if (text == "square") return Initiator{"square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}};
  auto points = parse_point_list(text, max_generator_points);
  if (!points) return make_error("initiator: " + points.error().what + " (or one of segment, triangle, square)");
  if (points->size() < 2) return make_error("initiator: needs at least 2 points");
  for (std::size_t i = 1; i < points->size(); ++i)
    if ((*points)[i - 1] == (*points)[i])
      return make_error("initiator: points " + std::to_string(i) + " and " + std::to_string(i + 1) + " are the same");
  return Initiator{"", std::move(*points)};
}

std::vector<double> generator_ratios(const Generator& generator) {
  std::vector<double> ratios;
  for (std::size_t i = 1; i < generator.points.size(); ++i)
    ratios.push_back(glm::distance(generator.points[i - 1], generator.points[i]));
  return ratios;
}

Result<BuiltCurve> plan_generator_curve(const Initiator& initiator, const Generator& generator, int depth) {
  GLINT_TRY(validate_generator(generator));
  if (initiator.points.size() < 2) return make_error("initiator: needs at least 2 points");
  if (depth < 0) return make_error("depth must be 0 or more; got " + std::to_string(depth));
  const std::uint64_t pieces = generator.points.size() - 1;
  const std::uint64_t initial_segments = initiator.points.size() - 1;
  std::uint64_t segments = initial_segments;
  for (int i = 0; i < depth && i <= max_curve_generations; ++i) segments = saturating_multiply(segments, pieces);
  if (depth > max_curve_generations || segments > max_curve_segments) {
    const double predicted = double(initial_segments) * std::pow(double(pieces), depth);
    return make_error("depth " + std::to_string(depth) + " would make " + std::to_string(initial_segments) + " x " +
                      std::to_string(pieces) + "^" + std::to_string(depth) + " = " +
                      detail::significant_text(predicted, 4) + " segments; " + limits_text());
  }

  BuiltCurve plan;
  plan.segments = segments;
  const std::vector<double> ratios = generator_ratios(generator);
  double ratio_sum = 0;
  for (double r : ratios) ratio_sum += r;
  double initial_length = 0;
  for (std::size_t i = 1; i < initiator.points.size(); ++i)
    initial_length += glm::distance(initiator.points[i - 1], initiator.points[i]);
  plan.exact_length = initial_length * std::pow(ratio_sum, depth);

  bool equal_ratios = true;
  for (double r : ratios) equal_ratios = equal_ratios && std::abs(r - ratios.front()) <= 1e-12 * ratios.front();
  if (equal_ratios) {
    plan.dimension = SimilarityDimension{
        similarity_dimension(pieces, ratios.front()),
        "log " + std::to_string(pieces) + " / log " + detail::significant_text(1 / ratios.front(), 6)};
  } else {
    auto dimension = similarity_dimension(ratios);
    if (!dimension) return dimension.error();
    plan.dimension = SimilarityDimension{
        *dimension, "solves sum of r_i^D = 1 over the " + std::to_string(pieces) + " pieces of unequal scale"};
  }
  plan.description =
      "koch: " + initiator_phrase(initiator) + ", " + generator_phrase(generator) + ", depth " + std::to_string(depth);
  return plan;
}

Result<BuiltCurve> generator_curve(const Initiator& initiator, const Generator& generator, int depth, BumpSide side) {
  auto planned = plan_generator_curve(initiator, generator, depth);
  if (!planned) return planned.error();
  BuiltCurve built = std::move(*planned);

  // A counter-clockwise polygon has its outside on the right of every edge;
  // the generator's bump is on the left, so it is mirrored there.
  bool mirror = is_closed(initiator.points) && twice_signed_area(initiator.points) > 0;
  if (side == BumpSide::inward) mirror = !mirror;
  const double side_sign = mirror ? -1.0 : 1.0;

  std::vector<glm::dvec2> points = initiator.points;
  std::vector<bool> reversed(points.size() - 1, false);
  const std::size_t pieces = generator.points.size() - 1;
  auto piece_reversed = [&](std::size_t p) {
    return !generator.reversed_pieces.empty() && generator.reversed_pieces[p];
  };
  // The generator placed on the segment from `from` to `to`: its point p.
  auto place = [&](glm::dvec2 from, glm::dvec2 to, std::size_t p) {
    const glm::dvec2 along = to - from;
    const glm::dvec2 left = glm::dvec2(-along.y, along.x) * side_sign;
    return from + generator.points[p].x * along + generator.points[p].y * left;
  };
  for (int generation = 0; generation < depth; ++generation) {
    std::vector<glm::dvec2> next;
    std::vector<bool> next_reversed;
    next.reserve((points.size() - 1) * pieces + 1);
    next_reversed.reserve((points.size() - 1) * pieces);
    next.push_back(points.front());
    for (std::size_t s = 0; s + 1 < points.size(); ++s) {
      const glm::dvec2 a = points[s];
      const glm::dvec2 b = points[s + 1];
      for (std::size_t k = 1; k <= pieces; ++k) {
        // A reversed segment runs the generator from b back to a, read backwards.
        const std::size_t p = reversed[s] ? pieces - k : k;
        const std::size_t piece = reversed[s] ? p : k - 1;
        // The last point is the segment's own end, kept exact so that neighbours still meet.
        next.push_back(k == pieces ? b : (reversed[s] ? place(b, a, p) : place(a, b, p)));
        next_reversed.push_back(reversed[s] != piece_reversed(piece));
      }
    }
    points = std::move(next);
    reversed = std::move(next_reversed);
  }
  built.curve.polylines.push_back(Polyline{std::move(points)});
  if (side == BumpSide::inward) built.description += ", bumps inward";
  return built;
}

}  // namespace glint::curves
