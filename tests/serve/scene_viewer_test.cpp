// The scene viewer's endpoints against the command line: the overrides
// (wireframe, shininess, a moved light, the orbited camera) draw what
// `glint render` draws with the same options, /api/scene.explain answers
// what `glint explain --json` prints for the same view, and every bad value
// is refused, naming its parameter (in the command's words where the
// command has the option).

#include <glint/serve/server.h>

#include <chrono>
#include <fstream>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <glint/core/png.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::serve {
namespace {

using test::run_glint;
using test::scratch_path;

struct Viewer {
  std::unique_ptr<Server> server;
  std::string showcase = test::source_dir() + "/examples/showcase.json";

  explicit Viewer(double max_seconds = RequestLimits{}.max_seconds) {
    ServerOptions options;
    options.port = 0;
    options.root = test::source_dir() + "/examples";
    options.limits.max_seconds = max_seconds;
    auto started = Server::start(options);
    EXPECT_TRUE(started) << started.error().message();
    if (started) server = std::move(*started);
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", server->port());
    c.set_read_timeout(120);
    return c;
  }
};

Image8 decode(const std::string& png, const std::string& name) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary) << png;
  auto image = read_png(path);
  EXPECT_TRUE(image) << image.error().message();
  return image ? std::get<Image8>(*image) : Image8{};
}

Image8 rendered_by_cli(const std::string& scene, std::vector<std::string> options, const std::string& name) {
  std::vector<std::string> args = {"render", scene, "-o", scratch_path(name)};
  args.insert(args.end(), options.begin(), options.end());
  const test::CliRun run = run_glint(args);
  EXPECT_EQ(run.exit_status, 0) << run.err;
  auto image = read_png(scratch_path(name));
  EXPECT_TRUE(image) << (image ? "" : image.error().message());
  return image ? std::get<Image8>(*image) : Image8{};
}

TEST(ServeSceneViewer, OverridesDrawWhatRenderDrawsWithTheSameOptions) {
  Viewer viewer;
  ASSERT_TRUE(viewer.server);
  httplib::Client client = viewer.client();
  struct Case {
    std::string name, query;
    std::vector<std::string> cli;
  };
  const std::vector<Case> cases = {
      {"wireframe", "wireframe=1", {"--wireframe"}},
      {"shininess", "shininess=3", {"--shininess", "3"}},
      {"light", "light=1&light-position=2,3,-1", {"--light", "1", "--light-position", "2,3,-1"}},
      {"orbit", "yaw=35&pitch=-20&dolly=1.3&pan-x=0.1&pan-y=-0.05&wireframe=1",
       {"--orbit", "35,-20", "--dolly", "1.3", "--pan", "0.1,-0.05", "--wireframe"}},
  };
  const Image8 plain = rendered_by_cli(viewer.showcase, {"--size", "160x90", "--samples", "1"}, "viewer-plain.png");
  for (const Case& c : cases) {
    std::vector<std::string> cli = {"--size", "160x90", "--samples", "1", "--shading", "phong"};
    cli.insert(cli.end(), c.cli.begin(), c.cli.end());
    const Image8 expected = rendered_by_cli(viewer.showcase, cli, "viewer-" + c.name + ".cli.png");
    auto response = client.Get("/api/scene.png?path=showcase.json&size=160x90&samples=1&shading=phong&" + c.query);
    ASSERT_TRUE(response) << c.name;
    ASSERT_EQ(response->status, 200) << c.name << ": " << response->body;
    const Image8 served = decode(response->body, "viewer-" + c.name + ".served.png");
    EXPECT_TRUE(served.samples == expected.samples) << c.name;
    EXPECT_FALSE(served.samples == plain.samples) << c.name;
  }
  // Quick compression for frames while the mouse moves: other bytes, the same pixels.
  auto quick = client.Get("/api/scene.png?path=showcase.json&size=160x90&samples=1&compression=1&wireframe=1");
  auto normal = client.Get("/api/scene.png?path=showcase.json&size=160x90&samples=1&wireframe=1");
  ASSERT_TRUE(quick && normal);
  EXPECT_EQ(decode(quick->body, "viewer-quick.png").samples, decode(normal->body, "viewer-normal.png").samples);
}

