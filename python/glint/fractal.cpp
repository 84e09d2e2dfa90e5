// glint.terrain, glint.dimension and glint.curve: the parameters and checks of
// `glint terrain`, `glint dimension` and `glint curve`. Every header of the
// curves and terrain modules the package uses is included here.
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glint/curves/curve.h>
#include <glint/curves/dimension.h>
#include <glint/curves/generator_curve.h>
#include <glint/curves/lsystem.h>
#include <glint/curves/space_filling.h>
#include <glint/curves/surface_dimension.h>
#include <glint/terrain/terrain.h>

#include "arrays.h"

namespace glint::python {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

terrain::TerrainShape control_shape(const DoubleArray& controls) {
  if (controls.ndim() != 2)
    throw py::value_error("shape: expected 'none', 'cone', 'ridge' or a 2-d array of control heights");
  terrain::TerrainShape shape;
  shape.rows = static_cast<int>(controls.shape(0));
  shape.columns = static_cast<int>(controls.shape(1));
  shape.controls.assign(controls.data(), controls.data() + controls.size());
  return shape;
}

// `options` holds the numbers given by keyword; the method, shape and tile
// are read here as `glint terrain` reads --method, --shape and --tile.
py::array_t<float> generate(terrain::TerrainOptions options, const std::string& method, const py::object& shape,
                            double shape_height, std::optional<std::pair<int, int>> tile, bool raw, unsigned threads) {
  auto parsed = terrain::parse_terrain_method(method);
  if (!parsed) raise(with_location(parsed.error(), "method"));
  options.method = *parsed;
  options.normalize = !raw;
  if (py::isinstance<py::str>(shape)) {
    const auto name = shape.cast<std::string>();
    auto named = terrain::named_shape(name, shape_height);
    if (!named)
      throw py::value_error("shape: expected 'none', 'cone', 'ridge' or a 2-d array of control heights, not '" + name +
                            "'");
    options.shape = std::move(*named);
  } else {
    options.shape = control_shape(shape.cast<DoubleArray>());
  }
  if (tile) {
    options.tiled = true;
    options.tile_x = tile->first;
    options.tile_y = tile->second;
  }
  if (Status valid = terrain::validate_terrain_options(options); !valid) raise(as_keyword_error(valid.error()));
  Result<terrain::Heightfield> field = make_error("not generated");
  {
    py::gil_scoped_release unlocked;
    field = terrain::generate_terrain(options, static_cast<int>(threads));
  }
  terrain::Heightfield heights = take(std::move(field));
  return adopt(std::move(heights.heights), {heights.height, heights.width});
}

py::dict fit_dict(const curves::DimensionFit& fit) {
  py::dict out;
  out["dimension"] = fit.dimension;
  out["method"] = fit.method;
  out["scales"] = py::array_t<double>(static_cast<py::ssize_t>(fit.scales.size()), fit.scales.data());
  out["values"] = py::array_t<double>(static_cast<py::ssize_t>(fit.values.size()), fit.values.data());
  out["slope"] = fit.slope;
  out["intercept"] = fit.intercept;
  out["r_squared"] = fit.r_squared;
  return out;
}

bool is_profile(const std::vector<glm::dvec2>& points) {
  if (points.size() < 4) return false;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!(points[i].x > points[i - 1].x)) return false;
  return true;
}

