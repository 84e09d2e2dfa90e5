// glint serve's speed through its endpoints on loopback, each against the
// same work called directly in the library (the peer), printing the ratio:
//   a Mandelbrot stream's preview latency, time to its first tile and time
//   to the full picture, for the whole set and for the deep locations in
//   ../shared/mandelbrot (skipped, with a line, where the folder is absent),
//   against the same render, colouring and PNG called directly;
//   the same views' reference orbit and preview called directly (where a
//   first view's preview time goes);
//   zooms by 2 at a point of the previous view (the whole set, 1e50 and
//   4e533 at their files' iterations): the preview latency the explorer
//   sees while zooming, its preview drawn against the previous view's orbit;
//   the scene viewer's orbit frame rate for examples/showcase.json at
//   640x480 (the issue asks for at least 20 frames per second on 2 cores),
//   the frames while the mouse moves and once it stops.
//   glint_bench_serve [FRAMES=60] [THREADS=0] [DEEP_SIZE=512x384] [zooms: the zoom series only]
//   glint_bench_serve RUNS THREADS DEEP_SIZE firstviews: the deep locations' first views, RUNS each
//   glint_bench_serve RUNS 1 DEEP_SIZE previewcpu: a first view's preview phase by phase, in CPU time
// bench/serve/browser_bench.py measures the same milestones in the page.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include <httplib.h>
#include <mpfr.h>
#include <nlohmann/json.hpp>

#include <glint/core/png.h>
#include <glint/escape/coloring.h>
#include <glint/escape/decimal.h>
#include <glint/escape/location.h>
#include <glint/escape/reference_orbit.h>
#include <glint/escape/settings.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>
#include <glint/serve/escape_query.h>
#include <glint/serve/server.h>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// When each kind of record of a stream first arrived complete (seconds
// after the request), read record by record as the body comes.
struct StreamTimes {
  double preview = -1, first_tile = -1, picture = -1;
  int tiles = 0;
  bool failed = false;
  bool preview_nearby = false;  // drawn against another view's orbit (the stats record says)
  nlohmann::json phases;        // the server's own times for each phase (the stats record's)
};

StreamTimes time_stream(httplib::Client& client, const std::string& query) {
  StreamTimes times;
  std::string body;
  std::size_t at = 0;
  const auto start = Clock::now();
  auto response =
      client.Get("/api/mandelbrot.stream?" + query, httplib::Headers{}, [&](const char* data, std::size_t size) {
        body.append(data, size);
        while (at + 5 <= body.size()) {
          std::size_t length = 0;
          for (int i = 1; i <= 4; ++i) length = length << 8 | static_cast<unsigned char>(body[at + i]);
          if (at + 5 + length > body.size()) break;
          const char type = body[at];
          const double now = seconds_since(start);
          if (type == 'P' && times.preview < 0) times.preview = now;
          if (type == 'T' && times.tiles++ == 0) times.first_tile = now;
          if (type == 'F') times.picture = now;
          if (type == 'e') times.failed = true;
          if (type == 's') {
            const auto stats = nlohmann::json::parse(body.substr(at + 5, length), nullptr, false);
            times.preview_nearby = stats.value("previewOrbit", "") == "nearby";
            if (stats.contains("phases")) times.phases = stats["phases"];
          }
          at += 5 + length;
        }
        return true;
      });
  times.failed = times.failed || !response || response->status != 200 || times.picture < 0;
  return times;
}

// The same picture called directly: the render, its colouring, its PNG
// (seconds of each; negative when it failed).
struct DirectTimes {
  double render = -1, color = -1, png = -1;
};

DirectTimes direct_times(const glint::serve::EscapeRequest& request) {
  DirectTimes times;
  const auto start = Clock::now();
  auto field = glint::escape::render_escape_time(request.params);
  if (!field) return times;
  times.render = seconds_since(start);
  const auto color_start = Clock::now();
  auto image = glint::escape::color_field8(*field, request.palette, request.color);
  if (!image) return times;
  times.color = seconds_since(color_start);
  const auto png_start = Clock::now();
  if (glint::encode_png(*image)) times.png = seconds_since(png_start);
  return times;
}

