#include "scene_view.h"

#include <charconv>
#include <cmath>
#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

#include <glint/core/text.h>
#include <glint/scene/loader.h>

namespace glint::serve {
namespace {

std::string shown(const std::string& text) { return "'" + quoted_excerpt(text, 40) + "'"; }

Result<double> number(const Query& query, const std::string& name, double fallback, double min, double max) {
  const auto found = query.find(name);
  if (found == query.end()) return fallback;
  const std::string& text = found->second;
  double value = 0;
  const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || stop != text.data() + text.size() || error != std::errc{} || !std::isfinite(value) ||
      value < min || value > max) {
    char range[64];
    std::snprintf(range, sizeof range, "%g to %g", min, max);
    return make_error(std::string("expected a number from ") + range + ", got " + shown(text), name);
  }
  return value;
}

// `place`: the error's key, when it is not the parameter's name.
Result<std::optional<int>> whole(const Query& query, const std::string& name, int min, int max,
                                 const std::string& place = "") {
  if (!query.contains(name)) return std::optional<int>{};
  const std::string& text = query.find(name)->second;
  int value = 0;
  const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || stop != text.data() + text.size() || error != std::errc{} || value < min || value > max)
    return make_error("expected a whole number from " + std::to_string(min) + " to " + std::to_string(max) +
                          ", got " + shown(text),
                      place.empty() ? name : place);
  return std::optional<int>{value};
}

Result<std::optional<render::Shading>> shading(const Query& query, const std::string& name) {
  const auto found = query.find(name);
  if (found == query.end() || found->second.empty()) return std::optional<render::Shading>{};
  std::string names;
  for (const auto& [choice, value] : scene::shading_choices()) {
    if (choice == found->second) return std::optional<render::Shading>{value};
    names += (names.empty() ? "" : ", ") + choice;
  }
  return make_error("expected one of " + names + ", got " + shown(found->second), name);
}

// "X,Y,Z": three finite numbers, as the command's --light-position takes them.
Result<glm::vec3> point(const std::string& text, const std::string& name) {
  glm::vec3 out(0);
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    double value = 0;
    const auto [stop, error] = std::from_chars(at, end, value);
    const bool separated = i == 2 ? stop == end : stop != end && *stop == ',';
    if (error != std::errc{} || !std::isfinite(value) || !separated)
      return make_error("expected X,Y,Z (finite numbers), got " + shown(text), name);
    out[i] = static_cast<float>(value);
    at = stop + 1;
  }
  return out;
}

Status read_pixel(const Query& query, std::pair<int, int>& pixel) {
  const auto found = query.find("pixel");
  if (found == query.end()) return make_error("expected X,Y, the pixel to explain", "--pixel");
  const std::string& text = found->second;
  const std::size_t comma = text.find(',');
  // glint explain's --pixel message, word for word.
  const Error error = make_error(
      "expected X,Y (column and row from the top-left corner, e.g. 320,240), got \"" + text + "\"", "--pixel");
  if (comma == std::string::npos) return error;
  auto part = [](std::string_view digits, int& out) {
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string_view::npos)
      return false;
    std::from_chars(digits.data(), digits.data() + digits.size(), out);
    return true;
  };
  const std::string_view view(text);
  if (!part(view.substr(0, comma), pixel.first) || !part(view.substr(comma + 1), pixel.second)) return error;
  return {};
}

// `out` from a result, or the result's error.
template <class T, class U>
Status assign(T& out, Result<U> result) {
  if (!result) return result.error();
  out = std::move(*result);
  return {};
}

// Two pictures of the same height, side by side.
Image8 beside(const Image8& left, const Image8& right) {
  Image8 out(left.width + right.width, left.height, left.channels);
  for (int y = 0; y < left.height; ++y) {
    std::copy(left.row(y).begin(), left.row(y).end(), out.row(y).begin());
    std::copy(right.row(y).begin(), right.row(y).end(), out.row(y).begin() + left.width * left.channels);
  }
  return out;
}

}  // namespace

