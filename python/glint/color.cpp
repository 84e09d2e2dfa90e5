// glint.color.convert: `glint color SPACE:COMPONENTS --to SPACE`, vectorised
// over arrays whose last axis holds one colour's components. The conversion,
// its range checks and its gamut fitting are the colour library's, the CLI's own.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glint/color/conversion.h>

#include "arrays.h"

namespace glint::python {
namespace {

using namespace glint::color;

Space space_named(const std::string& name) {
  const std::optional<Space> space = space_from_name(name);
  if (!space)
    throw py::value_error("color.convert: unknown colour space '" + name + "'; expected one of " + space_list());
  return *space;
}

// "values[1, 2]": the colour's index in the array, all axes but the last
// ("values" for an array of one colour).
std::string element_name(std::size_t index, const std::vector<py::ssize_t>& shape) {
  if (shape.size() == 1) return "values";
  std::vector<std::size_t> position(shape.size() - 1);
  for (std::size_t axis = position.size(); axis-- > 0;) {
    position[axis] = index % static_cast<std::size_t>(shape[axis]);
    index /= static_cast<std::size_t>(shape[axis]);
  }
  std::string name = "values[";
  for (std::size_t axis = 0; axis < position.size(); ++axis)
    name += (axis > 0 ? ", " : "") + std::to_string(position[axis]);
  return name + "]";
}

py::array_t<double> convert(const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                            const std::string& from, const std::string& to) {
  const Space source = space_named(from);
  const Space target = space_named(to);
  const std::size_t in_count = space_components(source).size();
  if (in_count == 0) raise(with_location(color_from_components(source, {}).error(), "color.convert"));
  const Result<Components> probe = color_to_components(Rgb{}, target);
  if (!probe) raise(with_location(probe.error(), "color.convert"));
  const std::size_t out_count = probe->count;
  if (values.ndim() < 1 || static_cast<std::size_t>(values.shape(values.ndim() - 1)) != in_count)
    throw py::value_error("color.convert: a " + from + " colour has " + std::to_string(in_count) +
                          " components, so the array's last axis must be " + std::to_string(in_count));
  const std::vector<py::ssize_t> in_shape(values.shape(), values.shape() + values.ndim());
  std::vector<py::ssize_t> shape = in_shape;
  shape.back() = static_cast<py::ssize_t>(out_count);
  const std::size_t count = static_cast<std::size_t>(values.size()) / in_count;
  std::vector<double> out(count * out_count);
  std::optional<Error> failed;
  {
    py::gil_scoped_release unlocked;
    const double* in = values.data();
    for (std::size_t i = 0; i < count; ++i) {
      const Result<ColorValue> color = color_from_components(source, {in + i * in_count, in_count});
      if (!color) {
        failed = with_location(color.error(), element_name(i, in_shape));
        break;
      }
      const Components converted = *color_to_components(color->rgb, target);
      std::copy_n(converted.values.begin(), out_count, out.begin() + static_cast<std::ptrdiff_t>(i * out_count));
    }
  }
  if (failed) raise(with_location(*failed, "color.convert"));
  return adopt(std::move(out), std::move(shape));
}

}  // namespace

void bind_color(py::module_& m) {
  py::module_ color = m.def_submodule("color", "Colour models, as `glint color` converts");
  color.def("convert", &convert, py::arg("values"), py::arg("source"), py::arg("target"),
            "Converts colours between rgb, cmy, cmyk, rgb8, rgb15, rgb16, hsv, hsl, xyz, lab, srgb-linear and (from) "
            "wavelength as `glint color VALUE --to TARGET` does: the same ranges, and colours outside the sRGB gamut "
            "fitted for the RGB-based targets -> float64, the same shape with the last axis resized to the target's "
            "components.");
}

}  // namespace glint::python
