// glint serve's endpoints on loopback: every bad parameter refused with the
// command line's own message, the pictures the command line's pixel for
// pixel, files confined to the root, limits, and cancellation.

#include <glint/serve/server.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>

#include <glint/core/png.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::serve {
namespace {

using Clock = std::chrono::steady_clock;
using test::run_glint;
using test::scratch_path;

// A view whose pixels near the boundary run to a million iterations, at the
// largest size a server takes by default: seconds of work even in a Release
// build on two cores (2 s measured), for the tests that stop or cancel it.
const std::string slow_view = "re=-0.75&im=0.1&zoom=50&iterations=1000000&size=2048x2048";

std::unique_ptr<Server> start_server(ServerOptions options = {}) {
  options.port = 0;
  if (options.root == ".") options.root = test::fresh_folder("serve-root");
  auto server = Server::start(options);
  EXPECT_TRUE(server) << server.error().message();
  return server ? std::move(*server) : nullptr;
}

httplib::Client client_for(const Server& server) {
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(120);
  return client;
}

Image8 decode(const std::string& png, const std::string& name) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary) << png;
  auto image = read_png(path);
  EXPECT_TRUE(image) << image.error().message();
  return image ? std::get<Image8>(*image) : Image8{};
}

// The command's message for the same options, without "glint: ".
std::string cli_message(std::vector<std::string> args) {
  args.insert(args.end(), {"-o", scratch_path("serve-cli-refused.png"), "-q"});
  const test::CliRun run = run_glint(args);
  EXPECT_EQ(run.exit_status, 2) << run.err;
  std::string message = run.err;
  if (message.starts_with("glint: ")) message.erase(0, 7);
  while (!message.empty() && message.back() == '\n') message.pop_back();
  return message;
}

TEST(ServeEndpoints, EveryBadParameterIsRefusedWithTheCommandsMessage) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  struct Case {
    std::string query;
    std::vector<std::string> cli;
  };
  const std::vector<Case> cases = {
      {"iterations=abc", {"--iterations", "abc"}},
      {"iterations=0", {"--iterations", "0"}},
      {"iterations=-5", {"--iterations", "-5"}},
      {"iterations=3000000000", {"--iterations", "3000000000"}},
      {"size=0x5", {"--size", "0x5"}},
      {"size=abc", {"--size", "abc"}},
      {"size=", {"--size", ""}},
      {"size=40000x10", {"--size", "40000x10"}},
      {"formula=x", {"--formula", "x"}},
      {"power=1", {"--power", "1"}},
      {"power=abc", {"--power", "abc"}},
      {"power=65", {"--power", "65"}},
      {"palette=nope", {"--palette", "nope"}},
      {"cycle=nan", {"--cycle", "nan"}},
      {"cycle=-1", {"--cycle", "-1"}},
      {"cycle=1e400", {"--cycle", "1e400"}},
      {"zoom=abc", {"--zoom", "abc"}},
      {"zoom=0", {"--zoom", "0"}},
      {"zoom=-2", {"--zoom", "-2"}},
      {"zoom=1e200000", {"--zoom", "1e200000"}},
      {"re=1x", {"--re", "1x"}},
      {"wide-precision=q", {"--wide-precision", "q"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"mandelbrot"};
    args.insert(args.end(), c.cli.begin(), c.cli.end());
    const std::string expected = cli_message(args);
    auto response = client.Get("/api/mandelbrot.png?" + c.query);
    ASSERT_TRUE(response) << c.query;
    EXPECT_EQ(response->status, 400) << c.query;
    EXPECT_EQ(response->body, expected + "\n") << c.query;
    auto stream = client.Get("/api/mandelbrot.stream?" + c.query);
    ASSERT_TRUE(stream) << c.query;
    EXPECT_EQ(stream->status, 400) << c.query;
    EXPECT_EQ(stream->body, expected + "\n") << c.query;
  }
  // Julia's own: c missing or malformed.
  for (const auto& [query, cli] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"size=8x8", {"julia"}}, {"c=1", {"julia", "--c", "1"}}, {"c=1,x", {"julia", "--c", "1,x"}}}) {
    auto response = client.Get("/api/julia.png?" + query);
    ASSERT_TRUE(response);
    EXPECT_EQ(response->status, 400) << query;
    EXPECT_EQ(response->body, cli_message(cli) + "\n") << query;
  }
}

