// glint_bench_python_peer: the C++ side of bench/python. Reads one request a
// line on standard input and answers one line on standard output, so that
// bench_python.py can alternate each call through Python with the same call
// through the C++ API, both warm, in one run:
//   render SCENE WIDTH HEIGHT THREADS        -> "WALL CPU"  scene::load_scene + scene::render_scene
//   mandelbrot WIDTH HEIGHT ITERATIONS THREADS -> "WALL CPU"  escape::render_escape_time (the default view)
// WALL is the call's elapsed time and CPU the process's CPU time (all its
// threads) during it, both in seconds: on a loaded machine the CPU times still
// say whether both sides did the same work.
//   pixels SCENE WIDTH HEIGHT THREADS PATH   -> "ok"       the render's bytes written to PATH, to compare
// An error answers "error: MESSAGE".

#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <glint/escape/escape_time.h>
#include <glint/escape/settings.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

namespace {

using Clock = std::chrono::steady_clock;

double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

glint::Result<glint::Image8> render(const std::string& scene, int width, int height, unsigned threads) {
  auto description = glint::scene::load_scene(scene);
  if (!description) return description.error();
  glint::scene::RenderOptions options;
  options.width = width;
  options.height = height;
  options.threads = threads;
  return glint::scene::render_scene(*description, options);
}

std::string answer(const std::string& line) {
  std::istringstream words(line);
  std::string command, scene, path;
  int width = 0, height = 0;
  unsigned threads = 0;
  words >> command;
  const auto start = Clock::now();
  const double cpu_start = process_cpu_seconds();
  auto seconds = [&] {
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    return std::to_string(wall) + " " + std::to_string(process_cpu_seconds() - cpu_start);
  };
  if (command == "render" && words >> scene >> width >> height >> threads) {
    auto image = render(scene, width, height, threads);
    return image ? seconds() : "error: " + image.error().message();
  }
  if (command == "mandelbrot") {
    long long iterations = 0;
    if (!(words >> width >> height >> iterations >> threads))
      return "error: mandelbrot WIDTH HEIGHT ITERATIONS THREADS";
    glint::escape::EscapeSettings settings;
    settings.view = glint::escape::default_view(settings.kind);
    settings.size = std::to_string(width) + "x" + std::to_string(height);
    settings.iterations = iterations;
    settings.threads = threads;
    auto params = glint::escape::escape_params(settings);
    if (!params) return "error: " + params.error().message();
    auto field = glint::escape::render_escape_time(*params);
    return field ? seconds() : "error: " + field.error().message();
  }
  if (command == "pixels" && words >> scene >> width >> height >> threads >> path) {
    auto image = render(scene, width, height, threads);
    if (!image) return "error: " + image.error().message();
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(image->samples.data()), std::streamsize(image->samples.size()));
    return out ? "ok" : "error: cannot write " + path;
  }
  return "error: unknown request '" + line + "'";
}

}  // namespace

int main() {
  std::string line;
  while (std::getline(std::cin, line)) std::cout << answer(line) << std::endl;
  return 0;
}
