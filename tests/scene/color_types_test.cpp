// The colour figures: the RGB and CMY cubes and the spectrum strip.
#include <cmath>

#include <gtest/gtest.h>

#include <glint/color/spectrum.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

namespace glint::test {
namespace {

Image8 render(const std::string& text) {
  auto scene = scene::parse_scene(text, "color.json", ".");
  EXPECT_TRUE(scene) << scene.error().message();
  auto image = scene::render_scene(*scene);
  EXPECT_TRUE(image) << image.error().message();
  return *image;
}

std::string cube_scene(const std::string& model, bool labels, const std::string& eye) {
  return R"({"image": {"width": 96, "height": 96, "background": [0.5, 0.5, 0.5]},
             "camera": {"eye": )" +
         eye + R"(, "center": [0, 0, 0], "up": [0, 1, 0], "ortho": [-1, 1, -1, 1, 0.1, 10]},
             "objects": [{"type": "colorCube", "model": ")" +
         model + R"(", "labels": )" + (labels ? "true" : "false") + "}]}";
}

void expect_pixel(const Image8& image, int x, int y, int r, int g, int b, int tolerance) {
  const std::uint8_t* p = image.pixel(x, y);
  EXPECT_NEAR(p[0], r, tolerance) << x << "," << y;
  EXPECT_NEAR(p[1], g, tolerance) << x << "," << y;
  EXPECT_NEAR(p[2], b, tolerance) << x << "," << y;
}

TEST(ColorCube, CornersAreTheirCoordinates) {
  // Looking down the diagonal from (1, 1, 1): the nearest corner is in the middle.
  const Image8 rgb = render(cube_scene("rgb", false, "[3, 3, 3]"));
  expect_pixel(rgb, 48, 48, 255, 255, 255, 8);  // W = (1, 1, 1)
  const Image8 cmy = render(cube_scene("cmy", false, "[3, 3, 3]"));
  expect_pixel(cmy, 48, 48, 0, 0, 0, 8);  // (C, M, Y) = (1, 1, 1) is black
  // From the far side, (0, 0, 0): K in RGB, W in CMY.
  expect_pixel(render(cube_scene("rgb", false, "[-3, -3, -3]")), 48, 48, 0, 0, 0, 8);
  expect_pixel(render(cube_scene("cmy", false, "[-3, -3, -3]")), 48, 48, 255, 255, 255, 8);
  // The grey diagonal R = G = B: the middle of the near face seen head-on is (1, 0.5, 0.5).
  expect_pixel(render(cube_scene("rgb", false, "[3, 0, 0]")), 48, 48, 255, 128, 128, 8);
}

TEST(ColorCube, LabelsAreWrittenNearTheVisibleCorners) {
  const Image8 plain = render(cube_scene("rgb", false, "[3, 2, 2.5]"));
  const Image8 labelled = render(cube_scene("rgb", true, "[3, 2, 2.5]"));
  int changed = 0;
  for (std::size_t i = 0; i < plain.samples.size(); ++i) changed += plain.samples[i] != labelled.samples[i];
  EXPECT_GT(changed, 100);
}

TEST(Spectrum, StripColorsAreTheWavelengthColors) {
  const Image8 image = render(R"({"image": {"width": 401, "height": 40},
      "camera": {"eye": [0, 0, 1], "center": [0, 0, 0], "ortho": [-1, 1, -0.1, 0.1, 0.1, 10]},
      "objects": [{"type": "spectrum", "from": 380, "to": 780, "length": 2, "height": 0.2, "bands": false}]})");
  for (double nm : {450.0, 520.0, 580.0, 650.0}) {
    const auto expected = color::wavelength_to_color(nm);
    ASSERT_TRUE(expected);
    const int x = int(std::lround((nm - 380) / 400 * 401 - 0.5));
    expect_pixel(image, x, 20, int(std::lround(expected->rgb.r * 255)), int(std::lround(expected->rgb.g * 255)),
                 int(std::lround(expected->rgb.b * 255)), 6);
  }
}

}  // namespace
}  // namespace glint::test