TEST(ServeEndpoints, UnknownAndRepeatedParametersAreRefused) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  auto unknown = client.Get("/api/mandelbrot.png?threads=64");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 400);
  EXPECT_EQ(unknown->body, "mandelbrot: unknown parameter 'threads'\n");
  auto repeated = client.Get("/api/mandelbrot.png?zoom=2&zoom=3");
  ASSERT_TRUE(repeated);
  EXPECT_EQ(repeated->status, 400);
  EXPECT_EQ(repeated->body, "--zoom: given more than once\n");
  auto c_for_mandelbrot = client.Get("/api/mandelbrot.png?c=0,0");
  ASSERT_TRUE(c_for_mandelbrot);
  EXPECT_EQ(c_for_mandelbrot->status, 400);
}

TEST(ServeEndpoints, PicturesAreTheCommandsPixelForPixel) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  struct Case {
    std::string endpoint, query;
    std::vector<std::string> cli;
  };
  const std::vector<Case> cases = {
      {"mandelbrot", "size=96x64", {"mandelbrot", "--size", "96x64"}},
      {"mandelbrot",
       "re=-0.7436438870371587&im=0.1318259042053119&zoom=2e5&iterations=3000&size=80x60&smooth=1&palette=ocean",
       {"mandelbrot", "--re", "-0.7436438870371587", "--im", "0.1318259042053119", "--zoom", "2e5", "--iterations",
        "3000", "--size", "80x60", "--smooth", "--palette", "ocean"}},
      {"mandelbrot", "zoom=4&re=-0.1&im=0.9&size=64x64&equalize=1&distance=1",
       {"mandelbrot", "--zoom", "4", "--re", "-0.1", "--im", "0.9", "--size", "64x64", "--equalize", "--distance"}},
      {"mandelbrot", "size=64x48&cycle=40&smooth=1&palette=classic",
       {"mandelbrot", "--size", "64x48", "--cycle", "40", "--smooth", "--palette", "classic"}},
      {"mandelbrot", "size=32x24&cycle=1e-310", {"mandelbrot", "--size", "32x24", "--cycle", "1e-310"}},
      {"mandelbrot", "size=64x48&bands=1&cycle=20", {"mandelbrot", "--size", "64x48", "--bands", "--cycle", "20"}},
      {"julia", "c=-0.8,0.156&size=72x72&iterations=500", {"julia", "--c", "-0.8,0.156", "--size", "72x72",
                                                           "--iterations", "500"}},
  };
  int index = 0;
  for (const Case& c : cases) {
    const std::string name = "serve-same-" + std::to_string(index++);
    std::vector<std::string> args = c.cli;
    args.insert(args.end(), {"-o", scratch_path(name + ".cli.png"), "-q"});
    const test::CliRun run = run_glint(args);
    ASSERT_EQ(run.exit_status, 0) << run.err;
    auto expected = read_png(scratch_path(name + ".cli.png"));
    ASSERT_TRUE(expected);
    auto response = client.Get("/api/" + c.endpoint + ".png?" + c.query);
    ASSERT_TRUE(response);
    ASSERT_EQ(response->status, 200) << response->body;
    EXPECT_EQ(response->get_header_value("Content-Type"), "image/png");
    const Image8 served = decode(response->body, name + ".served.png");
    const Image8& cli = std::get<Image8>(*expected);
    EXPECT_EQ(served.width, cli.width) << c.query;
    EXPECT_EQ(served.height, cli.height) << c.query;
    EXPECT_TRUE(served.samples == cli.samples) << c.query << ": the served picture differs from the command's";
  }
}

