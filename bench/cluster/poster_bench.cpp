// glint_bench_poster LOCATION WxH THREADS [BAND_ROWS]
//   One process. What a poster's band costs beyond its pixels, against the
//   bytes that broadcasting that part would send. The reference orbit is
//   computed once (as glint mandelbrot --poster does before broadcasting
//   it); then bands of 1, 2 and 4 rows from the middle of the WxH image are
//   rendered against it (the best of 3 each), with BLA and without. A band's
//   time is fitted as fixed + rows x per row; the fixed part with BLA less
//   the one without is what every band builds again from the orbit for BLA
//   (the BLA table, whose radii depend on the whole image's pixel spacing,
//   the restart table and its series, and the 16 x 16 sample that judges
//   BLA). A narrow image of the poster's height (16xH) leaves the fixed part
//   nearly alone; perf then splits it between build_bla's merges and the
//   rest. Prints those, the BLA table's bytes (its entries counted as
//   escape/perturbation.cpp's build_bla lays them out), and the fixed parts
//   paid over a whole poster of bands of BAND_ROWS rows (default: about 2
//   million pixels a band, as --poster). The orbit keeps the BLA table the
//   first band builds, so those fits measure bands after the first; an A/B
//   in user CPU time then renders 8 bands against the one orbit and each
//   against a copy of its own (the table built for every band, as before).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <glint/escape/decimal.h>
#include <glint/escape/extended_float.h>
#include <glint/escape/location.h>
#include <glint/escape/reference_orbit.h>

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double user_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec) + double(usage.ru_utime.tv_usec) * 1e-6;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one;
}

