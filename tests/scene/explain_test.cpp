// explain_pixel against the picture it explains: the explained colour is the
// pixel written (within one unit of rounding) on every sampled pixel of the
// showcase and of a quad-and-model scene under each shading, its terms add
// up to the colour before clamping, and one sphere's terms are checked
// against a hand calculation.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glint/core/file.h>
#include <glint/scene/explain.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

#include "support/image_compare.h"

namespace glint::test {
namespace {

scene::PreparedScene prepared_from_file(const std::string& path) {
  auto description = scene::load_scene(path);
  EXPECT_TRUE(description) << description.error().message();
  auto prepared = scene::prepare_scene(*description);
  EXPECT_TRUE(prepared) << prepared.error().message();
  return *prepared;
}

scene::PreparedScene prepared_from_text(const std::string& text) {
  auto description = scene::parse_scene(text, "explain.json", ".");
  EXPECT_TRUE(description) << description.error().message();
  auto prepared = scene::prepare_scene(*description);
  EXPECT_TRUE(prepared) << prepared.error().message();
  return *prepared;
}

// emission + global ambient + each light's total is the sum before clamping,
// and clamping it gives the colour.
void expect_terms_add_up(const render::IlluminationTerms& t) {
  glm::vec3 sum = t.emission + t.global_ambient;
  for (const render::LightTerms& light : t.lights) {
    sum += light.total;
    const glm::vec3 parts = light.attenuation * light.spot * (light.ambient + light.diffuse + light.specular);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(light.total[k], parts[k], 1e-6f);
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sum[k], t.unclamped[k], 1e-5f);
    EXPECT_EQ(t.color[k], std::clamp(t.unclamped[k], 0.0f, 1.0f));
  }
}

void expect_consistent(const scene::PixelExplanation& e) {
  if (e.shade.terms) expect_terms_add_up(*e.shade.terms);
  for (const render::ShadedCorner& corner : e.shade.corners)
    if (corner.terms) expect_terms_add_up(*corner.terms);
  if (e.shade.shading == render::Shading::gouraud || !e.shade.lit) {
    glm::vec4 interpolated(0);
    for (std::size_t k = 0; k < 3; ++k) interpolated += e.triangle.weights[k] * e.shade.corners[k].color;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(e.shade.color[k], interpolated[k], 1e-6f);
  }
}

struct Agreement {
  int explained = 0;  // pixels with an object
  int background = 0;
  int disagreeing = 0;
};

// Every `step`-th pixel of the scene at width x height: the explanation
// agrees with the pixel written, and with `glint render`'s picture.
Agreement check_pixels(const scene::PreparedScene& prepared, scene::RenderOptions options, int step) {
  Agreement a;
  const int width = *options.width, height = *options.height;
  options.samples = 1;
  auto picture = scene::render_prepared(prepared, options);
  EXPECT_TRUE(picture);
  for (int y = step / 2; y < height; y += step) {
    for (int x = step / 2; x < width; x += step) {
      auto e = scene::explain_pixel(prepared, x, y, options);
      if (!e) {
        EXPECT_NE(e.error().message().find("background"), std::string::npos) << e.error().message();
        ++a.background;
        continue;
      }
      ++a.explained;
      expect_consistent(*e);
      bool agrees = true;
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(e->rendered[k], picture->pixel(x, y)[k]) << x << "," << y;
        agrees = agrees && std::abs(int(e->explained[k]) - int(e->rendered[k])) <= 1;
      }
      if (!agrees) {
        ++a.disagreeing;
        ADD_FAILURE() << "pixel " << x << "," << y << " (" << e->object_path << "): explained "
                      << int(e->explained[0]) << " " << int(e->explained[1]) << " " << int(e->explained[2])
                      << ", rendered " << int(e->rendered[0]) << " " << int(e->rendered[1]) << " "
                      << int(e->rendered[2]);
      }
    }
  }
  return a;
}

TEST(ExplainPixel, AgreesWithTheShowcasePictureUnderEveryShading) {
  const scene::PreparedScene prepared = prepared_from_file(source_dir() + "/examples/showcase.json");
  for (const auto& [name, shading] : scene::shading_choices()) {
    SCOPED_TRACE(name);
    scene::RenderOptions options;
    options.width = 192;
    options.height = 108;
    options.shading = shading;
    const Agreement a = check_pixels(prepared, options, 11);
    EXPECT_GT(a.explained, 50);
    EXPECT_GT(a.background, 20);
    EXPECT_EQ(a.disagreeing, 0);
  }
  // The scene's own shadings (flat, Gouraud and Phong spheres side by side).
  scene::RenderOptions options;
  options.width = 192;
  options.height = 108;
  EXPECT_EQ(check_pixels(prepared, options, 7).disagreeing, 0);
}

