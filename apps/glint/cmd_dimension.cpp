// glint dimension FILE: estimates the fractal dimension of a curve, point set
// or profile read from CSV or SVG, or of a surface from a heightmap PNG.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include <glint/core/png.h>
#include <glint/core/text.h>
#include <glint/curves/curve_io.h>
#include <glint/curves/dimension.h>
#include <glint/curves/surface_dimension.h>

#include "command.h"
#include "option_checks.h"

namespace glint::cli {
namespace {

struct DimensionOptions {
  std::string file;
  std::string method = "auto";
  double min_scale = 0;
  double max_scale = 0;
  int scales = 10;
  int offsets = 4;
  std::size_t max_lag = 0;
  double min_frequency = 0;
  double max_frequency = 0;
  bool points = false;
};

struct Measurement {
  curves::DimensionFit fit;
  std::optional<curves::DimensionFit> cross_check;  // heightmaps: the power spectrum's estimate
  std::string input;                                // what was read, in words
};

bool looks_like_profile(const curves::Curve& curve) {
  if (curve.polylines.size() != 1 || curve.polylines.front().points.size() < 4) return false;
  const auto& points = curve.polylines.front().points;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!(points[i].x > points[i - 1].x)) return false;
  return true;
}

Result<Measurement> measure_curve(const curves::Curve& curve, const DimensionOptions& options) {
  Measurement measurement;
  const bool profile = looks_like_profile(curve);
  measurement.input =
      std::to_string(curve.polylines.size()) + (curve.polylines.size() == 1 ? " polyline, " : " polylines, ") +
      std::to_string(curves::point_count(curve)) + " points" + (profile ? " (a profile: x increases)" : "");
  std::string method = options.method;
  if (method == "auto") method = profile && !options.points ? "madogram" : "box";
  if (method == "madogram" || method == "variogram") {
    if (!profile)
      return make_error("the " + method + " needs a profile (one polyline with increasing x); use --method box");
    curves::ProfileDimensionOptions profile_options;
    profile_options.order = method == "madogram" ? 1 : 2;
    if (options.max_lag != 0) profile_options.max_lag = options.max_lag;
    auto fit = curves::profile_dimension(curve.polylines.front().points, profile_options);
    if (!fit) return fit.error();
    measurement.fit = std::move(*fit);
    return measurement;
  }
  if (method != "box") return make_error("--method: expected auto, box, madogram or variogram; got '" + method + "'");
  curves::BoxCountingOptions box_options;
  box_options.min_scale = options.min_scale;
  box_options.max_scale = options.max_scale;
  box_options.scale_count = options.scales;
  box_options.grid_offsets = options.offsets;
  Result<curves::DimensionFit> fit = make_error("no data");
  if (options.points) {
    std::vector<glm::dvec2> all;
    for (const auto& polyline : curve.polylines) all.insert(all.end(), polyline.points.begin(), polyline.points.end());
    fit = curves::box_counting_dimension(all, curves::PointConnection::separate_points, box_options);
  } else {
    fit = curves::box_counting_dimension(curve, box_options);
  }
  if (!fit) return fit.error();
  measurement.fit = std::move(*fit);
  return measurement;
}

// A greyscale (or colour: the mean of R, G and B) PNG as heights.
Result<Measurement> measure_heightmap(const DimensionOptions& options) {
  auto image = read_png(options.file);
  if (!image) return image.error();
  std::vector<float> heights;
  int width = 0, height = 0, bits = 8, channels = 1;
  std::visit(
      [&](const auto& img) {
        width = img.width;
        height = img.height;
        channels = img.channels;
        bits = sizeof(img.samples[0]) * 8;
        const int color_channels = img.channels >= 3 ? 3 : 1;
        heights.reserve(std::size_t(width) * std::size_t(height));
        for (int y = 0; y < height; ++y)
          for (int x = 0; x < width; ++x) {
            const auto* p = img.pixel(x, y);
            float sum = 0;
            for (int c = 0; c < color_channels; ++c) sum += float(p[c]);
            heights.push_back(sum / float(color_channels));
          }
      },
      *image);
  Measurement measurement;
  measurement.input = std::to_string(width) + " x " + std::to_string(height) + " " + std::to_string(bits) + "-bit " +
                      (channels >= 3 ? "colour image (the mean of R, G, B as heights)" : "heightmap");
  std::string method = options.method == "auto" ? "madogram" : options.method;
  if (method == "madogram" || method == "variogram") {
    curves::SurfaceDimensionOptions surface;
    surface.order = method == "madogram" ? 1 : 2;
    surface.max_lag = options.max_lag;
    auto fit = curves::surface_dimension(heights, width, height, surface);
    if (!fit) return fit.error();
    measurement.fit = std::move(*fit);
  } else if (method != "spectrum") {
    return make_error("--method: a heightmap is measured by auto, madogram, variogram or spectrum; got '" + method +
                      "'");
  }
  curves::SpectrumDimensionOptions spectrum;
  spectrum.min_frequency = options.min_frequency;
  spectrum.max_frequency = options.max_frequency;
  auto cross_check = curves::surface_spectrum_dimension(heights, width, height, spectrum);
  if (method == "spectrum") {
    if (!cross_check) return cross_check.error();
    measurement.fit = std::move(*cross_check);
  } else if (cross_check) {
    measurement.cross_check = std::move(*cross_check);
  }
  return measurement;
}

// One branch per kind of input file.
Result<Measurement> measure_file(const DimensionOptions& options) {
  if (file_extension(options.file) == ".png") {
    auto measurement = measure_heightmap(options);
    // Errors reading the image already name the file.
    if (!measurement && measurement.error().where.empty()) return with_location(measurement.error(), options.file);
    return measurement;
  }
  auto format = curves::curve_file_format(options.file);
  if (!format) return format.error();
  auto curve = curves::read_curve_file(options.file);
  if (!curve) return curve.error();
  auto measurement = measure_curve(*curve, options);
  if (!measurement) return with_location(measurement.error(), options.file);
  return measurement;
}

void print_fit(const curves::DimensionFit& fit) {
  const bool boxes = fit.method == "box counting";
  const bool spectrum = fit.method == "power spectrum";
  const char* scale_name = boxes ? "scales" : spectrum ? "frequencies" : "lags";
  std::printf("D = %.3f (%s over %zu %s from %.4g to %.4g, r^2 = %.4f)\n", fit.dimension, fit.method.c_str(),
              fit.scales.size(), scale_name, fit.scales.front(), fit.scales.back(), fit.r_squared);
}

int run_dimension(const DimensionOptions& options) {
  auto measurement = measure_file(options);
  if (!measurement) return report(with_location(measurement.error(), "dimension"), exit_bad_input);
  const curves::DimensionFit& fit = measurement->fit;
  std::printf("read %s: %s\n", options.file.c_str(), measurement->input.c_str());
  print_fit(fit);
  if (measurement->cross_check) {
    std::printf("cross-check: ");
    print_fit(*measurement->cross_check);
  }
  const bool boxes = fit.method == "box counting";
  const bool spectrum = fit.method == "power spectrum";
  std::printf("%s  %s\n",
              boxes      ? "box size"
              : spectrum ? "frequency"
                         : "lag",
              boxes      ? "boxes"
              : spectrum ? "mean power"
                         : "mean increment");
  for (std::size_t i = 0; i < fit.scales.size(); ++i) std::printf("%.6g  %.6g\n", fit.scales[i], fit.values[i]);
  return exit_ok;
}

const bool registered = register_command({
    "dimension",
    "Estimate the fractal dimension of a curve or profile (CSV, SVG) or a heightmap (PNG)",
    [](CLI::App& app) -> std::function<int()> {
      auto options = std::make_shared<DimensionOptions>();
      app.add_option("file", options->file, "A .csv (x,y per line) or .svg curve or profile, or a .png heightmap")
          ->required();
      app.add_option("--method", options->method,
                     "auto (default: madogram for a profile or heightmap, else box counting), box, madogram, "
                     "variogram, or spectrum (heightmaps)");
      app.add_option("--min-scale", options->min_scale,
                     "box: the smallest box side (default: twice the median segment)")
          ->check(finite_number(0));
      app.add_option("--max-scale", options->max_scale, "box: the largest box side (default: a quarter of the extent)")
          ->check(finite_number(0));
      app.add_option("--scales", options->scales, "box: how many box sizes (default 10)")->check(whole_number(1, 1000));
      app.add_option("--offsets", options->offsets, "box: shifted grids per size; the fewest boxes is kept (default 4)")
          ->check(whole_number(1, 1000));
      app.add_option("--max-lag", options->max_lag,
                     "madogram/variogram: the largest lag in samples (profiles: lags 1, 2, 4, ... up to it, default 4; "
                     "heightmaps: default (n-1)/64, 4..32)")
          ->check(whole_number(0, 1u << 30));
      app.add_option("--min-frequency", options->min_frequency,
                     "heightmap spectrum: the fitted band's low end, cycles across the image (default 4)")
          ->check(finite_number(0));
      app.add_option("--max-frequency", options->max_frequency,
                     "heightmap spectrum: the band's high end (default a quarter of the analysed square's side)")
          ->check(finite_number(0));
      app.add_flag("--points", options->points, "box: count the points alone, not the segments between them");
      app.footer(
          "Examples: glint dimension c4.csv  ->  D = 1.4 (box counting over 10 scales ..., r^2 = 0.999)\n"
          "          glint dimension heightmap.png  ->  D = 2.16 (madogram ...), cross-check: D = 2.15 (power spectrum "
          "...)\n"
          "Memory: about 60 to 70 bytes per point of a curve or profile (4 M points: 240 to 290 MB), 22 per pixel "
          "of a heightmap (4097 x 4097: 360 MB; the 8192 x 8192 limit: 1.5 GB).");
      return [options] { return run_dimension(*options); };
    },
});

}  // namespace
}  // namespace glint::cli
