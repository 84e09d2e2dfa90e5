#include "workbench_routes.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <system_error>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <glint/color/cie.h>
#include <glint/color/notation.h>
#include <glint/color/spectrum.h>
#include <glint/core/image.h>
#include <glint/core/png.h>
#include <glint/core/text.h>
#include <glint/curves/dimension.h>
#include <glint/curves/generator_curve.h>
#include <glint/curves/space_filling.h>
#include <glint/curves/surface_dimension.h>
#include <glint/render/framebuffer.h>
#include <glint/scene/generated_views.h>
#include <glint/serve/escape_query.h>
#include <glint/scene/render.h>
#include <glint/terrain/planet.h>
#include <glint/terrain/terrain.h>
#include <glint/terrain/terrain_mesh.h>

#include "render_control.h"
#include "request_work.h"

namespace glint::serve {
namespace {

using nlohmann::json;

void answer_error(httplib::Response& response, int status, const std::string& message) {
  response.status = status;
  response.set_content(quoted_excerpt(message, 1000) + "\n", "text/plain; charset=utf-8");
}

std::string shown(const std::string& text) { return "'" + quoted_excerpt(text, 40) + "'"; }

// The query's parameters, each known to the endpoint and given once, read
// with the command line's checks (apps/glint's option_checks) and messages,
// which name the flag only ("--depth: ...").
class Parameters {
 public:
  static Result<Parameters> read(const Query& query, const std::set<std::string>& known, const std::string& command) {
    for (auto it = query.begin(); it != query.end(); it = query.upper_bound(it->first)) {
      if (!known.contains(it->first)) return make_error("unknown parameter " + shown(it->first), command);
      if (query.count(it->first) > 1) return make_error("given more than once", "--" + it->first);
    }
    return Parameters(query);
  }

  std::optional<std::string> text(const std::string& name) const {
    const auto found = query_.find(name);
    if (found == query_.end()) return std::nullopt;
    return found->second;
  }

  // As on the command line, the minimum is the library's to check.
  template <class Whole>
  Status whole(const std::string& name, std::uint64_t min, std::uint64_t max, Whole& out) const {
    const std::optional<std::string> value = text(name);
    if (!value) return {};
    std::uint64_t parsed = 0;
    const char* end = value->data() + value->size();
    const auto [stop, error] = std::from_chars(value->data(), end, parsed);
    if (value->empty() || stop != end || error != std::errc{} || parsed > max)
      return make_error("expected a whole number from " + std::to_string(min) + " to " + std::to_string(max) +
                            ", got " + shown(*value),
                        "--" + name);
    out = static_cast<Whole>(parsed);
    return {};
  }

  Status finite(const std::string& name, double& out) const {
    const std::optional<std::string> value = text(name);
    if (!value) return {};
    double parsed = 0;
    const char* begin = value->data() + (!value->empty() && (*value)[0] == '+' ? 1 : 0);
    const auto [stop, error] = std::from_chars(begin, value->data() + value->size(), parsed);
    if (value->empty() || stop != value->data() + value->size() || error != std::errc{} || !std::isfinite(parsed))
      return make_error("expected a finite number, got " + shown(*value), "--" + name);
    out = parsed;
    return {};
  }

  // CLI11's Range check, in its words (a value that is no number is out of range too).
  Status in_range(const std::string& name, int min, int max, int& out) const {
    const std::optional<std::string> value = text(name);
    if (!value) return {};
    int parsed = 0;
    const char* end = value->data() + value->size();
    const auto [stop, error] = std::from_chars(value->data(), end, parsed);
    if (value->empty() || stop != end || error != std::errc{} || parsed < min || parsed > max)
      return make_error("Value " + *value + " not in range " + std::to_string(min) + " to " + std::to_string(max),
                        "--" + name);
    out = parsed;
    return {};
  }

