// glint colorize: colours an EXR keyframe (glint's, Kalles Fraktaler's or
// Fraktaler-3's) with glint's palettes and the colouring of glint mandelbrot,
// so that the same flags give the same PNG as the render that wrote it.

#include <cstdio>
#include <memory>
#include <string>

#include <glint/color/palette.h>
#include <glint/core/png.h>
#include <glint/escape/coloring.h>
#include <glint/escape/settings.h>
#include <glint/media/exr.h>

#include "command.h"
#include "file_names.h"
#include "option_checks.h"

namespace glint::cli {
namespace {

struct ColorizeOptions {
  std::string input, output, palette = "fire";
  double cycle = 0;
  int depth = 8;
  bool bands = false, smooth = false, equalize = false, distance = false;
};

int run_colorize(const ColorizeOptions& o) {
  const std::string cmd = "colorize";
  if (o.depth != 8 && o.depth != 16) return report(cmd + ": --depth: expected 8 or 16", exit_bad_input);
  auto palette = color::named_palette(o.palette, 256);
  if (!palette) return report(with_location(palette.error(), cmd + ": --palette"), exit_bad_input);
  // The flags mean what they mean to glint mandelbrot, whose colouring this repeats.
  auto mode = escape::choose_coloring(o.bands, o.smooth, o.equalize, o.cycle);
  if (!mode) return report(with_location(as_flag_error(mode.error()), cmd), exit_bad_input);
  escape::ColorParams color_params;
  color_params.mode = *mode;
  color_params.distance_shading = o.distance;
  color_params.cycle = o.cycle;
  if (Status valid = escape::validate(color_params); !valid)
    return report(with_location(as_flag_error(valid.error()), cmd), exit_bad_input);

  OutputSet outputs;
  if (Status s = reserve_outputs(outputs, {o.output}); !s) return report(with_location(s.error(), cmd), exit_failure);
  auto keyframe = media::read_escape_exr(o.input);
  if (!keyframe) return report(with_location(keyframe.error(), cmd), exit_bad_input);
  escape::EscapeField& field = keyframe->field;
  // glint mandelbrot equalises by the smooth counts when it has them; so does this, from NF.
  if (color_params.mode == escape::Coloring::smooth && field.smooth.empty())
    return report(cmd + ": " + o.input + ": --smooth needs the NF channel", exit_bad_input);
  if (o.distance && field.distance.empty())
    return report(cmd + ": " + o.input + ": --distance needs the DEX and DEY channels", exit_bad_input);
  Status written;
  if (o.depth == 16) {
    auto image = escape::color_field16(field, *palette, color_params);
    written = image ? write_png(o.output, *image) : Status(image.error());
  } else {
    auto image = escape::color_field8(field, *palette, color_params);
    written = image ? write_png(o.output, *image) : Status(image.error());
  }
  if (written) written = outputs.commit();
  if (!written) return report(with_location(written.error(), cmd), exit_failure);
  if (keyframe->not_calculated > 0)
    std::fprintf(stderr, "colorize: %zu pixels were not calculated (N = 0); coloured as the interior\n",
                 keyframe->not_calculated);
  return exit_ok;
}

std::function<int()> setup_colorize(CLI::App& app) {
  auto o = std::make_shared<ColorizeOptions>();
  app.add_option("input", o->input, "EXR keyframe (channels N or N0/N1; NF, DEX/DEY for --smooth, --distance)")
      ->required();
  app.add_option("-o,--output", o->output, "Output PNG")->required();
  app.add_option("--palette", o->palette, "Colour table: fire (default), grey, ocean, rainbow, classic");
  app.add_flag("--bands", o->bands, "The course's bands, palette[count mod 256], instead of the default colouring");
  app.add_flag("--smooth", o->smooth, "Smooth counts, N + NF, cycling through the palette every --cycle iterations");
  app.add_option("--cycle", o->cycle,
                 "Iterations per trip through the palette, for --bands and --smooth (default: its 256 entries; "
                 "given alone: --smooth)")
      ->check(finite_number());
  app.add_flag("--equalize", o->equalize, "Histogram-equalised colours");
  app.add_flag("--distance", o->distance, "Shade the exterior by the distance estimate, |(DEX, DEY)|");
  app.add_option("--depth", o->depth, "PNG bits per sample: 8 (default) or 16")->check(whole_number(0, 1u << 30));
  app.footer(
      "Colouring (default): as glint mandelbrot's, smooth counts over the view's own range (docs/mandelbrot.md).\n"
      "Memory: about 50 bytes per pixel (at most 2^28 pixels, 32768 on a side: up to 13 GB)");
  return [o] { return run_colorize(*o); };
}

const bool registered = register_command({
    "colorize",
    "Colour an EXR keyframe (glint's, Kalles Fraktaler's, Fraktaler-3's) with glint's palettes",
    [](CLI::App& app) { return setup_colorize(app); },
});

}  // namespace
}  // namespace glint::cli
