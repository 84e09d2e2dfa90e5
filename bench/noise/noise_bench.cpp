// 8-octave fBm throughput: glint's SIMD simplex fBm against FastNoise2's
// FractalFBm over Simplex (when built with -DGLINT_FASTNOISE2_DIR=...; see
// build_fastnoise2.sh) and libnoise's noise::module::Perlin, on the same grids
// in one run:
//   2D: a 4096 x 4096 grid, step 1/256 (glint: fbm_grid_2d; FastNoise2:
//       GenUniformGrid2D; libnoise: GetValue(x, y, 0), as it has only 3D noise);
//   3D: a 256^3 grid, step 1/64 (glint: fbm_grid_3d; FastNoise2:
//       GenUniformGrid3D; libnoise: GetValue(x, y, z)).
// Every library: 8 octaves, lacunarity 2, gain (persistence) 0.5, frequency 1
// (FastNoise2's Simplex scale 1), weighted strength 0; libnoise at standard
// quality. Work is split into the same blocks for every library (64 rows in 2D,
// one 256 x 256 slice in 3D) and handed to glint::parallel_for, on 1 and then
// 2 threads. libnoise runs on a subset (--libnoise-share, default 1/16 of the
// blocks) and its rate is that subset's samples over its time.
//
//   glint_bench_noise [--reps 5] [--libnoise-share 16] [--threads N]   (default: 1, then 2)
//
// glint and each peer run alternately, --reps times each; the figures are the
// medians, wall clock and per CPU second (the process's user + system time,
// which only counts the time the threads ran: the machine may be shared). The
// load average is printed beside every pair. After the timings each output's
// range, mean |value| and count of zeros show that all of it was computed.

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <libnoise/noise.h>

#if GLINT_BENCH_FASTNOISE2
#include <FastNoise/FastNoise.h>
#endif

#include <glint/core/parallel.h>
#include <glint/terrain/noise.h>

namespace {

constexpr int grid_2d = 4096;
constexpr int grid_3d = 256;
constexpr int rows_per_block_2d = 64;
constexpr double step_2d = 1.0 / 256.0;  // 16 first-octave cycles across the 2D grid
constexpr double step_3d = 1.0 / 64.0;   // 4 across the 3D grid
constexpr int octaves = 8;
constexpr std::size_t slice_3d = static_cast<std::size_t>(grid_3d) * grid_3d;

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
}

