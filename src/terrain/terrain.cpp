#include <glint/terrain/terrain.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cmath>
#include <complex>
#include <limits>

#include <glint/core/fft.h>
#include <glint/core/parallel.h>
#include <glint/core/portable_math.h>
#include <glint/core/random.h>
#include <glint/terrain/noise.h>

namespace glint::terrain {
namespace {

// The course's triangle method stops once it has this many triangles.
constexpr std::size_t max_course_triangles = std::size_t{1} << 23;

bool stopped(const std::atomic<bool>* cancel) { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }

// Six significant digits for messages, the same text on every machine (std::to_chars).
std::string number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 6);
  std::string text(buffer, result.ptr);
  return text == "-0" ? "0" : text;
}

bool is_power_of_two(std::uint64_t n) { return n != 0 && (n & (n - 1)) == 0; }

// A standard normal variate that depends only on the seed and a key (a
// sample's global position, a frequency), by Box-Muller on two hashed
// uniforms: no sequence, so any thread may draw any sample's number.
double hashed_gaussian(std::uint64_t seed, std::int64_t a, std::int64_t b) {
  const std::uint64_t key = mix64(mix64(mix64(seed) ^ std::uint64_t(a)) ^ std::uint64_t(b) * 0x9E3779B97F4A7C15ull);
  const std::uint64_t second = mix64(key ^ 0xD1B54A32D192ED03ull);
  const double u1 = (double((key >> 11) + 1)) * 0x1.0p-53;  // (0, 1]
  const double u2 = double(second >> 11) * 0x1.0p-53;
  const double radius = std::sqrt(-2.0 * portable_log(u1));
  return radius * portable_cos_sin_turns(u2).first;
}

Heightfield flat_field(int size) {
  Heightfield field;
  field.width = field.height = size;
  field.heights.assign(std::size_t(size) * std::size_t(size), 0.0f);
  return field;
}

double hurst_of(const TerrainOptions& options) { return 3.0 - options.dimension; }

// The shape's bilinear interpolation at terrain coordinates (u, v) in [0, 1].
double shape_at(const TerrainShape& shape, double u, double v) {
  const double x = u * (shape.columns - 1), y = v * (shape.rows - 1);
  const int x0 = std::min(int(x), shape.columns - 2), y0 = std::min(int(y), shape.rows - 2);
  const double fx = x - x0, fy = y - y0;
  auto c = [&](int i, int j) { return shape.controls[std::size_t(j) * std::size_t(shape.columns) + std::size_t(i)]; };
  return (1 - fy) * ((1 - fx) * c(x0, y0) + fx * c(x0 + 1, y0)) +
         fy * ((1 - fx) * c(x0, y0 + 1) + fx * c(x0 + 1, y0 + 1));
}

void add_shape(Heightfield& field, const TerrainShape& shape, int threads) {
  if (shape.controls.empty()) return;
  const double last = double(field.width - 1);
  parallel_for(std::size_t(field.height), unsigned(threads), [&](std::size_t y) {
    float* row = field.heights.data() + y * std::size_t(field.width);
    for (int x = 0; x < field.width; ++x) row[x] += float(shape_at(shape, x / last, double(y) / last));
  });
}

int fbm_octaves(const TerrainOptions& options) {
  if (options.octaves > 0) return options.octaves;
  // Down to the octave whose wavelength is one sample spacing: one octave
  // past the grid's Nyquist frequency, which keeps the shortest lags as
  // rough as fBm's (measured: stopping at Nyquist reads D 0.02 low at D = 2.5).
  const double finest = options.size - 1;
  int octaves = 1;
  double frequency = options.frequency;
  while (frequency * options.lacunarity <= finest * (1 + 1e-9) && octaves < max_fbm_octaves) {
    frequency *= options.lacunarity;
    ++octaves;
  }
  return octaves;
}

