#include <glint/serve/escape_query.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <system_error>

#include <glint/core/text.h>
#include <glint/escape/settings.h>

namespace glint::serve {
namespace {

using escape::SetKind;

// The command line's own checks on an option's text (apps/glint's
// option_checks: whole_number, finite_number, non_empty) with its messages,
// which name the flag only ("--iterations: ..."), as CLI11 reports them.
std::string shown(const std::string& text) { return "'" + quoted_excerpt(text, 40) + "'"; }

Status whole_number(const std::string& flag, const std::string& text, std::uint64_t min, std::uint64_t max) {
  const Error expected = make_error(
      "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max) + ", got " + shown(text),
      flag);
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  // As on the command line, the minimum is the library's to check.
  if (text.empty() || stop != end || error != std::errc{} || value > max) return expected;
  return {};
}

Result<double> finite_number(const std::string& flag, const std::string& text) {
  double value = 0;
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const auto [stop, error] = std::from_chars(begin, text.data() + text.size(), value);
  if (text.empty() || stop != text.data() + text.size() || error != std::errc{} || !std::isfinite(value))
    return make_error("expected a finite number, got " + shown(text), flag);
  return value;
}

// Each parameter once; a flag is 1 or 0.
class Parameters {
 public:
  explicit Parameters(const Query& query) : query_(query) {}

  std::optional<std::string> text(const std::string& name) {
    const auto found = query_.find(name);
    if (found == query_.end()) return std::nullopt;
    return found->second;
  }
  Result<std::optional<bool>> flag(const std::string& name) {
    const std::optional<std::string> value = text(name);
    if (!value) return std::optional<bool>{};
    if (*value == "1") return std::optional<bool>{true};
    if (*value == "0") return std::optional<bool>{false};
    return make_error("expected 1 or 0, got " + shown(*value), "--" + name);
  }

 private:
  const Query& query_;
};

}  // namespace

Result<EscapeRequest> escape_request(SetKind kind, const Query& query, const RequestLimits& limits) {
  EscapeRequest request;
  request.command = kind == SetKind::julia ? "julia" : "mandelbrot";
  const std::string& cmd = request.command;
  const std::set<std::string> known = {"re",    "im",       "zoom",  "c",        "iterations",     "size",
                                       "formula", "power",  "palette", "bands", "smooth", "equalize", "distance",
                                       "cycle", "wide-precision", session_parameter};
  for (auto it = query.begin(); it != query.end(); it = query.upper_bound(it->first)) {
    if (!known.contains(it->first) || (kind == SetKind::mandelbrot && it->first == "c"))
      return make_error("unknown parameter " + shown(it->first), cmd);
    if (query.count(it->first) > 1) return make_error("given more than once", "--" + it->first);
  }
  Parameters p(query);

  // The command line's parse-time checks, in its order of options.
  escape::EscapeSettings settings;
  settings.kind = kind;
  settings.view = escape::default_view(kind);
  settings.iterations = 256;
  if (kind == SetKind::julia) {
    const std::optional<std::string> c = p.text("c");
    if (!c) return make_error("--c is required");
    settings.c = *c;
  }
  // As on the command line, an empty centre or zoom is one not given.
  if (auto re = p.text("re"); re && !re->empty()) settings.view.re = *re;
  if (auto im = p.text("im"); im && !im->empty()) settings.view.im = *im;
  if (auto zoom = p.text("zoom"); zoom && !zoom->empty()) settings.view.zoom = *zoom;
  if (auto iterations = p.text("iterations")) {
    GLINT_TRY(whole_number("--iterations", *iterations, 1, escape::max_iteration_limit));
    settings.iterations = std::stoll(*iterations);
  }
  if (auto size = p.text("size")) {
    if (size->empty()) return make_error("must not be empty", "--size");
    settings.size = *size;
  }
  if (auto formula = p.text("formula")) settings.formula = *formula;
  if (auto power = p.text("power")) {
    GLINT_TRY(whole_number("--power", *power, 0, 1u << 30));
    settings.power = std::stoi(*power);
  }
  const std::string palette_name = p.text("palette").value_or("fire");
  auto bands = p.flag("bands");
  if (!bands) return bands.error();
  auto smooth = p.flag("smooth");
  if (!smooth) return smooth.error();
  std::optional<double> cycle;
  if (auto text = p.text("cycle")) {
    auto value = finite_number("--cycle", *text);
    if (!value) return value.error();
    cycle = *value;
  }
  auto equalize = p.flag("equalize");
  if (!equalize) return equalize.error();
  auto distance = p.flag("distance");
  if (!distance) return distance.error();
  if (auto wide = p.text("wide-precision")) settings.wide_precision = *wide;

  // The colouring as `glint mandelbrot` chooses it from the same flags.
  auto mode =
      escape::choose_coloring(bands->value_or(false), smooth->value_or(false), equalize->value_or(false), cycle.value_or(0));
  if (!mode) return with_location(with_flag_place(mode.error()), cmd);
  request.color.mode = *mode;
  request.color.distance_shading = distance->value_or(request.color.distance_shading);
  if (cycle) request.color.cycle = *cycle;
  settings.smooth = *mode != escape::Coloring::bands;
  settings.distance = request.color.distance_shading;

  auto checked = escape::escape_params(settings);
  if (!checked) return with_location(with_flag_place(checked.error()), cmd);
  request.params = std::move(*checked);
  auto palette = color::named_palette(palette_name, 256);
  if (!palette) return with_location(palette.error(), cmd + ": --palette");
  request.palette = std::move(*palette);
  if (Status valid = escape::validate(request.color); !valid) return with_location(with_flag_place(valid.error()), cmd);

  const std::size_t pixels =
      static_cast<std::size_t>(request.params.width) * static_cast<std::size_t>(request.params.height);
  if (pixels > limits.max_pixels)
    return make_error(settings.size + " is " + std::to_string(pixels) + " pixels, over this server's limit of " +
                          std::to_string(limits.max_pixels) + " a picture",
                      cmd + ": --size");
  if (request.params.max_iterations > limits.max_iterations)
    return make_error(std::to_string(request.params.max_iterations) + " is over this server's limit of " +
                          std::to_string(limits.max_iterations),
                      cmd + ": --iterations");
  return request;
}

escape::EscapeParams stream_preview_params(const escape::EscapeParams& picture) {
  const double pixels = static_cast<double>(picture.width) * static_cast<double>(picture.height);
  const int scale = std::max(8, static_cast<int>(std::ceil(std::sqrt(pixels / stream_preview_max_pixels))));
  escape::EscapeParams preview = picture;
  preview.width = std::max(1, picture.width / scale);
  preview.height = std::max(1, picture.height / scale);
  // The full picture's orbit has the copies its view reads; a preview of
  // a few thousand pixels gains nothing from the 106-bit pass.
  preview.wide_precision = escape::WidePrecision::off;
  // Nor from the restart series, whose serial set-up is most of a deep
  // preview's time (escape_time.h), nor from the vectorised kernel: past
  // 1e290 it reads a copy of the BLA table in doubles made for its pixel
  // spacing (tens of MB at 4e533, made for each preview), and a few
  // thousand pixels take the scalar BLA loop in about 0.6 of its time
  // (4e533 and 1e50 against a kept table, measured).
  preview.restart_series = false;
  preview.vector_perturbation = false;
  return preview;
}

}  // namespace glint::serve
