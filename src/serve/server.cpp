#include <glint/serve/server.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <filesystem>
#include <future>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <glint/core/file.h>
#include <glint/core/input_file.h>
#include <glint/core/parallel.h>
#include <glint/core/png.h>
#include <glint/core/text.h>
#include <glint/escape/coloring.h>
#include <glint/escape/decimal.h>
#include <glint/escape/location.h>
#include <glint/escape/reference_orbit.h>

#include "client_connection.h"
#include "orbit_cache.h"
#include "render_control.h"
#include "scene_routes.h"
#include "stream_tiles.h"
#include "web_files.h"
#include "workbench_routes.h"

namespace glint::serve {

namespace {

using Clock = std::chrono::steady_clock;
using escape::SetKind;

// A stream's records: one type byte, the payload's length (4 bytes, big
// endian), the payload. The page reads them as they arrive.
enum class Record : char {
  preview = 'P',   // a PNG at an eighth of the size or less (stream_preview_params)
  tile = 'T',      // a tile of the full picture as it finishes: x, y, w, h, its PNG (stream_tiles.h)
  picture = 'F',   // the full PNG
  progress = 'p',  // "DONE TOTAL" of the full picture
  stats = 's',     // JSON: how it was rendered
  error = 'e',     // the one-line message; nothing follows
};

std::string record(Record type, const std::string& payload) {
  std::string out(5, '\0');
  out[0] = static_cast<char>(type);
  const auto length = static_cast<std::uint32_t>(payload.size());
  for (int i = 0; i < 4; ++i) out[1 + i] = static_cast<char>((length >> (24 - 8 * i)) & 0xffu);
  return out + payload;
}

std::string content_type(std::string_view name) {
  const std::string extension = file_extension(name);
  if (extension == ".html") return "text/html; charset=utf-8";
  if (extension == ".js") return "text/javascript; charset=utf-8";
  if (extension == ".css") return "text/css; charset=utf-8";
  if (extension == ".png") return "image/png";
  if (extension == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

void answer_error(httplib::Response& response, int status, const std::string& message) {
  // Messages quote the request's values: escaped and cut, one line always.
  response.status = status;
  response.set_content(quoted_excerpt(message, 1000) + "\n", "text/plain; charset=utf-8");
}

void answer_error(httplib::Response& response, int status, const Error& error) {
  answer_error(response, status, error.message());
}

std::string method_name(escape::Method method) {
  switch (method) {
    case escape::Method::direct_double: return "direct";
    case escape::Method::perturbation_double: return "perturbation";
    case escape::Method::perturbation_vector: return "perturbation (vectorised)";
    case escape::Method::perturbation_extended: return "perturbation (extended exponent)";
  }
  return "";
}

// What a stream's render hands over, as it goes, to the connection's thread,
// which writes it: the preview's record and the colouring of the tiles it
// gives, the full picture's finished tiles (coloured there, off the
// render's workers), that all its pixels are done (tiles still to send
// are not worth it then: the whole picture is being coloured), and, at the
// end, that the render is over.
class StreamOutbox {
 public:
  struct Batch {
    std::vector<std::string> records;
    std::optional<escape::ColorParams> tile_coloring;  // with the preview
    std::vector<FinishedTile> tiles;
    bool pixels_done = false;
    bool finished = false;
  };

  void send_preview(std::string record, escape::ColorParams tile_coloring) {
    const std::lock_guard guard(lock_);
    records_.push_back(std::move(record));
    tile_coloring_ = std::move(tile_coloring);
    changed_.notify_one();
  }
  void send_tiles(std::vector<FinishedTile> tiles) {
    const std::lock_guard guard(lock_);
    for (FinishedTile& tile : tiles) tiles_.push_back(std::move(tile));
    changed_.notify_one();
  }
  void pixels_done() {
    const std::lock_guard guard(lock_);
    pixels_done_ = true;
    changed_.notify_one();
  }
  void finish() {
    const std::lock_guard guard(lock_);
    finished_ = true;
    changed_.notify_one();
  }
  // Everything handed over so far, waiting until `until` for something.
  Batch take(Clock::time_point until) {
    std::unique_lock guard(lock_);
    changed_.wait_until(guard, until,
                        [&] { return finished_ || pixels_done_ || !records_.empty() || !tiles_.empty(); });
    Batch batch{std::move(records_), std::move(tile_coloring_), std::move(tiles_), pixels_done_, finished_};
    records_.clear();
    tile_coloring_.reset();
    tiles_.clear();
    pixels_done_ = false;  // told once
    return batch;
  }

 private:
  std::mutex lock_;
  std::condition_variable changed_;
  std::vector<std::string> records_;
  std::optional<escape::ColorParams> tile_coloring_;
  std::vector<FinishedTile> tiles_;
  bool pixels_done_ = false;
  bool finished_ = false;
};

// When each phase of a stream ended, in seconds from the moment its handler
// began (the request read and routed), for the stats record: where a
// preview's time goes (the benchmark prints them). -1: not reached.
struct StreamPhases {
  Clock::time_point start;
  // orbit_end: when a first view's orbit itself ended, before the rest of
  // the table built alongside it (which `orbit` includes).
  double checked = -1, slot = -1, orbit_lookup = -1, orbit_end = -1, orbit = -1, preview_pixels = -1,
         preview_png = -1, preview_sent = -1, picture_pixels = -1, picture_png = -1;

  void mark(double& phase) const { phase = std::chrono::duration<double>(Clock::now() - start).count(); }
  nlohmann::json json() const {
    auto ms = [](double seconds) { return seconds < 0 ? -1.0 : std::round(seconds * 1e4) / 10; };
    return {{"checked", ms(checked)},          {"slot", ms(slot)},
            {"orbitLookup", ms(orbit_lookup)}, {"orbitEnd", ms(orbit_end)},
            {"orbit", ms(orbit)},
            {"previewPixels", ms(preview_pixels)}, {"previewPng", ms(preview_png)},
            {"previewSent", ms(preview_sent)}, {"picturePixels", ms(picture_pixels)},
            {"picturePng", ms(picture_png)}};
  }
};

}  // namespace

struct Server::State {
  ServerOptions options;
  std::string root;  // absolute, symbolic links resolved
  httplib::Server http;
  std::thread listener;
  int port = 0;
  RenderGate gate;
  Sessions sessions;
  LiveRenders live;
  std::atomic<std::size_t> cancelled{0};
  std::unique_ptr<SceneCache> scenes;
  OrbitCache orbits{4, std::size_t{256} << 20};
  std::atomic<bool> listening{true};
  std::mutex stop_lock;

  explicit State(const ServerOptions& o)
      : options(o), gate(std::max(1u, o.concurrent_renders), o.max_waiting_renders) {}

  // A render's cancellation, registered with its session and with the server.
  std::shared_ptr<Cancellation> begin_render(const std::string& session) {
    auto cancellation = std::make_shared<Cancellation>();
    live.add(cancellation);
    sessions.begin(session, cancellation);
    return cancellation;
  }
  void end_render(const std::string& session, const std::shared_ptr<Cancellation>& cancellation) {
    sessions.end(session, cancellation);
    if (cancellation->cancelled()) ++cancelled;
    live.remove(cancellation);
  }

  // Renders and colours one picture into a PNG, waiting for a slot first.
  Result<std::string> render_png(const EscapeRequest& request, const Cancellation& cancellation,
                                 escape::RenderControl control, escape::RenderStats* stats) {
    auto slot = gate.acquire(cancellation);
    if (!slot) return slot.error();
    control.cancel = cancellation.flag();
    auto field = escape::render_escape_time(request.params, control);
    if (!field) return field.error();
    if (stats != nullptr) *stats = field->stats;
    auto image = escape::color_field8(*field, request.palette, request.color);
    if (!image) return image.error();
    return encode_png(*image);
  }

  // Why a cancelled render stopped, in the command's words.
  std::string cancelled_message(const EscapeRequest& request, CancelReason reason) const {
    switch (reason) {
      case CancelReason::over_time: {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g", options.limits.max_seconds);
        return request.command + ": stopped after " + seconds +
               " s, this server's time limit for one picture; ask for fewer pixels or iterations";
      }
      case CancelReason::superseded: return request.command + ": cancelled: a newer view of this session replaced it";
      case CancelReason::disconnected: return request.command + ": cancelled: the client went away";
      case CancelReason::stopping: return request.command + ": cancelled: the server is stopping";
      case CancelReason::none: break;
    }
    return request.command + ": cancelled";
  }

  // Runs `work` on a thread of its own while the calling thread checks, every
  // 100 ms, the time limit and `still_wanted` (false: the client is gone);
  // either cancels the work, which then ends soon.
  template <class Work>
  auto supervise(Work work, Cancellation& cancellation, Clock::time_point deadline,
                 const std::function<bool()>& still_wanted) {
    auto done = std::async(std::launch::async, std::move(work));
    while (done.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
      if (Clock::now() > deadline) cancellation.cancel(CancelReason::over_time);
      if (still_wanted && !still_wanted()) cancellation.cancel(CancelReason::disconnected);
      if (cancellation.cancelled()) gate.wake_all();
    }
    return done.get();
  }

  Clock::time_point deadline_from_now() const {
    return Clock::now() + std::chrono::milliseconds(static_cast<long long>(options.limits.max_seconds * 1000));
  }

  Result<EscapeRequest> request_for(SetKind kind, const httplib::Request& http_request) const {
    auto request = escape_request(kind, http_request.params, options.limits);
    if (request) request->params.threads = options.threads;
    return request;
  }

  void picture(SetKind kind, const httplib::Request& http_request, httplib::Response& response) {
    auto request = request_for(kind, http_request);
    if (!request) return answer_error(response, 400, request.error());
    const std::string session = http_request.get_param_value(session_parameter);
    const std::shared_ptr<Cancellation> cancellation = begin_render(session);
    const ClientConnection connection(http_request);
    const Result<std::string> png = supervise([&] { return render_png(*request, *cancellation, {}, nullptr); },
                                              *cancellation, deadline_from_now(),
                                              [&] { return connection.still_open(); });
    end_render(session, cancellation);
    if (cancellation->cancelled())
      return answer_error(response, cancellation->reason() == CancelReason::over_time ? 503 : 409,
                          cancelled_message(*request, cancellation->reason()));
    if (!png) return answer_error(response, 503, with_location(png.error(), request->command));
    response.set_content(*png, "image/png");
  }

  void stream(SetKind kind, const httplib::Request& http_request, httplib::Response& response) {
    StreamPhases phases{Clock::now()};
    auto checked = request_for(kind, http_request);
    if (!checked) return answer_error(response, 400, checked.error());
    phases.mark(phases.checked);
    auto request = std::make_shared<EscapeRequest>(std::move(*checked));
    const std::string session = http_request.get_param_value(session_parameter);
    // The provider runs on this request's connection, whose socket stays
    // open while it does: a client gone is seen within 100 ms, not only
    // once a write fails (the first write after its close succeeds).
    const ClientConnection connection(http_request);
    response.set_header("Cache-Control", "no-store");
    response.set_chunked_content_provider(
        "application/octet-stream", [this, request, session, phases, connection](std::size_t, httplib::DataSink& sink) {
          return stream_records(*request, session, phases, connection, sink);
        });
  }

  // A stream's renders, on a thread of their own: the preview, handed over
  // as its record at once, then the full picture, its tiles handed over as
  // they finish. A deep view's reference orbit serves both, computed once
  // (or kept from the same view asked before); where the last few views
  // left an orbit whose centre lies inside this view (a zoom or a pan), the
  // preview is drawn against that one instead, with the table of BLA steps
  // that view built, on every thread, and this view's own orbit is started
  // once the preview's pixels are done (on 2 cores, computed beside the
  // preview it made the preview wait). Returns the full PNG.
  Result<std::string> render_stream(const EscapeRequest& request, const Cancellation& cancellation,
                                    std::function<void(std::size_t, std::size_t)> progress, StreamOutbox& outbox,
                                    escape::RenderStats& stats, std::string& preview_orbit, StreamPhases& phases) {
    auto slot = gate.acquire(cancellation);
    if (!slot) return slot.error();
    phases.mark(phases.slot);
    escape::RenderControl control;
    control.cancel = cancellation.flag();
    EscapeRequest preview = request;
    preview.params = stream_preview_params(request.params);

    escape::ReferenceOrbit own = orbits.own(request.params);
    const escape::ReferenceOrbit nearby = own.empty() ? orbits.nearby(preview.params) : escape::ReferenceOrbit{};
    phases.mark(phases.orbit_lookup);
    // A first view's preview reads a BLA table of its own spacing: built
    // alongside the orbit, on the other core, it is ready soon after.
    auto compute_own = [&](const escape::EscapeParams* table_view) -> Status {
      if (!own.empty()) return {};
      auto orbit = table_view != nullptr
                       ? escape::compute_reference_orbit_with_table(request.params, *table_view, control)
                       : escape::compute_reference_orbit(request.params, control);
      if (!orbit) return orbit.error();
      own = std::move(*orbit);
      orbits.add(request.params, own);
      phases.mark(phases.orbit);
      phases.orbit_end = phases.orbit - own.times().table_seconds;
      return {};
    };
    Result<escape::EscapeField> preview_field = make_error("no preview");
    preview_orbit = !nearby.empty() ? "nearby" : !own.empty() ? "kept" : "computed";
    std::future<Status> computing;
    if (!nearby.empty()) {
      preview_field = escape::render_escape_time_nearby(preview.params, nearby, control);
      if (preview_field) computing = std::async(std::launch::async, compute_own, nullptr);
    } else {
      GLINT_TRY(compute_own(&preview.params));
      preview_field = escape::render_escape_time(preview.params, own, control);
    }
    if (!preview_field) return preview_field.error();
    phases.mark(phases.preview_pixels);
    auto preview_image = escape::color_field8(*preview_field, preview.palette, preview.color);
    if (!preview_image) return preview_image.error();
    auto preview_png = encode_png(*preview_image, stream_png_level);
    if (!preview_png) return preview_png.error();
    phases.mark(phases.preview_png);
    outbox.send_preview(record(Record::preview, *preview_png), tile_coloring(request.color, *preview_field));
    if (computing.valid()) GLINT_TRY(computing.get());

    TileGatherer tiles(request.params.width, request.params.height);
    control.progress = std::move(progress);
    control.tile = [&](const escape::EscapeField& field, const escape::FieldRect& rect) {
      std::vector<FinishedTile> finished = tiles.add(field, rect);
      if (!finished.empty()) outbox.send_tiles(std::move(finished));
    };
    auto field = escape::render_escape_time(request.params, own, control);
    if (!field) return field.error();
    phases.mark(phases.picture_pixels);
    outbox.pixels_done();
    stats = field->stats;
    auto image = escape::color_field8(*field, request.palette, request.color);
    if (!image) return image.error();
    auto png = encode_png(*image, stream_png_level);
    phases.mark(phases.picture_png);
    return png;
  }

  // The stream's body. The connection's thread writes what the render hands
  // over as it comes (tiles coloured with the preview's range, from
  // stream_tile_delay after the preview on), and progress every 100 ms (a
  // write that fails finds a client gone), and watches the time limit;
  // tiles still waiting when the pixels are all done are dropped, the whole
  // picture follows at once.
  bool stream_records(const EscapeRequest& request, const std::string& session, StreamPhases phases,
                      const ClientConnection& connection, httplib::DataSink& sink) {
    const std::shared_ptr<Cancellation> cancellation = begin_render(session);
    const Clock::time_point deadline = deadline_from_now();
    std::mutex progress_lock;
    std::size_t done = 0, total = 1;
    bool writable = true;
    auto write_record = [&](const std::string& bytes) {
      if (writable && !sink.write(bytes.data(), bytes.size())) writable = false;
    };
    auto write = [&](Record type, const std::string& payload) { write_record(record(type, payload)); };

    const auto started = Clock::now();
    StreamOutbox outbox;
    escape::RenderStats stats;
    std::string preview_orbit;  // the orbit the preview was drawn against, for the stats record
    auto progress = [&](std::size_t d, std::size_t t) {
      const std::lock_guard guard(progress_lock);
      done = d;
      total = t;
    };
    auto rendering = std::async(std::launch::async, [&] {
      Result<std::string> png = render_stream(request, *cancellation, progress, outbox, stats, preview_orbit, phases);
      outbox.finish();
      return png;
    });
    std::optional<escape::ColorParams> tile_color;
    std::vector<FinishedTile> waiting_tiles;
    auto tiles_from = Clock::time_point::max();  // set once the preview has come
    auto next_progress = started + std::chrono::milliseconds(100);
    for (;;) {
      const auto until = waiting_tiles.empty() ? next_progress : std::min(next_progress, tiles_from);
      StreamOutbox::Batch batch = outbox.take(until);
      for (const std::string& bytes : batch.records) write_record(bytes);
      if (batch.tile_coloring) {
        phases.mark(phases.preview_sent);
        tile_color = std::move(batch.tile_coloring);
        tiles_from = Clock::now() + stream_tile_delay;
      }
      if (batch.finished) break;
      for (FinishedTile& tile : batch.tiles) waiting_tiles.push_back(std::move(tile));
      if (batch.pixels_done) {
        waiting_tiles.clear();
        tile_color.reset();
      }
      if (tile_color && Clock::now() >= tiles_from) {
        for (const FinishedTile& tile : waiting_tiles) {
          auto payload = tile_payload(tile, request.palette, *tile_color);
          if (payload) write(Record::tile, *payload);
        }
        waiting_tiles.clear();
      }
      if (Clock::now() >= next_progress) {
        next_progress = Clock::now() + std::chrono::milliseconds(100);
        std::size_t d = 0, t = 1;
        {
          const std::lock_guard guard(progress_lock);
          d = done;
          t = total;
        }
        write(Record::progress, std::to_string(d) + " " + std::to_string(t));
      }
      if (Clock::now() > deadline) cancellation->cancel(CancelReason::over_time);
      if (!writable || !connection.still_open()) cancellation->cancel(CancelReason::disconnected);
      if (cancellation->cancelled()) gate.wake_all();
    }
    const Result<std::string> picture_png = rendering.get();
    end_render(session, cancellation);
    if (cancellation->cancelled()) {
      write(Record::error, cancelled_message(request, cancellation->reason()));
    } else if (!picture_png) {
      write(Record::error, with_location(picture_png.error(), request.command).message());
    } else if (writable) {
      const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
      const nlohmann::json summary = {{"method", method_name(stats.method)},
                                      {"iterations", stats.iterations},
                                      {"seconds", seconds},
                                      {"referenceLength", stats.reference_length},
                                      {"previewOrbit", stats.method == escape::Method::direct_double ? "none" : preview_orbit},
                                      {"phases", phases.json()}};
      write(Record::stats, summary.dump());
      write(Record::picture, *picture_png);
    }
    if (writable) sink.done();
    return writable;
  }

  // A file under the root, named by a relative path: absolute paths, ".."
  // escapes and symbolic links leading out are refused.
  Result<std::string> confined_path(const std::string& relative) const {
    if (relative.empty()) return make_error("expected a path relative to the server's root", "path");
    if (relative.front() == '/')
      return make_error("'" + quoted_excerpt(relative) +
                            "' is an absolute path; refused (give one relative to the "
                            "server's root)",
                        "path");
    const std::string path = (std::filesystem::path(root) / relative).string();
    if (!is_inside_folder(path, root))
      return make_error("'" + quoted_excerpt(relative) + "' " + outside_confinement(root, root, "the server's root"),
                        "path");
    return path;
  }

  static nlohmann::json location_json(const escape::Location& location) {
    return {{"re", location.view.re},
            {"im", location.view.im},
            {"zoom", location.view.zoom},
            {"iterations", location.iterations}};
  }

  void read_location_file(const httplib::Request& http_request, httplib::Response& response) const {
    auto path = confined_path(http_request.get_param_value("path"));
    if (!path) return answer_error(response, 400, path.error());
    auto text = read_file(*path, options.max_upload_bytes);
    if (!text) return answer_error(response, 400, make_error(text.error().what, http_request.get_param_value("path")));
    auto location = escape::parse_location(without_utf8_bom(*text), http_request.get_param_value("path"));
    if (!location) return answer_error(response, 400, location.error());
    response.set_content(location_json(*location).dump(), "application/json");
  }

  // Files under the root with one of `extensions`, at most 1000, by path.
  void list_files(httplib::Response& response, const std::set<std::string>& extensions) const {
    namespace fs = std::filesystem;
    std::vector<std::string> names;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end;
         it != end && names.size() < 1000; it.increment(ec)) {
      if (ec) break;
      if (it.depth() > 4) {
        it.disable_recursion_pending();
        continue;
      }
      const std::string extension = file_extension(it->path().string());
      if (!it->is_regular_file(ec) || !extensions.contains(extension)) continue;
      const std::string path = it->path().string();
      if (is_inside_folder(path, root)) names.push_back(fs::path(path).lexically_relative(root).string());
    }
    std::sort(names.begin(), names.end());
    response.set_content(nlohmann::json(names).dump(), "application/json");
  }

  void routes() {
    http.Get("/api/mandelbrot.png", [this](const auto& q, auto& r) { picture(SetKind::mandelbrot, q, r); });
    http.Get("/api/julia.png", [this](const auto& q, auto& r) { picture(SetKind::julia, q, r); });
    http.Get("/api/mandelbrot.stream", [this](const auto& q, auto& r) { stream(SetKind::mandelbrot, q, r); });
    http.Get("/api/julia.stream", [this](const auto& q, auto& r) { stream(SetKind::julia, q, r); });
    http.Get("/api/location", [](const httplib::Request& q, httplib::Response& r) {
      for (const auto& [key, value] : q.params) {
        if (key != "re" && key != "im" && key != "zoom" && key != "iterations")
          return answer_error(r, 400, make_error("unknown parameter '" + quoted_excerpt(key) + "'", "location"));
      }
      // Read back through the location reader, so the file it offers is one glint reads.
      const std::string text = "Re: " + q.get_param_value("re") + "\nIm: " + q.get_param_value("im") +
                               "\nZoom: " + q.get_param_value("zoom") + "\nIterations: " +
                               (q.has_param("iterations") ? q.get_param_value("iterations") : "256") + "\n";
      auto parsed = escape::parse_location(text, "location");
      if (!parsed) return answer_error(r, 400, parsed.error());
      r.set_header("Content-Disposition", "attachment; filename=\"location.txt\"");
      r.set_content(escape::format_location(*parsed), "text/plain; charset=utf-8");
    });
    http.Post("/api/location", [](const httplib::Request& q, httplib::Response& r) {
      auto location = escape::parse_location(without_utf8_bom(q.body), "location");
      if (!location) return answer_error(r, 400, location.error());
      r.set_content(location_json(*location).dump(), "application/json");
    });
    http.Get("/api/files", [this](const httplib::Request&, httplib::Response& r) {
      list_files(r, {".kfr", ".txt", ".location"});
    });
    add_scene_routes(http, {root, options.limits.max_pixels, options.max_upload_bytes, options.threads,
                            options.limits.max_seconds, &gate, &live, &sessions, scenes.get(),
                            [this](const std::string& relative) { return confined_path(relative); }});
    http.Get("/api/file", [this](const httplib::Request& q, httplib::Response& r) { read_location_file(q, r); });
    add_workbench_routes(http, options, gate, live);
    // The app's own files, by name; anything else is 404.
    http.Get(R"(/([A-Za-z0-9_.-]*))", [](const httplib::Request& q, httplib::Response& r) {
      const std::string name = q.matches[1].str().empty() ? "index.html" : q.matches[1].str();
      for (const WebFile& file : web_files())
        if (file.name == name) return r.set_content(file.content.data(), file.content.size(), content_type(name));
      answer_error(r, 404, "no such page: " + quoted_excerpt(q.path));
    });

    http.set_error_handler([](const httplib::Request& q, httplib::Response& r) {
      if (!r.body.empty()) return;
      if (r.status == 404) return answer_error(r, 404, "no such page: " + quoted_excerpt(q.path));
      if (r.status == 413) return answer_error(r, 413, "the request is too large for this server");
      answer_error(r, r.status, "HTTP error " + std::to_string(r.status));
    });
    http.set_exception_handler([](const httplib::Request&, httplib::Response& r, std::exception_ptr failure) {
      std::string what = "internal error";
      try {
        std::rethrow_exception(failure);
      } catch (const std::bad_alloc&) {
        what = "out of memory";
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {}
      answer_error(r, 500, what);
    });
    const bool loopback = is_loopback_host(options.host);
    http.set_pre_routing_handler([this, loopback](const httplib::Request& q, httplib::Response& r) {
      accept_gzip_at_most(q);
      if (!loopback) return httplib::Server::HandlerResponse::Unhandled;
      // A page from another site must not reach a loopback server through a
      // name that resolves to 127.0.0.1 (DNS rebinding): the Host header must
      // name the loopback address the server was asked for.
      const std::string host = q.get_header_value("Host");
      const std::string port_suffix = ":" + std::to_string(port);
      for (const char* name : {"127.0.0.1", "localhost", "[::1]"})
        if (host == name + port_suffix || host == name) return httplib::Server::HandlerResponse::Unhandled;
      answer_error(r, 403, "the Host header must name this loopback server, not '" + quoted_excerpt(host) + "'");
      return httplib::Server::HandlerResponse::Handled;
    });
  }

  // Debian's cpp-httplib compresses every text and JSON response in the
  // first encoding the client accepts of brotli and gzip, and brotli at its
  // default quality (11) took 20 ms for explorer.js's 19 KB (gzip: 0.5 ms):
  // Chromium, which accepts br, waited 35-60 ms for each of the page's
  // scripts, and the page asked for its picture only after them. So a
  // request's Accept-Encoding is cut down to gzip, or to nothing. (httplib
  // hands handlers its own non-const request as const, so the header may be
  // changed; it has no setting for the encodings it offers.)
  static void accept_gzip_at_most(const httplib::Request& q) {
    auto& headers = const_cast<httplib::Request&>(q).headers;
    const bool gzip = q.get_header_value("Accept-Encoding").find("gzip") != std::string::npos;
    headers.erase("Accept-Encoding");
    if (gzip) headers.emplace("Accept-Encoding", "gzip");
  }
};

bool is_loopback_host(const std::string& host) {
  if (host == "localhost" || host == "::1" || host == "[::1]") return true;
  return host.starts_with("127.") && host.find_first_not_of("0123456789.") == std::string::npos;
}

Result<std::unique_ptr<Server>> Server::start(const ServerOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::canonical(options.root.empty() ? "." : options.root, ec);
  if (ec || !fs::is_directory(root, ec))
    return make_error("'" + quoted_excerpt(options.root) + "' is not a folder", "--root");
  if (options.port < 0 || options.port > 65535) return make_error("expected a port from 0 to 65535", "--port");
  // A client that goes away must be a failed write, not the end of the process.
  std::signal(SIGPIPE, SIG_IGN);

  auto state = std::make_unique<State>(options);
  state->root = root.string();
  state->scenes = std::make_unique<SceneCache>(state->root);
  State& s = *state;
  const unsigned connections = std::max(2u, options.connection_threads);
  s.http.new_task_queue = [connections] { return new httplib::ThreadPool(connections); };
  s.http.set_payload_max_length(options.max_upload_bytes);
  s.http.set_keep_alive_max_count(100);
  s.http.set_keep_alive_timeout(5);
  s.http.set_read_timeout(10);
  s.http.set_write_timeout(10);
  s.http.set_default_headers({{"X-Content-Type-Options", "nosniff"}});
  // A stream's records are small writes one after another: with Nagle's
  // algorithm one can wait for the client's (delayed, up to 40 ms)
  // acknowledgement of the one before.
  s.http.set_tcp_nodelay(true);
  // httplib's default adds SO_REUSEPORT, with which a second server on the
  // same port would share it silently instead of being refused.
  s.http.set_socket_options([](socket_t socket) {
    int yes = 1;
    setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  if (options.port == 0) {
    s.port = s.http.bind_to_any_port(options.host);
    if (s.port < 0) return make_error("cannot listen on " + quoted_excerpt(options.host), "--host");
  } else {
    if (!s.http.bind_to_port(options.host, options.port))
      return make_error("cannot listen on " + quoted_excerpt(options.host) + " port " + std::to_string(options.port) +
                        " (in use, or not an address of this machine)");
    s.port = options.port;
  }
  s.routes();
  s.listener = std::thread([&s] {
    s.http.listen_after_bind();
    s.listening = false;
  });
  // httplib forgets a stop() that comes before its loop runs, and would then
  // listen for ever: a server is returned only once it runs (or has ended).
  while (!s.http.is_running() && s.listening) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return std::unique_ptr<Server>(new Server(std::move(state)));
}

Server::Server(std::unique_ptr<State> state) : state_(std::move(state)) {}

Server::~Server() { stop(); }

int Server::port() const { return state_->port; }

std::string Server::url() const {
  const std::string& host = state_->options.host;
  const bool ipv6 = host.find(':') != std::string::npos && host.front() != '[';
  return "http://" + (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(state_->port) + "/";
}

void Server::stop() {
  State& s = *state_;
  const std::lock_guard stopping_guard(s.stop_lock);
  s.live.stop_all();
  s.gate.wake_all();
  s.http.stop();
  if (s.listener.joinable()) s.listener.join();
}

void Server::wait() {
  while (state_->listening) std::this_thread::sleep_for(std::chrono::milliseconds(200));
}

std::size_t Server::active_renders() const { return state_->live.size(); }

std::size_t Server::running_renders() const { return state_->gate.held(); }

std::size_t Server::waiting_renders() const { return state_->gate.waiting(); }

std::size_t Server::cancelled_renders() const { return state_->cancelled; }

}  // namespace glint::serve