Heightfield fbm_terrain(const TerrainOptions& options, int threads, const std::atomic<bool>* cancel) {
  Heightfield field = flat_field(options.size);
  FbmOptions fbm;
  fbm.octaves = fbm_octaves(options);
  fbm.lacunarity = float(options.lacunarity);
  fbm.gain = float(portable_pow(options.lacunarity, -hurst_of(options)));
  fbm.frequency = 1.0f;
  fbm.seed = std::uint32_t(mix64(options.seed));
  const double step = options.frequency / (options.size - 1);
  fbm_grid_2d(fbm, options.tile_x * options.frequency, options.tile_y * options.frequency, step, options.size,
              options.size, field.heights, threads, cancel);
  double energy = 0, amplitude = 1;
  for (int i = 0; i < fbm.octaves; ++i, amplitude *= fbm.gain) energy += amplitude * amplitude;
  const float scale = float(options.amplitude / std::sqrt(energy));
  for (float& h : field.heights) h *= scale;
  return field;
}

// Spectral synthesis on an M x M periodic grid (M the power of two at least
// size - 1), cropped to size x size: where size = M + 1 the last row and
// column repeat the first, so the terrain tiles with itself.
Result<Heightfield> spectral_terrain(const TerrainOptions& options, int threads, const std::atomic<bool>* cancel) {
  std::size_t m = 2;
  while (m < std::size_t(options.size - 1)) m *= 2;
  const double hurst = hurst_of(options);
  std::vector<std::complex<double>> grid(m * m);
  const auto half = std::int64_t(m / 2);
  const double frequency_unit = double(options.size - 1) / double(m);  // cycles per terrain width per grid cycle
  // The sampled field's spectrum: the continuous power law folded back from
  // the nearest aliases, so that the shortest lags keep fBm's variance. It
  // depends on |kx| and |ky| only, so one quadrant is tabulated.
  const std::size_t quadrant = m / 2 + 1;
  std::vector<double> amplitudes(quadrant * quadrant);
  parallel_for(quadrant, unsigned(threads), [&](std::size_t ky) {
    if (stopped(cancel)) return;
    for (std::size_t kx = 0; kx < quadrant; ++kx) {
      double power = 0;
      for (std::int64_t ay = -1; ay <= 1; ++ay)
        for (std::int64_t ax = -1; ax <= 1; ++ax) {
          const double fx = double(std::int64_t(kx) + ax * std::int64_t(m)) * frequency_unit;
          const double fy = double(std::int64_t(ky) + ay * std::int64_t(m)) * frequency_unit;
          const double f2 = fx * fx + fy * fy;
          if (f2 > 0) power += portable_pow(f2, -(hurst + 1));
        }
      amplitudes[ky * quadrant + kx] = std::sqrt(power);
    }
  });
  if (stopped(cancel)) return make_error("cancelled");
  parallel_for(m, unsigned(threads), [&](std::size_t row) {
    if (stopped(cancel)) return;
    const std::int64_t ky = std::int64_t(row) < half ? std::int64_t(row) : std::int64_t(row) - std::int64_t(m);
    for (std::size_t column = 0; column < m; ++column) {
      const std::int64_t kx =
          std::int64_t(column) < half ? std::int64_t(column) : std::int64_t(column) - std::int64_t(m);
      if (kx == 0 && ky == 0) continue;  // no mean
      const double amplitude = amplitudes[std::size_t(std::abs(ky)) * quadrant + std::size_t(std::abs(kx))];
      grid[row * m + column] = {amplitude * hashed_gaussian(options.seed, kx, ky * 2),
                                amplitude * hashed_gaussian(options.seed, kx, ky * 2 + 1)};
    }
  });
  if (stopped(cancel)) return make_error("cancelled");
  std::vector<Status> row_status(m);
  parallel_for(m, unsigned(threads), [&](std::size_t row) {
    if (!stopped(cancel)) row_status[row] = fft(std::span(grid).subspan(row * m, m), true);
  });
  if (stopped(cancel)) return make_error("cancelled");
  std::vector<std::complex<double>> columns(m * m);
  parallel_for(m, unsigned(threads), [&](std::size_t column) {
    if (stopped(cancel)) return;
    std::span<std::complex<double>> line(columns.data() + column * m, m);
    for (std::size_t row = 0; row < m; ++row) line[row] = grid[row * m + column];
    row_status[column] = fft(line, true);
  });
  if (stopped(cancel)) return make_error("cancelled");
  for (const Status& status : row_status)
    if (!status) return status.error();
  Heightfield field = flat_field(options.size);
  for (int y = 0; y < options.size; ++y)
    for (int x = 0; x < options.size; ++x)
      field.heights[std::size_t(y) * std::size_t(options.size) + std::size_t(x)] =
          float(columns[(std::size_t(x) % m) * m + std::size_t(y) % m].real());
  // Scale so that Var(z(p + h) - z(p)) = amplitude^2 |h|^(2H) holds at one
  // sample's spacing along the rows.
  double sum = 0;
  std::size_t count = 0;
  for (int y = 0; y < options.size; ++y)
    for (int x = 1; x < options.size; ++x, ++count) {
      const double d = double(field.at(x, y)) - double(field.at(x - 1, y));
      sum += d * d;
    }
  const double wanted = options.amplitude * portable_pow(1.0 / (options.size - 1), hurst);
  const double scale = sum > 0 ? wanted / std::sqrt(sum / double(count)) : 0;
  for (float& h : field.heights) h = float(h * scale);
  return field;
}

