#include <glint/fractal/location.h>

#include <cctype>
#include <charconv>
#include <cmath>

#include <glint/core/file.h>
#include <glint/core/text.h>

namespace glint::fractal {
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

// The parts of a checked decimal.
struct DecimalParts {
  bool negative = false;
  std::string_view integer, fraction;
  long long exponent = 0;
};

Result<DecimalParts> split_decimal(std::string_view text, std::string_view what) {
  const auto bad = [&](const std::string& why) {
    return make_error(std::string(what) + " '" + std::string(text.substr(0, 40)) + (text.size() > 40 ? "..." : "") +
                      "' is not a decimal number: " + why);
  };
  if (text.empty()) return bad("it is empty");
  if (text.size() > max_decimal_length)
    return bad("longer than " + std::to_string(max_decimal_length) + " characters");
  DecimalParts parts;
  std::size_t i = 0;
  if (text[i] == '+' || text[i] == '-') parts.negative = text[i++] == '-';
  const std::size_t integer_start = i;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
  parts.integer = text.substr(integer_start, i - integer_start);
  if (i < text.size() && text[i] == '.') {
    const std::size_t fraction_start = ++i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    parts.fraction = text.substr(fraction_start, i - fraction_start);
  }
  if (parts.integer.empty() && parts.fraction.empty()) return bad("expected digits");
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    std::size_t start = i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    const std::size_t digits = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == digits) return bad("expected digits after the exponent mark");
    if (i - digits > 9) return bad("the exponent is beyond +-10^9");
    if (text[start] == '+') ++start;
    std::from_chars(text.data() + start, text.data() + i, parts.exponent);
  }
  if (i != text.size()) return bad("unexpected '" + std::string(1, text[i]) + "'");
  return parts;
}

}  // namespace

Status check_decimal(std::string_view text, std::string_view what) {
  auto parts = split_decimal(text, what);
  if (!parts) return parts.error();
  return {};
}

Result<double> log10_of_decimal(std::string_view text, std::string_view what) {
  auto parts = split_decimal(text, what);
  if (!parts) return parts.error();
  // Leading significant digit position gives the magnitude; the next 17
  // digits give the mantissa.
  std::string digits = std::string(parts->integer) + std::string(parts->fraction);
  const std::size_t first = digits.find_first_not_of('0');
  if (parts->negative || first == std::string::npos)
    return make_error(std::string(what) + " must be greater than 0, not '" + std::string(text.substr(0, 40)) + "'");
  const long long point = static_cast<long long>(parts->integer.size());
  const long long magnitude = point - static_cast<long long>(first) - 1 + parts->exponent;
  const std::string mantissa_digits = digits.substr(first, 17);
  const double mantissa = std::stod("0." + mantissa_digits) * 10.0;
  return static_cast<double>(magnitude) + std::log10(mantissa);
}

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

}  // namespace glint::fractal
