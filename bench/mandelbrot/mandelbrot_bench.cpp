// glint_bench_mandelbrot [--size N] [--only NAME] [--threads T]
// glint_bench_mandelbrot --fraktaler3 BINARY [--wisdom TUNED] [--glint CLI] [--rounds R] [--peer-timeout S] [--only NAME]
//
// Renders every location in ../shared/mandelbrot at 1024 x 1024 with its own
// maximum iterations and prints wall time, iterations per second (skipped
// iterations counted as done), the share skipped by BLA, and the ratio to the
// published Kalles Fraktaler 2.12 time and to the target (a tenth of it).
// Then two shallow views, the whole set and a 1e-6 view at 10^4 iterations,
// in iterations per second against a plain double loop on one core (the
// peer, run here on the same pixels), with interior detection off so that
// every counted iteration was computed.
//
// With --fraktaler3, the deep locations instead, each rendered alternately by
// glint and by Fraktaler-3 (fraktaler3.cpp), with the ratio of their times.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <glint/escape/decimal.h>
#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>

#include "fraktaler3.h"

namespace {

using namespace glint::escape;
using Clock = std::chrono::steady_clock;

struct Published {
  const char* file;
  double kf_seconds;  // Kalles Fraktaler 2.12, 1024 x 1024 (../shared/mandelbrot/README.md); 0: none
};

constexpr Published locations[] = {
    {"1e14.txt", 7.6},   {"1e50.txt", 29.5},    {"5e113.txt", 10.6}, {"5e227.txt", 268.0},
    {"4e533.txt", 22.0}, {"1e1086.txt", 274.0}, {"flake.txt", 0.0},
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The peer for shallow views: the plain loop, one core, in doubles.
double plain_loop_rate(const EscapeParams& p, std::uint64_t& iterations) {
  const double s = 4.0 / (std::stod(p.view.zoom) * p.height);
  const double re = std::stod(p.view.re), im = std::stod(p.view.im);
  iterations = 0;
  std::uint64_t checksum = 0;
  const auto start = Clock::now();
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const double cx = re + (x + 0.5 - p.width / 2.0) * s, cy = im + (p.height / 2.0 - y - 0.5) * s;
      double zx = 0, zy = 0;
      std::uint32_t n = 0;
      while (n < p.max_iterations && zx * zx + zy * zy <= 4.0) {
        const double t = zx * zx - zy * zy + cx;
        zy = 2 * zx * zy + cy;
        zx = t;
        ++n;
      }
      iterations += n;
      checksum += n;
    }
  }
  const double elapsed = seconds_since(start);
  if (checksum == 1) std::printf(" ");  // keeps the loop from being optimised away
  return static_cast<double>(iterations) / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  int size = 1024;
  unsigned threads = 0;
  std::string only, counts_file;
  WidePrecision wide = WidePrecision::automatic;
  glint::bench::Fraktaler3Options peer;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--size") == 0)
      size = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--fraktaler3") == 0)
      peer.binary = argv[i + 1];
    else if (std::strcmp(argv[i], "--glint") == 0)
      peer.glint_cli = argv[i + 1];
    else if (std::strcmp(argv[i], "--wisdom") == 0)
      peer.tuned_wisdom = argv[i + 1];
    else if (std::strcmp(argv[i], "--rounds") == 0)
      peer.rounds = std::max(1, std::atoi(argv[i + 1]));
    else if (std::strcmp(argv[i], "--peer-timeout") == 0)
      peer.timeout_seconds = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--only") == 0)
      only = argv[i + 1];
    else if (std::strcmp(argv[i], "--counts") == 0)  // each location's counts, uint32 row by row, to FILE.LOCATION
      counts_file = argv[i + 1];
    else if (std::strcmp(argv[i], "--threads") == 0)
      threads = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (std::strcmp(argv[i], "--wide-precision") == 0)  // auto (default), off or sensitive
      wide = std::strcmp(argv[i + 1], "off") == 0         ? WidePrecision::off
             : std::strcmp(argv[i + 1], "sensitive") == 0 ? WidePrecision::sensitive_pixels
                                                          : WidePrecision::automatic;
  }
  if (!peer.binary.empty()) {
    peer.locations = std::string(GLINT_SOURCE_DIR) + "/../shared/mandelbrot";
    peer.only = only;
    peer.size = size;
    return glint::bench::compare_with_fraktaler3(peer);
  }
  std::printf("glint escape-time benchmark, %dx%d, threads %u (0 = all)\n\n", size, size, threads);
  std::printf("%-11s %9s %8s %8s %12s %8s %9s %9s %9s\n", "location", "zoom", "iters", "time s", "iter/s", "skipped",
              "KF 2.12 s", "vs KF", "vs target");
  for (const Published& loc : locations) {
    if (!only.empty() && only != loc.file) continue;
    auto location = read_location(std::string(GLINT_SOURCE_DIR) + "/../shared/mandelbrot/" + loc.file);
    if (!location) {
      std::printf("%s: %s\n", loc.file, location.error().message().c_str());
      return 1;
    }
    EscapeParams p;
    p.view = location->view;
    p.width = p.height = size;
    p.max_iterations = location->iterations;
    p.threads = threads;
    p.wide_precision = wide;
    const auto start = Clock::now();
    auto field = render_escape_time(p);
    const double elapsed = seconds_since(start);
    if (!field) {
      std::printf("%s: %s\n", loc.file, field.error().message().c_str());
      return 1;
    }
    const double rate = static_cast<double>(field->stats.iterations) / elapsed;
    const double skipped = 100.0 * static_cast<double>(field->stats.skipped) /
                           static_cast<double>(std::max<std::uint64_t>(1, field->stats.iterations));
    char kf[32] = "-", vs_kf[32] = "-", vs_target[32] = "-";
    if (loc.kf_seconds > 0) {
      std::snprintf(kf, sizeof kf, "%.1f", loc.kf_seconds);
      std::snprintf(vs_kf, sizeof vs_kf, "%.2fx", loc.kf_seconds / elapsed);
      std::snprintf(vs_target, sizeof vs_target, "%.2fx", loc.kf_seconds / 10.0 / elapsed);
    }
    const double log10_zoom = *log10_of_decimal(p.view.zoom, "zoom");
    char zoom[32];
    std::snprintf(zoom, sizeof zoom, "%.2fe%.0f", std::pow(10.0, log10_zoom - std::floor(log10_zoom)),
                  std::floor(log10_zoom));
    std::printf("%-11s %9s %8u %8.2f %12.3g %7.2f%% %9s %9s %9s\n", loc.file, zoom, p.max_iterations, elapsed, rate,
                skipped, kf, vs_kf, vs_target);
    const double pixels = static_cast<double>(size) * size;
    std::printf(
        "            per pixel: %.0f iterations, %.0f steps, %.0f BLA steps (%.0f quadratic, %.0f cubic, %.1f series; "
        "%.0f iterations each), %.1f rebases, %.1f exits from the kernel; "
        "reference %zu iterations; %llu of %llu sensitive pixels again at 106 bits\n",
        static_cast<double>(field->stats.iterations) / pixels,
        static_cast<double>(field->stats.perturbation_steps) / pixels,
        static_cast<double>(field->stats.bla_steps) / pixels,
        static_cast<double>(field->stats.quadratic_steps) / pixels,
        static_cast<double>(field->stats.cubic_steps) / pixels,
        static_cast<double>(field->stats.series_steps) / pixels,
        static_cast<double>(field->stats.skipped) /
            static_cast<double>(std::max<std::uint64_t>(1, field->stats.bla_steps)),
        static_cast<double>(field->stats.rebases) / pixels, static_cast<double>(field->stats.kernel_exits) / pixels,
        field->stats.reference_length, static_cast<unsigned long long>(field->stats.wide_pixels),
        static_cast<unsigned long long>(field->stats.sensitive_pixels));
    std::fflush(stdout);
    if (!counts_file.empty()) {
      std::FILE* out = std::fopen((counts_file + "." + loc.file).c_str(), "wb");
      if (out == nullptr ||
          std::fwrite(field->counts.data(), sizeof field->counts[0], field->counts.size(), out) != field->counts.size())
        std::printf("%s: cannot write the counts\n", counts_file.c_str());
      if (out != nullptr) std::fclose(out);
    }
  }
  if (!only.empty() && only != "shallow") return 0;

  std::printf("\n%-22s %10s %8s %12s %14s %8s\n", "shallow view", "iters", "time s", "iter/s", "plain 1 core", "ratio");
  struct Shallow {
    const char* name;
    View view;
    std::uint32_t iterations;
  };
  const Shallow shallow[] = {
      {"whole set", View{"-0.75", "0", "1"}, 10000},
      {"1e-6 seahorse valley", View{"-0.743643887037151", "0.131825904205330", "1e6"}, 10000},
  };
  for (const Shallow& view : shallow) {
    EscapeParams p;
    p.view = view.view;
    p.width = p.height = size;
    p.max_iterations = view.iterations;
    p.threads = threads;
    p.interior_detection = false;
    const auto start = Clock::now();
    auto field = render_escape_time(p);
    const double elapsed = seconds_since(start);
    if (!field) return 1;
    const double rate = static_cast<double>(field->stats.iterations) / elapsed;
    std::uint64_t plain_iterations = 0;
    const double plain = plain_loop_rate(p, plain_iterations);
    std::printf("%-22s %10.3g %8.2f %12.3g %14.3g %7.1fx\n", view.name, static_cast<double>(field->stats.iterations),
                elapsed, rate, plain, rate / plain);
    if (plain_iterations != field->stats.iterations)
      std::printf("  (iteration totals differ: %llu plain)\n", static_cast<unsigned long long>(plain_iterations));
    std::fflush(stdout);
  }
  return 0;
}