TEST(ServeSceneViewer, ExplainAnswersWhatExplainPrintsForTheSameView) {
  Viewer viewer;
  ASSERT_TRUE(viewer.server);
  httplib::Client client = viewer.client();
  struct Case {
    std::string pixel, query;
    std::vector<std::string> cli;
  };
  // The Phong sphere (light 1's highlight), the flat one with a shininess
  // override, and the Gouraud one under an orbit and a moved light.
  const std::vector<Case> cases = {
      {"496,230", "", {}},
      {"170,250", "shading=flat&shininess=90", {"--shading", "flat", "--shininess", "90"}},
      {"330,250", "yaw=10&pitch=15&dolly=0.9&light=0&light-position=-4,6,6",
       {"--orbit", "10,15", "--dolly", "0.9", "--light", "0", "--light-position", "-4,6,6"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"explain", viewer.showcase, "--pixel", c.pixel, "--size", "640x480", "--json"};
    args.insert(args.end(), c.cli.begin(), c.cli.end());
    const test::CliRun run = run_glint(args);
    ASSERT_EQ(run.exit_status, 0) << run.err;
    auto response =
        client.Get("/api/scene.explain?path=showcase.json&size=640x480&pixel=" + c.pixel + "&" + c.query);
    ASSERT_TRUE(response);
    ASSERT_EQ(response->status, 200) << response->body;
    EXPECT_EQ(response->get_header_value("Content-Type"), "application/json");
    const nlohmann::json served = nlohmann::json::parse(response->body);
    EXPECT_EQ(served, nlohmann::json::parse(run.out)) << c.pixel;
    EXPECT_TRUE(served.contains("triangle")) << response->body;
  }
  // The pasted text is explained as the file is.
  std::ifstream file(viewer.showcase);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  auto pasted = client.Post("/api/scene.explain?size=640x480&pixel=496,230", text, "application/json");
  ASSERT_TRUE(pasted);
  ASSERT_EQ(pasted->status, 200) << pasted->body;
  auto by_path = client.Get("/api/scene.explain?path=showcase.json&size=640x480&pixel=496,230");
  ASSERT_TRUE(by_path);
  EXPECT_EQ(nlohmann::json::parse(pasted->body)["terms"], nlohmann::json::parse(by_path->body)["terms"]);
  // The background, and a pixel off the picture, are the command's errors.
  for (const std::string pixel : {"2,2", "640,10"}) {
    const test::CliRun run = run_glint({"explain", viewer.showcase, "--pixel", pixel, "--size", "640x480"});
    EXPECT_EQ(run.exit_status, 2);
    auto refused = client.Get("/api/scene.explain?path=showcase.json&size=640x480&pixel=" + pixel);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 400);
    // "glint: /path/to/showcase.json: pixel ...": the server names the file by its path under the root.
    const std::string message = run.err.substr(std::string("glint: " + viewer.showcase + ": ").size());
    EXPECT_EQ(refused->body, "showcase.json: " + message) << pixel;
  }
}

TEST(ServeSceneViewer, LightsAreListedForThePageToDrag) {
  Viewer viewer;
  ASSERT_TRUE(viewer.server);
  httplib::Client client = viewer.client();
  auto response = client.Get("/api/scene.lights?path=showcase.json");
  ASSERT_TRUE(response);
  ASSERT_EQ(response->status, 200) << response->body;
  const nlohmann::json lights = nlohmann::json::parse(response->body);
  ASSERT_EQ(lights["lights"].size(), 3u);
  EXPECT_EQ(lights["lights"][1]["position"], nlohmann::json::parse("[-5.0, 2.0, 3.0, 1.0]"));
  EXPECT_EQ(lights["camera"]["center"], nlohmann::json::parse("[0.0, 0.10000000149011612, 0.0]"));
}