 private:
  explicit Parameters(const Query& query) : query_(query) {}
  const Query& query_;
};

Status size_within(const Parameters& p, const std::string& fallback, std::size_t max_pixels, int& width, int& height) {
  const std::string text = p.text("size").value_or(fallback);
  auto size = parse_image_size(text, render::max_image_side);
  if (!size) return with_location(size.error(), "--size");
  if (std::size_t(size->width) * std::size_t(size->height) > max_pixels)
    return make_error("over this server's limit of " + std::to_string(max_pixels) + " pixels a picture", "--size");
  width = size->width;
  height = size->height;
  return {};
}

// Supersampled pixels are what a scene's framebuffer holds.
Status samples_within(int width, int height, int samples, std::size_t max_pixels) {
  const std::size_t subsamples = std::size_t(width) * std::size_t(height) * std::size_t(samples * samples);
  if (subsamples > 4 * max_pixels)
    return make_error("width x height x samples^2 is " + std::to_string(subsamples) + ", over this server's limit of " +
                          std::to_string(4 * max_pixels),
                      "--samples");
  return {};
}

// ---- Curves -------------------------------------------------------------

const char* curve_kinds = "koch, snowflake, dragon, levy, hilbert, peano";

int default_depth(const std::string& kind) {
  if (kind == "dragon" || kind == "levy") return 12;
  if (kind == "peano") return 3;
  return 4;
}

std::string segment_limit_message(std::uint64_t segments) {
  return "the curve has " + std::to_string(segments) + " segments, over this server's limit of " +
         std::to_string(max_served_curve_segments) + " for a drawn curve; choose a smaller depth";
}

// As `glint curve KIND` builds it, with the server's segment limit checked
// before any work (a generator of n pieces has n^depth of them per initiator segment).
Result<curves::BuiltCurve> build_curve(const Parameters& p, const std::string& kind, int depth) {
  if (kind == "hilbert" || kind == "peano") {
    const bool hilbert = kind == "hilbert";
    const int most = hilbert ? curves::max_hilbert_order : curves::max_peano_order;
    if (depth >= 1 && depth <= most) {
      const std::uint64_t cells = hilbert ? std::uint64_t{1} << (2 * depth) : std::uint64_t(std::pow(9, depth));
      if (cells - 1 > max_served_curve_segments) return make_error(segment_limit_message(cells - 1), "--depth");
    }
    return hilbert ? curves::hilbert_curve(depth) : curves::peano_curve(depth);
  }
  if (kind != "koch" && kind != "snowflake" && kind != "dragon" && kind != "levy")
    return make_error("unknown curve '" + quoted_excerpt(kind) + "'; expected one of " + curve_kinds);
  const std::string initiator_text = p.text("initiator").value_or(kind == "snowflake" ? "triangle" : "segment");
  const std::optional<std::string> generator_given = p.text("generator");
  if ((kind == "dragon" || kind == "levy") && generator_given)
    return make_error("--generator: '" + kind + "' has its own generator; use 'glint curve koch --generator ...'");
  const std::string generator_text = generator_given.value_or(kind == "koch" || kind == "snowflake" ? "koch" : kind);
  auto initiator = curves::parse_initiator(initiator_text);
  if (!initiator) return with_location(initiator.error(), "--initiator");
  auto generator = curves::parse_generator(generator_text);
  if (!generator) return with_location(generator.error(), "--generator");
  const std::string bump = p.text("bump").value_or("out");
  if (bump != "out" && bump != "in") return make_error("--bump: expected 'out' or 'in'");
  auto plan = curves::plan_generator_curve(*initiator, *generator, depth);
  if (!plan) return plan.error();
  if (plan->segments > max_served_curve_segments) return make_error(segment_limit_message(plan->segments), "--depth");
  return curves::generator_curve(*initiator, *generator, depth,
                                 bump == "in" ? curves::BumpSide::inward : curves::BumpSide::outward);
}

json fit_json(const curves::DimensionFit& fit) {
  return {{"dimension", fit.dimension},
          {"method", fit.method},
          {"rSquared", fit.r_squared},
          {"scales", fit.scales},
          {"values", fit.values}};
}

Result<json> curve_answer(const Query& query) {
  auto p = Parameters::read(query, {"kind", "depth", "initiator", "generator", "bump"}, "curve");
  if (!p) return p.error();
  const std::string kind = p->text("kind").value_or("koch");
  int depth = default_depth(kind);
  GLINT_TRY(p->whole("depth", 0, 1u << 30, depth));
  auto built = build_curve(*p, kind, depth);
  if (!built) return with_location(built.error(), "curve");
  double largest = 0;
  for (const auto& polyline : built->curve.polylines)
    for (const glm::dvec2& point : polyline.points) largest = std::max({largest, std::abs(point.x), std::abs(point.y)});
  const char* input = p->text("initiator") ? "--initiator" : "--generator";
  if (!std::isfinite(largest) || !std::isfinite(built->exact_length))
    return make_error(std::string(input) + ": the curve's " + (std::isfinite(largest) ? "length" : "coordinates") +
                          " passes the largest double; give smaller coordinates",
                      "curve");

  json answer = {{"description", built->description}, {"segments", built->segments}, {"length", built->exact_length}};
  answer["dimension"] = built->dimension
                            ? json{{"value", built->dimension->value}, {"formula", built->dimension->formula}}
                            : json(nullptr);
  auto boxes = curves::box_counting_dimension(built->curve);
  answer["boxCounting"] = boxes ? fit_json(*boxes) : json{{"error", boxes.error().message()}};
  json polylines = json::array();
  for (const auto& polyline : built->curve.polylines) {
    std::vector<double> flat;
    flat.reserve(2 * polyline.points.size());
    for (const glm::dvec2& point : polyline.points) {
      flat.push_back(point.x);
      flat.push_back(point.y);
    }
    polylines.push_back(std::move(flat));
  }
  answer["polylines"] = std::move(polylines);
  return answer;
}

// ---- Terrain ------------------------------------------------------------

struct TerrainRequest {
  terrain::TerrainOptions options;
  std::string method = "fbm";
  terrain::TerrainLook look;
  int width = 960, height = 540;  // the view's, as `glint terrain --image-size`
  int samples = 2;
};

Result<TerrainRequest> terrain_request(const Query& query, const ServerOptions& server) {
  auto p = Parameters::read(
      query,
      {"method", "dimension", "size", "seed", "sea-level", "snow-line", "height-scale", "image-size", "samples",
       session_parameter},
      "terrain");
  if (!p) return p.error();
  TerrainRequest request;
  terrain::TerrainOptions& options = request.options;
  GLINT_TRY(p->finite("dimension", options.dimension));
  GLINT_TRY(p->whole("size", 2, 1u << 30, options.size));
  GLINT_TRY(p->whole("seed", 0, UINT64_MAX, options.seed));
  GLINT_TRY(p->finite("sea-level", request.look.sea_level));
  GLINT_TRY(p->finite("snow-line", request.look.snow_line));
  GLINT_TRY(p->finite("height-scale", request.look.height_scale));
  GLINT_TRY(p->in_range("samples", 1, 8, request.samples));
  const std::string image_size = p->text("image-size").value_or("960x540");
  if (image_size.empty()) return make_error("must not be empty", "--image-size");

  request.method = p->text("method").value_or("fbm");
  auto method = terrain::parse_terrain_method(request.method);
  if (!method) return with_location(method.error(), "--method");
  options.method = *method;
  if (Status valid = terrain::validate_terrain_options(options); !valid) return with_flag_place(valid.error());
  if (options.size > max_served_terrain_size)
    return make_error("a terrain of " + std::to_string(options.size) + "^2 samples is over this server's limit of " +
                          std::to_string(max_served_terrain_size) + "^2",
                      "--size");
  if (Status valid = terrain::validate_terrain_look(request.look); !valid) return with_flag_place(valid.error());
  auto size = parse_image_size(image_size, render::max_image_side);
  if (!size) return with_location(size.error(), "--image-size");
  request.width = size->width;
  request.height = size->height;
  if (std::size_t(request.width) * std::size_t(request.height) > server.limits.max_pixels)
    return make_error("over this server's limit of " + std::to_string(server.limits.max_pixels) + " pixels a picture",
                      "--image-size");
  GLINT_TRY(samples_within(request.width, request.height, request.samples, server.limits.max_pixels));
  return request;
}

// The last few terrains generated, so that a page's view, heightmap and
// measurement of one terrain generate it once.
class TerrainCache {
 public:
  // A cancelled generation is not kept.
  Result<std::shared_ptr<const terrain::Heightfield>> field(const terrain::TerrainOptions& options, unsigned threads,
                                                            const Cancellation& cancellation) {
    char key[160];
    std::snprintf(key, sizeof key, "%d %.17g %d %llu", static_cast<int>(options.method), options.dimension,
                  options.size, static_cast<unsigned long long>(options.seed));
    {
      const std::lock_guard guard(lock_);
      for (const auto& [k, f] : entries_)
        if (k == key) return f;
    }
    auto generated = terrain::generate_terrain(options, int(threads), cancellation.flag());
    if (!generated) return generated.error();
    auto shared = std::make_shared<const terrain::Heightfield>(std::move(*generated));
    const std::lock_guard guard(lock_);
    entries_.emplace_front(key, shared);
    if (entries_.size() > 4) entries_.pop_back();
    return shared;
  }

