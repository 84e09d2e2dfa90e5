#include "view_options.h"

#include <charconv>
#include <cmath>
#include <system_error>
#include <vector>

#include <glint/core/text.h>

#include "option_checks.h"

namespace glint::cli {
namespace {

// `count` finite numbers separated by commas.
Result<std::vector<double>> numbers(const std::string& text, std::size_t count, const std::string& flag,
                                    const std::string& form) {
  std::vector<double> values;
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (std::size_t i = 0; i < count; ++i) {
    double value = 0;
    const auto [stop, error] = std::from_chars(at, end, value);
    const bool separated = i + 1 == count ? stop == end : stop != end && *stop == ',';
    if (error != std::errc{} || !std::isfinite(value) || !separated)
      return make_error("expected " + form + " (finite numbers), got '" + quoted_excerpt(text, 40) + "'", flag);
    values.push_back(value);
    at = stop + 1;
  }
  return values;
}

}  // namespace

void add_view_options(CLI::App& app, ViewOptions& view) {
  app.add_option("--orbit", view.orbit,
                 "YAW,PITCH: the camera turned about its centre of view, in degrees (yaw about the up vector, pitch "
                 "from -89 to 89), as the scene viewer's drag")
      ->check(non_empty());
  app.add_option("--dolly", view.dolly, "The eye's distance from the centre of view, times this (0.01 to 100)")
      ->check(finite_number(0.01, 100));
  app.add_option("--pan", view.pan, "X,Y: eye and centre moved along right and up, in units of their distance")
      ->check(non_empty());
  app.add_flag("--wireframe", view.wireframe,
               "Draw every object's polygons as their edges (glPolygonMode(GL_FRONT_AND_BACK, GL_LINE))");
  app.add_option("--shininess", view.shininess, "Every material's shininess (GL_SHININESS, 0 to 128)")
      ->check(finite_number(0, 128));
  auto* light = app.add_option("--light", view.light, "The light --light-position moves (0 for the first)")
                    ->check(whole_number(0, 7));
  app.add_option("--light-position", view.light_position,
                 "X,Y,Z: the light's new position in world coordinates (a directional light's direction)")
      ->check(non_empty())
      ->needs(light);
  light->needs(app.get_option("--light-position"));
}

Status apply_view_options(const ViewOptions& view, scene::RenderOptions& options) {
  if (!view.orbit.empty()) {
    auto turn = numbers(view.orbit, 2, "--orbit", "YAW,PITCH");
    if (!turn) return turn.error();
    if (std::abs((*turn)[0]) > 1e6 || std::abs((*turn)[1]) > 89)
      return make_error("expected a yaw from -1e6 to 1e6 and a pitch from -89 to 89, got '" + view.orbit + "'",
                        "--orbit");
    options.camera.yaw = (*turn)[0];
    options.camera.pitch = (*turn)[1];
  }
  options.camera.dolly = view.dolly;
  if (!view.pan.empty()) {
    auto pan = numbers(view.pan, 2, "--pan", "X,Y");
    if (!pan) return pan.error();
    if (std::abs((*pan)[0]) > 100 || std::abs((*pan)[1]) > 100)
      return make_error("expected X and Y from -100 to 100, got '" + view.pan + "'", "--pan");
    options.camera.pan_x = (*pan)[0];
    options.camera.pan_y = (*pan)[1];
  }
  options.wireframe = view.wireframe;
  if (view.shininess >= 0) options.shininess = static_cast<float>(view.shininess);
  if (view.light >= 0) {
    auto position = numbers(view.light_position, 3, "--light-position", "X,Y,Z");
    if (!position) return position.error();
    options.lights = {{static_cast<std::size_t>(view.light),
                       glm::vec3((*position)[0], (*position)[1], (*position)[2])}};
  }
  return {};
}

}  // namespace glint::cli
