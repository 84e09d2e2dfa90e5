#pragma once
// What the commands read off their output files' names, and how they reserve them.

#include <cstdio>
#include <string>
#include <vector>

#include <glint/core/file.h>
#include <glint/curves/curve_io.h>

namespace glint::cli {

// The name's extension in lower case, with its dot (".obj"), or "" when none.
std::string extension_of(const std::string& path);

// The MTL file written beside an OBJ, named after the OBJ's stem.
std::string mtl_beside(const std::string& obj_path);

// Adds every non-empty path to `outputs` before the work starts, stopping at
// the first that cannot be written.
Status reserve_outputs(OutputSet& outputs, const std::vector<std::string>& paths);

// Where a command prints its text summary: standard output, or standard
// error when one of `outputs` is standard output ("-", or another name of
// the same file, such as /dev/stdout), so that the two never mix.
std::FILE* summary_stream(const std::vector<std::string>& outputs);

// The format of a curve or profile output: `format` ("svg", "png", "csv")
// when given, else the name's extension; standard output ("-") has none, so
// there `format` is needed. Errors name -o.
Result<curves::CurveFileFormat> curve_output_format(const std::string& output, const std::string& format);

// The largest absolute coordinate of `curve` (infinity when one is not finite).
double largest_coordinate(const curves::Curve& curve);
// Pictures (SVG, PNG) of curves reach at most this far from the origin.
inline constexpr double max_drawn_coordinate = 1e300;

// The choices of --format for curve outputs, and its help text.
inline const std::vector<std::string> curve_format_names = {"svg", "png", "csv"};
inline constexpr const char* curve_format_help =
    "The output's format: svg, png or csv (default: -o's extension; needed for -o -, standard output)";

}  // namespace glint::cli