// The coarse grid that displacement refines: the shape's control heights, or
// random corners of variance amplitude^2 / 2 (so that two corners differ with
// fBm's variance amplitude^2 across the width). Returns its step in samples.
template <class Noise>
int place_coarse_grid(Heightfield& field, const TerrainOptions& options, const Noise& noise) {
  const bool shaped = !options.shape.controls.empty();
  const int cells = shaped ? options.shape.columns - 1 : 1;
  const int coarse = (options.size - 1) / cells;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i)
      field.heights[std::size_t(j * coarse) * std::size_t(options.size) + std::size_t(i * coarse)] =
          shaped ? float(options.shape.controls[std::size_t(j) * std::size_t(cells + 1) + std::size_t(i)])
                 : float(options.amplitude * std::sqrt(0.5) * noise(i * coarse, j * coarse));
  return coarse;
}

// Fournier, Fussell and Carpenter's edge midpoints on the grid's triangles
// (each square split along its (+1, +1) diagonal; the split triangles keep
// that diagonal, so every level is the same grid at half the step).
Heightfield midpoint_terrain(const TerrainOptions& options, int threads, const std::atomic<bool>* cancel) {
  Heightfield field = flat_field(options.size);
  const int size = options.size;
  const double hurst = hurst_of(options);
  const double spacing = 1.0 / (size - 1);
  const std::int64_t origin_x = std::int64_t(options.tile_x) * (size - 1);
  const std::int64_t origin_y = std::int64_t(options.tile_y) * (size - 1);
  auto at = [&](int x, int y) -> float& { return field.heights[std::size_t(y) * std::size_t(size) + std::size_t(x)]; };
  auto noise = [&](int x, int y) { return hashed_gaussian(options.seed, origin_x + x, origin_y + y); };
  const int coarse = place_coarse_grid(field, options, noise);
  const double factor = std::sqrt(portable_pow(2.0, -2 * hurst) - 0.25);
  for (int step = coarse; step >= 2 && !stopped(cancel); step /= 2) {
    const int half = step / 2;
    const double straight = options.amplitude * portable_pow(step * spacing, hurst) * factor;
    const double diagonal = options.amplitude * portable_pow(std::sqrt(2.0) * step * spacing, hurst) * factor;
    // Rows of the new level: those on the old grid get their horizontal
    // midpoints, those between get vertical and diagonal midpoints.
    parallel_for(std::size_t((size - 1) / half + 1), unsigned(threads), [&](std::size_t r) {
      const int y = int(r) * half;
      if (y % step == 0) {
        for (int x = half; x < size; x += step)
          at(x, y) = float(0.5 * (double(at(x - half, y)) + double(at(x + half, y))) + straight * noise(x, y));
      } else {
        for (int x = 0; x < size; x += step)
          at(x, y) = float(0.5 * (double(at(x, y - half)) + double(at(x, y + half))) + straight * noise(x, y));
        for (int x = half; x < size; x += step)
          at(x, y) =
              float(0.5 * (double(at(x - half, y - half)) + double(at(x + half, y + half))) + diagonal * noise(x, y));
      }
    });
  }
  return field;
}