// A deep view's first preview called directly: its reference orbit, then
// the preview (an eighth of the size) against it, as the stream renders it.
void print_first_preview_split(const glint::serve::EscapeRequest& request) {
  using namespace glint;
  const auto orbit_start = Clock::now();
  auto orbit = escape::compute_reference_orbit(request.params);
  const double orbit_seconds = seconds_since(orbit_start);
  if (!orbit || orbit->empty()) return;
  escape::EscapeParams preview = request.params;
  preview.width = std::max(1, preview.width / 8);
  preview.height = std::max(1, preview.height / 8);
  preview.wide_precision = escape::WidePrecision::off;
  const auto series_start = Clock::now();
  auto with_series = escape::render_escape_time(preview, *orbit);
  const double series_seconds = seconds_since(series_start);
  preview.restart_series = false;
  preview.vector_perturbation = false;
  const auto preview_start = Clock::now();
  auto field = escape::render_escape_time(preview, *orbit);
  const double preview_seconds = seconds_since(preview_start);
  if (!field || !with_series) return;
  std::printf(
      "  directly: reference orbit %.0f ms (%zu iterations, %ld bits), preview %dx%d against it %.1f ms "
      "(%.1f ms with the restart series)\n",
      orbit_seconds * 1e3, orbit->length(), orbit->precision_bits(), preview.width, preview.height,
      preview_seconds * 1e3, series_seconds * 1e3);
}

void bench_view(httplib::Client& client, const std::string& name, const glint::serve::Query& query, unsigned threads,
                int runs) {
  using namespace glint;
  serve::RequestLimits limits;
  limits.max_iterations = escape::max_deep_iterations;
  auto request = serve::escape_request(escape::SetKind::mandelbrot, query, limits);
  if (!request) {
    std::printf("%s: %s\n", name.c_str(), request.error().message().c_str());
    return;
  }
  request->params.threads = threads;
  std::string text;
  for (const auto& [key, value] : query) text += (text.empty() ? "" : "&") + key + "=" + value;
  for (int run = 0; run < runs; ++run) {
    const StreamTimes times = time_stream(client, text);
    const DirectTimes direct = direct_times(*request);
    // The server renders each stream on a thread of its own, whose memory
    // is touched for the first time: the same call on a new thread.
    const DirectTimes fresh = std::async(std::launch::async, [&] { return direct_times(*request); }).get();
    const double alone = direct.render + direct.color + direct.png;
    const double alone_fresh = fresh.render + fresh.color + fresh.png;
    std::printf(
        "mandelbrot %s %dx%d, %u iterations: preview %.0f ms, first tile %.0f ms (%d tiles), full picture "
        "%.0f ms through the stream; alone %.0f ms (render %.0f, colouring %.0f, PNG %.0f) (ratio %.2f), "
        "alone on a new thread %.0f ms (ratio %.2f)%s\n",
        name.c_str(), request->params.width, request->params.height, request->params.max_iterations,
        times.preview * 1e3, times.first_tile * 1e3, times.tiles, times.picture * 1e3, alone * 1e3, direct.render * 1e3,
        direct.color * 1e3, direct.png * 1e3, times.picture / alone, alone_fresh * 1e3, times.picture / alone_fresh,
        times.failed || direct.png < 0 || fresh.png < 0 ? " FAILED" : "");
    std::fflush(stdout);
  }
  print_first_preview_split(*request);
}