std::string load_average() {
  std::FILE* file = std::fopen("/proc/loadavg", "r");
  if (file == nullptr) return "unknown";
  char text[128] = {};
  const bool read = std::fgets(text, sizeof text, file) != nullptr;
  std::fclose(file);
  std::string line = read ? text : "unknown";
  const std::size_t third_space = line.find(' ', line.find(' ', line.find(' ') + 1) + 1);
  return line.substr(0, third_space);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Workload {
  const char* name;
  std::size_t samples;
  std::function<void()> run;
};

struct Rates {
  double wall = 0;  // millions of samples per second, median
  double cpu = 0;   // per CPU second, median
};

// Runs the workloads in turn, reps rounds, and returns each one's median rates.
std::vector<Rates> alternate(const std::vector<Workload>& workloads, int reps) {
  std::vector<std::vector<double>> wall(workloads.size()), cpu(workloads.size());
  for (int r = 0; r < reps; ++r)
    for (std::size_t w = 0; w < workloads.size(); ++w) {
      const double cpu_start = cpu_seconds();
      const auto start = std::chrono::steady_clock::now();
      workloads[w].run();
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double cpu_used = std::max(cpu_seconds() - cpu_start, 1e-6);
      const auto samples = static_cast<double>(workloads[w].samples);
      wall[w].push_back(samples / seconds / 1e6);
      cpu[w].push_back(samples / cpu_used / 1e6);
    }
  std::vector<Rates> rates;
  for (std::size_t w = 0; w < workloads.size(); ++w) rates.push_back({median(wall[w]), median(cpu[w])});
  return rates;
}

void report(const char* what, unsigned threads, const std::vector<Workload>& workloads, const std::vector<Rates>& rates,
            const std::string& load_before) {
  std::printf("%s, %u thread%s (load %s -> %s)\n", what, threads, threads == 1 ? "" : "s", load_before.c_str(),
              load_average().c_str());
  for (std::size_t w = 0; w < workloads.size(); ++w) {
    std::printf("  %-10s %7.1f M/s wall, %7.1f M per CPU second", workloads[w].name, rates[w].wall, rates[w].cpu);
    if (w > 0)
      std::printf("   glint / %s: %5.2fx wall, %5.2fx per CPU second", workloads[w].name,
                  rates[0].wall / rates[w].wall, rates[0].cpu / rates[w].cpu);
    std::printf("\n");
  }
}

// Range, mean |value| and zero count: an output left partly uncomputed shows here.
void describe(const char* name, const std::vector<float>& v) {
  float low = v.empty() ? 0.0f : v[0], high = low;
  double sum_abs = 0;
  std::size_t zeros = 0;
  for (float x : v) {
    low = std::min(low, x);
    high = std::max(high, x);
    sum_abs += std::fabs(x);
    zeros += x == 0.0f;
  }
  std::printf("  %-22s %10zu samples, range [%.4f, %.4f], mean |v| %.4f, zeros %zu\n", name, v.size(), low, high,
              sum_abs / static_cast<double>(std::max<std::size_t>(v.size(), 1)), zeros);
}

noise::module::Perlin make_perlin() {
  noise::module::Perlin perlin;
  perlin.SetOctaveCount(octaves);
  perlin.SetFrequency(1.0);
  perlin.SetLacunarity(2.0);
  perlin.SetPersistence(0.5);
  perlin.SetNoiseQuality(noise::QUALITY_STD);
  perlin.SetSeed(1);
  return perlin;
}

#if GLINT_BENCH_FASTNOISE2
FastNoise::SmartNode<FastNoise::FractalFBm> make_fastnoise2_fbm() {
  auto simplex = FastNoise::New<FastNoise::Simplex>();
  simplex->SetScale(1.0f);  // frequency 1
  auto fbm = FastNoise::New<FastNoise::FractalFBm>();
  fbm->SetSource(simplex);
  fbm->SetOctaveCount(octaves);
  fbm->SetLacunarity(2.0f);
  fbm->SetGain(0.5f);
  fbm->SetWeightedStrength(0.0f);
  return fbm;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  int libnoise_share = 16;
  std::vector<unsigned> thread_counts{1, 2};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--reps" && i + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--libnoise-share" && i + 1 < argc) {
      libnoise_share = std::clamp(std::atoi(argv[++i]), 1, 64);
    } else if (arg == "--threads" && i + 1 < argc) {
      thread_counts = {static_cast<unsigned>(std::clamp(std::atoi(argv[++i]), 1, 64))};
    } else {
      std::fprintf(stderr, "usage: glint_bench_noise [--reps N] [--libnoise-share K] [--threads N]\n");
      return 2;
    }
  }
  const glint::terrain::FbmOptions options;  // 8 octaves, lacunarity 2, gain 0.5, frequency 1, seed 1
  const noise::module::Perlin perlin = make_perlin();
  std::printf("glint kernel %s", glint::terrain::fbm_kernel_target());
#if GLINT_BENCH_FASTNOISE2
  const auto fastnoise2 = make_fastnoise2_fbm();
  std::printf(", FastNoise2 %s feature set %s", FASTNOISE2_VERSION,
              FastSIMD::GetFeatureSetString(fastnoise2->GetActiveFeatureSet()));
#else
  std::printf(", FastNoise2 not built in (configure with -DGLINT_FASTNOISE2_DIR=...)");
#endif
  std::printf("; medians of %d alternating runs; libnoise on 1/%d of the blocks\n", reps, libnoise_share);

  const int blocks_2d = grid_2d / rows_per_block_2d;
  const std::size_t block_2d = static_cast<std::size_t>(grid_2d) * rows_per_block_2d;
  std::vector<float> glint_2d(static_cast<std::size_t>(grid_2d) * grid_2d), glint_3d(slice_3d * grid_3d);
  std::vector<float> libnoise_2d(block_2d * static_cast<std::size_t>(blocks_2d / libnoise_share));
  std::vector<float> libnoise_3d(slice_3d * static_cast<std::size_t>(grid_3d / libnoise_share));