// Diamond-square: the centre of each square from its four corners, then each
// edge midpoint from its two corners and the two centres beside it (three
// at the border). The displacement shrinks by 2^(-H/2) per half step.
Heightfield diamond_square_terrain(const TerrainOptions& options, int threads, const std::atomic<bool>* cancel) {
  Heightfield field = flat_field(options.size);
  const int size = options.size;
  const double hurst = hurst_of(options);
  const double spacing = 1.0 / (size - 1);
  auto at = [&](int x, int y) -> float& { return field.heights[std::size_t(y) * std::size_t(size) + std::size_t(x)]; };
  auto noise = [&](int x, int y) { return hashed_gaussian(options.seed, x, y); };
  const int coarse = place_coarse_grid(field, options, noise);
  const double factor = std::sqrt(portable_pow(2.0, -2 * hurst) - 0.25);
  for (int step = coarse; step >= 2 && !stopped(cancel); step /= 2) {
    const int half = step / 2;
    const double diamond = options.amplitude * portable_pow(std::sqrt(0.5) * step * spacing, hurst) * factor;
    const double square = options.amplitude * portable_pow(0.5 * step * spacing, hurst) * factor;
    const std::size_t centre_rows = std::size_t((size - 1) / step);
    parallel_for(centre_rows, unsigned(threads), [&](std::size_t r) {
      const int y = half + int(r) * step;
      for (int x = half; x < size; x += step)
        at(x, y) = float(0.25 * (double(at(x - half, y - half)) + double(at(x + half, y - half)) +
                                 double(at(x - half, y + half)) + double(at(x + half, y + half))) +
                         diamond * noise(x, y));
    });
    parallel_for(std::size_t((size - 1) / half + 1), unsigned(threads), [&](std::size_t r) {
      const int y = int(r) * half;
      for (int x = (y % step == 0) ? half : 0; x < size; x += step) {
        double sum = 0;
        int count = 0;
        if (x >= half) sum += at(x - half, y), ++count;
        if (x + half < size) sum += at(x + half, y), ++count;
        if (y >= half) sum += at(x, y - half), ++count;
        if (y + half < size) sum += at(x, y + half), ++count;
        at(x, y) = float(sum / count + square * noise(x, y));
      }
    });
  }
  return field;
}

