// glint.render and PNG output: the same calls as `glint render`.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include <glint/core/png.h>
#include <glint/render/framebuffer.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

#include "arrays.h"

namespace glint::python {
namespace {

scene::RenderOptions render_options(std::optional<std::pair<int, int>> size, std::optional<int> samples,
                                    const std::optional<std::string>& shading, unsigned threads) {
  scene::RenderOptions options;
  options.threads = threads;
  if (size) {
    const auto [width, height] = *size;
    const std::string limit = std::to_string(render::max_image_side);
    if (width < 1 || height < 1 || width > render::max_image_side || height > render::max_image_side)
      throw py::value_error("size: " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1x1 .. " +
                            limit + "x" + limit);
    options.width = width;
    options.height = height;
  }
  if (samples) {
    if (*samples < 1 || *samples > render::max_samples_per_side)
      throw py::value_error("samples: expected 1 to " + std::to_string(render::max_samples_per_side) + ", not " +
                            std::to_string(*samples));
    options.samples = *samples;
  }
  if (shading) {
    if (*shading == "flat")
      options.shading = render::Shading::flat;
    else if (*shading == "gouraud")
      options.shading = render::Shading::gouraud;
    else if (*shading == "phong")
      options.shading = render::Shading::phong;
    else
      throw py::value_error("shading: expected flat, gouraud or phong, not '" + *shading + "'");
  }
  return options;
}

py::array_t<std::uint8_t> image_array(Image8&& image) {
  const std::vector<py::ssize_t> shape{image.height, image.width, image.channels};
  return adopt(std::move(image.samples), shape);
}

// The scene is read from `path`, or parsed from `text` (named `name` in
// messages, relative paths from `base_dir`); the GIL is released throughout.
py::array_t<std::uint8_t> render(const std::optional<std::string>& path, const std::optional<std::string>& text,
                                 const std::string& name, const std::string& base_dir,
                                 std::optional<std::pair<int, int>> size, std::optional<int> samples,
                                 const std::optional<std::string>& shading, unsigned threads) {
  const scene::RenderOptions options = render_options(size, samples, shading, threads);
  Result<Image8> image = make_error("no scene given");
  {
    py::gil_scoped_release unlocked;
    auto description = path ? scene::load_scene(*path) : scene::parse_scene(text.value_or(""), name, base_dir);
    image = description ? scene::render_scene(*description, options) : Result<Image8>(description.error());
  }
  return image_array(take(std::move(image)));
}

void write_png_array(const std::string& path, const py::array_t<std::uint8_t, py::array::c_style>& pixels) {
  if (pixels.ndim() != 3 || pixels.shape(2) < 1 || pixels.shape(2) > 4)
    throw py::value_error("write_png: expected a uint8 array of shape (height, width, 1 to 4 channels)");
  Image8 image(static_cast<int>(pixels.shape(1)), static_cast<int>(pixels.shape(0)), static_cast<int>(pixels.shape(2)));
  std::copy(pixels.data(), pixels.data() + pixels.size(), image.samples.begin());
  py::gil_scoped_release unlocked;
  check(write_png(path, image));
}

// Any PNG -> uint8 or uint16 (H, W, channels), as the CLI's commands read them.
py::array read_png_array(const std::string& path) {
  Result<std::variant<Image8, Image16>> read = make_error("not read");
  {
    py::gil_scoped_release unlocked;
    read = read_png(path);
  }
  return std::visit(
      [](auto&& image) -> py::array {
        const std::vector<py::ssize_t> shape{image.height, image.width, image.channels};
        return adopt(std::move(image.samples), shape);
      },
      take(std::move(read)));
}

}  // namespace

void bind_scene(py::module_& m) {
  m.def("_render", &render, py::arg("path"), py::arg("text"), py::arg("name"), py::arg("base_dir"), py::arg("size"),
        py::arg("samples"), py::arg("shading"), py::arg("threads"));
  m.def("write_png", &write_png_array, py::arg("path"), py::arg("pixels"),
        "Writes a uint8 array (H, W, channels) as a PNG, as the CLI writes its images.");
  m.def("read_png", &read_png_array, py::arg("path"), "Reads a PNG -> uint8 or uint16 (H, W, channels).");
}

}  // namespace glint::python