Status read_scene_query(const Query& query, std::size_t max_pixels, SceneRequest& request, bool explain) {
  std::set<std::string> known = {"path",      "size",  "shading",        "yaw",         "pitch",  "dolly",
                                 "pan-x",     "pan-y", "wireframe",      "shininess",   "light",  "light-position",
                                 "session"};
  if (explain)
    known.insert("pixel");
  else
    known.insert({"compare", "samples", "compression"});
  for (auto it = query.begin(); it != query.end(); it = query.upper_bound(it->first)) {
    if (!known.contains(it->first)) return make_error("unknown parameter " + shown(it->first));
    if (query.count(it->first) > 1) return make_error("given more than once", it->first);
  }
  scene::RenderOptions& options = request.options;
  const auto size = query.find("size");
  if (size != query.end()) {
    auto parsed = parse_image_size(size->second, 4096);
    if (!parsed) return with_location(parsed.error(), "--size");
    request.width = parsed->width;
    request.height = parsed->height;
  }
  if (static_cast<std::size_t>(request.width) * static_cast<std::size_t>(request.height) > max_pixels)
    return make_error("over this server's limit of " + std::to_string(max_pixels) + " pixels a picture", "--size");
  options.width = request.width;
  options.height = request.height;
  GLINT_TRY(assign(options.shading, shading(query, "shading")));
  GLINT_TRY(assign(request.compare, shading(query, "compare")));
  GLINT_TRY(assign(options.camera.yaw, number(query, "yaw", 0, -1e6, 1e6)));
  GLINT_TRY(assign(options.camera.pitch, number(query, "pitch", 0, -89, 89)));
  GLINT_TRY(assign(options.camera.dolly, number(query, "dolly", 1, 0.01, 100)));
  GLINT_TRY(assign(options.camera.pan_x, number(query, "pan-x", 0, -100, 100)));
  GLINT_TRY(assign(options.camera.pan_y, number(query, "pan-y", 0, -100, 100)));
  GLINT_TRY(assign(options.samples, whole(query, "samples", 1, 4)));
  std::optional<int> wireframe, compression, light;
  GLINT_TRY(assign(wireframe, whole(query, "wireframe", 0, 1)));
  options.wireframe = wireframe.value_or(0) == 1;
  GLINT_TRY(assign(compression, whole(query, "compression", 0, 9)));
  request.png_level = compression.value_or(6);
  // The overrides `glint render` has too are refused in its words (--shininess: ...).
  if (const auto found = query.find("shininess"); found != query.end()) {
    const std::string& text = found->second;
    double shininess = 0;
    const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
    const auto [stop, error] = std::from_chars(begin, text.data() + text.size(), shininess);
    if (text.empty() || stop != text.data() + text.size() || error != std::errc{} || !(shininess >= 0) ||
        shininess > 128)
      return make_error("expected a finite number from 0 to 128, got " + shown(text), "--shininess");
    options.shininess = static_cast<float>(shininess);
  }
  GLINT_TRY(assign(light, whole(query, "light", 0, 7, "--light")));
  const auto position = query.find("light-position");
  if (light.has_value() != (position != query.end()))
    return make_error("give light=INDEX and light-position=X,Y,Z together", light ? "light-position" : "light");
  if (light) {
    glm::vec3 where(0);
    GLINT_TRY(assign(where, point(position->second, "--light-position")));
    options.lights = {{static_cast<std::size_t>(*light), where}};
  }
  if (explain) {
    std::pair<int, int> pixel;
    GLINT_TRY(read_pixel(query, pixel));
    request.pixel = pixel;
  }
  return {};
}

std::string scene_lights_json(const scene::PreparedScene& prepared) {
  const scene::SceneDescription& scene = prepared.description;
  auto vec = [](auto v) {
    nlohmann::json out = nlohmann::json::array();
    for (int i = 0; i < v.length(); ++i) out.push_back(v[i]);
    return out;
  };
  nlohmann::json lights = nlohmann::json::array();
  for (const scene::SceneLight& light : scene.lights) lights.push_back({{"position", vec(light.light.position)}});
  const nlohmann::json camera = {
      {"eye", vec(scene.camera.eye)}, {"center", vec(scene.camera.center)}, {"up", vec(scene.camera.up)}};
  return nlohmann::json{{"lights", lights}, {"camera", camera}}.dump();
}

Result<std::shared_ptr<const SceneCache::Entry>> SceneCache::prepared(const SceneRequest& request, unsigned threads) {
  const std::string key = request.name + '\n' + request.base_dir + '\n' + request.text;
  {
    const std::lock_guard guard(lock_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if ((*it)->key != key) continue;
      entries_.splice(entries_.begin(), entries_, it);
      return entries_.front();
    }
  }
  auto description = scene::parse_scene(request.text, request.name, request.base_dir);
  if (!description) return description.error();
  scene::PrepareOptions options;
  options.threads = threads;
  options.confine = true;
  options.confine_root = root_;
  options.cancel = request.options.cancel;  // a cancelled preparation returns an error and is not kept
  auto prepared = scene::prepare_scene(std::move(*description), options);
  if (!prepared) return prepared.error();
  auto entry = std::make_shared<Entry>();
  entry->key = key;
  entry->prepared = std::move(*prepared);
  const std::lock_guard guard(lock_);
  entries_.push_front(entry);
  if (entries_.size() > 4) entries_.pop_back();
  return std::shared_ptr<const Entry>(entry);
}

Result<Image8> SceneCache::render(const SceneRequest& request, unsigned threads) {
  auto entry = prepared(request, threads);
  if (!entry) return entry.error();
  scene::RenderOptions options = request.options;
  options.threads = threads;
  Result<Image8> first = scene::render_prepared((*entry)->prepared, options);
  if (!first || !request.compare) return first;
  options.shading = request.compare;
  auto second = scene::render_prepared((*entry)->prepared, options);
  if (!second) return second.error();
  return beside(*first, *second);
}

Result<scene::PixelExplanation> SceneCache::explain(const SceneRequest& request, unsigned threads) {
  auto entry = prepared(request, threads);
  if (!entry) return entry.error();
  scene::RenderOptions options = request.options;
  options.threads = threads;
  const auto [x, y] = request.pixel.value_or(std::pair{0, 0});
  return scene::explain_pixel((*entry)->prepared, x, y, options);
}

Result<std::string> SceneCache::lights(const SceneRequest& request, unsigned threads) {
  auto entry = prepared(request, threads);
  if (!entry) return entry.error();
  return scene_lights_json((*entry)->prepared);
}

}  // namespace glint::serve