// The course's method: a point near each triangle's centre, displaced and
// joined to the corners, three new triangles, recursively; then the
// triangles are sampled onto the grid by linear interpolation.
Heightfield course_triangle_terrain(const TerrainOptions& options, int threads, const std::atomic<bool>* cancel) {
  struct Vertex {
    double x, y, z;
  };
  const double hurst = hurst_of(options);
  Random random(options.seed);
  std::vector<Vertex> vertices;
  const double corner = options.amplitude * std::sqrt(0.5);
  for (int i = 0; i < 4; ++i) vertices.push_back({double(i & 1), double(i >> 1), corner * random.gaussian()});
  std::vector<std::array<std::uint32_t, 3>> triangles = {{0, 1, 3}, {0, 3, 2}};
  // For an equilateral triangle of side l, the corners' mean differs from a
  // corner with variance sigma^2 l^2H / 3, while fBm wants sigma^2 (l / sqrt 3)^2H
  // at the centre: the displacement adds the difference. Each level divides
  // areas by three, so lengths by sqrt(3).
  double length = 1;
  const double factor = std::sqrt(portable_pow(3.0, -hurst) - 1.0 / 3.0);
  const std::size_t wanted = std::size_t(options.size - 1) * std::size_t(options.size - 1) * 2;
  while (triangles.size() * 3 <= std::min(wanted, max_course_triangles) && !stopped(cancel)) {
    const double deviation = options.amplitude * portable_pow(length, hurst) * factor;
    length /= std::sqrt(3.0);
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(triangles.size() * 3);
    for (std::size_t k = 0; k < triangles.size(); ++k) {
      // The last levels take most of the time: the flag is looked at every 65,536 triangles.
      if ((k & 0xffff) == 0 && stopped(cancel)) return flat_field(options.size);
      const auto& t = triangles[k];
      // Barycentric weights near (1/3, 1/3, 1/3): "a point near the centre".
      double w[3];
      for (double& weight : w) weight = 1 + 0.5 * (random.uniform() - 0.5);
      const double total = w[0] + w[1] + w[2];
      const Vertex &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
      Vertex p{(w[0] * a.x + w[1] * b.x + w[2] * c.x) / total, (w[0] * a.y + w[1] * b.y + w[2] * c.y) / total,
               (w[0] * a.z + w[1] * b.z + w[2] * c.z) / total + deviation * random.gaussian()};
      const auto index = std::uint32_t(vertices.size());
      vertices.push_back(p);
      next.push_back({t[0], t[1], index});
      next.push_back({t[1], t[2], index});
      next.push_back({t[2], t[0], index});
    }
    triangles = std::move(next);
  }
  Heightfield field = flat_field(options.size);
  const double last = options.size - 1;
  // Rows in parallel: each row takes the triangles whose y range covers it.
  std::vector<std::vector<std::uint32_t>> by_row(std::size_t(options.size));
  for (std::uint32_t i = 0; i < triangles.size(); ++i) {
    if ((i & 0xffff) == 0 && stopped(cancel)) return field;
    const auto& t = triangles[i];
    const double low = std::min({vertices[t[0]].y, vertices[t[1]].y, vertices[t[2]].y}) * last;
    const double high = std::max({vertices[t[0]].y, vertices[t[1]].y, vertices[t[2]].y}) * last;
    for (int y = int(std::ceil(low - 1e-9)); y <= int(std::floor(high + 1e-9)) && y < options.size; ++y)
      if (y >= 0) by_row[std::size_t(y)].push_back(i);
  }
  parallel_for(std::size_t(options.size), unsigned(threads), [&](std::size_t row) {
    if (stopped(cancel)) return;
    const double y = double(row) / last;
    float* out = field.heights.data() + row * std::size_t(options.size);
    for (std::uint32_t i : by_row[row]) {
      const auto& t = triangles[i];
      const Vertex &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
      const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
      if (area == 0) continue;
      // The row crosses the triangle between the edges' crossings.
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (const auto& [p, q] : {std::pair{&a, &b}, std::pair{&b, &c}, std::pair{&c, &a}}) {
        if (y < std::min(p->y, q->y) || y > std::max(p->y, q->y)) continue;
        const double x_low = p->y == q->y ? std::min(p->x, q->x) : p->x + (y - p->y) * (q->x - p->x) / (q->y - p->y);
        const double x_high = p->y == q->y ? std::max(p->x, q->x) : x_low;
        low = std::min(low, x_low);
        high = std::max(high, x_high);
      }
      if (!(low <= high)) continue;
      low *= last;
      high *= last;
      for (int x = std::max(0, int(std::ceil(low - 1e-6))); x <= int(std::floor(high + 1e-6)) && x < options.size;
           ++x) {
        const double px = x / last;
        const double wa = ((b.x - px) * (c.y - y) - (c.x - px) * (b.y - y)) / area;
        const double wb = ((c.x - px) * (a.y - y) - (a.x - px) * (c.y - y)) / area;
        const double wc = 1 - wa - wb;
        constexpr double inside = -1e-9;
        if (wa < inside || wb < inside || wc < inside) continue;
        out[x] = float(wa * a.z + wb * b.z + wc * c.z);
      }
    }
  });
  return field;
}

void normalize_heights(Heightfield& field) {
  const auto [low, high] = std::minmax_element(field.heights.begin(), field.heights.end());
  const double min = *low, range = double(*high) - double(*low);
  if (!(range > 0)) return;
  for (float& h : field.heights) h = float((double(h) - min) / range);
}

}  // namespace

