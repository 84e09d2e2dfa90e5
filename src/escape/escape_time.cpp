// The escape-time renderer's front: checks, view decoding, the choice of
// method by depth, and the direct double-precision path for shallow views.

#include <glint/escape/escape_time.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include <mpfr.h>

#include <glint/core/parallel.h>
#include <glint/escape/decimal.h>
#include <glint/escape/reference_orbit.h>

#include "escape_internal.h"

namespace glint::escape {
namespace detail {

TileProgress::TileProgress(const RenderControl& control, const EscapeField& field, std::size_t total)
    : control_(control), field_(field), total_(total) {}

void TileProgress::tile_done(const FieldRect& rect) {
  if (!control_.progress && !control_.tile) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t done = ++done_;
  if (control_.progress) control_.progress(done, total_);
  if (control_.tile) control_.tile(field_, rect);
}

double smooth_count(std::uint32_t n, double zr, double zi, double cr, double ci, int power) {
  double extra = 0;
  for (int k = 0; k < 64 && zr * zr + zi * zi <= 0x1p32; ++k) {
    double pr = zr, pi = zi;
    for (int j = 1; j < power; ++j) {
      const double t = pr * zr - pi * zi;
      pi = pr * zi + pi * zr;
      pr = t;
    }
    zr = pr + cr;
    zi = pi + ci;
    ++extra;
  }
  const double log2_abs = 0.5 * std::log2(zr * zr + zi * zi);
  return n + extra + 1.0 - std::log(log2_abs) / std::log(static_cast<double>(power));
}

float phase_turns(double zr, double zi) {
  const double turns = std::atan2(zi, zr) / (2 * std::numbers::pi);
  const float wrapped = static_cast<float>(turns - std::floor(turns));
  return wrapped < 1.0f ? wrapped : 0.0f;  // a tiny negative angle rounds up to 1
}

Result<ViewGeometry> decode_view(const EscapeParams& params) {
  ViewGeometry g;
  auto log10_zoom = log10_of_decimal(params.view.zoom, "zoom");
  if (!log10_zoom) return log10_zoom.error();
  g.log10_zoom = *log10_zoom;
  mpfr_t zoom, s;
  mpfr_init2(zoom, 80);
  mpfr_init2(s, 80);
  mpfr_set_str(zoom, params.view.zoom.c_str(), 10, MPFR_RNDN);
  mpfr_mul_si(s, zoom, params.height, MPFR_RNDN);
  mpfr_si_div(s, 4, s, MPFR_RNDN);
  long exponent = 0;
  const double mantissa = mpfr_get_d_2exp(&exponent, s, MPFR_RNDN);
  g.scale = FloatExp::from_parts(mantissa, exponent);
  // s - scale, from s at 160 bits, for pixels iterated with a 106-bit mantissa.
  mpfr_t wide_s;
  mpfr_init2(wide_s, 160);
  mpfr_set_prec(zoom, 160);
  mpfr_set_str(zoom, params.view.zoom.c_str(), 10, MPFR_RNDN);
  mpfr_mul_si(wide_s, zoom, params.height, MPFR_RNDN);
  mpfr_si_div(wide_s, 4, wide_s, MPFR_RNDN);
  mpfr_set_d(s, mantissa, MPFR_RNDN);
  mpfr_mul_2si(s, s, exponent, MPFR_RNDN);
  mpfr_sub(wide_s, wide_s, s, MPFR_RNDN);
  if (!mpfr_zero_p(wide_s)) {
    const double low = mpfr_get_d_2exp(&exponent, wide_s, MPFR_RNDN);
    g.scale_low = FloatExp::from_parts(low, exponent);
  }
  mpfr_clear(wide_s);
  mpfr_clear(zoom);
  mpfr_clear(s);
  g.direct_scale = 4.0 / (std::strtod(params.view.zoom.c_str(), nullptr) * params.height);
  g.centre_re = std::strtod(params.view.re.c_str(), nullptr);
  g.centre_im = std::strtod(params.view.im.c_str(), nullptr);
  // Bits to tell the pixels apart (log2 1/s), 20 for a centre up to 10^6
  // away, and 64 to spare for the reference orbit's rounding.
  const double bits = -g.scale.log2_magnitude() + 20 + 64;
  g.precision_bits = std::max(64L, static_cast<long>(std::ceil(bits)));
  g.rows = params.height;
  return g;
}

Status place_reference(const EscapeParams& params, const OrbitCentre& centre, ViewGeometry& geometry) {
  // Each centre rounded as its orbit's computation rounds it; their
  // difference at two bits more than the wider of the two loses nothing
  // that the double it ends in could hold.
  const long bits = std::max(geometry.precision_bits, centre.precision_bits) + 2;
  const std::string* view_parts[2] = {&params.view.re, &params.view.im};
  const std::string* orbit_parts[2] = {&centre.re, &centre.im};
  double pixels[2] = {};
  mpfr_t view, orbit, difference;
  mpfr_init2(view, geometry.precision_bits);
  mpfr_init2(orbit, centre.precision_bits);
  mpfr_init2(difference, bits);
  for (int k = 0; k < 2; ++k) {
    mpfr_set_str(view, view_parts[k]->c_str(), 10, MPFR_RNDN);
    mpfr_set_str(orbit, orbit_parts[k]->c_str(), 10, MPFR_RNDN);
    mpfr_sub(difference, view, orbit, MPFR_RNDN);
    long exponent = 0;
    const double mantissa = mpfr_get_d_2exp(&exponent, difference, MPFR_RNDN);
    pixels[k] = (FloatExp::from_parts(mantissa, exponent) / geometry.scale).to_double();
  }
  mpfr_clear(view);
  mpfr_clear(orbit);
  mpfr_clear(difference);
  if (!(std::fabs(pixels[0]) <= params.width / 2.0 && std::fabs(pixels[1]) <= params.height / 2.0))
    return make_error("the reference orbit's centre lies outside the view");
  geometry.reference_x = pixels[0];
  geometry.reference_y = pixels[1];
  geometry.centre_re = std::strtod(centre.re.c_str(), nullptr);
  geometry.centre_im = std::strtod(centre.im.c_str(), nullptr);
  return {};
}

namespace {

bool in_main_cardioid_or_bulb(double x, double y) {
  const double xq = x - 0.25;
  const double q = xq * xq + y * y;
  if (q * (q + xq) <= 0.25 * y * y) return true;
  return (x + 1.0) * (x + 1.0) + y * y <= 0.0625;
}

// The plain loop for any power, with dz/dc (Mandelbrot) or dz/dz_0 (Julia)
// when asked; for d = 2 its operations are those of the vector kernel.
std::uint32_t direct_pixel(double zr, double zi, double cr, double ci, int power, std::uint32_t max, bool mandelbrot,
                           bool derivative, double& out_r, double& out_i, double& dr, double& di) {
  dr = mandelbrot ? 0.0 : 1.0;
  di = 0.0;
  for (std::uint32_t n = 0;; ++n) {
    if (zr * zr + zi * zi > 4.0) {
      out_r = zr;
      out_i = zi;
      return n;
    }
    if (n >= max) return never_escaped;
    if (derivative) {  // dz' = d z^(d-1) dz (+ 1)
      double pr = 1.0, pi = 0.0;
      for (int j = 1; j < power; ++j) {
        const double t = pr * zr - pi * zi;
        pi = pr * zi + pi * zr;
        pr = t;
      }
      const double t = power * (pr * dr - pi * di) + (mandelbrot ? 1.0 : 0.0);
      di = power * (pr * di + pi * dr);
      dr = t;
    }
    if (power == 2) {
      const double x2 = zr * zr, y2 = zi * zi;
      zi = 2 * zr * zi + ci;
      zr = x2 - y2 + cr;
    } else {
      double pr = zr, pi = zi;
      for (int j = 1; j < power; ++j) {
        const double t = pr * zr - pi * zi;
        pi = pr * zi + pi * zr;
        pr = t;
      }
      zr = pr + cr;
      zi = pi + ci;
    }
  }
}

Status render_direct(const EscapeParams& params, const ViewGeometry& g, EscapeField& field,
                     const RenderControl& control) {
  constexpr int tile = 32;
  const int tiles_x = (params.width + tile - 1) / tile;
  const int tiles_y = (g.rows + tile - 1) / tile;
  const std::size_t tile_count = static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y);
  TileProgress progress(control, field, tile_count);
  std::vector<std::uint64_t> tile_iterations(tile_count, 0);
  const bool mandelbrot = params.kind == SetKind::mandelbrot;
  const double sign = params.formula == Formula::minus ? -1.0 : 1.0;
  const bool vector_kernel = params.power == 2 && !params.distance;
  const bool bulb_check = params.interior_detection && mandelbrot && params.power == 2;
  const double s = g.direct_scale;
  const double half_w = params.width / 2.0, half_h = params.height / 2.0;