// A heightmap (H, W): madogram, variogram or spectrum, with the spectrum as
// cross-check. Points (N, 2): one polyline, or separate points with
// points=True; a profile (x increasing) is measured by its madogram.
py::dict dimension(const py::array& data, std::string method, bool points, double min_scale, double max_scale,
                   int scales, int offsets, std::size_t max_lag, double min_frequency, double max_frequency) {
  auto fail = [](const Error& error) { raise(with_location(error, "dimension")); };
  if (data.ndim() == 2 && data.shape(1) == 2) {
    const auto xy = data.cast<DoubleArray>();
    std::vector<glm::dvec2> polyline(static_cast<std::size_t>(xy.shape(0)));
    for (std::size_t i = 0; i < polyline.size(); ++i) polyline[i] = {xy.data()[2 * i], xy.data()[2 * i + 1]};
    const bool profile = is_profile(polyline);
    if (method == "auto") method = profile && !points ? "madogram" : "box";
    Result<curves::DimensionFit> fit = make_error("no data");
    {
      py::gil_scoped_release unlocked;
      if (method == "madogram" || method == "variogram") {
        if (!profile)
          fail(make_error("the " + method + " needs a profile (one polyline with increasing x); use method='box'"));
        curves::ProfileDimensionOptions options;
        options.order = method == "madogram" ? 1 : 2;
        if (max_lag != 0) options.max_lag = max_lag;
        fit = curves::profile_dimension(polyline, options);
      } else if (method == "box") {
        curves::BoxCountingOptions options;
        options.min_scale = min_scale;
        options.max_scale = max_scale;
        options.scale_count = scales;
        options.grid_offsets = offsets;
        if (points) {
          fit = curves::box_counting_dimension(polyline, curves::PointConnection::separate_points, options);
        } else {
          curves::Curve curve;
          curve.polylines.push_back({std::move(polyline)});
          fit = curves::box_counting_dimension(curve, options);
        }
      } else {
        fail(make_error("method: expected auto, box, madogram or variogram; got '" + method + "'"));
      }
    }
    if (!fit) fail(fit.error());
    return fit_dict(*fit);
  }
  if (data.ndim() != 2) throw py::value_error("dimension: expected a heightmap (H, W) or points (N, 2)");
  const auto heights_array = data.cast<FloatArray>();
  const std::vector<float> heights(heights_array.data(), heights_array.data() + heights_array.size());
  const int width = static_cast<int>(heights_array.shape(1)), height = static_cast<int>(heights_array.shape(0));
  if (method == "auto") method = "madogram";
  if (method != "madogram" && method != "variogram" && method != "spectrum")
    fail(make_error("method: a heightmap is measured by auto, madogram, variogram or spectrum; got '" + method + "'"));
  std::optional<curves::DimensionFit> fit, cross_check;
  {
    py::gil_scoped_release unlocked;
    if (method != "spectrum") {
      curves::SurfaceDimensionOptions surface;
      surface.order = method == "madogram" ? 1 : 2;
      surface.max_lag = max_lag;
      auto measured = curves::surface_dimension(heights, width, height, surface);
      if (!measured) fail(measured.error());
      fit = std::move(*measured);
    }
    curves::SpectrumDimensionOptions spectrum;
    spectrum.min_frequency = min_frequency;
    spectrum.max_frequency = max_frequency;
    auto measured = curves::surface_spectrum_dimension(heights, width, height, spectrum);
    if (method == "spectrum" && !measured) fail(measured.error());
    if (measured) (fit ? cross_check : fit) = std::move(*measured);
  }
  py::dict out = fit_dict(*fit);
  out["cross_check"] = cross_check ? py::object(fit_dict(*cross_check)) : py::none();
  return out;
}

struct CurveArgs {
  std::string kind;
  int depth;
  std::string initiator, generator, bump, axiom;
  std::vector<std::string> rules;
  double angle;
  std::string draw;
  double heading;
};

int default_depth(const std::string& kind) {
  if (kind == "dragon" || kind == "levy") return 12;
  if (kind == "peano") return 3;
  if (kind == "plant") return 5;
  return 4;
}

// `glint curve`'s choice of builder for each kind.
Result<curves::BuiltCurve> build(const CurveArgs& a, int depth) {
  const std::string& kind = a.kind;
  if (kind == "koch" || kind == "snowflake" || kind == "dragon" || kind == "levy") {
    const std::string initiator_text =
        a.initiator.empty() ? (kind == "snowflake" ? "triangle" : "segment") : a.initiator;
    const std::string generator_text =
        a.generator.empty() ? (kind == "koch" || kind == "snowflake" ? "koch" : kind) : a.generator;
    if ((kind == "dragon" || kind == "levy") && !a.generator.empty())
      return make_error("generator: '" + kind + "' has its own generator; use curve('koch', generator=...)");
    auto initiator = curves::parse_initiator(initiator_text);
    if (!initiator) return with_location(initiator.error(), "initiator");
    auto generator = curves::parse_generator(generator_text);
    if (!generator) return with_location(generator.error(), "generator");
    if (a.bump != "out" && a.bump != "in") return make_error("bump: expected 'out' or 'in'");
    return curves::generator_curve(*initiator, *generator, depth,
                                   a.bump == "in" ? curves::BumpSide::inward : curves::BumpSide::outward);
  }
  if (kind == "hilbert") return curves::hilbert_curve(depth);
  if (kind == "peano") return curves::peano_curve(depth);
  if (kind == "sierpinski" || kind == "arrowhead" || kind == "plant") return curves::builtin_lsystem_curve(kind, depth);
  if (kind == "lsystem") {
    if (a.axiom.empty()) return make_error("lsystem: axiom is required (with rules and angle)");
    auto system = curves::make_lsystem(a.axiom, a.rules, a.angle, a.draw);
    if (!system) return system.error();
    system->initial_heading_degrees = a.heading;
    return curves::lsystem_curve(*system, depth);
  }
  return make_error(
      "unknown curve '" + kind +
      "'; expected one of koch, snowflake, dragon, levy, hilbert, peano, sierpinski, arrowhead, plant, lsystem");
}

