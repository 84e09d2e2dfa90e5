// glint curve KIND: fractal curves generation by generation (Koch family,
// space-filling curves, L-systems), written as SVG, PNG or CSV.

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <glint/curves/curve_io.h>
#include <glint/curves/generator_curve.h>
#include <glint/curves/lsystem.h>
#include <glint/curves/space_filling.h>

#include "command.h"
#include "file_names.h"
#include "option_checks.h"

namespace glint::cli {
namespace {

struct CurveOptions {
  std::string kind;
  int depth = -1;  // -1: the kind's default
  std::string initiator;
  std::string generator;
  std::string bump = "out";
  std::string axiom;
  std::vector<std::string> rules;
  double angle = 90;
  std::string draw = "FG";
  double heading = 0;
  std::string output;
  std::string format;  // empty: by the output's extension
  curves::PlotStyle style;
};

const char* kinds_text = "koch, snowflake, dragon, levy, hilbert, peano, sierpinski, arrowhead, plant, lsystem";

int default_depth(const std::string& kind) {
  if (kind == "dragon" || kind == "levy") return 12;
  if (kind == "peano") return 3;
  if (kind == "plant") return 5;
  return 4;
}

Result<curves::BuiltCurve> build(const CurveOptions& options, int depth) {
  const std::string& kind = options.kind;
  if (kind == "koch" || kind == "snowflake" || kind == "dragon" || kind == "levy") {
    std::string initiator_text =
        options.initiator.empty() ? (kind == "snowflake" ? "triangle" : "segment") : options.initiator;
    std::string generator_text =
        options.generator.empty() ? (kind == "koch" || kind == "snowflake" ? "koch" : kind) : options.generator;
    if ((kind == "dragon" || kind == "levy") && !options.generator.empty())
      return make_error("--generator: '" + kind + "' has its own generator; use 'glint curve koch --generator ...'");
    auto initiator = curves::parse_initiator(initiator_text);
    if (!initiator) return with_location(initiator.error(), "--initiator");
    auto generator = curves::parse_generator(generator_text);
    if (!generator) return with_location(generator.error(), "--generator");
    if (options.bump != "out" && options.bump != "in") return make_error("--bump: expected 'out' or 'in'");
    return curves::generator_curve(*initiator, *generator, depth,
                                   options.bump == "in" ? curves::BumpSide::inward : curves::BumpSide::outward);
  }
  if (kind == "hilbert") return curves::hilbert_curve(depth);
  if (kind == "peano") return curves::peano_curve(depth);
  if (kind == "sierpinski" || kind == "arrowhead" || kind == "plant") return curves::builtin_lsystem_curve(kind, depth);
  if (kind == "lsystem") {
    if (options.axiom.empty()) return make_error("lsystem: --axiom is required (with --rule and --angle)");
    auto system = curves::make_lsystem(options.axiom, options.rules, options.angle, options.draw);
    if (!system) return system.error();
    system->initial_heading_degrees = options.heading;
    return curves::lsystem_curve(*system, depth);
  }
  return make_error("unknown curve '" + kind + "'; expected one of " + kinds_text);
}

int run_curve(const CurveOptions& options) {
  const int depth = options.depth >= 0 ? options.depth : default_depth(options.kind);
  if (!options.format.empty() && options.output.empty())
    return report("curve: --format: applies to -o, which is not given", exit_bad_input);
  curves::CurveFileFormat format{};
  if (!options.output.empty()) {
    auto chosen = curve_output_format(options.output, options.format);
    if (!chosen) return report(with_location(chosen.error(), "curve"), exit_bad_input);
    format = *chosen;
    const Status style = curves::validate_plot_style(options.style);
    if (!style) return report(with_location(style.error(), "curve"), exit_bad_input);
  }
  OutputSet outputs;
  if (Status s = reserve_outputs(outputs, {options.output}); !s)
    return report(with_location(s.error(), "curve"), exit_failure);
  auto built = build(options, depth);
  if (!built) return report(with_location(built.error(), "curve"), exit_bad_input);
  // Finite input can still reach past the largest double (a 1e308 initiator
  // grows with each generation): refused as the input it comes from.
  const double largest = largest_coordinate(built->curve);
  const bool drawn = !options.output.empty() && format != curves::CurveFileFormat::csv;
  const char* input = !options.initiator.empty() ? "--initiator" : "--generator";
  const char* too_large = !std::isfinite(largest)                   ? "coordinates pass the largest double"
                          : drawn && largest > max_drawn_coordinate ? "coordinates pass 1e300, too large to draw"
                          : !std::isfinite(built->exact_length)     ? "length passes the largest double"
                                                                    : nullptr;
  if (too_large != nullptr)
    return report(std::string("curve: ") + input + ": the curve's " + too_large + "; give smaller coordinates",
                  exit_bad_input);
  std::FILE* summary = summary_stream({options.output});
  std::fprintf(summary, "%s\n", built->description.c_str());
  std::fprintf(summary, "segments: %llu\n", static_cast<unsigned long long>(built->segments));
  std::fprintf(summary, "length: %.10g\n", built->exact_length);
  if (built->dimension) {
    std::fprintf(summary, "similarity dimension: %.6g (%s)\n", built->dimension->value,
                 built->dimension->formula.c_str());
  } else {
    std::fprintf(summary, "similarity dimension: not known for this system (measure it: glint dimension FILE)\n");
  }
  if (!options.output.empty()) {
    const Status written = curves::write_curve_file(options.output, built->curve, options.style, format);
    if (!written) return report(with_location(written.error(), "curve"), exit_failure);
    if (Status committed = outputs.commit(); !committed)
      return report(with_location(committed.error(), "curve"), exit_failure);
    std::fprintf(summary, "wrote %s\n", options.output.c_str());
  }
  return exit_ok;
}

const bool registered = register_command({
    "curve",
    "Fractal curves: Koch family, dragon, Hilbert, Peano, Sierpinski, L-systems (SVG, PNG or CSV)",
    [](CLI::App& app) -> std::function<int()> {
      auto options = std::make_shared<CurveOptions>();
      app.add_option("kind", options->kind, std::string("The curve: ") + kinds_text)->required();
      app.add_option(
             "--depth,--order,-d", options->depth,
             "Generations (the order of a space-filling curve); default 4 (peano 3, dragon and levy 12, plant 5)")
          ->check(whole_number(0, 1u << 30));
      app.add_option("--initiator", options->initiator,
                     "koch: segment, triangle, square or a polyline 'x,y x,y ...' (closed if it ends where it starts)");
      app.add_option("--generator", options->generator,
                     "koch: square-bump, koch, quadratic-koch, levy, dragon or points from 0,0 to 1,0: "
                     "'0,0 0.333,0 0.5,0.289 0.667,0 1,0'");
      app.add_option("--bump", options->bump,
                     "koch: the generator's bump points 'out' of the figure (default) or 'in'");
      app.add_option("--axiom", options->axiom, "lsystem: the start string");
      app.add_option("--rule", options->rules, "lsystem: a rule such as F=F+F-F-F+F (repeat for more)");
      app.add_option("--angle", options->angle, "lsystem: the turning angle in degrees (default 90)")
          ->check(finite_number());
      app.add_option("--draw", options->draw, "lsystem: the symbols that draw a step (default FG; f moves)");
      app.add_option("--heading", options->heading, "lsystem: the initial heading in degrees (0 = +x)")
          ->check(finite_number());
      app.add_option("-o,--output", options->output, "Write the curve: .svg, .png or .csv");
      app.add_option("--format", options->format, curve_format_help)->check(CLI::IsMember(curve_format_names));
      app.add_option("--size", options->style.size, "Picture size in pixels along the longer side (default 1024)")
          ->check(whole_number(1, 1u << 30));
      app.add_option("--stroke-width", options->style.stroke_width, "Line width in pixels (default 1.5)")
          ->check(finite_number());
      app.footer(
          "Prints the description, the number of segments, the exact length and the similarity dimension.\n"
          "Limits: " +
          std::to_string(curves::max_curve_segments) + " segments and " +
          std::to_string(curves::max_curve_generations) +
          " generations, checked before any work.\n"
          "Memory: about 25 bytes per segment, 45 with a .csv and 70 with an .svg (the segment limit: 110, 180 and "
          "280 MB); a .png adds 4 bytes per pixel (8192 on its longer side: 250 MB in all).\n"
          "Examples:\n"
          "  glint curve koch --initiator square --generator square-bump --depth 4 -o c4.svg\n"
          "  glint curve hilbert --order 6 -o hilbert.png\n"
          "  glint curve lsystem --axiom F --rule F=F+F-F-F+F --angle 90 --depth 4 -o quadratic.svg");
      return [options] { return run_curve(*options); };
    },
});

}  // namespace
}  // namespace glint::cli