// The query's view zoomed by 2 at pixel (x, y) of a width x height picture:
// the new centre halfway between the old one and that point's c.
glint::serve::Query zoomed_at(glint::serve::Query query, int width, int height, double x, double y) {
  const auto log10_zoom = glint::escape::log10_of_decimal(query.find("zoom")->second, "zoom");
  const long bits = static_cast<long>((log10_zoom ? std::max(0.0, *log10_zoom) : 0.0) * 3.33) + 96;
  mpfr_t zoom, s, value;
  mpfr_inits2(bits, zoom, s, value, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_str(zoom, query.find("zoom")->second.c_str(), 10, MPFR_RNDN);
  mpfr_mul_si(s, zoom, height, MPFR_RNDN);
  mpfr_si_div(s, 4, s, MPFR_RNDN);
  const double offsets[2] = {(x + 0.5 - width / 2.0) / 2, (height / 2.0 - y - 0.5) / 2};
  const char* keys[2] = {"re", "im"};
  const int digits = static_cast<int>(static_cast<double>(bits) / 3.32) + 2;
  for (int k = 0; k < 2; ++k) {
    auto entry = query.find(keys[k]);
    mpfr_set_str(value, entry == query.end() ? "0" : entry->second.c_str(), 10, MPFR_RNDN);
    mpfr_t step;
    mpfr_init2(step, bits);
    mpfr_mul_d(step, s, offsets[k], MPFR_RNDN);
    mpfr_add(value, value, step, MPFR_RNDN);
    mpfr_clear(step);
    char* text = nullptr;
    mpfr_asprintf(&text, "%.*Re", digits, value);
    query.erase(keys[k]);
    query.emplace(keys[k], text);
    mpfr_free_str(text);
  }
  mpfr_mul_2ui(zoom, zoom, 1, MPFR_RNDN);
  char* text = nullptr;
  mpfr_asprintf(&text, "%.17Re", zoom);
  query.erase("zoom");
  query.emplace("zoom", text);
  mpfr_free_str(text);
  mpfr_clears(zoom, s, value, static_cast<mpfr_ptr>(nullptr));
  return query;
}

std::string query_text(const glint::serve::Query& query) {
  std::string text;
  for (const auto& [key, value] : query) text += (text.empty() ? "" : "&") + key + "=" + value;
  return text;
}

// One stream's phases as the server timed them (ms from its handler's
// start), beside when its preview arrived here.
std::string phase_text(const StreamTimes& times) {
  auto at = [&](const char* key) { return times.phases.is_object() ? times.phases.value(key, -1.0) : -1.0; };
  char text[320];
  std::snprintf(text, sizeof text,
                "preview in %.1f ms; server: slot %.1f, orbit looked up %.1f, own orbit %.1f (its table %.1f), "
                "preview pixels %.1f, PNG %.1f, sent %.1f, picture pixels %.1f, PNG %.1f",
                times.preview * 1e3, at("slot"), at("orbitLookup"), at("orbitEnd"), at("orbit"), at("previewPixels"),
                at("previewPng"), at("previewSent"), at("picturePixels"), at("picturePng"));
  return text;
}

// A zoom's preview called directly: a view zoomed by 2 at a point of the
// query's, its preview drawn against the first view's orbit, with the BLA
// table the first view's preview built (kept with the orbit) and with one
// it builds for itself (the same orbit read back from its bytes, which
// keep no table).
void print_zoom_preview_split(const glint::serve::Query& query, int width, int height) {
  using namespace glint;
  serve::RequestLimits limits;
  limits.max_iterations = escape::max_deep_iterations;
  auto first = serve::escape_request(escape::SetKind::mandelbrot, query, limits);
  auto zoomed = serve::escape_request(escape::SetKind::mandelbrot, zoomed_at(query, width, height, width * 0.3,
                                                                              height * 0.25), limits);
  if (!first || !zoomed) return;
  auto needs = escape::needs_reference_orbit(first->params);
  if (!needs || !*needs) return;
  auto orbit = escape::compute_reference_orbit(first->params);
  if (!orbit) return;
  auto preview_of = [](escape::EscapeParams params) {
    params.width = std::max(1, params.width / 8);
    params.height = std::max(1, params.height / 8);
    params.wide_precision = escape::WidePrecision::off;
    params.restart_series = false;
    params.vector_perturbation = false;
    return params;
  };
  if (!escape::render_escape_time(preview_of(first->params), *orbit)) return;
  const auto kept_start = Clock::now();
  auto with_kept = escape::render_escape_time_nearby(preview_of(zoomed->params), *orbit);
  const double kept_seconds = seconds_since(kept_start);
  auto fresh = escape::deserialize_reference_orbit(escape::serialize_reference_orbit(*orbit));
  if (!fresh || !with_kept) return;
  const auto own_start = Clock::now();
  auto with_own = escape::render_escape_time_nearby(preview_of(zoomed->params), *fresh);
  const double own_seconds = seconds_since(own_start);
  if (!with_own) return;
  std::printf("    directly: a zoom's preview against the first view's orbit %.1f ms with its kept BLA table, %.1f ms "
              "building its own\n",
              kept_seconds * 1e3, own_seconds * 1e3);
}

// Zooms by 2 at a point of the previous view, one after another in one
// session, as the wheel does in the page: each stream's preview can be
// drawn against the previous view's orbit, while its own is computed.
void bench_zooms(httplib::Client& client, const std::string& name, glint::serve::Query query, int steps) {
  int width = 0, height = 0;
  if (std::sscanf(query.find("size")->second.c_str(), "%dx%d", &width, &height) != 2) return;
  query.emplace("session", "zoom-bench");
  const StreamTimes first = time_stream(client, query_text(query));
  std::string previews, pictures, phases = "    first view: " + phase_text(first) + "\n";
  bool failed = first.failed;
  int nearby = 0;
  for (int step = 0; step < steps; ++step) {
    // Points about the view, never its centre: a third across and a quarter down, and so on.
    const double x = width * (step % 2 == 0 ? 0.3 : 0.65), y = height * (step % 3 == 0 ? 0.25 : 0.7);
    query = zoomed_at(query, width, height, x, y);
    const StreamTimes times = time_stream(client, query_text(query));
    failed = failed || times.failed;
    nearby += times.preview_nearby ? 1 : 0;
    phases += "    zoom " + std::to_string(step + 1) + ": " + phase_text(times) + "\n";
    char ms[32];
    std::snprintf(ms, sizeof ms, "%s%.0f", previews.empty() ? "" : ", ", times.preview * 1e3);
    previews += ms;
    std::snprintf(ms, sizeof ms, "%s%.0f", pictures.empty() ? "" : ", ", times.picture * 1e3);
    pictures += ms;
  }
  std::printf(
      "mandelbrot %s, %d zooms by 2 at a point of the previous view: previews %s ms (%d drawn against the "
      "previous view's orbit), full pictures %s ms (the first view: preview %.0f ms, picture %.0f ms)%s\n",
      name.c_str(), steps, previews.c_str(), nearby, pictures.c_str(), first.preview * 1e3, first.picture * 1e3,
      failed ? " FAILED" : "");
  std::printf("%s", phases.c_str());
  query.erase("session");
  print_zoom_preview_split(query, width, height);
  std::fflush(stdout);
}

// The first view of a location, `runs` times, each on a server of its own
// (so no orbit is kept from before): the server's phases; then called
// directly, the orbit and the preview building its BLA table after it,
// against the orbit with the preview's table built alongside and the
// preview reading it.
void bench_first_views(const glint::serve::ServerOptions& options, const std::string& name,
                       const glint::serve::Query& query, int runs) {
  using namespace glint;
  std::printf("mandelbrot %s, first views on a fresh server each:\n", name.c_str());
  for (int run = 0; run < runs; ++run) {
    auto server = serve::Server::start(options);
    if (!server) return;
    httplib::Client client("127.0.0.1", (*server)->port());
    client.set_read_timeout(3600);
    const StreamTimes times = time_stream(client, query_text(query));
    std::printf("    run %d: %s%s\n", run + 1, phase_text(times).c_str(), times.failed ? " FAILED" : "");
    std::fflush(stdout);
  }
  serve::RequestLimits limits;
  limits.max_iterations = escape::max_deep_iterations;
  auto request = serve::escape_request(escape::SetKind::mandelbrot, query, limits);
  if (!request) return;
  request->params.threads = options.threads;
  const escape::EscapeParams preview = serve::stream_preview_params(request->params);
  for (int run = 0; run < runs; ++run) {
    const auto alone_start = Clock::now();
    auto alone = escape::compute_reference_orbit(request->params);
    const double alone_seconds = seconds_since(alone_start);
    if (!alone || alone->empty()) return;
    const auto after_start = Clock::now();
    auto after = escape::render_escape_time(preview, *alone);
    const double after_seconds = seconds_since(after_start);
    const auto with_start = Clock::now();
    auto with_table = escape::compute_reference_orbit_with_table(request->params, preview);
    const double with_seconds = seconds_since(with_start);
    if (!with_table) return;
    const auto reading_start = Clock::now();
    auto reading = escape::render_escape_time(preview, *with_table);
    const double reading_seconds = seconds_since(reading_start);
    const escape::OrbitTimes alone_times = alone->times(), with_times = with_table->times();
    std::printf("    directly: orbit %.1f ms (CPU %.1f) then preview %.1f ms (%.1f in all); orbit with the preview's "
                "table alongside %.1f ms (CPU %.1f, then the table's rest %.1f) then preview %.1f ms (%.1f in all)%s\n",
                alone_seconds * 1e3, alone_times.orbit_cpu_seconds * 1e3, after_seconds * 1e3,
                (alone_seconds + after_seconds) * 1e3, with_times.orbit_seconds * 1e3,
                with_times.orbit_cpu_seconds * 1e3, with_times.table_seconds * 1e3, reading_seconds * 1e3,
                (with_seconds + reading_seconds) * 1e3,
                !after || !reading || after->counts != reading->counts ? " DIFFERENT" : "");
  }
  std::fflush(stdout);
}

// CPU time of this thread, for phases measured under a loaded machine.
double thread_cpu_now() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

// A first view's preview in CPU time, every phase on this one thread (so
// the figures hold under load): the orbit, the preview's BLA table (the
// preview's first render against the orbit less its second, which finds
// the table kept with the orbit), its pixels (the second render: the
// render's set-up against a kept table, then every pixel), its colouring
// and its PNG. THREADS is not read: one thread, so that the phases add up.
void bench_preview_cpu(const std::string& name, const glint::serve::Query& query, int runs) {
  using namespace glint;
  serve::RequestLimits limits;
  limits.max_iterations = escape::max_deep_iterations;
  auto request = serve::escape_request(escape::SetKind::mandelbrot, query, limits);
  if (!request) return;
  request->params.threads = 1;
  const escape::EscapeParams preview = serve::stream_preview_params(request->params);
  for (int run = 0; run < runs; ++run) {
    const double orbit_start = thread_cpu_now();
    auto orbit = escape::compute_reference_orbit(request->params);
    const double orbit_cpu = thread_cpu_now() - orbit_start;
    if (!orbit) return;
    const double first_start = thread_cpu_now();
    auto first = escape::render_escape_time(preview, *orbit);
    const double first_cpu = thread_cpu_now() - first_start;
    const double again_start = thread_cpu_now();
    auto again = escape::render_escape_time(preview, *orbit);
    const double pixels_cpu = thread_cpu_now() - again_start;
    if (!first || !again) return;
    const double color_start = thread_cpu_now();
    auto image = escape::color_field8(*first, request->palette, request->color);
    const double color_cpu = thread_cpu_now() - color_start;
    if (!image) return;
    const double png_start = thread_cpu_now();
    auto png = encode_png(*image);
    const double png_cpu = thread_cpu_now() - png_start;
    std::printf("mandelbrot %s preview %dx%d, one thread, CPU: orbit %.1f ms (%zu iterations), table %.1f ms, "
                "pixels %.1f ms, colouring %.2f ms, PNG %.2f ms (%zu bytes)%s\n",
                name.c_str(), preview.width, preview.height, orbit_cpu * 1e3, orbit->length(),
                (first_cpu - pixels_cpu) * 1e3, pixels_cpu * 1e3, color_cpu * 1e3, png_cpu * 1e3,
                png ? png->size() : std::size_t{0}, first->counts != again->counts ? " DIFFERENT" : "");
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glint;
  const int frames = argc > 1 ? std::atoi(argv[1]) : 60;
  const unsigned threads = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 0;
  const std::string deep_size = argc > 3 ? argv[3] : "512x384";
  // "zooms": only the zoom series (the first view of each location, then its zooms).
  const bool zooms_only = argc > 4 && std::string(argv[4]) == "zooms";
  // "firstviews": only the first views of the deep locations, FRAMES times each, each on a fresh server.
  const bool first_views_only = argc > 4 && std::string(argv[4]) == "firstviews";
  // "previewcpu": a first view's preview phase by phase in CPU time on one thread, FRAMES times each.
  const bool preview_cpu_only = argc > 4 && std::string(argv[4]) == "previewcpu";
  serve::ServerOptions options;
  options.port = 0;
  options.root = std::string(GLINT_SOURCE_DIR) + "/examples";
  options.threads = threads;
  options.limits.max_iterations = escape::max_deep_iterations;
  options.limits.max_seconds = 3600;
  auto server = serve::Server::start(options);
  if (!server) {
    std::fprintf(stderr, "%s\n", server.error().message().c_str());
    return 1;
  }
  httplib::Client client("127.0.0.1", (*server)->port());
  client.set_read_timeout(3600);
  const std::string shared = std::string(GLINT_SOURCE_DIR) + "/../shared/mandelbrot";
  if (preview_cpu_only) {
    for (const char* name : {"1e14", "1e50", "5e113", "4e533"}) {
      auto location = escape::read_location(shared + "/" + name + ".txt");
      if (!location) continue;
      bench_preview_cpu(name,
                        {{"re", location->view.re},
                         {"im", location->view.im},
                         {"zoom", location->view.zoom},
                         {"iterations", std::to_string(location->iterations)},
                         {"size", deep_size}},
                        frames);
    }
    return 0;
  }
  if (first_views_only) {
    for (const char* name : {"1e14", "1e50", "5e113", "4e533"}) {
      auto location = escape::read_location(shared + "/" + name + ".txt");
      if (!location) {
        std::printf("%s: %s\n", name, location.error().message().c_str());
        continue;
      }
      bench_first_views(options, name,
                        {{"re", location->view.re},
                         {"im", location->view.im},
                         {"zoom", location->view.zoom},
                         {"iterations", std::to_string(location->iterations)},
                         {"size", deep_size}},
                        frames);
    }
    return 0;
  }

  // Mandelbrot: the whole set at 1024x768, 1000 iterations, smooth; then
  // the shared deep locations with their own iterations.
  if (!std::filesystem::is_directory(shared)) std::printf("deep locations skipped: no folder %s\n", shared.c_str());
  if (!zooms_only)
    bench_view(client, "whole set", {{"size", "1024x768"}, {"iterations", "1000"}, {"smooth", "1"}}, threads, 3);
  for (const char* name : {"1e14", "1e50", "5e113", "4e533"}) {
    if (zooms_only || !std::filesystem::is_directory(shared)) break;
    auto location = escape::read_location(shared + "/" + name + ".txt");
    if (!location) {
      std::printf("%s: %s\n", name, location.error().message().c_str());
      continue;
    }
    // The location's own iterations, then the explorer's automatic count for
    // its zoom (explorer.js: 256 (1 + log10(zoom) / 2)^1.25), what a zoom
    // in the page asks for.
    const auto log10_zoom = escape::log10_of_decimal(location->view.zoom, "zoom");
    const double depth = log10_zoom ? std::max(0.0, *log10_zoom) : 0.0;
    const auto automatic = static_cast<long>(std::lround(256 * std::pow(1 + depth / 2, 1.25)));
    for (const long iterations : {static_cast<long>(location->iterations), automatic}) {
      bench_view(client, name,
                 {{"re", location->view.re},
                  {"im", location->view.im},
                  {"zoom", location->view.zoom},
                  {"iterations", std::to_string(iterations)},
                  {"size", deep_size}},
                 threads, 1);
    }
  }

  bench_zooms(client, "whole set",
              {{"re", "0"}, {"im", "0"}, {"zoom", "1"}, {"size", "1024x768"}, {"iterations", "1000"}, {"smooth", "1"}},
              6);
  for (const char* name : {"1e14", "1e50", "5e113", "4e533"}) {
    if (!std::filesystem::is_directory(shared)) break;
    auto location = escape::read_location(shared + "/" + name + ".txt");
    if (!location) continue;
    bench_zooms(client, name,
                {{"re", location->view.re},
                 {"im", location->view.im},
                 {"zoom", location->view.zoom},
                 {"iterations", std::to_string(location->iterations)},
                 {"size", deep_size}},
                6);
  }

  if (zooms_only) return 0;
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
    std::printf(
        "showcase 640x480 orbit, %dx%d samples, PNG level %d: %.1f frames/s through /api/scene.png, "
        "%.1f drawn and encoded directly (draw %.1f ms, PNG %.1f ms a frame; ratio %.2f), "
        "%d/%d frames answered\n",
        samples, samples, level, endpoint_fps, direct_fps, draw_seconds * 1e3 / frames, encode_seconds * 1e3 / frames,
        endpoint_fps / direct_fps, ok, frames);
  }
  return 0;
}
