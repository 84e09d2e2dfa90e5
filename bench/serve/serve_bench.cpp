// glint serve's speed through its endpoints on loopback, each against the
// same work called directly in the library (the peer), printing the ratio:
//   preview latency and time to the full picture of a Mandelbrot stream;
//   the scene viewer's orbit frame rate for examples/showcase.json at
//   640x480 (the issue asks for at least 20 frames per second on 2 cores),
//   the frames while the mouse moves and once it stops.
//   glint_bench_serve [FRAMES=60] [THREADS=0]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <httplib.h>

#include <glint/core/png.h>
#include <glint/escape/settings.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>
#include <glint/serve/server.h>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

int main(int argc, char** argv) {
  using namespace glint;
  const int frames = argc > 1 ? std::atoi(argv[1]) : 60;
  const unsigned threads = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 0;
  serve::ServerOptions options;
  options.port = 0;
  options.root = std::string(GLINT_SOURCE_DIR) + "/examples";
  options.threads = threads;
  auto server = serve::Server::start(options);
  if (!server) {
    std::fprintf(stderr, "%s\n", server.error().message().c_str());
    return 1;
  }
  httplib::Client client("127.0.0.1", (*server)->port());
  client.set_read_timeout(300);

  // Mandelbrot: the whole set at 1024x768, 1000 iterations, smooth.
  const std::string view = "size=1024x768&iterations=1000&smooth=1";
  for (int run = 0; run < 3; ++run) {
    double preview = -1;
    const auto start = Clock::now();
    auto response = client.Get("/api/mandelbrot.stream?" + view, httplib::Headers{},
                               [&](const char* data, std::size_t) {
                                 if (preview < 0 && data[0] == 'P') preview = seconds_since(start);
                                 return true;
                               });
    const double full = seconds_since(start);
    escape::EscapeSettings settings;
    settings.iterations = 1000;
    settings.size = "1024x768";
    settings.smooth = true;
    settings.threads = threads;
    auto params = escape::escape_params(settings);
    const auto direct_start = Clock::now();
    auto field = escape::render_escape_time(*params);
    const double direct = seconds_since(direct_start);
    std::printf("mandelbrot 1024x768: preview %.1f ms, full picture %.1f ms through the stream; "
                "render alone %.1f ms (ratio %.2f)%s\n",
                preview * 1e3, full * 1e3, direct * 1e3, full / direct, response && field ? "" : " FAILED");
  }

  // Scene viewer: orbiting the showcase, one frame after another, as the
  // page asks while the mouse moves (one sample, zlib level 1) and once it
  // stops (the scene's 3x3 samples, level 6); directly, the same orbit drawn
  // and encoded in the library, with the draw and the encoding timed apart.
  auto description = scene::load_scene(options.root + "/showcase.json");
  auto prepared = scene::prepare_scene(std::move(*description));
  if (!prepared) {
    std::fprintf(stderr, "%s\n", prepared.error().message().c_str());
    return 1;
  }
  for (const auto& [samples, level] : {std::pair{1, 1}, std::pair{1, 6}, std::pair{3, 6}}) {
    int ok = 0;
    const auto start = Clock::now();
    for (int frame = 0; frame < frames; ++frame) {
      const std::string query = "path=showcase.json&size=640x480&samples=" + std::to_string(samples) +
                                "&compression=" + std::to_string(level) + "&yaw=" + std::to_string(frame * 3) +
                                "&pitch=10";
      auto response = client.Get("/api/scene.png?" + query);
      ok += response && response->status == 200 ? 1 : 0;
    }
    const double endpoint_fps = frames / seconds_since(start);
    scene::RenderOptions render;
    render.width = 640;
    render.height = 480;
    render.samples = samples;
    render.threads = threads;
    render.camera.pitch = 10;
    double draw_seconds = 0, encode_seconds = 0;
    for (int frame = 0; frame < frames; ++frame) {
      render.camera.yaw = frame * 3;
      const auto draw_start = Clock::now();
      auto image = scene::render_prepared(*prepared, render);
      draw_seconds += seconds_since(draw_start);
      const auto encode_start = Clock::now();
      if (image) (void)encode_png(*image, level);
      encode_seconds += seconds_since(encode_start);
    }
    const double direct_fps = frames / (draw_seconds + encode_seconds);
    std::printf("showcase 640x480 orbit, %dx%d samples, PNG level %d: %.1f frames/s through /api/scene.png, "
                "%.1f drawn and encoded directly (draw %.1f ms, PNG %.1f ms a frame; ratio %.2f), "
                "%d/%d frames answered\n",
                samples, samples, level, endpoint_fps, direct_fps, draw_seconds * 1e3 / frames,
                encode_seconds * 1e3 / frames, endpoint_fps / direct_fps, ok, frames);
  }
  return 0;
}
