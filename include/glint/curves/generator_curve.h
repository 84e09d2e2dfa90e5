#pragma once
// Generator curves, the Koch family: an initiator polyline whose every segment
// is replaced, generation after generation, by a generator polyline from
// (0, 0) to (1, 0) scaled, rotated and placed on it.

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include <glint/core/result.h>
#include <glint/curves/curve.h>

namespace glint::curves {

struct Generator {
  std::string name;
  // From exactly (0, 0) to exactly (1, 0); piece i runs from points[i] to points[i + 1].
  std::vector<glm::dvec2> points;
  // Piece i is traversed backwards: the generator is placed from the piece's
  // end to its start, so its bump falls on the other side and its own pieces
  // come in reverse order. The Heighway dragon (the Lévy generator with its
  // second piece reversed) needs this; empty means no piece is reversed.
  std::vector<bool> reversed_pieces;
};

struct Initiator {
  std::string name;
  std::vector<glm::dvec2> points;  // closed when the last point equals the first
};

// Which side the generator's bump goes. For a closed initiator "outward" is
// outside the polygon whatever its orientation; for an open one it is the
// left of the direction of travel, as the generator is drawn (up for a
// segment from (0, 0) to (1, 0)).
enum class BumpSide { outward, inward };

// Built-in generators: "square-bump" (the course's: 5 pieces of 1/3),
// "koch" (4 pieces of 1/3), "quadratic-koch" (the Minkowski sausage: 8 pieces
// of 1/4), "levy" (Lévy C: 2 pieces of 1/√2) and "dragon" (Heighway: the Lévy
// generator with its second piece reversed).
std::vector<std::string> builtin_generator_names();
// A built-in name, or a point list such as "0,0 0.333,0 0.5,0.289 0.667,0 1,0".
Result<Generator> parse_generator(std::string_view text);
// Checks the endpoints, that there are at least two pieces, that no piece is
// empty or as long as the generator itself, and the size limits.
Status validate_generator(const Generator& generator);

// "segment", "triangle" (equilateral), "square" (all with side 1), or a point list.
std::vector<std::string> builtin_initiator_names();
Result<Initiator> parse_initiator(std::string_view text);

// Lengths of the generator's pieces (the similarity ratios).
std::vector<double> generator_ratios(const Generator& generator);

// Segment count and exact length of generation `depth`, and the similarity
// dimension, without building anything. Fails with the limits stated when the
// depth exceeds max_curve_generations or the curve max_curve_segments.
Result<BuiltCurve> plan_generator_curve(const Initiator& initiator, const Generator& generator, int depth);

// Builds generation `depth` (0 is the initiator itself).
Result<BuiltCurve> generator_curve(const Initiator& initiator, const Generator& generator, int depth,
                                   BumpSide side = BumpSide::outward);

}  // namespace glint::curves