// build_bla's entries for an orbit of last index n: levels of n/2, n/4, ...
// entries (while the last has 2 or more), one per skip of 2^(k+1).
std::size_t bla_entries(std::size_t n) {
  if (n < 2) return 0;
  std::size_t total = 0, level = n / 2;
  total += level;
  while (level >= 2) {
    level /= 2;
    total += level;
  }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: glint_bench_poster LOCATION WxH THREADS [BAND_ROWS]\n");
    return 2;
  }
  auto location = glint::escape::read_location(argv[1]);
  if (!location) {
    std::fprintf(stderr, "%s\n", location.error().message().c_str());
    return 1;
  }
  glint::escape::EscapeParams params;
  params.view = location->view;
  params.max_iterations = location->iterations;
  params.smooth = true;
  params.wide_precision = glint::escape::WidePrecision::off;  // as posters render
  std::sscanf(argv[2], "%dx%d", &params.width, &params.height);
  params.threads = static_cast<unsigned>(std::atoi(argv[3]));
  const long band_rows =
      argc > 4 ? std::atol(argv[4]) : std::clamp((1L << 21) / params.width, 1L, static_cast<long>(params.height));
  std::printf("%s %dx%d, %u thread(s), load %s\n", argv[1], params.width, params.height, params.threads,
              load_average().c_str());

  auto t = Clock::now();
  auto orbit = glint::escape::compute_reference_orbit(params);
  const double orbit_s = seconds_since(t);
  if (!orbit) {
    std::fprintf(stderr, "%s\n", orbit.error().message().c_str());
    return 1;
  }
  const std::size_t orbit_bytes = glint::escape::serialize_reference_orbit(*orbit).size();
  std::printf("orbit: %zu iterations at %ld bits: %.2f s, %zu bytes\n", orbit->length(), orbit->precision_bits(),
              orbit_s, orbit_bytes);

  // A band's time, fixed + rows x per row, fitted to bands of 1 and 4 rows.
  struct Fit {
    double fixed = 0, per_row = 0;
  };
  auto fit = [&](const glint::escape::EscapeParams& p, const char* label) -> glint::Result<Fit> {
    double best[5] = {};
    for (int rows : {1, 2, 4}) {
      best[rows] = 1e300;
      for (int rep = 0; rep < 3; ++rep) {
        const auto start = Clock::now();
        auto band = glint::escape::render_escape_rows(p, *orbit, p.height / 2, rows);
        if (!band) return band.error();
        best[rows] = std::min(best[rows], seconds_since(start));
      }
      std::printf("%s: band of %d row(s): %.3f s\n", label, rows, best[rows]);
    }
    Fit f;
    f.per_row = (best[4] - best[1]) / 3;
    f.fixed = std::max(0.0, best[1] - f.per_row);
    return f;
  };
  auto with_bla = fit(params, "BLA");
  glint::escape::EscapeParams plain = params;
  plain.use_bla = false;
  auto without_bla = fit(plain, "no BLA");
  if (!with_bla || !without_bla) {
    std::fprintf(stderr, "%s\n", (with_bla ? without_bla.error() : with_bla.error()).message().c_str());
    return 1;
  }
  // A/B, user CPU time: 8 bands of 1 row rendered against the one orbit
  // (its BLA table built by the first band that needs it and kept: what each
  // rank of --poster does now) and each against a copy of its own, made
  // beforehand (the table built again for every band, as before the table
  // was kept), alternately 3 times, the best of each.
  auto band_cpu = [&](bool kept) -> glint::Result<double> {
    constexpr int band_count = 8;
    std::vector<glint::escape::ReferenceOrbit> copies;
    for (int b = 0; b < band_count; ++b) {
      auto copy = glint::escape::deserialize_reference_orbit(glint::escape::serialize_reference_orbit(*orbit));
      if (!copy) return copy.error();
      copies.push_back(kept ? *orbit : *copy);
    }
    const double start = user_seconds();
    for (int b = 0; b < band_count; ++b) {
      auto band = glint::escape::render_escape_rows(params, copies[std::size_t(b)], params.height / 4 + b, 1);
      if (!band) return band.error();
    }
    return user_seconds() - start;
  };
  double kept_best = 1e300, rebuilt_best = 1e300;
  for (int rep = 0; rep < 3; ++rep) {
    auto kept = band_cpu(true);
    auto rebuilt = band_cpu(false);
    if (!kept || !rebuilt) {
      std::fprintf(stderr, "%s\n", (kept ? rebuilt.error() : kept.error()).message().c_str());
      return 1;
    }
    kept_best = std::min(kept_best, *kept);
    rebuilt_best = std::min(rebuilt_best, *rebuilt);
  }
  std::printf("8 bands of 1 row, user CPU: table kept %.3f s, table built per band %.3f s: %.3f s a band saved\n",
              kept_best, rebuilt_best, (rebuilt_best - kept_best) / 8);

  const double fixed = with_bla->fixed, per_row = with_bla->per_row;
  const double bla_fixed = std::max(0.0, with_bla->fixed - without_bla->fixed);
  // Past zoom 1e290 the table is kept in FloatExp (and a copy in doubles,
  // scaled, made from it); above, in doubles: 9 numbers an entry, and the
  // index of each orbit step's first entry.
  const double log10_spacing = std::log10(4.0 / params.height) - *glint::escape::log10_of_decimal(params.view.zoom, "zoom");
  const bool extended = log10_spacing < -290;
  const std::size_t entries = bla_entries(orbit->length());
  const std::size_t entry_bytes = 9 * (extended ? sizeof(glint::escape::FloatExp) : sizeof(double));
  const std::size_t table_bytes = entries * entry_bytes + 4 * (orbit->length() + 2);
  const double bands = std::ceil(static_cast<double>(params.height) / static_cast<double>(band_rows));
  std::printf("per band: %.3f s fixed, of which %.3f s BLA's (table, restarts, the 16 x 16 sample that judges it; "
              "%.3f s fixed without BLA), %.4f s per row of %d pixels\n",
              fixed, bla_fixed, without_bla->fixed, per_row, params.width);
  std::printf("BLA table: %zu entries of %zu bytes (%s), %zu bytes with its index; %.1f per orbit byte\n", entries,
              entry_bytes, extended ? "FloatExp" : "double", table_bytes,
              static_cast<double>(table_bytes) / static_cast<double>(orbit_bytes));
  std::printf("poster of %.0f bands of %ld rows: BLA's fixed part %.1f s in all, all fixed parts %.1f s (%.1f%% of "
              "%.1f s of bands), load %s\n",
              bands, band_rows, bands * bla_fixed, bands * fixed, 100.0 * fixed / (fixed + per_row * static_cast<double>(band_rows)),
              bands * (fixed + per_row * static_cast<double>(band_rows)), load_average().c_str());
  return 0;
}