// The stream's records: type byte, big-endian length, payload.
std::vector<std::pair<char, std::string>> records(const std::string& body) {
  std::vector<std::pair<char, std::string>> out;
  std::size_t at = 0;
  while (at + 5 <= body.size()) {
    std::size_t length = 0;
    for (int i = 0; i < 4; ++i) length = length << 8 | static_cast<unsigned char>(body[at + 1 + i]);
    if (at + 5 + length > body.size()) break;
    out.emplace_back(body[at], body.substr(at + 5, length));
    at += 5 + length;
  }
  return out;
}

TEST(ServeEndpoints, StreamSendsAPreviewThenTheCommandsPicture) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  auto response = client.Get("/api/mandelbrot.stream?size=96x64&iterations=300&session=s1");
  ASSERT_TRUE(response);
  ASSERT_EQ(response->status, 200);
  const auto got = records(response->body);
  std::string preview, picture;
  for (const auto& [type, payload] : got) {
    if (type == 'P') preview = payload;
    if (type == 'F') picture = payload;
    EXPECT_NE(type, 'e') << payload;
  }
  ASSERT_FALSE(preview.empty());
  ASSERT_FALSE(picture.empty());
  const Image8 small = decode(preview, "serve-stream-preview.png");
  EXPECT_EQ(small.width, 12);
  EXPECT_EQ(small.height, 8);
  auto direct = client.Get("/api/mandelbrot.png?size=96x64&iterations=300");
  ASSERT_TRUE(direct);
  EXPECT_TRUE(decode(picture, "serve-stream-full.png").samples == decode(direct->body, "serve-direct.png").samples);
}

// The full picture's tiles come before it, as they finish, each a block of
// 64 x 64 pixels (less at the right and bottom edges) at most once. Band
// colouring colours each pixel on its own: its tiles are the picture's own
// pixels. The default range colouring takes the whole view's range, which
// tiles take from the preview instead: near the picture's colours.
TEST(ServeEndpoints, StreamSendsTilesAsTheyFinishThenThePicture) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  const std::string location = "re=-0.7436438870371587&im=0.1318259042053119&zoom=1e12&iterations=3000&size=";
  // Tiles are sent from stream_tile_delay after the preview on: the picture
  // must take longer than that, so it is drawn larger where this build draws
  // fast (a Release build in a tenth of the sanitizer build's time).
  int width = 200, height = 136;
  for (int scale = 1; scale < 4; ++scale) {
    const auto start = Clock::now();
    auto timed = client.Get("/api/mandelbrot.png?" + location + std::to_string(width) + "x" + std::to_string(height));
    ASSERT_TRUE(timed);
    if (std::chrono::duration<double>(Clock::now() - start).count() >= 0.3) break;
    width = 200 * (scale + 1);
    height = 136 * (scale + 1);
  }
  for (const std::string coloring : {"&bands=1", ""}) {
    const std::string view = location + std::to_string(width) + "x" + std::to_string(height) + coloring;
    auto response = client.Get("/api/mandelbrot.stream?" + view);
    ASSERT_TRUE(response);
    ASSERT_EQ(response->status, 200);
    std::vector<std::string> tiles;
    std::string picture;
    for (const auto& [type, payload] : records(response->body)) {
      EXPECT_NE(type, 'e') << payload;
      if (type == 'T') {
        EXPECT_TRUE(picture.empty()) << "a tile after the picture";
        tiles.push_back(payload);
      }
      if (type == 'F') picture = payload;
    }
    ASSERT_FALSE(picture.empty());
    ASSERT_FALSE(tiles.empty()) << "no tile came before the picture" << coloring;
    auto direct = client.Get("/api/mandelbrot.png?" + view);
    ASSERT_TRUE(direct);
    const Image8 whole = decode(picture, "serve-tiles-picture.png");
    EXPECT_TRUE(whole.samples == decode(direct->body, "serve-tiles-direct.png").samples) << coloring;
    std::set<std::pair<int, int>> places;
    double difference = 0;
    std::size_t samples = 0;
    for (const std::string& payload : tiles) {
      ASSERT_GT(payload.size(), 16u);
      int place[4] = {};
      for (int k = 0; k < 4; ++k)
        for (int b = 0; b < 4; ++b) place[k] = place[k] << 8 | static_cast<unsigned char>(payload[4 * k + b]);
      const auto [x, y, w, h] = place;
      EXPECT_TRUE(places.insert({x, y}).second) << "tile " << x << "," << y << " came twice";
      EXPECT_EQ(x % 64, 0);
      EXPECT_EQ(y % 64, 0);
      EXPECT_EQ(w, std::min(64, width - x));
      EXPECT_EQ(h, std::min(64, height - y));
      const Image8 tile = decode(payload.substr(16), "serve-tile.png");
      ASSERT_EQ(tile.width, w);
      ASSERT_EQ(tile.height, h);
      for (int row = 0; row < h; ++row) {
        for (int column = 0; column < 3 * w; ++column) {
          const int got = tile.samples[static_cast<std::size_t>(row * 3 * w + column)];
          const int want = whole.samples[static_cast<std::size_t>((y + row) * 3 * width + 3 * x + column)];
          if (coloring == "&bands=1") {
            ASSERT_EQ(got, want) << "tile " << x << "," << y;
          }
          difference += std::abs(got - want);
          ++samples;
        }
      }
    }
    EXPECT_LT(difference / static_cast<double>(samples), 6.0) << "tiles far from the picture" << coloring;
  }
}

