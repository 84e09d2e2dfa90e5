#include <glint/curves/lsystem.h>

#include <array>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include <glint/core/portable_math.h>
#include <glint/curves/dimension.h>

#include "curve_text.h"

namespace glint::curves {
namespace {

constexpr std::size_t max_rule_length = 10000;
constexpr std::uint64_t saturated = std::numeric_limits<std::uint64_t>::max();

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return a > saturated - b ? saturated : a + b; }

std::string without_spaces(std::string_view text) {
  std::string result;
  for (char c : text)
    if (c != ' ' && c != '\t') result += c;
  return result;
}

Status check_brackets(const std::string& text, const std::string& what) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '[') ++depth;
    if (text[i] == ']' && --depth < 0)
      return make_error(what + ": ']' at position " + std::to_string(i + 1) + " has no matching '['");
  }
  if (depth != 0) return make_error(what + ": " + std::to_string(depth) + " '[' without a matching ']'");
  return {};
}

bool is_turtle_command(char c) { return c == '+' || c == '-' || c == '|' || c == '[' || c == ']'; }

std::string limits_text() {
  return "the limits are " + std::to_string(max_lsystem_symbols) + " symbols, " + std::to_string(max_curve_segments) +
         " segments and " + std::to_string(max_curve_generations) + " generations";
}

// The dimension of the simplest self-similar systems: one drawing symbol
// rewritten into n copies of itself and turns, ending at distance d from its start.
std::optional<SimilarityDimension> simple_similarity_dimension(const LSystem& system) {
  if (system.rules.size() != 1) return std::nullopt;
  const auto& [symbol, rule] = *system.rules.begin();
  if (system.draw_symbols.find(symbol) == std::string::npos) return std::nullopt;
  std::uint64_t copies = 0;
  for (char c : rule) {
    if (c == symbol) {
      ++copies;
    } else if (c != '+' && c != '-' && c != '|') {
      return std::nullopt;
    }
  }
  LSystem unit = system;
  unit.step = 1;
  unit.initial_heading_degrees = 0;
  const Curve path = turtle_curve(unit, rule);
  if (path.polylines.size() != 1 || copies < 2) return std::nullopt;
  const double span = glm::distance(path.polylines.front().points.front(), path.polylines.front().points.back());
  if (!(span > 1 + 1e-9)) return std::nullopt;
  return SimilarityDimension{std::log(double(copies)) / std::log(span),
                             "log " + std::to_string(copies) + " / log " + detail::significant_text(span, 6)};
}

}  // namespace

Result<LSystem> make_lsystem(std::string_view axiom, const std::vector<std::string>& rules, double angle_degrees,
                             std::string_view draw_symbols) {
  LSystem system;
  system.axiom = without_spaces(axiom);
  if (system.axiom.empty()) return make_error("axiom: is empty");
  if (system.axiom.size() > max_rule_length)
    return make_error("axiom: longer than " + std::to_string(max_rule_length) + " symbols (the limit)");
  GLINT_TRY(check_brackets(system.axiom, "axiom"));
  for (const std::string& text : rules) {
    const std::string rule = without_spaces(text);
    const std::size_t equals = rule.find('=');
    if (equals != 1)
      return make_error("rule '" + text + "': expected one symbol, '=' and its replacement, as in F=F+F-F-F+F");
    const char symbol = rule[0];
    if (is_turtle_command(symbol))
      return make_error("rule '" + text + "': the turtle commands + - | [ ] cannot be rewritten");
    std::string replacement = rule.substr(2);
    if (replacement.size() > max_rule_length)
      return make_error("rule '" + text + "': longer than " + std::to_string(max_rule_length) + " symbols (the limit)");
    GLINT_TRY(check_brackets(replacement, "rule '" + text + "'"));
    if (!system.rules.emplace(symbol, std::move(replacement)).second)
      return make_error("rule '" + text + "': a second rule for '" + std::string(1, symbol) + "'");
  }
  if (!std::isfinite(angle_degrees) || std::abs(angle_degrees) > 360)
    return make_error("angle: must be between -360 and 360 degrees; got " + detail::significant_text(angle_degrees, 6));
  system.angle_degrees = angle_degrees;
  system.draw_symbols = std::string(draw_symbols);
  if (system.draw_symbols.empty()) return make_error("draw symbols: none given, so nothing would be drawn");
  return system;
}

LSystemSize lsystem_size(const LSystem& system, int depth) {
  std::array<std::uint64_t, 256> symbols{};
  std::array<std::uint64_t, 256> segments{};
  for (int c = 0; c < 256; ++c) {
    symbols[c] = 1;
    segments[c] = system.draw_symbols.find(static_cast<char>(c)) != std::string::npos ? 1 : 0;
  }
  for (int d = 0; d < depth; ++d) {
    std::array<std::uint64_t, 256> next_symbols = symbols;
    std::array<std::uint64_t, 256> next_segments = segments;
    for (const auto& [symbol, replacement] : system.rules) {
      std::uint64_t count = 0;
      std::uint64_t drawn = 0;
      for (char c : replacement) {
        count = saturating_add(count, symbols[static_cast<unsigned char>(c)]);
        drawn = saturating_add(drawn, segments[static_cast<unsigned char>(c)]);
      }
      next_symbols[static_cast<unsigned char>(symbol)] = count;
      next_segments[static_cast<unsigned char>(symbol)] = drawn;
    }
    symbols = next_symbols;
    segments = next_segments;
  }
  LSystemSize size;
  for (char c : system.axiom) {
    size.symbols = saturating_add(size.symbols, symbols[static_cast<unsigned char>(c)]);
    size.segments = saturating_add(size.segments, segments[static_cast<unsigned char>(c)]);
  }
  return size;
}

