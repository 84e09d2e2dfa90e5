#include <glint/curves/curve_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include <glint/core/file.h>
#include <glint/core/png.h>
#include <glint/core/text.h>

#include "curve_text.h"
#include "plot_frame.h"

namespace glint::curves {
namespace {

bool is_separator(char c) { return c == ' ' || c == ',' || c == '\t' || c == '\n' || c == '\r'; }

// Reads the numbers of an SVG points list or path data one by one.
class NumberScanner {
 public:
  explicit NumberScanner(std::string_view text) : text_(text) {}

  void skip_separators() {
    while (position_ < text_.size() && is_separator(text_[position_])) ++position_;
  }
  bool at_end() {
    skip_separators();
    return position_ >= text_.size();
  }
  // The next character if it starts no number (a path command), else 0.
  char peek_command() {
    skip_separators();
    if (position_ >= text_.size()) return 0;
    const char c = text_[position_];
    return std::isalpha(static_cast<unsigned char>(c)) && c != 'e' && c != 'E' ? c : 0;
  }
  void advance() { ++position_; }
  std::optional<double> number() {
    skip_separators();
    std::size_t start = position_;
    if (start < text_.size() && text_[start] == '+') ++start;
    double value = 0;
    const auto result = std::from_chars(text_.data() + start, text_.data() + text_.size(), value);
    if (result.ec != std::errc() || !std::isfinite(value)) return std::nullopt;
    position_ = static_cast<std::size_t>(result.ptr - text_.data());
    return value;
  }
  std::size_t position() const { return position_; }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
};

// The value of attribute `name` inside one tag's text, or nothing.
std::optional<std::string_view> attribute(std::string_view tag, std::string_view name) {
  std::size_t from = 0;
  while ((from = tag.find(name, from)) != std::string_view::npos) {
    const bool starts_word = from > 0 && std::isspace(static_cast<unsigned char>(tag[from - 1]));
    std::size_t after = from + name.size();
    while (after < tag.size() && std::isspace(static_cast<unsigned char>(tag[after]))) ++after;
    if (starts_word && after < tag.size() && tag[after] == '=') {
      ++after;
      while (after < tag.size() && std::isspace(static_cast<unsigned char>(tag[after]))) ++after;
      if (after < tag.size() && (tag[after] == '"' || tag[after] == '\'')) {
        const std::size_t end = tag.find(tag[after], after + 1);
        if (end == std::string_view::npos) return std::nullopt;
        return tag.substr(after + 1, end - after - 1);
      }
    }
    from += name.size();
  }
  return std::nullopt;
}

Result<Polyline> parse_points_attribute(std::string_view points, bool close, const std::string& where) {
  NumberScanner scanner(points);
  Polyline polyline;
  while (!scanner.at_end()) {
    const auto x = scanner.number();
    const auto y = x ? scanner.number() : std::nullopt;
    if (!x || !y)
      return make_error("points: expected pairs of numbers near character " + std::to_string(scanner.position() + 1),
                        where);
    polyline.points.emplace_back(*x, -*y);
  }
  if (close && polyline.points.size() > 2 && polyline.points.front() != polyline.points.back())
    polyline.points.push_back(polyline.points.front());
  return polyline;
}

Status parse_path_data(std::string_view data, Curve& curve, const std::string& where) {
  NumberScanner scanner(data);
  Polyline current;
  glm::dvec2 position{0, 0};
  glm::dvec2 subpath_start{0, 0};
  char command = 0;
  auto finish = [&] {
    if (current.points.size() >= 2) curve.polylines.push_back(std::move(current));
    current = Polyline{};
  };
  auto need = [&](std::optional<double> value) -> Result<double> {
    if (!value)
      return make_error("path: expected a number for '" + std::string(1, command) + "' near character " +
                            std::to_string(scanner.position() + 1),
                        where);
    return *value;
  };
  while (!scanner.at_end()) {
    if (const char c = scanner.peek_command(); c != 0) {
      scanner.advance();
      command = c;
      if (command == 'Z' || command == 'z') {
        if (!current.points.empty() && current.points.back() != subpath_start) current.points.push_back(subpath_start);
        position = subpath_start;
        finish();
        continue;
      }
      if (std::string_view("MmLlHhVv").find(command) == std::string_view::npos)
        return make_error("path: the curved or unknown command '" + std::string(1, command) +
                              "' is not supported (only M, L, H, V and Z)",
                          where);
    }
    if (command == 0 || command == 'Z' || command == 'z')
      return make_error("path: numbers before a command near character " + std::to_string(scanner.position() + 1),
                        where);
    const bool relative = std::islower(static_cast<unsigned char>(command)) != 0;
    const glm::dvec2 base = relative ? position : glm::dvec2(0, 0);
    glm::dvec2 next = position;
    const char kind = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
    if (kind == 'M' || kind == 'L') {
      auto x = need(scanner.number());
      if (!x) return x.error();
      auto y = need(scanner.number());
      if (!y) return y.error();
      next = base + glm::dvec2(*x, -*y);
    } else if (kind == 'H') {
      auto x = need(scanner.number());
      if (!x) return x.error();
      next.x = (relative ? position.x : 0) + *x;
    } else {
      auto y = need(scanner.number());
      if (!y) return y.error();
      next.y = (relative ? position.y : 0) - *y;
    }
    if (kind == 'M') {
      finish();
      subpath_start = next;
      current.points.push_back(next);
      command = relative ? 'l' : 'L';  // later pairs after a moveto are linetos
    } else {
      if (current.points.empty()) current.points.push_back(position);
      current.points.push_back(next);
    }
    position = next;
  }
  finish();
  return {};
}

// "line:column" of a byte offset, both from 1.
std::string text_position(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, offset);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t line_start = before.find_last_of('\n');
  const std::size_t column = line_start == std::string_view::npos ? offset + 1 : offset - line_start;
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

std::string curve_to_csv(const Curve& curve) {
  std::string text;
  text.reserve(point_count(curve) * 40);
  for (std::size_t i = 0; i < curve.polylines.size(); ++i) {
    if (i > 0) text += '\n';
    for (const glm::dvec2& p : curve.polylines[i].points) {
      detail::append_shortest(text, p.x);
      text += ',';
      detail::append_shortest(text, p.y);
      text += '\n';
    }
  }
  return text;
}

std::string curve_to_svg(const Curve& curve, const PlotStyle& style) {
  // The frame is only used for the picture's size; a curve that cannot be framed gets a nominal one.
  auto frame = detail::plot_frame(curve, style);
  const Bounds bounds = curve_bounds(curve);
  const double scale = frame ? frame->scale : 1;
  const int width = frame ? frame->width : style.size;
  const int height = frame ? frame->height : style.size;
  const double units_per_pixel = 1 / scale;
  const double left = bounds.min.x - (frame ? frame->offset.x : 0) * units_per_pixel;
  // SVG's y runs down, so user y is -y and the top row is the highest y in the frame.
  const double top = -bounds.min.y - (frame ? height - frame->offset.y : 0) * units_per_pixel;
  auto n = [](double v) { return detail::significant_text(v, 10); };
  auto hex = [](std::uint8_t v) {
    const char* digits = "0123456789abcdef";
    return std::string{digits[v >> 4], digits[v & 15]};
  };
  std::string text = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  text += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
          std::to_string(height) + "\" viewBox=\"" + n(left) + " " + n(top) + " " + n(width * units_per_pixel) + " " +
          n(height * units_per_pixel) + "\">\n";
  text += "<rect x=\"" + n(left) + "\" y=\"" + n(top) + "\" width=\"" + n(width * units_per_pixel) + "\" height=\"" +
          n(height * units_per_pixel) + "\" fill=\"#" + hex(style.background[0]) + hex(style.background[1]) +
          hex(style.background[2]) + "\"/>\n";
  text += "<g fill=\"none\" stroke=\"#" + hex(style.stroke[0]) + hex(style.stroke[1]) + hex(style.stroke[2]) +
          "\" stroke-width=\"" + n(style.stroke_width * units_per_pixel) +
          "\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
  text.reserve(text.size() + point_count(curve) * 26 + curve.polylines.size() * 24);
  for (const Polyline& polyline : curve.polylines) {
    text += "<polyline points=\"";
    for (std::size_t i = 0; i < polyline.points.size(); ++i) {
      if (i > 0) text += ' ';
      detail::append_significant(text, polyline.points[i].x, 10);
      text += ',';
      detail::append_significant(text, -polyline.points[i].y, 10);
    }
    text += "\"/>\n";
  }
  text += "</g>\n</svg>\n";
  return text;
}

Result<Curve> parse_curve_csv(std::string_view text, const std::string& where) {
  Curve curve;
  Polyline current;
  std::size_t line_number = 0;
  std::size_t position = 0;
  bool seen_data = false;
  while (position <= text.size()) {
    std::size_t end = text.find('\n', position);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(position, end - position);
    position = end + 1;
    ++line_number;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (line.empty()) {
      if (current.points.size() > 0) curve.polylines.push_back(std::move(current));
      current = Polyline{};
      if (end == text.size()) break;
      continue;
    }
    if (line.front() == '#') continue;
    const std::size_t split = line.find_first_of(",; \t");
    std::string_view second = split == std::string_view::npos ? std::string_view{} : line.substr(split + 1);
    while (!second.empty() && (second.front() == ' ' || second.front() == '\t')) second.remove_prefix(1);
    const auto x = split == std::string_view::npos ? std::nullopt : detail::parse_double(line.substr(0, split));
    const auto y = detail::parse_double(second);
    if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) {
      if (!seen_data && curve.polylines.empty() && current.points.empty()) continue;  // a header line
      return make_error("expected two finite numbers 'x,y'; got '" + std::string(line.substr(0, 60)) + "'",
                        where + ":" + std::to_string(line_number));
    }
    seen_data = true;
    current.points.emplace_back(*x, *y);
    if (end == text.size()) break;
  }
  if (!current.points.empty()) curve.polylines.push_back(std::move(current));
  if (curve.polylines.empty()) return make_error("no points found; expected lines of 'x,y'", where);
  return curve;
}

Result<Curve> parse_curve_svg(std::string_view text, const std::string& where) {
  Curve curve;
  std::size_t position = 0;
  while ((position = text.find('<', position)) != std::string_view::npos) {
    if (text.substr(position, 4) == "<!--") {
      const std::size_t end = text.find("-->", position);
      if (end == std::string_view::npos) break;
      position = end + 3;
      continue;
    }
    const std::size_t end = text.find('>', position);
    if (end == std::string_view::npos)
      return make_error("an unterminated tag", where + ":" + text_position(text, position));
    const std::string_view tag = text.substr(position + 1, end - position - 1);
    const std::size_t tag_start = position;
    position = end + 1;
    std::size_t name_end = 0;
    while (name_end < tag.size() && !std::isspace(static_cast<unsigned char>(tag[name_end])) && tag[name_end] != '/')
      ++name_end;
    const std::string_view name = tag.substr(0, name_end);
    if (name != "polyline" && name != "polygon" && name != "line" && name != "path") continue;
    const std::string location = where + ":" + text_position(text, tag_start);
    if (name == "polyline" || name == "polygon") {
      const auto points = attribute(tag, "points");
      if (!points) return make_error("<" + std::string(name) + "> has no points attribute", location);
      auto polyline = parse_points_attribute(*points, name == "polygon", location);
      if (!polyline) return polyline.error();
      if (!polyline->points.empty()) curve.polylines.push_back(std::move(*polyline));
    } else if (name == "line") {
      double values[4];
      const char* names[4] = {"x1", "y1", "x2", "y2"};
      for (int i = 0; i < 4; ++i) {
        const auto value = attribute(tag, names[i]);
        const auto parsed = value ? detail::parse_double(*value) : std::optional<double>(0.0);
        if (!parsed || !std::isfinite(*parsed))
          return make_error("<line> attribute " + std::string(names[i]) + " is not a number", location);
        values[i] = *parsed;
      }
      curve.polylines.push_back(Polyline{{{values[0], -values[1]}, {values[2], -values[3]}}});
    } else {
      const auto data = attribute(tag, "d");
      if (!data) return make_error("<path> has no d attribute", location);
      GLINT_TRY(parse_path_data(*data, curve, location));
    }
  }
  if (curve.polylines.empty()) return make_error("no <polyline>, <polygon>, <line> or <path> with points found", where);
  return curve;
}

Result<CurveFileFormat> curve_file_format(const std::string& path) {
  const std::string extension = file_extension(path);
  if (extension == ".csv") return CurveFileFormat::csv;
  if (extension == ".svg") return CurveFileFormat::svg;
  if (extension == ".png") return CurveFileFormat::png;
  return make_error("unknown file type '" + quoted_excerpt(extension, 40) + "'; expected .svg, .png or .csv", path);
}

Result<Curve> read_curve_file(const std::string& path) {
  auto format = curve_file_format(path);
  if (!format) return format.error();
  if (*format == CurveFileFormat::png)
    return make_error("a PNG holds pixels, not a curve; give the curve as .csv or .svg", path);
  auto text = read_file(path, max_curve_file_bytes);
  if (!text) return text.error();
  return *format == CurveFileFormat::csv ? parse_curve_csv(without_utf8_bom(*text), path)
                                         : parse_curve_svg(*text, path);
}

Status write_curve_file(const std::string& path, const Curve& curve, const PlotStyle& style) {
  auto format = curve_file_format(path);
  if (!format) return format.error();
  return write_curve_file(path, curve, style, *format);
}

Status write_curve_file(const std::string& path, const Curve& curve, const PlotStyle& style, CurveFileFormat format) {
  switch (format) {
    case CurveFileFormat::csv: return write_text_file(path, curve_to_csv(curve));
    case CurveFileFormat::svg: {
      auto frame = detail::plot_frame(curve, style);
      if (!frame) return with_location(frame.error(), path);
      return write_text_file(path, curve_to_svg(curve, style));
    }
    default: {
      auto image = plot_curve(curve, style);
      if (!image) return with_location(image.error(), path);
      return write_png(path, *image);
    }
  }
}

}  // namespace glint::curves
