#pragma once
// glint mandelbrot/julia --poster: one image larger than memory should hold,
// rendered in bands of rows over the ranks of an MPI run (or in one
// process), against one reference orbit computed on the root and
// broadcast, and written top to bottom as a streamed PNG. Each rank builds
// the BLA table once, with its first band, and keeps it with the orbit for
// the others. Memory on every rank: one band (about 35 bytes a pixel), the
// orbit and its BLA table (3 to 5 times the orbit's bytes).

#include <string>

#include <glint/cluster/session.h>
#include <glint/color/palette.h>
#include <glint/core/result.h>
#include <glint/escape/coloring.h>
#include <glint/escape/escape_time.h>

namespace glint::cli {

// Bands of about this many pixels (and at most max_image_side rows) unless
// --band-rows says otherwise.
inline constexpr long long poster_band_pixels = 1 << 21;

// A poster's WIDTHxHEIGHT: width up to escape::max_image_side, height up to
// escape::max_poster_side. The error's place is "size".
Status set_poster_size(escape::EscapeParams& params, const std::string& size);

struct PosterJob {
  escape::EscapeParams params;  // of the whole image
  const color::Palette* palette = nullptr;
  escape::ColorParams color;  // bands or smooth: the colour of a pixel depends on it alone
  int depth = 8;
  int band_rows = 0;  // 0: about poster_band_pixels
  std::string output, write_location;
  bool progress = false;  // a progress bar on the root
};

// Renders and writes the poster; every rank returns the same status.
Status render_poster(const cluster::Session& session, const PosterJob& job);

}  // namespace glint::cli
