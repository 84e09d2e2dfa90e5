// glint color VALUE --to SPACE | --all: converts a colour between the models.

#include <cstdio>
#include <memory>
#include <set>
#include <string>

#include <glint/color/notation.h>

#include "command.h"

namespace glint::cli {
namespace {

struct ColorOptions {
  std::string value;
  std::string to;
  bool all = false;
};

int run_color(const ColorOptions& options) {
  if (options.all == !options.to.empty()) {
    return report("color: give exactly one of --to SPACE or --all", exit_bad_input);
  }
  std::optional<color::Space> target;
  if (!options.to.empty()) {
    target = color::space_from_name(options.to);
    if (!target) {
      return report("color: --to: unknown colour space '" + options.to + "'; expected one of " + color::space_list(),
                    exit_bad_input);
    }
  }
  const Result<color::ColorValue> value = color::parse_color_value(options.value);
  if (!value) return report(with_location(value.error(), "color"), exit_bad_input);

  std::vector<std::string> lines;
  std::vector<std::string> notes = value->notes;
  const auto convert = [&](color::Space space) -> Status {
    Result<color::FormattedColor> formatted = color::format_color_value(value->rgb, space);
    if (!formatted) return formatted.error();
    lines.push_back(formatted->text);
    notes.insert(notes.end(), formatted->notes.begin(), formatted->notes.end());
    return {};
  };
  if (target) {
    const Status status = convert(*target);
    if (!status) return report(with_location(status.error(), "color: --to"), exit_bad_input);
  } else {
    for (color::Space space : color::all_spaces()) {
      if (space == color::Space::wavelength) continue;
      const Status status = convert(space);
      if (!status) return report(with_location(status.error(), "color"), exit_failure);
    }
  }
  std::set<std::string> shown;
  for (const std::string& note : notes) {
    if (shown.insert(note).second) report("color: note: " + note, exit_ok);
  }
  for (const std::string& line : lines) std::printf("%s\n", line.c_str());
  return exit_ok;
}

const bool registered = register_command({
    "color",
    "Convert a colour between RGB, CMY, CMYK, HSV, HSL, hex, XYZ, L*a*b* and more",
    [](CLI::App& app) -> std::function<int()> {
      auto options = std::make_shared<ColorOptions>();
      app.add_option("value", options->value,
                     "The colour as SPACE:COMPONENTS, e.g. rgb:0.3,0.2,0.4, cmyk:0.1,0.2,0,0.6, hex:#4d3366, "
                     "wavelength:550")
          ->required();
      app.add_option("--to", options->to, "The space to convert to: " + color::space_list() + " (not wavelength)");
      app.add_flag("--all", options->all, "Print the colour in every space");
      app.footer(
          "Output uses the input syntax, so it can be fed back in; numbers have at most 6 decimals.\n"
          "Notes on standard error say when a value was adjusted (an illegal CMYK, a colour outside sRGB).\n"
          "Memory: constant (about 10 MB).");
      return [options] { return run_color(*options); };
    },
});

}  // namespace
}  // namespace glint::cli
