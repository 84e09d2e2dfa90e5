#include "file_names.h"

#include <algorithm>
#include <cmath>

#include <sys/stat.h>
#include <unistd.h>

#include <glint/core/text.h>

namespace glint::cli {

std::string extension_of(const std::string& path) { return file_extension(path); }

std::string mtl_beside(const std::string& obj_path) {
  const std::filesystem::path obj(obj_path);
  return (obj.parent_path() / (obj.stem().string() + ".mtl")).string();
}

Status reserve_outputs(OutputSet& outputs, const std::vector<std::string>& paths) {
  for (const std::string& path : paths)
    if (!path.empty()) GLINT_TRY(outputs.add(path));
  return {};
}

std::FILE* summary_stream(const std::vector<std::string>& outputs) {
  struct stat standard_output {};
  const bool known = ::fstat(STDOUT_FILENO, &standard_output) == 0;
  for (const std::string& path : outputs) {
    if (path == "-") return stderr;
    struct stat output {};
    if (known && !path.empty() && ::stat(path.c_str(), &output) == 0 && output.st_dev == standard_output.st_dev &&
        output.st_ino == standard_output.st_ino)
      return stderr;
  }
  return stdout;
}

Result<curves::CurveFileFormat> curve_output_format(const std::string& output, const std::string& format) {
  if (format == "svg") return curves::CurveFileFormat::svg;
  if (format == "png") return curves::CurveFileFormat::png;
  if (format == "csv") return curves::CurveFileFormat::csv;
  if (output == "-") return make_error("standard output has no extension: give --format svg, png or csv", "-o");
  auto by_name = curves::curve_file_format(output);
  if (!by_name) return with_location(by_name.error(), "-o");
  return by_name;
}

double largest_coordinate(const curves::Curve& curve) {
  double largest = 0;
  for (const curves::Polyline& line : curve.polylines)
    for (const glm::dvec2& p : line.points)
      for (const double c : {p.x, p.y}) largest = std::isfinite(c) ? std::max(largest, std::abs(c)) : HUGE_VAL;
  return largest;
}

}  // namespace glint::cli
