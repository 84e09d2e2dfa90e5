#pragma once
// The escape-time options by name, as `glint mandelbrot` / `glint julia` and
// glint.mandelbrot / glint.julia take them, checked and turned into
// EscapeParams in one place, so that both refuse the same input with the
// same message. An error's `where` is the option's key ("formula",
// "widePrecision", "c", "size"), which the CLI writes as its flag
// (--wide-precision) and Python as its keyword (wide_precision).

#include <string>

#include <glint/core/result.h>
#include <glint/escape/coloring.h>
#include <glint/escape/escape_time.h>

namespace glint::escape {

struct EscapeSettings {
  SetKind kind = SetKind::mandelbrot;
  View view;                     // decimals, checked by validate()
  std::string c;                 // a Julia set's c: "RE,IM", two decimals
  long long iterations = 256;    // 1 .. max_iteration_limit
  std::string size = "512x512";  // WIDTHxHEIGHT, each 1 .. max_image_side
  std::string formula = "plus";  // "plus" (z^d + c) or "minus" (z^d - c)
  int power = 2;                 // 2 .. max_power
  bool smooth = false, distance = false;
  std::string wide_precision = "auto";  // "auto", "off" or "sensitive"
  unsigned threads = 0;
};

// The view each command starts from: the whole Mandelbrot set (centre
// -0.75), or a Julia set centred on 0.
View default_view(SetKind kind);

// Every setting checked (validate() included) -> the render's parameters.
Result<EscapeParams> escape_params(const EscapeSettings& settings);

// Checks the colouring's parameters (the cycle's range; key "cycle").
Status validate(const ColorParams& params);

}  // namespace glint::escape