Result<TerrainMethod> parse_terrain_method(std::string_view name) {
  if (name == "fbm") return TerrainMethod::fbm;
  if (name == "spectral") return TerrainMethod::spectral;
  if (name == "midpoint") return TerrainMethod::midpoint;
  if (name == "diamond-square") return TerrainMethod::diamond_square;
  if (name == "triangles") return TerrainMethod::triangles;
  return make_error("expected fbm, spectral, midpoint, diamond-square or triangles, got '" + std::string(name) + "'");
}

std::string terrain_method_name(TerrainMethod method) {
  switch (method) {
    case TerrainMethod::fbm: return "fbm";
    case TerrainMethod::spectral: return "spectral";
    case TerrainMethod::midpoint: return "midpoint";
    case TerrainMethod::diamond_square: return "diamond-square";
    case TerrainMethod::triangles: return "triangles";
  }
  return "fbm";
}

TerrainShape cone_shape(double peak, int resolution) {
  TerrainShape shape{{}, resolution, resolution};
  for (int j = 0; j < resolution; ++j)
    for (int i = 0; i < resolution; ++i) {
      const double dx = 2.0 * i / (resolution - 1) - 1, dy = 2.0 * j / (resolution - 1) - 1;
      shape.controls.push_back(peak * std::max(0.0, 1 - std::sqrt(dx * dx + dy * dy)));
    }
  return shape;
}

TerrainShape ridge_shape(double peak, int resolution) {
  TerrainShape shape{{}, resolution, resolution};
  for (int j = 0; j < resolution; ++j)
    for (int i = 0; i < resolution; ++i) {
      const double across = std::abs(double(i - j)) / (resolution - 1);  // 0 on the diagonal, 1 at two corners
      shape.controls.push_back(peak * std::max(0.0, 1 - 2 * across));
    }
  return shape;
}

std::optional<TerrainShape> named_shape(std::string_view name, double peak) {
  if (name == "none") return TerrainShape{};
  if (name == "cone") return cone_shape(peak);
  if (name == "ridge") return ridge_shape(peak);
  return std::nullopt;
}

Status validate_terrain_options(const TerrainOptions& o) {
  if (!(o.dimension > 2 && o.dimension < 3))
    return make_error("must be in (2, 3) (the surface dimension D = 3 - H), got " + number(o.dimension), "dimension");
  if (o.size < 2 || o.size > max_terrain_size)
    return make_error("must be in [2, " + std::to_string(max_terrain_size) + "] samples per side (" +
                          std::to_string(max_terrain_size) + "^2 floats is the memory limit), got " +
                          std::to_string(o.size),
                      "size");
  if (!(o.amplitude > 0) || !std::isfinite(o.amplitude) || o.amplitude > 1e12)
    return make_error("must be positive and at most 1e12, got " + number(o.amplitude), "amplitude");
  if (o.method == TerrainMethod::fbm) {
    if (!(o.frequency > 0) || o.frequency > 1e6)
      return make_error("must be in (0, 1e6] cycles per terrain width, got " + number(o.frequency), "frequency");
    if (!(o.lacunarity > 1) || o.lacunarity > 16)
      return make_error("must be in (1, 16], got " + number(o.lacunarity), "lacunarity");
    if (o.octaves < 0 || o.octaves > max_fbm_octaves)
      return make_error(
          "must be in [0, " + std::to_string(max_fbm_octaves) + "] (0: automatic), got " + std::to_string(o.octaves),
          "octaves");
  }
  const bool displaced = o.method == TerrainMethod::midpoint || o.method == TerrainMethod::diamond_square;
  if (o.tiled) {
    if (o.method != TerrainMethod::fbm && o.method != TerrainMethod::midpoint)
      return make_error("tiles that join need the fbm or midpoint method (" + terrain_method_name(o.method) +
                            " depends on samples beyond a tile's edge)",
                        "tile");
    if (!o.shape.controls.empty()) return make_error("a shape applies to one terrain, not to tiles", "tile");
    if (std::abs(o.tile_x) > (1 << 20) || std::abs(o.tile_y) > (1 << 20))
      return make_error("tile indices must be within +-2^20", "tile");
  }
  if (!o.shape.controls.empty()) {
    const TerrainShape& s = o.shape;
    if (s.columns < 2 || s.rows < 2 || std::size_t(s.columns) * std::size_t(s.rows) != s.controls.size() ||
        s.controls.size() > max_shape_controls)
      return make_error("needs a grid of at least 2 x 2 and at most " + std::to_string(max_shape_controls) +
                            " control heights, rows x columns of them",
                        "shape");
    for (double c : s.controls)
      if (!std::isfinite(c) || std::abs(c) > 1e12) return make_error("control heights must be finite", "shape");
    if (displaced) {
      const int intervals = s.columns - 1;
      if (s.rows != s.columns || (o.size - 1) % intervals != 0 ||
          !is_power_of_two(std::uint64_t((o.size - 1) / intervals)))
        return make_error(terrain_method_name(o.method) +
                              " refines a square shape of n x n controls, so the size must be (n - 1) 2^k + 1: with " +
                              std::to_string(s.columns) + " x " + std::to_string(s.rows) + " controls, e.g. " +
                              std::to_string(intervals * 64 + 1) + " or " + std::to_string(intervals * 128 + 1),
                          "size");
    }
  } else if (displaced && !is_power_of_two(std::uint64_t(o.size - 1))) {
    return make_error(
        terrain_method_name(o.method) + " needs a size of 2^k + 1 (e.g. 257, 513, 1025), got " + std::to_string(o.size),
        "size");
  }
  return {};
}

