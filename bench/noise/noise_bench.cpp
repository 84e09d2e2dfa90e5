// 8-octave fBm throughput: glint's SIMD simplex fBm against libnoise's
// noise::module::Perlin (octaves 8, lacunarity 2, persistence 0.5, standard
// quality) on the same grids in one run, on 1 and 2 threads:
//   2D: a 4096 x 4096 grid (glint: fbm_grid_2d; libnoise: GetValue(x, y, 0),
//       as libnoise has only 3D noise);
//   3D: a 256^3 grid, as 256 slices of 256 x 256 points passed to the batch
//       fbm_3d (each slice's z coordinates are filled inside the timed loop).
// libnoise runs on a subset (--libnoise-share, default 1/16 of the rows or
// slices) and its rate is that subset's samples over its time.
//
//   glint_bench_noise [--reps 5] [--libnoise-share 16]
//
// prints samples per second (best of the repetitions, wall clock) and the
// ratios, and the load average before and after: the machine may be shared,
// so the rate per CPU second (the process's user + system time) is printed
// beside the wall-clock one.

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <libnoise/noise.h>

#include <glint/core/parallel.h>
#include <glint/terrain/noise.h>

namespace {

constexpr int grid_2d = 4096;
constexpr int grid_3d = 256;
constexpr double step_2d = 1.0 / 256.0;  // 16 first-octave cycles across the 2D grid
constexpr double step_3d = 1.0 / 64.0;   // 4 across the 3D grid

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
}

struct Timing {
  double wall = 1e300;  // best of the repetitions
  double cpu = 1e300;   // CPU seconds of that best repetition
};

Timing time_of(const std::function<void()>& work, int reps) {
  Timing best;
  for (int r = 0; r < reps; ++r) {
    const double cpu_start = cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    work();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (wall < best.wall) best = {wall, cpu_seconds() - cpu_start};
  }
  return best;
}

std::string load_average() {
  std::FILE* file = std::fopen("/proc/loadavg", "r");
  if (file == nullptr) return "unknown";
  char text[128] = {};
  const bool read = std::fgets(text, sizeof text, file) != nullptr;
  std::fclose(file);
  std::string line = read ? text : "unknown";
  if (!line.empty() && line.back() == '\n') line.pop_back();
  return line;
}

void report(const char* what, std::size_t glint_samples, Timing glint, std::size_t libnoise_samples, Timing libnoise) {
  const double g = static_cast<double>(glint_samples), l = static_cast<double>(libnoise_samples);
  std::printf("  %s glint %6.1f M/s, libnoise %5.2f M/s: ratio %5.1fx | per CPU second: %6.1f M, %5.2f M: %5.1fx\n",
              what, g / glint.wall / 1e6, l / libnoise.wall / 1e6, (g / glint.wall) / (l / libnoise.wall),
              g / glint.cpu / 1e6, l / libnoise.cpu / 1e6, (g / glint.cpu) / (l / libnoise.cpu));
}

noise::module::Perlin make_perlin() {
  noise::module::Perlin perlin;
  perlin.SetOctaveCount(8);
  perlin.SetFrequency(1.0);
  perlin.SetLacunarity(2.0);
  perlin.SetPersistence(0.5);
  perlin.SetNoiseQuality(noise::QUALITY_STD);
  perlin.SetSeed(1);
  return perlin;
}

double checksum(const std::vector<float>& v) {
  double sum = 0;
  for (float x : v) sum += x;
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  int libnoise_share = 16;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--reps" && i + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--libnoise-share" && i + 1 < argc) {
      libnoise_share = std::clamp(std::atoi(argv[++i]), 1, 256);
    } else {
      std::fprintf(stderr, "usage: glint_bench_noise [--reps N] [--libnoise-share K]\n");
      return 2;
    }
  }
  glint::terrain::FbmOptions options;  // 8 octaves, lacunarity 2, gain 0.5, frequency 1
  const noise::module::Perlin perlin = make_perlin();
  std::printf("glint kernel: %s; best of %d runs; libnoise on 1/%d of the rows or slices; load average %s\n",
              glint::terrain::fbm_kernel_target(), reps, libnoise_share, load_average().c_str());

  // 2D.
  std::vector<float> grid(static_cast<std::size_t>(grid_2d) * grid_2d);
  std::vector<float> libnoise_rows(grid.size() / libnoise_share);
  const int libnoise_row_count = grid_2d / libnoise_share;
  // 3D.
  const std::size_t slice = static_cast<std::size_t>(grid_3d) * grid_3d;
  std::vector<float> slice_x(slice), slice_y(slice);
  for (int j = 0; j < grid_3d; ++j)
    for (int i = 0; i < grid_3d; ++i) {
      slice_x[j * grid_3d + i] = static_cast<float>(i * step_3d);
      slice_y[j * grid_3d + i] = static_cast<float>(j * step_3d);
    }
  std::vector<float> volume(slice * grid_3d);
  const int libnoise_slice_count = grid_3d / libnoise_share;
  std::vector<float> libnoise_volume(slice * libnoise_slice_count);

  for (unsigned threads : {1u, 2u}) {
    const int t = static_cast<int>(threads);
    const Timing glint_2d =
        time_of([&] { glint::terrain::fbm_grid_2d(options, 0, 0, step_2d, grid_2d, grid_2d, grid, t); }, reps);
    const Timing libnoise_2d = time_of(
        [&] {
          glint::parallel_for(static_cast<std::size_t>(libnoise_row_count), threads, [&](std::size_t row) {
            const double y = static_cast<double>(row) * step_2d;
            for (int column = 0; column < grid_2d; ++column)
              libnoise_rows[row * grid_2d + column] = static_cast<float>(perlin.GetValue(column * step_2d, y, 0.0));
          });
        },
        reps);
    const Timing glint_3d = time_of(
        [&] {
          glint::parallel_for(grid_3d, threads, [&](std::size_t k) {
            thread_local std::vector<float> z;
            z.assign(slice, static_cast<float>(static_cast<double>(k) * step_3d));
            glint::terrain::fbm_3d(options, slice_x, slice_y, z, std::span<float>(volume).subspan(k * slice, slice));
          });
        },
        reps);
    const Timing libnoise_3d = time_of(
        [&] {
          glint::parallel_for(static_cast<std::size_t>(libnoise_slice_count), threads, [&](std::size_t k) {
            const double z = static_cast<double>(k) * step_3d;
            for (std::size_t p = 0; p < slice; ++p)
              libnoise_volume[k * slice + p] = static_cast<float>(perlin.GetValue(slice_x[p], slice_y[p], z));
          });
        },
        reps);
    std::printf("%u thread%s\n", threads, threads == 1 ? "" : "s");
    report("2D 4096x4096 8-octave fBm:", grid.size(), glint_2d, libnoise_rows.size(), libnoise_2d);
    report("3D 256^3     8-octave fBm:", volume.size(), glint_3d, libnoise_volume.size(), libnoise_3d);
  }
  std::printf("load average after: %s\n", load_average().c_str());
  std::printf("checksums %.3f %.3f %.3f %.3f\n", checksum(grid), checksum(libnoise_rows), checksum(volume),
              checksum(libnoise_volume));
  return 0;
}