TEST(ServeSceneViewer, BadOverridesAreRefusedNamingTheParameter) {
  Viewer viewer;
  ASSERT_TRUE(viewer.server);
  httplib::Client client = viewer.client();
  // In the command's words where it has the option.
  struct Case {
    std::string query;
    std::vector<std::string> cli;
  };
  const std::vector<Case> cases = {
      {"shininess=abc", {"--shininess", "abc"}},
      {"shininess=129", {"--shininess", "129"}},
      {"shininess=-1", {"--shininess", "-1"}},
      {"light=x&light-position=1,2,3", {"--light", "x", "--light-position", "1,2,3"}},
      {"light=9&light-position=1,2,3", {"--light", "9", "--light-position", "1,2,3"}},
      {"light=0&light-position=1,2", {"--light", "0", "--light-position", "1,2"}},
      {"light=0&light-position=1,2,nan", {"--light", "0", "--light-position", "1,2,nan"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"render", viewer.showcase, "-o", scratch_path("viewer-refused.png")};
    args.insert(args.end(), c.cli.begin(), c.cli.end());
    const test::CliRun run = run_glint(args);
    EXPECT_EQ(run.exit_status, 2) << c.query;
    ASSERT_TRUE(run.err.starts_with("glint: ")) << run.err;
    auto response = client.Get("/api/scene.png?path=showcase.json&" + c.query);
    ASSERT_TRUE(response);
    EXPECT_EQ(response->status, 400) << c.query;
    EXPECT_EQ(response->body, "scene: " + run.err.substr(7)) << c.query;
  }
  // The server's own.
  const std::vector<std::pair<std::string, std::string>> own = {
      {"wireframe=2", "scene: wireframe: expected a whole number from 0 to 1, got '2'\n"},
      {"compression=10", "scene: compression: expected a whole number from 0 to 9, got '10'\n"},
      {"light=0", "scene: light-position: give light=INDEX and light-position=X,Y,Z together\n"},
      {"light-position=1,2,3", "scene: light: give light=INDEX and light-position=X,Y,Z together\n"},
      {"light=3&light-position=1,2,3", "light: expected a light of the scene, 0 to 2, got 3\n"},
      {"threads=2", "scene: unknown parameter 'threads'\n"},
      {"yaw=1&yaw=2", "scene: yaw: given more than once\n"},
      {"pixel=1,1", "scene: unknown parameter 'pixel'\n"},
  };
  for (const auto& [query, message] : own) {
    auto response = client.Get("/api/scene.png?path=showcase.json&" + query);
    ASSERT_TRUE(response);
    EXPECT_EQ(response->status, 400) << query;
    EXPECT_EQ(response->body, message) << query;
  }
  auto explain = client.Get("/api/scene.explain?path=showcase.json&pixel=1");
  ASSERT_TRUE(explain);
  EXPECT_EQ(explain->status, 400);
  const test::CliRun run = run_glint({"explain", viewer.showcase, "--pixel", "1"});
  EXPECT_EQ(explain->body, "scene: " + run.err.substr(7));
  auto compare = client.Get("/api/scene.explain?path=showcase.json&pixel=1,1&compare=flat");
  ASSERT_TRUE(compare);
  EXPECT_EQ(compare->body, "scene: unknown parameter 'compare'\n");
}

// A scene's picture is bounded in time as the server's other pictures: past
// the limit it stops within a batch of its draw and answers 503 naming the
// limit, long before the whole picture would have come.
TEST(ServeSceneViewer, APictureOverTheTimeLimitStops) {
  struct Timed {
    int status = 0;
    std::string body;
    double seconds = 0;
  };
  const auto timed_big_picture = [](const Viewer& viewer) {
    httplib::Client client = viewer.client();
    const auto start = std::chrono::steady_clock::now();
    auto response = client.Get("/api/scene.png?path=showcase.json&size=1280x720&samples=4&shading=phong");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(response);
    return response ? Timed{response->status, response->body, seconds} : Timed{};
  };
  Viewer unlimited;
  ASSERT_TRUE(unlimited.server);
  const Timed whole = timed_big_picture(unlimited);
  ASSERT_EQ(whole.status, 200) << whole.body;
  ASSERT_GT(whole.seconds, 0.5) << "the picture must take well over the 0.2 s limit below";

  Viewer limited(0.2);
  ASSERT_TRUE(limited.server);
  const Timed over = timed_big_picture(limited);
  EXPECT_EQ(over.status, 503);
  EXPECT_EQ(over.body,
            "scene: stopped after 0.2 s, this server's time limit for one picture; ask for a smaller size or fewer "
            "samples\n");
  EXPECT_LT(over.seconds, 0.6 * whole.seconds) << "the whole took " << whole.seconds << " s";
  EXPECT_EQ(limited.server->active_renders(), 0u);
}

}  // namespace
}  // namespace glint::serve