  parallel_for(tile_count, params.threads, [&](std::size_t t) {
    if (progress.cancelled()) return;
    const int tx = static_cast<int>(t % static_cast<std::size_t>(tiles_x)) * tile;
    const int ty = g.first_row + static_cast<int>(t / static_cast<std::size_t>(tiles_x)) * tile;
    const int x_end = std::min(tx + tile, params.width), y_end = std::min(ty + tile, g.first_row + g.rows);
    constexpr std::size_t capacity = tile * tile;
    double z0r[capacity], z0i[capacity], cr[capacity], ci[capacity], zr[capacity], zi[capacity];
    std::uint32_t counts[capacity];
    std::size_t index[capacity];
    std::size_t batch = 0;
    std::uint64_t iterations = 0;
    for (int y = ty; y < y_end; ++y) {
      for (int x = tx; x < x_end; ++x) {
        // The view's formula, evaluated as written, in doubles.
        const double px = g.centre_re + (x + 0.5 - half_w) * s;
        const double py = g.centre_im + (half_h - y - 0.5) * s;
        const std::size_t i =
            static_cast<std::size_t>(y - g.first_row) * static_cast<std::size_t>(params.width) + static_cast<std::size_t>(x);
        double c_re = 0, c_im = 0, start_re = 0, start_im = 0;
        if (mandelbrot) {
          c_re = sign * px;
          c_im = sign * py;
        } else {
          c_re = sign * params.julia_re;
          c_im = sign * params.julia_im;
          start_re = px;
          start_im = py;
        }
        if (bulb_check && in_main_cardioid_or_bulb(c_re, c_im)) {
          field.counts[i] = never_escaped;
          iterations += params.max_iterations;
          continue;
        }
        z0r[batch] = start_re;
        z0i[batch] = start_im;
        cr[batch] = c_re;
        ci[batch] = c_im;
        index[batch] = i;
        ++batch;
      }
    }
    if (vector_kernel) {
      detail::escape_quadratic_batch(z0r, z0i, cr, ci, batch, params.max_iterations, params.interior_detection, counts,
                                     zr, zi);
    }
    for (std::size_t k = 0; k < batch; ++k) {
      const std::size_t i = index[k];
      double dr = 0, di = 0;
      if (!vector_kernel) {
        counts[k] = direct_pixel(z0r[k], z0i[k], cr[k], ci[k], params.power, params.max_iterations, mandelbrot,
                                 params.distance, zr[k], zi[k], dr, di);
      }
      field.counts[i] = counts[k];
      iterations += counts[k] == never_escaped ? params.max_iterations : counts[k];
      if (counts[k] == never_escaped) continue;
      if (params.smooth)
        field.smooth[i] = static_cast<float>(detail::smooth_count(counts[k], zr[k], zi[k], cr[k], ci[k], params.power));
      if (params.phase) field.phase[i] = detail::phase_turns(zr[k], zi[k]);
      if (params.distance) {
        double r = zr[k], im = zi[k];
        for (int e = 0; e < 64 && r * r + im * im <= 0x1p32; ++e) {  // continue to a large radius
          double pr = 1.0, pi = 0.0;
          for (int j = 1; j < params.power; ++j) {
            const double tmp = pr * r - pi * im;
            pi = pr * im + pi * r;
            pr = tmp;
          }
          const double tmp = params.power * (pr * dr - pi * di) + (mandelbrot ? 1.0 : 0.0);
          di = params.power * (pr * di + pi * dr);
          dr = tmp;
          const double nr = pr * r - pi * im, ni = pr * im + pi * r;
          r = nr + cr[k];
          im = ni + ci[k];
        }
        const double abs_z = std::sqrt(r * r + im * im);
        const double abs_dz = std::sqrt(dr * dr + di * di);
        field.distance[i] = static_cast<float>(std::min(abs_z * std::log(abs_z) / (abs_dz * s), 1e30));
      }
    }
    tile_iterations[t] = iterations;
    progress.tile_done({tx, ty - g.first_row, x_end - tx, y_end - ty});
  });
  if (progress.cancelled()) return make_error("interrupted");
  for (std::uint64_t n : tile_iterations) field.stats.iterations += n;
  field.stats.method = Method::direct_double;
  return {};
}

}  // namespace
}  // namespace detail

