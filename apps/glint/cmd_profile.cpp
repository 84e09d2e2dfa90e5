// glint profile: mountain profiles by Brownian walk, random midpoint
// displacement or spectral synthesis, with their measured dimension.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include <glint/curves/curve_io.h>
#include <glint/curves/dimension.h>
#include <glint/curves/profile.h>

#include "command.h"
#include "file_names.h"
#include "option_checks.h"

namespace glint::cli {
namespace {

struct ProfileCommandOptions {
  std::string method = "midpoint";
  double dimension = 0;
  double hurst = 0;
  std::size_t points = 1025;
  std::uint64_t seed = 1;
  double amplitude = 0;
  std::string control;
  double jitter = 0;
  std::string probabilities;
  std::string output;
  std::string format;  // empty: by the output's extension
  curves::PlotStyle style;
};

Result<std::array<double, 3>> parse_probabilities(const std::string& text) {
  std::array<double, 3> values{};
  std::istringstream stream(text);
  std::string item;
  int count = 0;
  while (std::getline(stream, item, ',')) {
    if (count == 3) return make_error("--probabilities: expected three numbers NE,E,SE such as 0.25,0.5,0.25");
    try {
      std::size_t used = 0;
      values[count] = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      return make_error("--probabilities: '" + item + "' is not a number");
    }
    ++count;
  }
  if (count != 3) return make_error("--probabilities: expected three numbers NE,E,SE such as 0.25,0.5,0.25");
  return values;
}

int run_profile(const ProfileCommandOptions& command) {
  curves::ProfileOptions options;
  auto method = curves::parse_profile_method(command.method);
  if (!method) return report(with_location(method.error(), "profile: --method"), exit_bad_input);
  options.method = *method;
  if (command.dimension != 0 && command.hurst != 0)
    return report("profile: give --dimension D or --hurst H (D = 2 - H), not both", exit_bad_input);
  if (options.method == curves::ProfileMethod::brownian) {
    if ((command.dimension != 0 && command.dimension != 1.5) || (command.hurst != 0 && command.hurst != 0.5))
      return report(
          "profile: a Brownian walk has D = 1.5 (H = 0.5); --dimension and --hurst apply to midpoint and spectral",
          exit_bad_input);
  } else {
    const double dimension = command.dimension != 0 ? command.dimension : 1.15;
    if (command.hurst == 0 && !(dimension > 1 && dimension < 2))
      return report("profile: --dimension " + std::to_string(dimension) + " is outside (1, 2) (D = 2 - H, H in (0, 1))",
                    exit_bad_input);
    options.hurst = command.hurst != 0 ? command.hurst : 2 - dimension;
  }
  options.points = command.points;
  options.seed = command.seed;
  options.amplitude = command.amplitude;
  options.split_jitter = command.jitter;
  if (!command.control.empty()) {
    auto controls = curves::parse_point_list(command.control, 10000);
    if (!controls) return report(with_location(controls.error(), "profile: --control"), exit_bad_input);
    options.control_points = std::move(*controls);
  }
  if (!command.probabilities.empty()) {
    if (options.method != curves::ProfileMethod::brownian)
      return report("profile: --probabilities applies to --method brownian", exit_bad_input);
    auto probabilities = parse_probabilities(command.probabilities);
    if (!probabilities) return report(with_location(probabilities.error(), "profile"), exit_bad_input);
    options.step_probabilities = *probabilities;
  }
  const Status valid = curves::validate_profile_options(options);
  if (!valid) return report(with_location(valid.error(), "profile"), exit_bad_input);
  if (!command.format.empty() && command.output.empty())
    return report("profile: --format: applies to -o, which is not given", exit_bad_input);
  curves::CurveFileFormat format{};
  if (!command.output.empty()) {
    auto chosen = curve_output_format(command.output, command.format);
    if (!chosen) return report(with_location(chosen.error(), "profile"), exit_bad_input);
    format = *chosen;
    const Status style = curves::validate_plot_style(command.style);
    if (!style) return report(with_location(style.error(), "profile"), exit_bad_input);
  }

  OutputSet outputs;
  if (Status s = reserve_outputs(outputs, {command.output}); !s)
    return report(with_location(s.error(), "profile"), exit_failure);
  auto profile = curves::generate_profile(options);
  if (!profile) return report(with_location(profile.error(), "profile"), exit_failure);
  const bool finite = std::all_of(profile->points.begin(), profile->points.end(),
                                  [](glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); });
  if (!finite)
    return report("profile: --amplitude or --control: the heights pass the largest double; give smaller ones",
                  exit_bad_input);
  const bool drawn = !command.output.empty() && format != curves::CurveFileFormat::csv;
  if (drawn && largest_coordinate(curves::profile_curve(*profile)) > max_drawn_coordinate)
    return report("profile: --amplitude or --control: the profile passes 1e300, too large to draw; give smaller values",
                  exit_bad_input);
  std::FILE* summary = summary_stream({command.output});
  std::fprintf(summary, "%s\n", profile->description.c_str());
  auto measured = curves::profile_dimension(profile->points);
  if (measured) {
    std::fprintf(summary, "measured: D = %.3f (%s over lags %g to %g, r^2 = %.4f)\n", measured->dimension,
                 measured->method.c_str(), measured->scales.front(), measured->scales.back(), measured->r_squared);
  }
  if (!command.output.empty()) {
    const Status written =
        curves::write_curve_file(command.output, curves::profile_curve(*profile), command.style, format);
    if (!written) return report(with_location(written.error(), "profile"), exit_failure);
    if (Status committed = outputs.commit(); !committed)
      return report(with_location(committed.error(), "profile"), exit_failure);
    std::fprintf(summary, "wrote %s\n", command.output.c_str());
  }
  return exit_ok;
}

const bool registered = register_command({
    "profile",
    "Mountain profiles: Brownian walk, random midpoint displacement or spectral synthesis of fBm",
    [](CLI::App& app) -> std::function<int()> {
      auto options = std::make_shared<ProfileCommandOptions>();
      app.add_option("--method", options->method, "brownian, midpoint (default) or spectral");
      app.add_option("--dimension", options->dimension, "The profile's dimension D = 2 - H in (1, 2); default 1.15")
          ->check(finite_number());
      app.add_option("--hurst", options->hurst, "The Hurst exponent H in (0, 1), instead of --dimension")
          ->check(finite_number());
      app.add_option("--points", options->points, "Number of points (midpoint: (controls - 1) x 2^k + 1); default 1025")
          ->check(whole_number(0, 1u << 30));
      app.add_option("--seed", options->seed, "Random seed; the same seed gives the same profile everywhere")
          ->check(whole_number(0, UINT64_MAX));
      app.add_option("--amplitude", options->amplitude,
                     "Standard deviation of the rise across the whole width (default a quarter of the width)")
          ->check(finite_number(0));
      app.add_option("--control", options->control, "The basic shape as points 'x,y x,y ...' with increasing x");
      app.add_option("--jitter", options->jitter,
                     "midpoint: split each interval at a random point in its middle fraction J instead of its midpoint")
          ->check(finite_number());
      app.add_option("--probabilities", options->probabilities,
                     "brownian: probabilities of the steps NE,E,SE (default 1/3 each)");
      app.add_option("-o,--output", options->output, "Write the profile: .svg, .png or .csv");
      app.add_option("--format", options->format, curve_format_help)->check(CLI::IsMember(curve_format_names));
      app.add_option("--size", options->style.size, "Picture size in pixels along the longer side (default 1024)")
          ->check(whole_number(1, 1u << 30));
      app.add_option("--stroke-width", options->style.stroke_width, "Line width in pixels (default 1.5)")
          ->check(finite_number());
      app.footer(
          "Prints what was generated and its dimension measured by the madogram.\n"
          "Memory: about 70 bytes per point (the 4194305-point limit: 290 MB with a .csv, 270 MB with an 8192-pixel "
          ".png).\n"
          "Example: glint profile --method midpoint --dimension 1.15 --points 1025 --seed 7 -o profile.svg");
      return [options] { return run_profile(*options); };
    },
});

}  // namespace
}  // namespace glint::cli