// Golden scenes that exercise the rest of the lighting and assembly: two-sided
// lighting of an inside-out cylinder, a near plane cutting triangles, a local
// viewer, a spotlight, culling in an orthographic view with eight lights,
// flat shading at the centroid and lighting off.
TEST(ExplainPixel, AgreesWithGoldenScenes) {
  for (const char* name : {"cylinder_inside_two_sided", "clipped_near_plane", "disk_loops_local_viewer",
                           "cylinder_tapered_spot", "ortho_culling_eight_lights", "disk_solid_flat_provoking",
                           "sphere_flat_normals_inside", "lighting_disabled"}) {
    SCOPED_TRACE(name);
    const scene::PreparedScene prepared =
        prepared_from_file(source_dir() + "/tests/golden/scene/" + std::string(name) + ".json");
    scene::RenderOptions options;
    options.width = 96;
    options.height = 96;
    const Agreement a = check_pixels(prepared, options, 9);
    EXPECT_GT(a.explained, 10);
    EXPECT_EQ(a.disagreeing, 0);
  }
}

// GLUT's solids (quads, pentagons as polygons, the teapot's patches), and the
// showcase lit with Phong's reflection form, a local viewer and flat faces
// lit at their centroids.
TEST(ExplainPixel, AgreesWithPolygonsReflectionAndCentroids) {
  scene::RenderOptions options;
  options.width = 160;
  options.height = 100;
  const Agreement solids = check_pixels(prepared_from_file(source_dir() + "/examples/geometry/solids.json"), options, 9);
  EXPECT_GT(solids.explained, 30);
  EXPECT_EQ(solids.disagreeing, 0);

  auto text = read_file(source_dir() + "/examples/showcase.json");
  ASSERT_TRUE(text);
  const std::string lighting = R"("lighting": {"ambient": [0.15, 0.15, 0.18, 1], "specular": "halfway"})";
  const std::size_t at = text->find(lighting);
  ASSERT_NE(at, std::string::npos);
  text->replace(at, lighting.size(),
                R"("lighting": {"ambient": [0.15, 0.15, 0.18, 1], "specular": "reflection", "localViewer": true,
                   "flatPoint": "centroid"})");
  for (const auto& shading : {render::Shading::flat, render::Shading::phong}) {
    options.shading = shading;
    const Agreement a = check_pixels(prepared_from_text(*text), options, 11);
    EXPECT_GT(a.explained, 30);
    EXPECT_EQ(a.disagreeing, 0);
  }
}

// One sphere whose pole faces the eye at the centre of a 101 x 101 picture:
// N = V = (0, 0, 1) there, the surface point at eye (0, 0, -4).
const std::string pole_scene = R"({
  "image": {"width": 101, "height": 101, "background": [0, 0, 0]},
  "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 30, "near": 1, "far": 10},
  "shading": "phong",
  "lighting": {"ambient": [0.1, 0.1, 0.1, 1]},
  "lights": [
    {"position": [0, 1, 1, 0], "ambient": [0.1, 0.1, 0.1, 1], "diffuse": [1, 1, 1, 1], "specular": [1, 1, 1, 1]},
    {"position": [0, 0, 3, 1], "diffuse": [0.5, 0.5, 0.5, 1], "specular": [0.2, 0.2, 0.2, 1],
     "attenuation": [1, 0.5, 0.25], "spotDirection": [0, -0.17364817766693, -0.98480775301221],
     "spotCutoff": 30, "spotExponent": 2}],
  "materials": {"m": {"ambient": [0.2, 0.3, 0.4, 1], "diffuse": [0.8, 0.5, 0.3, 1],
                      "specular": [0.5, 0.5, 0.5, 1], "emission": [0.05, 0, 0, 1], "shininess": 10}},
  "objects": [{"type": "sphere", "radius": 1, "slices": 32, "stacks": 16, "material": "m"}]
})";

void expect_vec(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], tolerance) << "component " << k;
}

