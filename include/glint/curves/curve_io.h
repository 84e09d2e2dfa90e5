#pragma once
// Curves in files: SVG (vector), PNG (anti-aliased raster) and CSV (one
// "x,y" point per line in order, an empty line between polylines).

#include <string>
#include <string_view>

#include <glint/core/result.h>
#include <glint/curves/curve.h>
#include <glint/curves/plot.h>

namespace glint::curves {

// Exact: every coordinate written as the shortest text that reads back to the same double.
std::string curve_to_csv(const Curve& curve);
// One <polyline> per polyline, in the curve's own units with y negated (SVG's
// y points down), 10 significant digits; `style` gives the pixel size and stroke.
std::string curve_to_svg(const Curve& curve, const PlotStyle& style = {});

// Reads what curve_to_csv writes; also accepts a header line, '#' comments,
// and ';', tab or space between the two numbers.
Result<Curve> parse_curve_csv(std::string_view text, const std::string& where);
// Reads <polyline>, <polygon>, <line> and <path> elements (M, L, H, V, Z,
// absolute or relative), with y negated back. Curved path commands are an
// error; transform attributes are not applied (a similarity leaves the
// dimension unchanged).
Result<Curve> parse_curve_svg(std::string_view text, const std::string& where);

inline constexpr std::size_t max_curve_file_bytes = std::size_t{1} << 28;

enum class CurveFileFormat { csv, svg, png };
// By the file name's extension (case-insensitive).
Result<CurveFileFormat> curve_file_format(const std::string& path);

// Reads a .csv or .svg curve.
Result<Curve> read_curve_file(const std::string& path);
// Writes .svg, .png or .csv by the extension, atomically.
Status write_curve_file(const std::string& path, const Curve& curve, const PlotStyle& style = {});
// The same in the given format, whatever the name ("-": standard output).
Status write_curve_file(const std::string& path, const Curve& curve, const PlotStyle& style, CurveFileFormat format);

}  // namespace glint::curves
