#pragma once
// The scene viewer's renders: a scene (a file under the root or pasted
// text) parsed and prepared once and kept, then drawn from a camera the
// page moves (orbit about the scene's centre of view, dolly, pan) under a
// chosen shading, or two shadings side by side, with the viewer's
// overrides (wireframe, shininess, a moved light); and one pixel of such a
// picture explained.

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/render/state.h>
#include <glint/scene/explain.h>
#include <glint/scene/prepare.h>
#include <glint/scene/render.h>
#include <glint/serve/escape_query.h>

namespace glint::serve {

struct SceneRequest {
  std::string text, name, base_dir;  // the scene, its name in messages, its folder
  int width = 640, height = 480;
  // The camera, shading, samples, wireframe, shininess and light overrides
  // as `glint render` takes them (its --orbit, --shading, --wireframe, ...).
  scene::RenderOptions options;
  std::optional<render::Shading> compare;  // a second picture beside the first
  int png_level = 6;                       // zlib's compression level of the answer (`compression`)
  std::optional<std::pair<int, int>> pixel;  // /api/scene.explain's pixel x,y
};

// The query's camera, size, shadings and overrides (errors name the
// parameter: --size, shading, yaw, light-position). With `explain`, `pixel`
// is read too (and `compare`, `samples` are refused).
Status read_scene_query(const Query& query, std::size_t max_pixels, SceneRequest& request, bool explain = false);

// The scene's lights and camera as JSON (for the page that drags a light):
// {"lights": [{"position": [x, y, z, w]}, ...], "camera": {"eye", "center", "up"}}.
std::string scene_lights_json(const scene::PreparedScene& prepared);

// Prepared scenes by their text, the last few kept.
class SceneCache {
 public:
  explicit SceneCache(std::string root) : root_(std::move(root)) {}
  // Draws the request (side by side with `compare` when given).
  Result<Image8> render(const SceneRequest& request, unsigned threads);
  // Explains request.pixel of the request's picture.
  Result<scene::PixelExplanation> explain(const SceneRequest& request, unsigned threads);
  // The prepared scene's lights and camera (scene_lights_json).
  Result<std::string> lights(const SceneRequest& request, unsigned threads);

 private:
  struct Entry {
    std::string key;
    scene::PreparedScene prepared;
  };
  Result<std::shared_ptr<const Entry>> prepared(const SceneRequest& request, unsigned threads);

  std::string root_;
  std::mutex lock_;
  std::list<std::shared_ptr<const Entry>> entries_;  // most recently used first
};

}  // namespace glint::serve
