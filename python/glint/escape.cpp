// glint.mandelbrot, glint.julia and glint.colorize: the parameters and checks
// of `glint mandelbrot` / `glint julia`, counts returned in the render's own buffer.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include <glint/color/palette.h>
#include <glint/core/text.h>
#include <glint/escape/coloring.h>
#include <glint/escape/decimal.h>
#include <glint/escape/escape_time.h>

#include "arrays.h"

namespace glint::python {
namespace {

using namespace glint::escape;

struct EscapeArgs {
  bool julia = false;
  std::string re, im, zoom, c_re, c_im;
  long long iterations = 256;
  std::pair<int, int> size{512, 512};
  std::string formula = "plus", wide = "auto";
  int power = 2;
  bool smooth = false, distance = false;
  unsigned threads = 0;
};

EscapeParams escape_params(const EscapeArgs& a) {
  const std::string cmd = a.julia ? "julia" : "mandelbrot";
  auto bad = [&](const std::string& what) { return py::value_error(cmd + ": " + what); };
  EscapeParams params;
  params.kind = a.julia ? SetKind::julia : SetKind::mandelbrot;
  if (a.julia) {
    if (!check_decimal(a.c_re, "c") || !check_decimal(a.c_im, "c"))
      throw bad("c: expected RE,IM as two decimals, not '" + a.c_re + "," + a.c_im + "'");
    params.julia_re = std::stod(a.c_re);
    params.julia_im = std::stod(a.c_im);
  }
  params.view = View{a.re, a.im, a.zoom};
  // The CLI's checks, with its messages: the iterations' range as the
  // library states it, the size as the command line's WxH is parsed.
  if (a.iterations < 1 || a.iterations > max_iteration_limit)
    throw bad("iterations must be from 1 to " + std::to_string(max_iteration_limit) + ", not " +
              std::to_string(a.iterations));
  params.max_iterations = static_cast<std::uint32_t>(a.iterations);
  auto size = parse_image_size(std::to_string(a.size.first) + "x" + std::to_string(a.size.second), max_image_side);
  if (!size) throw bad("size: " + size.error().what);
  params.width = size->width;
  params.height = size->height;
  if (a.formula != "plus" && a.formula != "minus")
    throw bad("formula: expected plus or minus, not '" + a.formula + "'");
  params.formula = a.formula == "minus" ? Formula::minus : Formula::plus;
  params.power = a.power;
  params.smooth = a.smooth;
  params.distance = a.distance;
  params.threads = a.threads;
  if (a.wide != "auto" && a.wide != "off" && a.wide != "sensitive")
    throw bad("wide_precision: expected auto, off or sensitive, not '" + a.wide + "'");
  params.wide_precision = a.wide == "off"         ? WidePrecision::off
                          : a.wide == "sensitive" ? WidePrecision::sensitive_pixels
                                                  : WidePrecision::automatic;
  if (Status valid = validate(params); !valid) raise(with_location(valid.error(), cmd));
  return params;
}

// (counts uint32 (H, W), smooth float32 or None, distance float32 or None).
py::tuple escape_time(const EscapeArgs& args) {
  const EscapeParams params = escape_params(args);
  Result<EscapeField> rendered = make_error("not rendered");
  {
    py::gil_scoped_release unlocked;
    rendered = render_escape_time(params);
  }
  if (!rendered) raise(with_location(rendered.error(), args.julia ? "julia" : "mandelbrot"));
  EscapeField field = std::move(*rendered);
  const std::vector<py::ssize_t> shape{field.height, field.width};
  py::object smooth = py::none(), distance = py::none();
  if (params.smooth) smooth = adopt(std::move(field.smooth), shape);
  if (params.distance) distance = adopt(std::move(field.distance), shape);
  return py::make_tuple(adopt(std::move(field.counts), shape), smooth, distance);
}

template <class T>
std::vector<T> field_values(const py::array_t<T, py::array::c_style | py::array::forcecast>& values,
                            const EscapeField& field, const char* name) {
  if (values.ndim() != 2 || values.shape(0) != field.height || values.shape(1) != field.width)
    throw py::value_error(std::string("colorize: ") + name + " must have the counts' shape (H, W)");
  return {values.data(), values.data() + values.size()};
}

// `glint mandelbrot`'s colouring: smooth mode when smooth values are given,
// equalised with equalize, distance shading when distances are given.
py::array_t<std::uint8_t> colorize(
    const py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>& counts,
    const std::string& palette_name,
    const std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>>& smooth,
    const std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>>& distance, bool equalize,
    double cycle, int power) {
  if (counts.ndim() != 2) throw py::value_error("colorize: counts must be a 2-d array (H, W)");
  EscapeField field;
  field.height = static_cast<int>(counts.shape(0));
  field.width = static_cast<int>(counts.shape(1));
  field.power = power;
  field.counts.assign(counts.data(), counts.data() + counts.size());
  if (smooth) field.smooth = field_values(*smooth, field, "smooth");
  if (distance) field.distance = field_values(*distance, field, "distance");
  auto palette = color::named_palette(palette_name, 256);
  if (!palette) raise(with_location(palette.error(), "colorize: palette"));
  if (!(cycle >= 0 && cycle <= 1e9)) throw py::value_error("colorize: cycle: expected 0 to 1e9 iterations");
  ColorParams params;
  params.mode = equalize ? Coloring::equalised : smooth ? Coloring::smooth : Coloring::bands;
  params.distance_shading = distance.has_value();
  params.cycle = cycle;
  Result<Image8> image = make_error("not coloured");
  {
    py::gil_scoped_release unlocked;
    image = color_field8(field, *palette, params);
  }
  Image8 pixels = take(std::move(image));
  const std::vector<py::ssize_t> shape{pixels.height, pixels.width, pixels.channels};
  return adopt(std::move(pixels.samples), shape);
}

}  // namespace

void bind_escape(py::module_& m) {
  m.def(
      "_escape_time",
      [](bool julia, std::string re, std::string im, std::string zoom, std::string c_re, std::string c_im,
         long long iterations, std::pair<int, int> size, std::string formula, int power, bool smooth, bool distance,
         std::string wide, unsigned threads) {
        return escape_time(EscapeArgs{julia, std::move(re), std::move(im), std::move(zoom), std::move(c_re),
                                      std::move(c_im), iterations, size, std::move(formula), std::move(wide), power,
                                      smooth, distance, threads});
      },
      py::arg("julia"), py::arg("re"), py::arg("im"), py::arg("zoom"), py::arg("c_re"), py::arg("c_im"),
      py::arg("iterations"), py::arg("size"), py::arg("formula"), py::arg("power"), py::arg("smooth"),
      py::arg("distance"), py::arg("wide_precision"), py::arg("threads"));
  m.def("_colorize", &colorize, py::arg("counts"), py::kw_only(), py::arg("palette") = "fire",
        py::arg("smooth") = py::none(), py::arg("distance") = py::none(), py::arg("equalize") = false,
        py::arg("cycle") = 0.0, py::arg("power") = 2,
        "Colours escape counts as `glint mandelbrot` does -> uint8 (H, W, 3).");
}

}  // namespace glint::python