Result<std::string> expand_lsystem(const LSystem& system, int depth) {
  if (depth < 0) return make_error("depth must be 0 or more; got " + std::to_string(depth));
  if (depth > max_curve_generations)
    return make_error("depth " + std::to_string(depth) + " is more than " + std::to_string(max_curve_generations) +
                      " generations; " + limits_text());
  const LSystemSize size = lsystem_size(system, depth);
  if (size.symbols > max_lsystem_symbols || size.segments > max_curve_segments) {
    auto count = [](std::uint64_t n) { return n == saturated ? std::string("more than 2^64") : std::to_string(n); };
    return make_error("depth " + std::to_string(depth) + " would make " + count(size.symbols) + " symbols and " +
                      count(size.segments) + " segments; " + limits_text());
  }
  std::string current = system.axiom;
  for (int d = 0; d < depth; ++d) {
    std::string next;
    next.reserve(static_cast<std::size_t>(lsystem_size(system, d + 1).symbols));
    for (char c : current) {
      const auto rule = system.rules.find(c);
      if (rule == system.rules.end()) {
        next += c;
      } else {
        next += rule->second;
      }
    }
    current = std::move(next);
  }
  return current;
}

Curve turtle_curve(const LSystem& system, std::string_view symbols) {
  struct Turtle {
    glm::dvec2 position{0, 0};
    double heading_turns = 0;
  };
  Turtle turtle;
  turtle.heading_turns = system.initial_heading_degrees / 360;
  const double turn = system.angle_degrees / 360;
  std::vector<Turtle> saved;
  Curve curve;
  Polyline stroke;
  auto finish_stroke = [&] {
    if (stroke.points.size() >= 2) curve.polylines.push_back(std::move(stroke));
    stroke = Polyline{};
  };
  auto rotate = [&](double turns) {
    turtle.heading_turns += turns;
    turtle.heading_turns -= std::floor(turtle.heading_turns);  // kept in [0, 1): exact, and no drift
  };
  for (char c : symbols) {
    if (system.draw_symbols.find(c) != std::string::npos || c == 'f') {
      const auto [cos_h, sin_h] = portable_cos_sin_turns(turtle.heading_turns);
      const glm::dvec2 next = turtle.position + system.step * glm::dvec2(cos_h, sin_h);
      if (c == 'f' && system.draw_symbols.find('f') == std::string::npos) {
        finish_stroke();
      } else {
        if (stroke.points.empty()) stroke.points.push_back(turtle.position);
        stroke.points.push_back(next);
      }
      turtle.position = next;
    } else if (c == '+') {
      rotate(turn);
    } else if (c == '-') {
      rotate(-turn);
    } else if (c == '|') {
      rotate(0.5);
    } else if (c == '[') {
      saved.push_back(turtle);
    } else if (c == ']' && !saved.empty()) {
      finish_stroke();
      turtle = saved.back();
      saved.pop_back();
    }
  }
  finish_stroke();
  return curve;
}

Result<BuiltCurve> lsystem_curve(const LSystem& system, int depth) {
  auto symbols = expand_lsystem(system, depth);
  if (!symbols) return symbols.error();
  BuiltCurve built;
  built.curve = turtle_curve(system, *symbols);
  built.segments = lsystem_size(system, depth).segments;
  if (built.segments == 0) return make_error("the L-system draws nothing at depth " + std::to_string(depth));
  built.exact_length = double(built.segments) * system.step;
  built.dimension = simple_similarity_dimension(system);
  built.description = "lsystem: axiom " + system.axiom + ", " + std::to_string(system.rules.size()) +
                      (system.rules.size() == 1 ? " rule" : " rules") + ", angle " +
                      detail::significant_text(system.angle_degrees, 6) + ", depth " + std::to_string(depth);
  return built;
}

std::vector<std::string> builtin_lsystem_names() { return {"sierpinski", "arrowhead", "plant"}; }

Result<LSystem> builtin_lsystem(std::string_view name) {
  if (name == "sierpinski") return make_lsystem("F--XF--F--XF", {"X=XF+G+XF--F--XF+G+X"}, 45);
  if (name == "arrowhead") return make_lsystem("F", {"F=G-F-G", "G=F+G+F"}, 60);
  if (name == "plant") {
    auto plant = make_lsystem("X", {"X=F+[[X]-X]-F[-FX]+X", "F=FF"}, 25, "F");
    if (plant) plant->initial_heading_degrees = 65;
    return plant;
  }
  return make_error("no built-in L-system named '" + std::string(name) +
                    "'; the built-ins are sierpinski, arrowhead, plant");
}

Result<BuiltCurve> builtin_lsystem_curve(std::string_view name, int depth) {
  auto system = builtin_lsystem(name);
  if (!system) return system.error();
  // The arrowhead keeps its width of 1 at every depth: each generation has 3 times the segments at half the step.
  if (name == "arrowhead" && depth >= 0 && depth <= max_curve_generations) system->step = std::ldexp(1.0, -depth);
  auto built = lsystem_curve(*system, depth);
  if (!built) return built.error();
  if (name == "sierpinski") built->dimension = SimilarityDimension{2.0, "space-filling (log 4 / log 2)"};
  if (name == "arrowhead") built->dimension = SimilarityDimension{std::log(3.0) / std::log(2.0), "log 3 / log 2"};
  built->description = std::string(name) + ": depth " + std::to_string(depth);
  return built;
}

}  // namespace glint::curves