// (N, 2) float64, polylines separated by a row of NaN (as matplotlib breaks lines).
py::array_t<double> curve(const CurveArgs& args) {
  const int depth = args.depth >= 0 ? args.depth : default_depth(args.kind);
  Result<curves::BuiltCurve> built = make_error("not built");
  {
    py::gil_scoped_release unlocked;
    built = build(args, depth);
  }
  if (!built) raise(with_location(built.error(), "curve"));
  const auto& polylines = built->curve.polylines;
  std::vector<double> xy;
  xy.reserve(2 * (curves::point_count(built->curve) + polylines.size()));
  for (std::size_t i = 0; i < polylines.size(); ++i) {
    if (i > 0) xy.insert(xy.end(), 2, std::numeric_limits<double>::quiet_NaN());
    for (const glm::dvec2& p : polylines[i].points) xy.insert(xy.end(), {p.x, p.y});
  }
  const auto rows = static_cast<py::ssize_t>(xy.size() / 2);
  return adopt(std::move(xy), {rows, 2});
}

}  // namespace

void bind_fractal(py::module_& m) {
  const terrain::TerrainOptions defaults;
  m.def(
      "terrain",
      [](std::string method, double dimension, int size, std::uint64_t seed, double amplitude, double frequency,
         double lacunarity, int octaves, py::object shape, double shape_height, std::optional<std::pair<int, int>> tile,
         bool raw, unsigned threads) {
        terrain::TerrainOptions options;
        options.dimension = dimension;
        options.size = size;
        options.seed = seed;
        options.amplitude = amplitude;
        options.frequency = frequency;
        options.lacunarity = lacunarity;
        options.octaves = octaves;
        return generate(options, method, shape, shape_height, tile, raw, threads);
      },
      py::arg("method") = terrain::terrain_method_name(defaults.method), py::arg("dimension") = defaults.dimension,
      py::arg("size") = defaults.size, py::arg("seed") = defaults.seed, py::kw_only(),
      py::arg("amplitude") = defaults.amplitude, py::arg("frequency") = defaults.frequency,
      py::arg("lacunarity") = defaults.lacunarity, py::arg("octaves") = defaults.octaves, py::arg("shape") = "none",
      py::arg("shape_height") = 0.5, py::arg("tile") = py::none(), py::arg("raw") = false, py::arg("threads") = 0,
      "A fractal heightmap as `glint terrain` makes it -> float32 (size, size), heights in [0, 1] unless raw or "
      "tiled.");
  m.def("dimension", &dimension, py::arg("data"), py::kw_only(), py::arg("method") = "auto", py::arg("points") = false,
        py::arg("min_scale") = 0.0, py::arg("max_scale") = 0.0, py::arg("scales") = 10, py::arg("offsets") = 4,
        py::arg("max_lag") = 0, py::arg("min_frequency") = 0.0, py::arg("max_frequency") = 0.0,
        "The fractal dimension of a heightmap (H, W) or of points (N, 2), as `glint dimension` measures it -> dict "
        "(dimension, method, scales, values, slope, intercept, r_squared; heightmaps: cross_check).");
  m.def(
      "curve",
      [](std::string kind, int depth, std::string initiator, std::string generator, std::string bump, std::string axiom,
         std::vector<std::string> rules, double angle, std::string draw, double heading) {
        return curve(CurveArgs{std::move(kind), depth, std::move(initiator), std::move(generator), std::move(bump),
                               std::move(axiom), std::move(rules), angle, std::move(draw), heading});
      },
      py::arg("kind"), py::arg("depth") = -1, py::kw_only(), py::arg("initiator") = "", py::arg("generator") = "",
      py::arg("bump") = "out", py::arg("axiom") = "", py::arg("rules") = std::vector<std::string>{},
      py::arg("angle") = 90.0, py::arg("draw") = "FG", py::arg("heading") = 0.0,
      "A fractal curve as `glint curve` builds it -> float64 (N, 2); polylines are separated by a NaN row.");
}

}  // namespace glint::python
