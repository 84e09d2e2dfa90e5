#pragma once
// A Mandelbrot or Julia request's query parameters, named as `glint
// mandelbrot` / `glint julia` name their options without the dashes (re, im,
// zoom, c, iterations, size, formula, power, palette, smooth, equalize,
// distance, cycle, wide-precision), checked by the same code and refused with
// the same one-line message the command prints after "glint: ", so that a
// page and the command line agree on every value. The flags (smooth,
// equalize, distance) take 1 or 0. A parameter left out keeps the command's
// default, so the picture is, byte for byte, the command's for the same
// options.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include <glint/color/palette.h>
#include <glint/core/result.h>
#include <glint/escape/coloring.h>
#include <glint/escape/escape_time.h>

namespace glint::serve {

// What one request may ask for, beyond the command's own limits.
struct RequestLimits {
  std::size_t max_pixels = std::size_t{1} << 22;         // 2048 x 2048, about 150 MB while it renders
  std::uint32_t max_iterations = 10'000'000;             // per pixel
  double max_seconds = 60;                               // wall-clock time of one picture
};

struct EscapeRequest {
  escape::EscapeParams params;
  escape::ColorParams color;
  color::Palette palette{{}};
  std::string command;  // "mandelbrot" or "julia", the start of every message
};

// The query as the HTTP library hands it over: name -> value, a name may repeat.
using Query = std::multimap<std::string, std::string>;

// Parameters other than the picture's that an endpoint takes (a session id).
inline constexpr const char* session_parameter = "session";

// Checks every parameter and builds the render's and the colouring's
// parameters. An error's message() is the command's line (without "glint: ")
// or names the server's limit that was passed; a parameter given twice or
// not known is refused too.
Result<EscapeRequest> escape_request(escape::SetKind kind, const Query& query, const RequestLimits& limits);

// The coarse preview a stream sends before the picture: an eighth of each
// side, or coarser where that would pass stream_preview_max_pixels (a big
// canvas's preview would take as much longer: its time is its pixels'),
// with none of the picture's passes that only pay over many pixels (the
// 106-bit pass, the restart series, the vectorised kernel).
inline constexpr int stream_preview_max_pixels = 10'000;
escape::EscapeParams stream_preview_params(const escape::EscapeParams& picture);

}  // namespace glint::serve
