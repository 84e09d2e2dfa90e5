#pragma once
// L-systems (Lindenmayer) drawn by turtle graphics.
//
// Symbols: the draw symbols (default F and G) move forward one step drawing
// a line; f moves forward without drawing; + turns left and - right by the
// angle; | turns round; [ saves the turtle's position and heading and ]
// restores them, starting a new stroke. Any other character is a variable that
// only the rewriting uses.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <glint/core/result.h>
#include <glint/curves/curve.h>

namespace glint::curves {

struct LSystem {
  std::string axiom;
  std::map<char, std::string> rules;  // symbols without a rule rewrite to themselves
  double angle_degrees = 90;
  std::string draw_symbols = "FG";
  double initial_heading_degrees = 0;  // 0 = towards +x
  double step = 1;
};

// Limits on the expanded string, checked before expanding.
inline constexpr std::uint64_t max_lsystem_symbols = std::uint64_t{1} << 26;

// Builds and validates an L-system from its text: rules as "F=F+F-F-F+F".
// Checks balanced brackets, one rule per symbol, the angle and the sizes.
Result<LSystem> make_lsystem(std::string_view axiom, const std::vector<std::string>& rules, double angle_degrees,
                             std::string_view draw_symbols = "FG");

// Exact sizes of the depth-th rewriting, computed without expanding.
struct LSystemSize {
  std::uint64_t symbols = 0;   // saturates at UINT64_MAX
  std::uint64_t segments = 0;  // draw symbols, saturating
};
LSystemSize lsystem_size(const LSystem& system, int depth);

// The depth-th rewriting of the axiom; fails, with the limits stated, past
// max_curve_generations, max_lsystem_symbols or max_curve_segments.
Result<std::string> expand_lsystem(const LSystem& system, int depth);

// Interprets a string with the turtle (no size check of its own).
Curve turtle_curve(const LSystem& system, std::string_view symbols);

// Expands and draws. The length is segments x step; the similarity dimension
// is given when the system is self-similar in the simple way: one drawing
// symbol rewritten into n copies of itself and turns only, whose path ends at
// distance d > 1 from its start (D = log n / log d).
Result<BuiltCurve> lsystem_curve(const LSystem& system, int depth);

// Built-in L-systems: "sierpinski" (Sierpiński's closed space-filling curve),
// "arrowhead" (Sierpiński's arrowhead curve) and "plant" (a branching plant).
std::vector<std::string> builtin_lsystem_names();
Result<LSystem> builtin_lsystem(std::string_view name);
// The built-ins' known dimensions, attached by builtin_lsystem_curve.
Result<BuiltCurve> builtin_lsystem_curve(std::string_view name, int depth);

}  // namespace glint::curves
