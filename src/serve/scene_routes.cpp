#include "scene_routes.h"

#include <filesystem>
#include <memory>
#include <set>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <glint/core/file.h>
#include <glint/core/input_file.h>
#include <glint/core/png.h>
#include <glint/core/text.h>

#include "request_work.h"

namespace glint::serve {
namespace {

// As the server's other endpoints answer: the one-line message, escaped and cut.
void answer_error(httplib::Response& response, int status, const std::string& message) {
  response.status = status;
  response.set_content(quoted_excerpt(message, 1000) + "\n", "text/plain; charset=utf-8");
}

void answer_cancelled(httplib::Response& response, const SessionWork& work) {
  const CancelledAnswer answer = cancelled_answer("scene", work);
  answer_error(response, answer.status, answer.message);
}

class SceneEndpoints {
 public:
  explicit SceneEndpoints(SceneRoutes routes) : routes_(std::move(routes)) {}

  enum class Answer { picture, explanation, lights };

  void answer(const httplib::Request& http_request, httplib::Response& response, bool from_body, Answer kind) const {
    SceneRequest request;
    if (Status read = read_scene_query(http_request.params, routes_.max_pixels, request, kind == Answer::explanation);
        !read)
      return answer_error(response, 400, with_location(read.error(), "scene").message());
    if (Status source = read_source(http_request, from_body, request); !source)
      return answer_error(response, 400, source.error().message());
    // Bounded in time as the server's other pictures: the time limit, the
    // client's leaving and the server's stop cancel the wait and the draw.
    const SessionWork work(*routes_.sessions, *routes_.live, http_request, "scene", routes_.max_seconds);
    auto slot = routes_.gate->acquire(work.cancellation());
    if (work.cancelled()) return answer_cancelled(response, work);
    if (!slot) return answer_error(response, 503, slot.error().message());
    request.options.cancel = work.cancellation().flag();
    response.set_header("Cache-Control", "no-store");
    if (kind == Answer::lights) {
      auto lights = routes_.scenes->lights(request, routes_.threads);
      if (work.cancelled()) return answer_cancelled(response, work);
      if (!lights) return answer_error(response, 400, lights.error().message());
      return response.set_content(*lights, "application/json");
    }
    if (kind == Answer::explanation) {
      auto explanation = routes_.scenes->explain(request, routes_.threads);
      if (work.cancelled()) return answer_cancelled(response, work);
      if (!explanation) return answer_error(response, 400, explanation.error().message());
      return response.set_content(scene::explanation_json(*explanation, -1), "application/json");
    }
    auto image = routes_.scenes->render(request, routes_.threads);
    if (work.cancelled()) return answer_cancelled(response, work);
    if (!image) return answer_error(response, 400, image.error().message());
    auto png = encode_png(*image, request.png_level);
    if (!png) return answer_error(response, 500, png.error().message());
    response.set_content(*png, "image/png");
  }

  void scene_text(const httplib::Request& http_request, httplib::Response& response) const {
    const std::string relative = http_request.get_param_value("path");
    auto path = routes_.confined_path(relative);
    if (!path) return answer_error(response, 400, path.error().message());
    auto text = read_file(*path, routes_.max_upload_bytes);
    if (!text) return answer_error(response, 400, make_error(text.error().what, relative).message());
    response.set_content(*text, "application/json");
  }

  // The scene files (.json) under the root, at most 1000, 4 folders deep, by path.
  void list_scenes(httplib::Response& response) const {
    namespace fs = std::filesystem;
    std::vector<std::string> names;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(routes_.root, fs::directory_options::skip_permission_denied, ec), end;
         it != end && names.size() < 1000; it.increment(ec)) {
      if (ec) break;
      if (it.depth() > 4) {
        it.disable_recursion_pending();
        continue;
      }
      if (!it->is_regular_file(ec) || file_extension(it->path().string()) != ".json") continue;
      const std::string path = it->path().string();
      if (is_inside_folder(path, routes_.root))
        names.push_back(fs::path(path).lexically_relative(routes_.root).string());
    }
    std::sort(names.begin(), names.end());
    response.set_content(nlohmann::json(names).dump(), "application/json");
  }

 private:
  // The scene: the body (pasted text, named scene.json, its files under the
  // root) or the file `path` under the root.
  Status read_source(const httplib::Request& http_request, bool from_body, SceneRequest& request) const {
    if (from_body) {
      request.text = http_request.body;
      request.name = "scene.json";
      request.base_dir = routes_.root;
      return {};
    }
    const std::string relative = http_request.get_param_value("path");
    auto path = routes_.confined_path(relative);
    if (!path) return path.error();
    auto text = read_file(*path, routes_.max_upload_bytes);
    if (!text) return make_error(text.error().what, relative);
    request.text = std::move(*text);
    request.name = relative;
    request.base_dir = std::filesystem::path(*path).parent_path().string();
    return {};
  }

  SceneRoutes routes_;
};

}  // namespace

void add_scene_routes(httplib::Server& http, SceneRoutes routes) {
  auto endpoints = std::make_shared<const SceneEndpoints>(std::move(routes));
  using Answer = SceneEndpoints::Answer;
  http.Get("/api/scenes", [endpoints](const httplib::Request&, httplib::Response& r) { endpoints->list_scenes(r); });
  http.Get("/api/scene-file",
           [endpoints](const httplib::Request& q, httplib::Response& r) { endpoints->scene_text(q, r); });
  for (const auto& [name, kind] : {std::pair{"/api/scene.png", Answer::picture},
                                   std::pair{"/api/scene.explain", Answer::explanation},
                                   std::pair{"/api/scene.lights", Answer::lights}}) {
    http.Get(name, [endpoints, kind](const httplib::Request& q, httplib::Response& r) {
      endpoints->answer(q, r, false, kind);
    });
    http.Post(name, [endpoints, kind](const httplib::Request& q, httplib::Response& r) {
      endpoints->answer(q, r, true, kind);
    });
  }
}

}  // namespace glint::serve