#if GLINT_BENCH_FASTNOISE2
  std::vector<float> fastnoise2_2d(glint_2d.size()), fastnoise2_3d(glint_3d.size());
#endif

  for (const unsigned threads : thread_counts) {
    std::vector<Workload> work_2d{
        {"glint", glint_2d.size(),
         [&] {
           glint::parallel_for(blocks_2d, threads, [&](std::size_t block) {
             const std::size_t row = block * rows_per_block_2d;
             glint::terrain::fbm_grid_2d(options, 0.0, static_cast<double>(row) * step_2d, step_2d, grid_2d,
                                         rows_per_block_2d, std::span<float>(glint_2d).subspan(row * grid_2d, block_2d),
                                         1);
           });
         }},
#if GLINT_BENCH_FASTNOISE2
        {"FastNoise2", fastnoise2_2d.size(),
         [&] {
           glint::parallel_for(blocks_2d, threads, [&](std::size_t block) {
             const std::size_t row = block * rows_per_block_2d;
             fastnoise2->GenUniformGrid2D(fastnoise2_2d.data() + row * grid_2d, 0.0f,
                                          static_cast<float>(static_cast<double>(row) * step_2d), grid_2d,
                                          rows_per_block_2d, static_cast<float>(step_2d),
                                          static_cast<float>(step_2d), 1);
           });
         }},
#endif
        {"libnoise", libnoise_2d.size(),
         [&] {
           glint::parallel_for(libnoise_2d.size() / block_2d, threads, [&](std::size_t block) {
             for (std::size_t i = 0; i < block_2d; ++i) {
               const std::size_t row = block * rows_per_block_2d + i / grid_2d;
               const std::size_t column = i % grid_2d;
               libnoise_2d[block * block_2d + i] = static_cast<float>(perlin.GetValue(
                   static_cast<double>(column) * step_2d, static_cast<double>(row) * step_2d, 0.0));
             }
           });
         }},
    };
    std::string load = load_average();
    report("2D 4096^2 8-octave fBm", threads, work_2d, alternate(work_2d, reps), load);

    std::vector<Workload> work_3d{
        {"glint", glint_3d.size(),
         [&] {
           glint::parallel_for(grid_3d, threads, [&](std::size_t layer) {
             glint::terrain::fbm_grid_3d(options, 0.0, 0.0, static_cast<double>(layer) * step_3d, step_3d, grid_3d,
                                         grid_3d, 1, std::span<float>(glint_3d).subspan(layer * slice_3d, slice_3d), 1);
           });
         }},
#if GLINT_BENCH_FASTNOISE2
        {"FastNoise2", fastnoise2_3d.size(),
         [&] {
           glint::parallel_for(grid_3d, threads, [&](std::size_t layer) {
             fastnoise2->GenUniformGrid3D(fastnoise2_3d.data() + layer * slice_3d, 0.0f, 0.0f,
                                          static_cast<float>(static_cast<double>(layer) * step_3d), grid_3d, grid_3d,
                                          1, static_cast<float>(step_3d), static_cast<float>(step_3d),
                                          static_cast<float>(step_3d), 1);
           });
         }},
#endif
        {"libnoise", libnoise_3d.size(),
         [&] {
           glint::parallel_for(libnoise_3d.size() / slice_3d, threads, [&](std::size_t layer) {
             for (std::size_t i = 0; i < slice_3d; ++i)
               libnoise_3d[layer * slice_3d + i] = static_cast<float>(
                   perlin.GetValue(static_cast<double>(i % grid_3d) * step_3d,
                                   static_cast<double>(i / grid_3d) * step_3d, static_cast<double>(layer) * step_3d));
           });
         }},
    };
    load = load_average();
    report("3D 256^3 8-octave fBm", threads, work_3d, alternate(work_3d, reps), load);
  }
  std::printf("outputs:\n");
  describe("glint 2D", glint_2d);
  describe("glint 3D", glint_3d);
#if GLINT_BENCH_FASTNOISE2
  describe("FastNoise2 2D", fastnoise2_2d);
  describe("FastNoise2 3D", fastnoise2_3d);
#endif
  describe("libnoise 2D (subset)", libnoise_2d);
  describe("libnoise 3D (subset)", libnoise_3d);
  return 0;
}