TEST(ServeEndpoints, ServerLimitsAreRefusedWithAClearMessage) {
  ServerOptions options;
  options.limits.max_pixels = 10000;
  options.limits.max_iterations = 5000;
  options.limits.max_seconds = 0.5;
  auto server = start_server(options);
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  auto pixels = client.Get("/api/mandelbrot.png?size=101x100");
  ASSERT_TRUE(pixels);
  EXPECT_EQ(pixels->status, 400);
  EXPECT_EQ(pixels->body, "mandelbrot: --size: 101x100 is 10100 pixels, over this server's limit of 10000 a picture\n");
  auto iterations = client.Get("/api/mandelbrot.png?iterations=5001&size=10x10");
  ASSERT_TRUE(iterations);
  EXPECT_EQ(iterations->status, 400);
  EXPECT_EQ(iterations->body, "mandelbrot: --iterations: 5001 is over this server's limit of 5000\n");

  ServerOptions slow;
  slow.limits.max_seconds = 0.5;
  auto timed = start_server(slow);
  ASSERT_TRUE(timed);
  httplib::Client timed_client = client_for(*timed);
  const auto start = Clock::now();
  auto over = timed_client.Get("/api/mandelbrot.png?" + slow_view);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_TRUE(over);
  EXPECT_EQ(over->status, 503);
  EXPECT_EQ(over->body,
            "mandelbrot: stopped after 0.5 s, this server's time limit for one picture; ask for fewer pixels or "
            "iterations\n");
  EXPECT_LT(seconds, 10.0) << "the render was not stopped at its time limit";
  EXPECT_EQ(timed->active_renders(), 0u);
}

TEST(ServeEndpoints, UploadsAreBounded) {
  ServerOptions options;
  options.max_upload_bytes = 4096;
  auto server = start_server(options);
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  auto large = client.Post("/api/location", std::string(5000, 'x'), "text/plain");
  ASSERT_TRUE(large);
  EXPECT_EQ(large->status, 413);
  auto good = client.Post("/api/location", "Re: -1.5\nIm: 0\nZoom: 1e3\nIterations: 999\n", "text/plain");
  ASSERT_TRUE(good);
  EXPECT_EQ(good->status, 200);
  EXPECT_EQ(good->body, R"({"im":"0","iterations":999,"re":"-1.5","zoom":"1e3"})");
  auto bad = client.Post("/api/location", "Re: -1.5\nIm: x\nZoom: 1\n", "text/plain");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(bad->body, "location:2: im 'x' is not a decimal number: expected digits\n");
}

TEST(ServeEndpoints, LocationsAreWrittenInGlintsFormat) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  auto saved = client.Get("/api/location?re=-0.5&im=0.25&zoom=1e1086&iterations=1200000");
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->status, 200);
  EXPECT_EQ(saved->body, "Re: -0.5\nIm: 0.25\nZoom: 1e1086\nIterations: 1200000\n");
  auto bad = client.Get("/api/location?re=-0.5&im=0.25&zoom=q");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
}

