#include <glint/escape/decimal.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

namespace glint::escape {
namespace {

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
  if (text.size() > max_decimal_length) return bad("longer than " + std::to_string(max_decimal_length) + " characters");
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

}  // namespace glint::escape
