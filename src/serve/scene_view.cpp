#include "scene_view.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <glint/core/text.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

namespace glint::serve {
namespace {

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
    return make_error(std::string("expected a number from ") + range + ", got '" + quoted_excerpt(text, 40) + "'",
                      name);
  }
  return value;
}

Result<std::optional<render::Shading>> shading(const Query& query, const std::string& name) {
  const auto found = query.find(name);
  if (found == query.end() || found->second.empty()) return std::optional<render::Shading>{};
  std::string names;
  for (const auto& [choice, value] : scene::shading_choices()) {
    if (choice == found->second) return std::optional<render::Shading>{value};
    names += (names.empty() ? "" : ", ") + choice;
  }
  return make_error("expected one of " + names + ", got '" + quoted_excerpt(found->second, 40) + "'", name);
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

scene::Camera moved(const scene::Camera& camera, const SceneCamera& change) {
  // Unmoved, the camera is the scene's to the bit, so the picture is `glint render`'s.
  if (change.yaw == 0 && change.pitch == 0 && change.dolly == 1 && change.pan_x == 0 && change.pan_y == 0)
    return camera;
  scene::Camera out = camera;
  const glm::vec3 view = camera.eye - camera.center;
  const float distance = glm::length(view);
  if (distance == 0) return out;
  const glm::vec3 up = glm::normalize(camera.up);
  glm::vec3 right = glm::cross(-view, up);
  right = glm::length(right) > 0 ? glm::normalize(right) : glm::vec3(1, 0, 0);
  glm::mat4 turn = glm::rotate(glm::mat4(1), static_cast<float>(glm::radians(change.yaw)), up);
  turn = turn * glm::rotate(glm::mat4(1), static_cast<float>(glm::radians(-change.pitch)), right);
  const glm::vec3 turned = glm::vec3(turn * glm::vec4(view, 0)) * static_cast<float>(change.dolly);
  const glm::vec3 new_right = glm::vec3(turn * glm::vec4(right, 0));
  const glm::vec3 new_up = glm::vec3(turn * glm::vec4(up, 0));
  const glm::vec3 shift =
      (new_right * static_cast<float>(change.pan_x) + new_up * static_cast<float>(change.pan_y)) * distance;
  out.center = camera.center + shift;
  out.eye = out.center + turned;
  out.up = new_up;
  return out;
}

}  // namespace

Status read_scene_query(const Query& query, std::size_t max_pixels, SceneRequest& request) {
  const auto size = query.find("size");
  if (size != query.end()) {
    auto parsed = parse_image_size(size->second, 4096);
    if (!parsed) return with_location(parsed.error(), "--size");
    request.width = parsed->width;
    request.height = parsed->height;
  }
  if (static_cast<std::size_t>(request.width) * static_cast<std::size_t>(request.height) > max_pixels)
    return make_error("over this server's limit of " + std::to_string(max_pixels) + " pixels a picture", "--size");
  auto main = shading(query, "shading");
  if (!main) return main.error();
  request.shading = *main;
  auto compare = shading(query, "compare");
  if (!compare) return compare.error();
  request.compare = *compare;
  auto yaw = number(query, "yaw", 0, -1e6, 1e6);
  if (!yaw) return yaw.error();
  auto pitch = number(query, "pitch", 0, -89, 89);
  if (!pitch) return pitch.error();
  auto dolly = number(query, "dolly", 1, 0.01, 100);
  if (!dolly) return dolly.error();
  auto pan_x = number(query, "pan-x", 0, -100, 100);
  if (!pan_x) return pan_x.error();
  auto pan_y = number(query, "pan-y", 0, -100, 100);
  if (!pan_y) return pan_y.error();
  request.camera = {*yaw, *pitch, *dolly, *pan_x, *pan_y};
  if (query.contains("samples")) {
    auto samples = number(query, "samples", 1, 1, 4);
    if (!samples) return samples.error();
    if (*samples != std::floor(*samples)) return make_error("expected a whole number from 1 to 4", "samples");
    request.samples = static_cast<int>(*samples);
  }
  return {};
}

Result<std::shared_ptr<SceneCache::Entry>> SceneCache::prepared(const SceneRequest& request, unsigned threads) {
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
  auto prepared = scene::prepare_scene(std::move(*description), options);
  if (!prepared) return prepared.error();
  auto entry = std::make_shared<Entry>();
  entry->key = key;
  entry->prepared = std::move(*prepared);
  const std::lock_guard guard(lock_);
  entries_.push_front(entry);
  if (entries_.size() > 4) entries_.pop_back();
  return entry;
}

Result<Image8> SceneCache::render(const SceneRequest& request, unsigned threads) {
  auto entry = prepared(request, threads);
  if (!entry) return entry.error();
  Entry& e = **entry;
  const std::lock_guard guard(e.lock);
  const scene::Camera original = e.prepared.description.camera;
  e.prepared.description.camera = moved(original, request.camera);
  scene::RenderOptions options;
  options.width = request.width;
  options.height = request.height;
  options.threads = threads;
  options.shading = request.shading;
  options.samples = request.samples;
  Result<Image8> first = scene::render_prepared(e.prepared, options);
  Result<Image8> second = make_error("not drawn");
  if (first && request.compare) {
    options.shading = request.compare;
    second = scene::render_prepared(e.prepared, options);
  }
  e.prepared.description.camera = original;
  if (!first) return first.error();
  if (!request.compare) return first;
  if (!second) return second.error();
  return beside(*first, *second);
}

}  // namespace glint::serve