TEST(ServeEndpoints, FilesAreReadOnlyInsideTheRoot) {
  namespace fs = std::filesystem;
  const std::string base = test::fresh_folder("serve-confined");
  const std::string root = base + "/root";
  fs::create_directories(root + "/deep");
  fs::create_directories(base + "/outside");
  // Kalles Fraktaler's .kfr: CRLF lines, Re/Im/Zoom/Iterations among its other keys.
  std::ofstream(root + "/deep/view.kfr")
      << "Re: -1.7490088\r\nIm: 0.0000031\r\nZoom: 1.00E8\r\nIterations: 4036\r\nIterDiv: 1.000000\r\n"
         "Colors: 255,255,255,128,0,64,\r\nSmooth: 1\r\n";
  std::ofstream(base + "/outside/secret.txt") << "Re: 1\nIm: 2\nZoom: 3\n";
  fs::create_symlink(base + "/outside/secret.txt", root + "/link.txt");
  fs::create_directory_symlink(base + "/outside", root + "/out");

  ServerOptions options;
  options.root = root;
  auto server = start_server(options);
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  auto kfr = client.Get("/api/file?path=deep/view.kfr");
  ASSERT_TRUE(kfr);
  EXPECT_EQ(kfr->status, 200) << kfr->body;
  EXPECT_EQ(kfr->body, R"({"im":"0.0000031","iterations":4036,"re":"-1.7490088","zoom":"1.00E8"})");
  auto listed = client.Get("/api/files");
  ASSERT_TRUE(listed);
  EXPECT_EQ(listed->body, R"(["deep/view.kfr"])");

  const std::string canonical_root = fs::canonical(root).string();
  for (const auto& [path, message] : std::vector<std::pair<std::string, std::string>>{
           {"..%2Foutside%2Fsecret.txt", "path: '../outside/secret.txt' is outside the server's root; refused "
                                         "(reading is confined to it)"},
           {"deep%2F..%2F..%2Foutside%2Fsecret.txt", "path: 'deep/../../outside/secret.txt' is outside the server's "
                                                     "root; refused (reading is confined to it)"},
           {"link.txt", "path: 'link.txt' is outside the server's root; refused (reading is confined to it)"},
           {"out%2Fsecret.txt", "path: 'out/secret.txt' is outside the server's root; refused (reading is confined "
                                "to it)"},
           {"%2Fetc%2Fpasswd", "path: '/etc/passwd' is an absolute path; refused (give one relative to the server's "
                               "root)"},
           {"", "path: expected a path relative to the server's root"},
       }) {
    auto response = client.Get("/api/file?path=" + path);
    ASSERT_TRUE(response);
    EXPECT_EQ(response->status, 400) << path;
    EXPECT_EQ(response->body, message + "\n") << path;
  }
  auto missing = client.Get("/api/file?path=none.kfr");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 400);
  // Nothing else of the file system is served: only the app's own files.
  for (const std::string page : {"/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/etc/passwd", "/deep/view.kfr"}) {
    auto response = client.Get(page);
    ASSERT_TRUE(response);
    EXPECT_EQ(response->status, 404) << page;
  }
  EXPECT_EQ(canonical_root.empty(), false);
}

TEST(ServeEndpoints, AppIsServedAndForeignHostNamesAreRefused) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<canvas id=\"picture\""), std::string::npos);
  auto script = client.Get("/explorer.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  auto rebound = client.Get("/", {{"Host", "attacker.example:80"}});
  ASSERT_TRUE(rebound);
  EXPECT_EQ(rebound->status, 403);
}