Status validate(const EscapeParams& params) {
  if (params.width < 1 || params.height < 1 || params.width > max_image_side || params.height > max_image_side ||
      static_cast<std::size_t>(params.width) * static_cast<std::size_t>(params.height) > max_image_pixels)
    return make_error("image size " + std::to_string(params.width) + "x" + std::to_string(params.height) +
                      " is outside 1x1 .. " + std::to_string(max_image_side) + "x" + std::to_string(max_image_side) +
                      " with at most " + std::to_string(max_image_pixels) + " pixels");
  if (params.max_iterations < 1 || params.max_iterations > max_iteration_limit)
    return make_error("iterations must be from 1 to " + std::to_string(max_iteration_limit) + ", not " +
                      std::to_string(params.max_iterations));
  if (params.power < 2 || params.power > max_power)
    return make_error("power must be from 2 to " + std::to_string(max_power) + ", not " + std::to_string(params.power));
  GLINT_TRY(check_decimal(params.view.re, "re"));
  GLINT_TRY(check_decimal(params.view.im, "im"));
  auto log10_zoom = log10_of_decimal(params.view.zoom, "zoom");
  if (!log10_zoom) return log10_zoom.error();
  if (*log10_zoom >= static_cast<double>(max_zoom_exponent))
    return make_error("zoom " + params.view.zoom.substr(0, 40) + " is beyond the limit 1e" +
                      std::to_string(max_zoom_exponent));
  if (*log10_zoom < -6) return make_error("zoom must be at least 1e-6, not " + params.view.zoom.substr(0, 40));
  const double centre_re = std::strtod(params.view.re.c_str(), nullptr);
  const double centre_im = std::strtod(params.view.im.c_str(), nullptr);
  if (!(std::fabs(centre_re) <= 1e6 && std::fabs(centre_im) <= 1e6))
    return make_error("the centre must lie within 10^6 of 0");
  if (!(std::fabs(params.julia_re) <= 1e6 && std::fabs(params.julia_im) <= 1e6))
    return make_error("the Julia parameter c must lie within 10^6 of 0");
  return {};
}

