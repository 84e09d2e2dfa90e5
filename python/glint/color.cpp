// glint.color.convert: the colour models of `glint color`, vectorised over
// arrays whose last axis holds one colour's components.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <glint/color/cie.h>
#include <glint/color/models.h>
#include <glint/color/srgb.h>

#include "arrays.h"

namespace glint::python {
namespace {

using namespace glint::color;

enum class Model { rgb, cmy, cmyk, hsv, hsl, xyz, lab, srgb_linear };

struct ModelName {
  const char* name;
  Model model;
  int components;
};

constexpr std::array<ModelName, 8> models{{{"rgb", Model::rgb, 3},
                                           {"cmy", Model::cmy, 3},
                                           {"cmyk", Model::cmyk, 4},
                                           {"hsv", Model::hsv, 3},
                                           {"hsl", Model::hsl, 3},
                                           {"xyz", Model::xyz, 3},
                                           {"lab", Model::lab, 3},
                                           {"srgb-linear", Model::srgb_linear, 3}}};

const ModelName& model_named(const std::string& name) {
  for (const ModelName& m : models)
    if (name == m.name) return m;
  throw py::value_error("color.convert: unknown colour space '" + name +
                        "'; expected one of rgb, cmy, cmyk, hsv, hsl, xyz, lab, srgb-linear");
}

// Into the course's RGB, the meeting point of every model, as `glint color` parses.
Rgb to_rgb(Model model, const double* v) {
  switch (model) {
    case Model::rgb: return {v[0], v[1], v[2]};
    case Model::cmy: return cmy_to_rgb({v[0], v[1], v[2]});
    case Model::cmyk: return cmyk_to_rgb({v[0], v[1], v[2], v[3]}).rgb;
    case Model::hsv: return hsv_to_rgb({v[0], v[1], v[2]});
    case Model::hsl: return hsl_to_rgb({v[0], v[1], v[2]});
    case Model::xyz: return xyz_to_rgb({v[0], v[1], v[2]});
    case Model::lab: return xyz_to_rgb(lab_to_xyz({v[0], v[1], v[2]}));
    case Model::srgb_linear: {
      const glm::dvec3 encoded = linear_to_srgb(glm::dvec3(v[0], v[1], v[2]));
      return {encoded.x, encoded.y, encoded.z};
    }
  }
  return {};
}

// Out of RGB, as `glint color --to` formats (without its gamut fitting).
void from_rgb(Model model, const Rgb& rgb, double* out) {
  auto put = [out](std::initializer_list<double> values) { std::copy(values.begin(), values.end(), out); };
  switch (model) {
    case Model::rgb: put({rgb.r, rgb.g, rgb.b}); return;
    case Model::cmy: {
      const Cmy c = rgb_to_cmy(rgb);
      put({c.c, c.m, c.y});
      return;
    }
    case Model::cmyk: {
      const Cmyk c = rgb_to_cmyk(rgb);
      put({c.c, c.m, c.y, c.k});
      return;
    }
    case Model::hsv: {
      const Hsv h = rgb_to_hsv(rgb);
      put({h.h, h.s, h.v});
      return;
    }
    case Model::hsl: {
      const Hsl h = rgb_to_hsl(rgb);
      put({h.h, h.s, h.l});
      return;
    }
    case Model::xyz: {
      const Xyz x = rgb_to_xyz(rgb);
      put({x.x, x.y, x.z});
      return;
    }
    case Model::lab: {
      const Lab l = xyz_to_lab(rgb_to_xyz(rgb));
      put({l.l, l.a, l.b});
      return;
    }
    case Model::srgb_linear: {
      const glm::dvec3 linear = srgb_to_linear(glm::dvec3(rgb.r, rgb.g, rgb.b));
      put({linear.x, linear.y, linear.z});
      return;
    }
  }
}

py::array_t<double> convert(const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                            const std::string& from, const std::string& to) {
  const ModelName& source = model_named(from);
  const ModelName& target = model_named(to);
  if (values.ndim() < 1 || values.shape(values.ndim() - 1) != source.components)
    throw py::value_error("color.convert: a " + from + " colour has " + std::to_string(source.components) +
                          " components, so the array's last axis must be " + std::to_string(source.components));
  std::vector<py::ssize_t> shape(values.shape(), values.shape() + values.ndim());
  shape.back() = target.components;
  const std::size_t count = static_cast<std::size_t>(values.size()) / static_cast<std::size_t>(source.components);
  std::vector<double> out(count * static_cast<std::size_t>(target.components));
  {
    py::gil_scoped_release unlocked;
    const double* in = values.data();
    for (std::size_t i = 0; i < count; ++i)
      from_rgb(target.model, to_rgb(source.model, in + i * std::size_t(source.components)),
               out.data() + i * std::size_t(target.components));
  }
  return adopt(std::move(out), std::move(shape));
}

}  // namespace

void bind_color(py::module_& m) {
  py::module_ color = m.def_submodule("color", "Colour models, as `glint color` converts");
  color.def("convert", &convert, py::arg("values"), py::arg("source"), py::arg("target"),
            "Converts colours between rgb, cmy, cmyk, hsv, hsl, xyz, lab and srgb-linear -> float64, the same shape "
            "with the last axis resized to the target's components.");
}

}  // namespace glint::python