TEST(ExplainPixel, OneSphereByHand) {
  const scene::PreparedScene prepared = prepared_from_text(pole_scene);
  auto e = scene::explain_pixel(prepared, 50, 50);
  ASSERT_TRUE(e) << e.error().message();
  EXPECT_EQ(e->object_path, "objects[0]");
  EXPECT_EQ(e->object_type, "sphere");
  ASSERT_TRUE(e->shade.terms);
  const render::IlluminationTerms& t = *e->shade.terms;
  expect_vec(t.position, {0, 0, -4});
  expect_vec(t.normal, {0, 0, 1});
  expect_vec(t.to_viewer, {0, 0, 1});
  expect_vec(t.emission, {0.05f, 0, 0});
  expect_vec(t.global_ambient, {0.02f, 0.03f, 0.04f});  // a_m x a_scene
  ASSERT_EQ(t.lights.size(), 2u);

  // Light 0, directional along (0, 1, 1): N.L = cos 45, H halfway to V at
  // 22.5 degrees from N, so the specular factor is cos^10 22.5 = 0.45306.
  const double root_half = std::sqrt(0.5);
  const double specular_factor = std::pow(std::cos(3.14159265358979323846 / 8), 10);
  const render::LightTerms& sun = t.lights[0];
  expect_vec(sun.to_light, glm::vec3(0, root_half, root_half));
  EXPECT_NEAR(sun.n_dot_l, root_half, 1e-5);
  expect_vec(sun.halfway, {0, 0.3826834f, 0.9238795f});
  EXPECT_NEAR(sun.highlight, 0.9238795, 1e-5);
  EXPECT_EQ(sun.attenuation, 1);
  EXPECT_EQ(sun.spot, 1);
  expect_vec(sun.ambient, {0.02f, 0.03f, 0.04f});
  expect_vec(sun.diffuse, glm::vec3(glm::dvec3(0.8, 0.5, 0.3) * root_half));
  expect_vec(sun.specular, glm::vec3(float(0.5 * specular_factor)));

  // Light 1 at (0, 0, 3): 2 away straight along N, attenuation
  // 1 / (1 + 0.5 x 2 + 0.25 x 4) = 1/3; its spot axis 10 degrees off the
  // point's direction, so spot = cos^2 10 = 0.96985; N.L = N.H = 1.
  const render::LightTerms& spot = t.lights[1];
  expect_vec(spot.to_light, {0, 0, 1});
  EXPECT_NEAR(spot.distance, 2, 1e-5);
  EXPECT_NEAR(spot.attenuation, 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(spot.spot, 0.9698463, 1e-5);
  EXPECT_NEAR(spot.n_dot_l, 1, 1e-6);
  EXPECT_NEAR(spot.highlight, 1, 1e-6);
  expect_vec(spot.diffuse, {0.4f, 0.25f, 0.15f});
  expect_vec(spot.specular, {0.1f, 0.1f, 0.1f});

  // The sum by hand: red 0.05 + 0.02 + (0.02 + 0.56569 + 0.22653) + 0.32328 x 0.5 = 1.04386, clamped to 1.
  EXPECT_NEAR(t.unclamped.r, 1.0438553, 1e-4);
  EXPECT_NEAR(t.unclamped.g, 0.7532309, 1e-4);
  EXPECT_NEAR(t.unclamped.b, 0.5994814, 1e-4);
  EXPECT_EQ(t.color.r, 1.0f);
  EXPECT_EQ(t.color.g, t.unclamped.g);
  expect_terms_add_up(t);
  EXPECT_EQ(e->explained, (std::array<std::uint8_t, 3>{255, 192, 153}));
  EXPECT_EQ(e->rendered, e->explained);
}

TEST(ExplainPixel, RefusesPixelsOutsideThePictureAndTheBackground) {
  const scene::PreparedScene prepared = prepared_from_text(pole_scene);
  for (auto [x, y] : {std::pair{-1, 0}, {0, -1}, {101, 50}, {50, 101}}) {
    auto e = scene::explain_pixel(prepared, x, y);
    ASSERT_FALSE(e);
    EXPECT_NE(e.error().message().find("outside the 101x101 picture"), std::string::npos) << e.error().message();
  }
  auto corner = scene::explain_pixel(prepared, 0, 0);
  ASSERT_FALSE(corner);
  EXPECT_EQ(corner.error().message(), "explain.json: pixel 0,0 shows the background: no filled triangle is drawn there");
  scene::RenderOptions larger;
  larger.width = 201;
  larger.height = 201;
  EXPECT_TRUE(scene::explain_pixel(prepared, 100, 100, larger));
}

TEST(ExplainPixel, JsonCarriesTheTerms) {
  const scene::PreparedScene prepared = prepared_from_text(pole_scene);
  auto e = scene::explain_pixel(prepared, 50, 50);
  ASSERT_TRUE(e);
  const nlohmann::json j = nlohmann::json::parse(scene::explanation_json(*e));
  EXPECT_EQ(j["pixel"], nlohmann::json::array({50, 50}));
  EXPECT_EQ(j["shading"], "phong");
  EXPECT_EQ(j["object"]["path"], "objects[0]");
  ASSERT_EQ(j["terms"]["lights"].size(), 2u);
  EXPECT_NEAR(j["terms"]["lights"][1]["attenuation"].get<double>(), 1.0 / 3.0, 1e-6);
  EXPECT_TRUE(j["terms"]["lights"][0].contains("H"));
  EXPECT_FALSE(j["terms"]["lights"][0].contains("R"));
  EXPECT_EQ(j["rendered"], j["explained"]);
  EXPECT_EQ(j["terms"]["clamped"][0], 1.0);
}

}  // namespace
}  // namespace glint::test
