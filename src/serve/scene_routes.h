#pragma once
// The scene viewer's endpoints (docs/serve.md): the scene files under the
// root, a scene's picture, one pixel explained, and its lights.

#include <cstddef>
#include <functional>
#include <string>

#include <glint/core/result.h>

#include "render_control.h"
#include "scene_view.h"

namespace httplib {
class Server;
}

namespace glint::serve {

// What the scene endpoints need of the server; the pointers outlive the routes.
struct SceneRoutes {
  std::string root;  // absolute, symbolic links resolved
  std::size_t max_pixels = 0;
  std::size_t max_upload_bytes = 0;
  unsigned threads = 0;
  double max_seconds = 0;        // a picture's time limit, as the server's other pictures
  RenderGate* gate = nullptr;    // a picture or an explanation waits for a slot
  LiveRenders* live = nullptr;   // the server's stop cancels a picture
  Sessions* sessions = nullptr;  // a picture of a session cancels that session's older one
  SceneCache* scenes = nullptr;
  // A file under the root named by a relative path, or why it is refused.
  std::function<Result<std::string>(const std::string& relative)> confined_path;
};

// Adds GET /api/scenes, /api/scene-file, and GET (path=) and POST (the scene
// in the body) /api/scene.png, /api/scene.explain and /api/scene.lights.
void add_scene_routes(httplib::Server& http, SceneRoutes routes);

}  // namespace glint::serve