 private:
  std::mutex lock_;
  std::deque<std::pair<std::string, std::shared_ptr<const terrain::Heightfield>>> entries_;
};

Result<Image8> terrain_view(const TerrainRequest& request, const terrain::Heightfield& field, unsigned threads,
                            const Cancellation& cancellation) {
  auto model = terrain::terrain_model(field, request.look, *cancellation.flag());
  if (!model) return model.error();
  return scene::render_terrain_view(std::move(model->mesh), request.look, request.width, request.height, request.samples,
                                    threads, cancellation.flag());
}

// What `glint terrain` prints and `glint dimension` measures on its heightmap.
// Once `cancellation` is cancelled the measurements stop within a row and
// the answer is incomplete: the caller answers 409 instead.
json terrain_summary(const TerrainRequest& request, const terrain::Heightfield& field,
                     const Cancellation& cancellation) {
  const terrain::TerrainLook& look = request.look;
  const float sea = look.sea_level > 0 ? terrain::height_quantile(field, look.sea_level)
                                       : *std::min_element(field.heights.begin(), field.heights.end());
  const float snow = std::max(terrain::height_quantile(field, look.snow_line), sea);
  json answer = {{"method", request.method},     {"dimension", request.options.dimension},
                 {"size", request.options.size}, {"seed", request.options.seed},
                 {"seaHeight", double(sea)},     {"snowHeight", double(snow)}};
  const Image16 map = terrain::heightmap_image(field);
  const std::vector<float> heights(map.samples.begin(), map.samples.end());
  auto measured = curves::surface_dimension(heights, map.width, map.height, {.cancel = cancellation.flag()});
  answer["measured"] = measured ? fit_json(*measured) : json{{"error", measured.error().message()}};
  auto spectrum =
      curves::surface_spectrum_dimension(heights, map.width, map.height, {.cancel = cancellation.flag()});
  answer["spectrum"] = spectrum ? fit_json(*spectrum) : json{{"error", spectrum.error().message()}};
  return answer;
}

// ---- Planets ------------------------------------------------------------

struct PlanetRequest {
  terrain::PlanetOptions planet;
  int width = 800, height = 800;
  int samples = 2;
};

Result<PlanetRequest> planet_request(const Query& query, const ServerOptions& server) {
  auto p = Parameters::read(
      query,
      {"seed", "ocean", "dimension", "clouds", "atmosphere", "relief", "snow-line", "subdivisions", "size", "samples",
       session_parameter},
      "planet");
  if (!p) return p.error();
  PlanetRequest request;
  terrain::PlanetOptions& o = request.planet;
  GLINT_TRY(p->whole("seed", 0, 4294967295u, o.seed));
  GLINT_TRY(p->finite("ocean", o.ocean));
  GLINT_TRY(p->finite("dimension", o.dimension));
  GLINT_TRY(p->finite("clouds", o.clouds));
  if (auto atmosphere = p->text("atmosphere")) {
    if (*atmosphere != "1" && *atmosphere != "0")
      return make_error("expected 1 or 0, got " + shown(*atmosphere), "--atmosphere");
    o.atmosphere = *atmosphere == "1";
  }
  GLINT_TRY(p->finite("relief", o.relief));
  GLINT_TRY(p->finite("snow-line", o.snow_line));
  GLINT_TRY(p->whole("subdivisions", 0, 1u << 30, o.subdivisions));
  if (auto size = p->text("size"); size && size->empty()) return make_error("must not be empty", "--size");
  GLINT_TRY(p->in_range("samples", 1, render::max_samples_per_side, request.samples));
  if (Status valid = terrain::validate_planet_options(o); !valid) return with_flag_place(valid.error());
  if (o.subdivisions > max_served_planet_subdivisions)
    return make_error(
        "an icosphere level above " + std::to_string(max_served_planet_subdivisions) + " is over this server's limit",
        "--subdivisions");
  GLINT_TRY(size_within(*p, "800x800", server.limits.max_pixels, request.width, request.height));
  GLINT_TRY(samples_within(request.width, request.height, request.samples, server.limits.max_pixels));
  return request;
}

// ---- Colour -------------------------------------------------------------

glm::dvec2 chromaticity(const color::Xyz& xyz) {
  const double sum = xyz.x + xyz.y + xyz.z;
  return {xyz.x / sum, xyz.y / sum};
}

double cross(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// The dominant wavelength: where the ray from the D65 white through the
// colour's chromaticity meets the spectral locus (cie1931_cmf at 1 nm steps,
// joined by straight lines). None for greys, and for purples, whose ray meets
// the line of purples instead.
std::optional<double> dominant_wavelength(const color::Rgb& rgb) {
  const color::Xyz xyz = color::rgb_to_xyz(rgb);
  if (xyz.x + xyz.y + xyz.z <= 1e-9) return std::nullopt;
  const glm::dvec2 white = chromaticity(color::d65_white());
  const glm::dvec2 direction = chromaticity(xyz) - white;
  if (std::hypot(direction.x, direction.y) < 1e-4) return std::nullopt;
  glm::dvec2 previous = chromaticity(color::cie1931_cmf(color::visible_min_nm)) - white;
  for (double nm = color::visible_min_nm + 1; nm <= color::visible_max_nm; nm += 1) {
    const glm::dvec2 next = chromaticity(color::cie1931_cmf(nm)) - white;
    const double a = cross(direction, previous), b = cross(direction, next);
    if (a != b && (a <= 0) != (b <= 0)) {
      const double t = a / (a - b);
      const glm::dvec2 hit = previous + t * (next - previous);
      if (hit.x * direction.x + hit.y * direction.y > 0) return nm - 1 + t;
    }
    previous = next;
  }
  return std::nullopt;
}

// `glint color VALUE --all`: every space's line, the notes, and the dominant wavelength.
Result<json> colour_answer(const Query& query) {
  auto p = Parameters::read(query, {"value"}, "color");
  if (!p) return p.error();
  const std::optional<std::string> text = p->text("value");
  if (!text) return make_error("value is required: SPACE:COMPONENTS, for example rgb:0.3,0.2,0.4", "color");
  auto value = color::parse_color_value(*text);
  if (!value) return with_location(value.error(), "color");
  std::vector<std::string> notes = value->notes;
  json spaces = json::object();
  for (color::Space space : color::all_spaces()) {
    if (space == color::Space::wavelength) continue;
    auto formatted = color::format_color_value(value->rgb, space);
    if (!formatted) return with_location(formatted.error(), "color");
    json entry = {{"text", formatted->text}};
    if (space != color::Space::hex) {
      auto numbers = color::color_to_components(value->rgb, space);
      if (!numbers) return with_location(numbers.error(), "color");
      entry["components"] = std::vector<double>(numbers->view().begin(), numbers->view().end());
    }
    spaces[std::string(color::space_name(space))] = std::move(entry);
    notes.insert(notes.end(), formatted->notes.begin(), formatted->notes.end());
  }
  std::vector<std::string> unique;
  for (const std::string& note : notes)
    if (std::find(unique.begin(), unique.end(), note) == unique.end()) unique.push_back(note);
  json answer = {{"value", *text}, {"spaces", std::move(spaces)}, {"notes", unique}};
  const std::optional<double> nm = dominant_wavelength(color::fit_srgb_gamut(value->rgb));
  if (nm) {
    const double tenths = std::round(*nm * 10) / 10;
    const std::optional<color::Band> band = color::band_of(tenths);
    answer["wavelength"] = {{"nm", tenths},
                            {"text", "wavelength:" + color::format_number(tenths)},
                            {"band", band ? json(std::string(color::band_name(*band))) : json(nullptr)}};
  } else {
    answer["wavelength"] = nullptr;
  }
  return answer;
}

// ---- Routes -------------------------------------------------------------

// 409 Conflict or 503 over the time limit (request_work.h), with the command's one line.
void answer_cancelled(httplib::Response& response, const std::string& command, const SessionWork& work) {
  const CancelledAnswer answer = cancelled_answer(command, work);
  answer_error(response, answer.status, answer.message);
}

void answer_json(httplib::Response& response, const Result<json>& answer) {
  if (!answer) return answer_error(response, 400, answer.error().message());
  response.set_header("Cache-Control", "no-store");
  response.set_content(answer->dump(), "application/json");
}

void answer_png(httplib::Response& response, const Result<Image8>& image, const std::string& command,
                const SessionWork& work) {
  if (work.cancelled()) return answer_cancelled(response, command, work);
  if (!image) return answer_error(response, 503, with_location(image.error(), command).message());
  auto png = encode_png(*image);
  if (!png) return answer_error(response, 500, png.error().message());
  response.set_header("Cache-Control", "no-store");
  response.set_content(*png, "image/png");
}

}  // namespace

void add_workbench_routes(httplib::Server& http, const ServerOptions& options, RenderGate& gate, LiveRenders& live) {
  auto terrains = std::make_shared<TerrainCache>();
  auto sessions = std::make_shared<Sessions>();
  const unsigned threads = options.threads;
  // Waits for one of the gate's slots, or until the work is superseded.
  auto slot = [&gate](const SessionWork& work) { return gate.acquire(work.cancellation()); };

  http.Get("/api/curve",
           [](const httplib::Request& q, httplib::Response& r) { answer_json(r, curve_answer(q.params)); });
  http.Get("/api/colour",
           [](const httplib::Request& q, httplib::Response& r) { answer_json(r, colour_answer(q.params)); });

  // A terrain endpoint: the request checked, a slot held, the heightfield
  // generated (or found in the cache), then `answer` writes the response.
  // The three endpoints are one kind: the page asks them one after the
  // other for one terrain, and its next terrain cancels whichever is running.
  auto terrain_route = [options, terrains, threads, slot, sessions, &live](auto answer) {
    return [options, terrains, threads, slot, sessions, &live, answer](const httplib::Request& q,
                                                                      httplib::Response& r) {
      auto request = terrain_request(q.params, options);
      if (!request) return answer_error(r, 400, request.error().message());
      const SessionWork work(*sessions, live, q, "terrain", options.limits.max_seconds);
      auto held = slot(work);
      if (work.cancelled()) return answer_cancelled(r, "terrain", work);
      if (!held) return answer_error(r, 503, held.error().message());
      auto field = terrains->field(request->options, threads, work.cancellation());
      if (work.cancelled()) return answer_cancelled(r, "terrain", work);
      if (!field) return answer_error(r, 503, with_location(field.error(), "terrain").message());
      answer(r, *request, **field, work);
    };
  };
  http.Get("/api/terrain", terrain_route([](httplib::Response& r, const TerrainRequest& request,
                                            const terrain::Heightfield& field, const SessionWork& work) {
             json summary = terrain_summary(request, field, work.cancellation());
             if (work.cancelled()) return answer_cancelled(r, "terrain", work);
             answer_json(r, summary);
           }));
  http.Get("/api/terrain-heightmap.png", terrain_route([](httplib::Response& r, const TerrainRequest&,
                                                          const terrain::Heightfield& field, const SessionWork&) {
             auto png = encode_png(terrain::heightmap_image(field));
             if (!png) return answer_error(r, 500, png.error().message());
             r.set_header("Cache-Control", "no-store");
             r.set_content(*png, "image/png");
           }));
  http.Get("/api/terrain.png", terrain_route([threads](httplib::Response& r, const TerrainRequest& request,
                                                       const terrain::Heightfield& field, const SessionWork& work) {
             answer_png(r, terrain_view(request, field, threads, work.cancellation()), "terrain", work);
           }));
  http.Get("/api/planet.png", [options, threads, slot, sessions, &live](const httplib::Request& q,
                                                                         httplib::Response& r) {
    auto request = planet_request(q.params, options);
    if (!request) return answer_error(r, 400, request.error().message());
    const SessionWork work(*sessions, live, q, "planet", options.limits.max_seconds);
    auto held = slot(work);
    if (work.cancelled()) return answer_cancelled(r, "planet", work);
    if (!held) return answer_error(r, 503, held.error().message());
    scene::RenderOptions render_options;
    render_options.threads = threads;
    render_options.cancel = work.cancellation().flag();
    answer_png(
        r,
        scene::render_scene(scene::planet_scene(request->planet, request->width, request->height, request->samples),
                            render_options),
        "planet", work);
  });
}

}  // namespace glint::serve