Result<Heightfield> generate_terrain(const TerrainOptions& options, int threads, const std::atomic<bool>* cancel) {
  GLINT_TRY(validate_terrain_options(options));
  if (stopped(cancel)) return make_error("cancelled");
  Heightfield field;
  switch (options.method) {
    case TerrainMethod::fbm:
      field = fbm_terrain(options, threads, cancel);
      add_shape(field, options.shape, threads);
      break;
    case TerrainMethod::spectral: {
      auto spectral = spectral_terrain(options, threads, cancel);
      if (!spectral) return spectral.error();
      field = std::move(*spectral);
      add_shape(field, options.shape, threads);
      break;
    }
    case TerrainMethod::midpoint: field = midpoint_terrain(options, threads, cancel); break;
    case TerrainMethod::diamond_square: field = diamond_square_terrain(options, threads, cancel); break;
    case TerrainMethod::triangles:
      field = course_triangle_terrain(options, threads, cancel);
      add_shape(field, options.shape, threads);
      break;
  }
  if (stopped(cancel)) return make_error("cancelled");
  if (options.normalize && !options.tiled) normalize_heights(field);
  return field;
}

float height_quantile(const Heightfield& field, double fraction) {
  if (field.heights.empty()) return 0;
  std::vector<float> sorted = field.heights;
  const auto last = sorted.size() - 1;
  const auto index = std::size_t(std::clamp(fraction, 0.0, 1.0) * double(last) + 0.5);
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(index), sorted.end());
  return sorted[index];
}

Heightfield flooded(const Heightfield& field, float sea_level) {
  Heightfield out = field;
  for (float& h : out.heights) h = std::max(h, sea_level);
  return out;
}

Image16 heightmap_image(const Heightfield& field, float low, float high) {
  Image16 image(field.width, field.height, 1);
  const float range = high > low ? high - low : 1.0f;
  for (std::size_t i = 0; i < field.heights.size(); ++i)
    image.samples[i] = to_unorm16((field.heights[i] - low) / range);
  return image;
}

Image16 heightmap_image(const Heightfield& field) {
  if (field.heights.empty()) return Image16(field.width, field.height, 1);
  const auto [lowest, highest] = std::minmax_element(field.heights.begin(), field.heights.end());
  return heightmap_image(field, *lowest, *highest);
}

}  // namespace glint::terrain