// Chromium accepts "gzip, deflate, br"; httplib would answer brotli at its
// default quality, about 20 ms for explorer.js (the page waits for its
// scripts before it asks for a picture), so text goes as gzip at most.
TEST(ServeEndpoints, TextIsSentAsGzipAtMost) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  client.set_decompress(false);
  auto plain = client.Get("/explorer.js");
  ASSERT_TRUE(plain);
  EXPECT_FALSE(plain->has_header("Content-Encoding"));
  auto chromiums = client.Get("/explorer.js", {{"Accept-Encoding", "gzip, deflate, br"}});
  ASSERT_TRUE(chromiums);
  EXPECT_EQ(chromiums->get_header_value("Content-Encoding"), "gzip");
  EXPECT_LT(chromiums->body.size(), plain->body.size());
  auto brotli_only = client.Get("/explorer.js", {{"Accept-Encoding", "br"}});
  ASSERT_TRUE(brotli_only);
  EXPECT_FALSE(brotli_only->has_header("Content-Encoding"));
  EXPECT_TRUE(brotli_only->body == plain->body);
}

TEST(ServeServer, RefusesABadRootAndABusyPort) {
  ServerOptions options;
  options.port = 0;
  options.root = scratch_path("serve-no-such-folder");
  auto missing = Server::start(options);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message(), "--root: '" + options.root + "' is not a folder");
  auto first = start_server();
  ASSERT_TRUE(first);
  ServerOptions same;
  same.port = first->port();
  same.root = test::fresh_folder("serve-root-2");
  auto second = Server::start(same);
  ASSERT_FALSE(second);
  EXPECT_NE(second.error().message().find("cannot listen on 127.0.0.1 port"), std::string::npos);
  EXPECT_TRUE(is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(is_loopback_host("localhost"));
  EXPECT_FALSE(is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(is_loopback_host("127.0.0.1.example.com"));
}

TEST(ServeScenes, ErrorsCarryTheirLineAndColumnOrKeyPath) {
  auto server = start_server();
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  auto syntax = client.Post("/api/scene.png", "{\"objects\": [\n  }", "application/json");
  ASSERT_TRUE(syntax);
  EXPECT_EQ(syntax->status, 400);
  EXPECT_TRUE(syntax->body.starts_with("scene.json:2:3: JSON syntax error")) << syntax->body;
  auto value = client.Post("/api/scene.png", R"({"objects": [{"type": "sphere", "slices": 1.5}]})", "application/json");
  ASSERT_TRUE(value);
  EXPECT_EQ(value->status, 400);
  EXPECT_EQ(value->body, "scene.json: objects[0].slices: expected an integer >= 2, got 1.5\n");
  auto shading = client.Post("/api/scene.png?shading=toon", "{}", "application/json");
  ASSERT_TRUE(shading);
  EXPECT_EQ(shading->status, 400);
  EXPECT_EQ(shading->body, "scene: shading: expected one of flat, gouraud, phong, got 'toon'\n");
  // A model outside the root is refused, as render --confine refuses it.
  auto model = client.Post("/api/scene.png", R"({"objects": [{"type": "mesh", "file": "../outside.obj"}]})",
                           "application/json");
  ASSERT_TRUE(model);
  EXPECT_EQ(model->status, 400);
  EXPECT_NE(model->body.find("objects[0].file: \"../outside.obj\" is outside"), std::string::npos) << model->body;
}

TEST(ServeScenes, TheShadingSwitchDrawsWhatRenderShadingDraws) {
  ServerOptions options;
  options.root = test::source_dir() + "/examples";
  auto server = start_server(options);
  ASSERT_TRUE(server);
  httplib::Client client = client_for(*server);
  std::vector<Image8> served;
  for (const std::string shading : {"flat", "phong"}) {
    const std::string name = "serve-scene-" + shading;
    const test::CliRun run = run_glint({"render", test::source_dir() + "/examples/showcase.json", "--size", "160x90",
                                        "--samples", "1", "--shading", shading, "-o", scratch_path(name + ".cli.png")});
    ASSERT_EQ(run.exit_status, 0) << run.err;
    auto expected = read_png(scratch_path(name + ".cli.png"));
    ASSERT_TRUE(expected);
    auto response = client.Get("/api/scene.png?path=showcase.json&size=160x90&samples=1&shading=" + shading);
    ASSERT_TRUE(response);
    ASSERT_EQ(response->status, 200) << response->body;
    served.push_back(decode(response->body, name + ".served.png"));
    EXPECT_TRUE(served.back().samples == std::get<Image8>(*expected).samples) << shading;
  }
  EXPECT_FALSE(served[0].samples == served[1].samples);
  // Side by side: the two shadings in one picture, twice as wide.
  auto both = client.Get("/api/scene.png?path=showcase.json&size=160x90&samples=1&shading=flat&compare=phong");
  ASSERT_TRUE(both);
  const Image8 pair = decode(both->body, "serve-scene-pair.png");
  ASSERT_EQ(pair.width, 320);
  EXPECT_TRUE(std::equal(served[1].row(45).begin(), served[1].row(45).end(), pair.row(45).begin() + 160 * 3));
  // An orbit moves the camera: another picture.
  auto orbit = client.Get("/api/scene.png?path=showcase.json&size=160x90&samples=1&shading=phong&yaw=40&pitch=20");
  ASSERT_TRUE(orbit);
  EXPECT_FALSE(decode(orbit->body, "serve-scene-orbit.png").samples == served[1].samples);
}

// Waits up to `seconds` for `done`.
template <class Condition>
bool eventually(Condition done, double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

TEST(ServeCancellation, ANewerViewOfTheSessionCancelsTheRenderAtOnce) {
  auto server = start_server();
  ASSERT_TRUE(server);
  std::string first_body;
  std::thread first([&] {
    httplib::Client client = client_for(*server);
    auto response = client.Get("/api/mandelbrot.stream?session=abc&" + slow_view);
    if (response) first_body = response->body;
  });
  ASSERT_TRUE(eventually([&] { return server->active_renders() == 1; }, 20));
  const auto start = Clock::now();
  httplib::Client client = client_for(*server);
  auto newer = client.Get("/api/mandelbrot.png?session=abc&size=32x24");
  first.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_TRUE(newer);
  EXPECT_EQ(newer->status, 200);
  const auto got = records(first_body);
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.back().first, 'e');
  EXPECT_EQ(got.back().second, "mandelbrot: cancelled: a newer view of this session replaced it");
  EXPECT_LT(seconds, 10.0) << "the superseded render ran on";
  EXPECT_EQ(server->cancelled_renders(), 1u);
  EXPECT_EQ(server->active_renders(), 0u);
}

TEST(ServeCancellation, AClientThatGoesAwayHasItsRenderCancelled) {
  auto server = start_server();
  ASSERT_TRUE(server);
  {
    httplib::Client client = client_for(*server);
    // Stops reading once the preview has come, while the full picture
    // renders: the client closes the connection. (Gone before the preview,
    // it would leave no full render to cancel.)
    std::string body;
    auto response = client.Get("/api/mandelbrot.stream?session=gone&" + slow_view, httplib::Headers{},
                               [&](const char* data, std::size_t size) {
                                 body.append(data, size);
                                 for (const auto& [type, payload] : records(body))
                                   if (type == 'P') return false;
                                 return true;
                               });
    EXPECT_FALSE(response);
  }
  EXPECT_TRUE(eventually([&] { return server->active_renders() == 0; }, 10)) << "the abandoned render ran on";
  EXPECT_EQ(server->cancelled_renders(), 1u);
}

// A plain picture request has no writes to fail while it renders: the
// server polls its connection (ClientConnection), and a client that gives
// up (here: its read timeout) has the render cancelled.
TEST(ServeCancellation, APictureWhoseClientGoesAwayIsCancelled) {
  auto server = start_server();
  ASSERT_TRUE(server);
  {
    httplib::Client client = client_for(*server);
    client.set_read_timeout(0, 300'000);
    auto response = client.Get("/api/mandelbrot.png?" + slow_view);
    EXPECT_FALSE(response) << "the picture came within 0.3 s; the test needs a slower view";
  }
  EXPECT_TRUE(eventually([&] { return server->active_renders() == 0; }, 10)) << "the abandoned render ran on";
  EXPECT_EQ(server->cancelled_renders(), 1u);
}

}  // namespace
}  // namespace glint::serve
