// glint.mandelbrot, glint.julia and glint.colorize: the settings and checks of
// `glint mandelbrot` / `glint julia` (escape/settings.h, shared with the CLI),
// counts returned in the render's own buffer.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include <glint/color/palette.h>
#include <glint/escape/coloring.h>
#include <glint/escape/escape_time.h>
#include <glint/escape/settings.h>

#include "arrays.h"

namespace glint::python {
namespace {

using namespace glint::escape;

// (counts uint32 (H, W), smooth float32 or None, distance float32 or None).
py::tuple escape_time(const EscapeSettings& settings) {
  const std::string cmd = settings.kind == SetKind::julia ? "julia" : "mandelbrot";
  Result<EscapeParams> checked = escape_params(settings);
  if (!checked) raise(with_location(as_keyword_error(checked.error()), cmd));
  const EscapeParams params = std::move(*checked);
  Result<EscapeField> rendered = make_error("not rendered");
  {
    py::gil_scoped_release unlocked;
    rendered = render_escape_time(params);
  }
  if (!rendered) raise(with_location(rendered.error(), cmd));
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

// `glint mandelbrot`'s colouring, its mode chosen as the CLI chooses it
// (choose_coloring): the view's range by default (of mu where smooth values
// are given), bands with bands, smooth cycling with a cycle, equalised with
// equalize; distance shading when distances are given.
py::array_t<std::uint8_t> colorize(
    const py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>& counts,
    const std::string& palette_name,
    const std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>>& smooth,
    const std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>>& distance, bool equalize,
    double cycle, int power, bool bands) {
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
  auto mode = choose_coloring(bands, false, equalize, cycle);
  if (!mode) raise(with_location(as_keyword_error(mode.error()), "colorize"));
  ColorParams params;
  params.mode = *mode;
  params.distance_shading = distance.has_value();
  params.cycle = cycle;
  if (Status valid = validate(params); !valid) raise(with_location(as_keyword_error(valid.error()), "colorize"));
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
      [](bool julia, std::string re, std::string im, std::string zoom, std::string c, long long iterations,
         std::string size, std::string formula, int power, bool smooth, bool distance, std::string wide,
         unsigned threads) {
        EscapeSettings settings;
        settings.kind = julia ? SetKind::julia : SetKind::mandelbrot;
        settings.view = View{std::move(re), std::move(im), std::move(zoom)};
        settings.c = std::move(c);
        settings.iterations = iterations;
        settings.size = std::move(size);
        settings.formula = std::move(formula);
        settings.power = power;
        settings.smooth = smooth;
        settings.distance = distance;
        settings.wide_precision = std::move(wide);
        settings.threads = threads;
        return escape_time(settings);
      },
      py::arg("julia"), py::arg("re"), py::arg("im"), py::arg("zoom"), py::arg("c"), py::arg("iterations"),
      py::arg("size"), py::arg("formula"), py::arg("power"), py::arg("smooth"), py::arg("distance"),
      py::arg("wide_precision"), py::arg("threads"));
  m.def("_colorize", &colorize, py::arg("counts"), py::kw_only(), py::arg("palette") = "fire",
        py::arg("smooth") = py::none(), py::arg("distance") = py::none(), py::arg("equalize") = false,
        py::arg("cycle") = 0.0, py::arg("power") = 2, py::arg("bands") = false,
        "Colours escape counts as `glint mandelbrot` does -> uint8 (H, W, 3).");
}

}  // namespace glint::python