namespace detail {

bool renders_directly(const ViewGeometry& geometry) { return !(geometry.scale < FloatExp(1e-10)); }
bool renders_extended(const ViewGeometry& geometry) { return geometry.scale < FloatExp(1e-290); }

Status validate_band(const EscapeParams& params, int first_row, int rows) {
  if (first_row == 0 && rows == params.height) return validate(params);
  if (params.width < 1 || params.height < 1 || params.height > max_poster_side)
    return make_error("poster size " + std::to_string(params.width) + "x" + std::to_string(params.height) +
                      " is outside 1x1 .. " + std::to_string(max_image_side) + "x" + std::to_string(max_poster_side));
  if (first_row < 0 || rows < 1 || first_row > params.height - rows)
    return make_error("rows " + std::to_string(first_row) + " + " + std::to_string(rows) + " are outside the image's " +
                      std::to_string(params.height));
  EscapeParams band = params;
  band.height = rows;
  return validate(band);
}

Result<EscapeField> render_view(const EscapeParams& params, const Reference* given, const RenderControl& control,
                                int first_row, int rows, BlaCache* bla, const OrbitCentre* nearby) {
  if (rows < 0) rows = params.height;
  GLINT_TRY(validate_band(params, first_row, rows));
  auto geometry = decode_view(params);
  if (!geometry) return geometry.error();
  geometry->first_row = first_row;
  geometry->rows = rows;
  const bool direct = renders_directly(*geometry);
  if (!direct && nearby != nullptr) GLINT_TRY(place_reference(params, *nearby, *geometry));
  // The wide pass's automatic budget is judged on the pixels rendered: a
  // band would judge it apart from the rest of its image.
  if (!direct && rows != params.height && wide_reference_wanted(params))
    return make_error("a band of a view with wide precision (its budget is the whole image's): give wide precision off");
  if (!direct && params.max_iterations > max_deep_iterations)
    return make_error("a deep view (pixel spacing below 1e-10) allows at most " + std::to_string(max_deep_iterations) +
                      " iterations, not " + std::to_string(params.max_iterations));
  EscapeField field;
  field.width = params.width;
  field.height = rows;
  field.max_iterations = params.max_iterations;
  field.power = params.power;
  const std::size_t pixels = static_cast<std::size_t>(params.width) * static_cast<std::size_t>(rows);
  field.counts.assign(pixels, never_escaped);
  if (params.smooth) field.smooth.assign(pixels, 0.0f);
  if (params.distance) field.distance.assign(pixels, 0.0f);
  if (params.phase) field.phase.assign(pixels, 0.0f);
  if (direct) {
    GLINT_TRY(render_direct(params, *geometry, field, control));
  } else {
    GLINT_TRY(render_perturbation(params, *geometry, renders_extended(*geometry), field, control, given, bla));
  }
  return field;
}

}  // namespace detail

Result<EscapeField> render_escape_time(const EscapeParams& params, const RenderControl& control) {
  return detail::render_view(params, nullptr, control);
}

}  // namespace glint::escape
