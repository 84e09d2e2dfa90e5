#include <glint/escape/settings.h>

#include <glint/core/text.h>
#include <glint/escape/decimal.h>

namespace glint::escape {

View default_view(SetKind kind) { return kind == SetKind::julia ? View{"0", "0", "1"} : View{"-0.75", "0", "1"}; }

Result<EscapeParams> escape_params(const EscapeSettings& s) {
  EscapeParams params;
  params.kind = s.kind;
  if (s.kind == SetKind::julia) {
    const std::size_t comma = s.c.find(',');
    const std::string re = s.c.substr(0, comma), im = comma == std::string::npos ? "" : s.c.substr(comma + 1);
    if (comma == std::string::npos || !check_decimal(re, "c") || !check_decimal(im, "c"))
      return make_error("expected RE,IM as two decimals, not '" + s.c + "'", "c");
    params.julia_re = std::stod(re);
    params.julia_im = std::stod(im);
  }
  params.view = s.view;
  if (s.iterations < 1 || s.iterations > max_iteration_limit)
    return make_error("iterations must be from 1 to " + std::to_string(max_iteration_limit) + ", not " +
                      std::to_string(s.iterations));
  params.max_iterations = static_cast<std::uint32_t>(s.iterations);
  const Result<ImageSize> size = parse_image_size(s.size, max_image_side);
  if (!size) return with_location(size.error(), "size");
  params.width = size->width;
  params.height = size->height;
  if (s.formula != "plus" && s.formula != "minus")
    return make_error("expected plus or minus, not '" + s.formula + "'", "formula");
  params.formula = s.formula == "minus" ? Formula::minus : Formula::plus;
  params.power = s.power;
  params.smooth = s.smooth;
  params.distance = s.distance;
  params.threads = s.threads;
  if (s.wide_precision == "auto")
    params.wide_precision = WidePrecision::automatic;
  else if (s.wide_precision == "off")
    params.wide_precision = WidePrecision::off;
  else if (s.wide_precision == "sensitive")
    params.wide_precision = WidePrecision::sensitive_pixels;
  else
    return make_error("expected auto, off or sensitive, not '" + s.wide_precision + "'", "widePrecision");
  GLINT_TRY(validate(params));
  return params;
}

Status validate(const ColorParams& params) {
  if (!(params.cycle >= 0 && params.cycle <= 1e9)) return make_error("expected 0 to 1e9 iterations", "cycle");
  return {};
}

}  // namespace glint::escape
