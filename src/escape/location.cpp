#include <glint/escape/location.h>

#include <cctype>
#include <charconv>

#include <glint/core/file.h>
#include <glint/core/text.h>
#include <glint/escape/decimal.h>

namespace glint::escape {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

Result<Location> parse_location(std::string_view text, const std::string& where) {
  Location location;
  bool have_re = false, have_im = false, have_zoom = false;
  std::size_t line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    line = trim(line);
    if (line.empty()) continue;
    const std::string at = where + ":" + std::to_string(line_number);
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return make_error("expected 'Key: value'", at);
    const std::string key = lower(trim(line.substr(0, colon)));
    const std::string_view value = trim(line.substr(colon + 1));
    if (key == "re" || key == "im" || key == "zoom") {
      if (Status checked = check_decimal(value, key); !checked) return with_location(checked.error(), at);
      (key == "re" ? location.view.re : key == "im" ? location.view.im : location.view.zoom) = std::string(value);
      (key == "re" ? have_re : key == "im" ? have_im : have_zoom) = true;
    } else if (key == "iterations") {
      unsigned long long n = 0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (ec != std::errc{} || ptr != value.data() + value.size() || n == 0 || n > max_iteration_limit)
        return make_error("Iterations must be a whole number from 1 to " + std::to_string(max_iteration_limit) +
                              ", not '" + std::string(value.substr(0, 40)) + "'",
                          at);
      location.iterations = static_cast<std::uint32_t>(n);
    }
  }
  if (!have_re || !have_im || !have_zoom)
    return make_error(std::string("missing ") + (!have_re ? "Re" : !have_im ? "Im" : "Zoom") + ": line", where);
  auto zoom = log10_of_decimal(location.view.zoom, "Zoom");
  if (!zoom) return with_location(zoom.error(), where);
  return location;
}

Result<Location> read_location(const std::string& path) {
  auto text = read_file(path, std::size_t{1} << 22);
  if (!text) return text.error();
  return parse_location(without_utf8_bom(*text), path);
}

std::string format_location(const Location& location) {
  return "Re: " + location.view.re + "\nIm: " + location.view.im + "\nZoom: " + location.view.zoom +
         "\nIterations: " + std::to_string(location.iterations) + "\n";
}

Status write_location(const std::string& path, const Location& location) {
  return write_text_file(path, format_location(location));
}

}  // namespace glint::escape
