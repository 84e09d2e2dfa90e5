#pragma once
// The scene viewer's renders: a scene (a file under the root or pasted
// text) parsed and prepared once and kept, then drawn from a camera the
// page moves (orbit about the scene's centre of view, dolly, pan) under a
// chosen shading, or two shadings side by side.

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/render/state.h>
#include <glint/scene/prepare.h>
#include <glint/serve/escape_query.h>

namespace glint::serve {

struct SceneCamera {
  double yaw = 0, pitch = 0;  // degrees about the centre of view: yaw about the up vector, pitch about the right one
  double dolly = 1;           // the eye's distance from the centre, times this
  double pan_x = 0, pan_y = 0;  // eye and centre moved along right and up, in units of that distance
};

struct SceneRequest {
  std::string text, name, base_dir;  // the scene, its name in messages, its folder
  int width = 640, height = 480;
  std::optional<render::Shading> shading, compare;  // compare: a second picture beside the first
  std::optional<int> samples;                       // N x N supersampling (default: the scene's)
  SceneCamera camera;
};

// The query's camera, size and shadings (errors name the parameter: --size, shading, yaw).
Status read_scene_query(const Query& query, std::size_t max_pixels, SceneRequest& request);

// Prepared scenes by their text, the last few kept.
class SceneCache {
 public:
  explicit SceneCache(std::string root) : root_(std::move(root)) {}
  // Draws the request (side by side with `compare` when given).
  Result<Image8> render(const SceneRequest& request, unsigned threads);

 private:
  struct Entry {
    std::string key;
    std::mutex lock;  // one render at a time moves its camera
    scene::PreparedScene prepared;
  };
  Result<std::shared_ptr<Entry>> prepared(const SceneRequest& request, unsigned threads);

  std::string root_;
  std::mutex lock_;
  std::list<std::shared_ptr<Entry>> entries_;  // most recently used first
};

}  // namespace glint::serve
