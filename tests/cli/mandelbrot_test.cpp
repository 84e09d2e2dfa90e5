// glint mandelbrot / glint julia end to end: outputs, location files, zoom
// sequences, determinism across thread counts, Ctrl-C and bad input.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <glint/core/png.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

bool exists(const std::string& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0;
}

std::string location_file(const std::string& file) { return source_dir() + "/tests/data/mandelbrot/" + file; }

// The uint32 values of a (rows, columns) .npy written by glint.
std::vector<std::uint32_t> read_npy(const std::string& path, std::string& header) {
  const std::string bytes = read_bytes(path);
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) return {};
  const std::size_t header_length =
      static_cast<unsigned char>(bytes[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  header = bytes.substr(10, header_length);
  std::vector<std::uint32_t> values((bytes.size() - 10 - header_length) / 4);
  std::memcpy(values.data(), bytes.data() + 10 + header_length, values.size() * 4);
  return values;
}

TEST(MandelbrotCli, WritesPngAndCountsOfThePlainLoop) {
  const std::string png = scratch_path("mandel_cli.png"), npy = scratch_path("mandel_cli.npy");
  std::remove(png.c_str());
  std::remove(npy.c_str());
  CliRun run = run_glint({"mandelbrot", "--re", "-0.5", "--im", "0.25", "--zoom", "1.25", "--size", "40x30",
                          "--iterations", "100", "-o", png, "--counts", npy});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_EQ(run.err, "");  // standard error is not a terminal: no progress bar
  auto image = read_png(png);
  ASSERT_TRUE(image.ok());
  const auto& rgb = std::get<Image8>(*image);
  EXPECT_EQ(rgb.width, 40);
  EXPECT_EQ(rgb.height, 30);
  std::string header;
  const auto counts = read_npy(npy, header);
  EXPECT_NE(header.find("'descr': '<u4'"), std::string::npos) << header;
  EXPECT_NE(header.find("'shape': (30, 40)"), std::string::npos) << header;
  EXPECT_EQ((10 + header.size()) % 64, 0u);
  ASSERT_EQ(counts.size(), 1200u);
  // The plain loop, pixel by pixel: row 0 at the top.
  const double s = 4.0 / (1.25 * 30);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) {
      const double cx = -0.5 + (x + 0.5 - 20) * s, cy = 0.25 + (15 - y - 0.5) * s;
      double zx = 0, zy = 0;
      std::uint32_t n = 0;
      for (; n < 100 && zx * zx + zy * zy <= 4; ++n) {
        const double t = zx * zx - zy * zy + cx;
        zy = 2 * zx * zy + cy;
        zx = t;
      }
      const std::uint32_t expected = zx * zx + zy * zy > 4 ? n : 4294967295u;
      EXPECT_EQ(counts[y * 40 + x], expected) << x << "," << y;
    }
  }
}

TEST(MandelbrotCli, LocationFileInAndOut) {
  const std::string png = scratch_path("mandel_loc.png"), loc = scratch_path("mandel_loc.txt");
  CliRun run = run_glint({"mandelbrot", "--location", location_file("1e14.txt"), "--size", "32x24", "--smooth", "-o",
                          png, "--write-location", loc});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const std::string written = read_bytes(loc);
  EXPECT_NE(written.find("Re: -1.759817130804847813610825010561798238243999999999999999999800\n"), std::string::npos);
  EXPECT_NE(written.find("Zoom: 1.00e014\n"), std::string::npos);
  EXPECT_NE(written.find("Iterations: 4036\n"), std::string::npos);
  // The written file reads back to the same image.
  const std::string again = scratch_path("mandel_loc_again.png");
  run = run_glint({"mandelbrot", "--location", loc, "--size", "32x24", "--smooth", "-o", again});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_EQ(read_bytes(png), read_bytes(again));
}

TEST(MandelbrotCli, SameBytesForAnyThreadCount) {
  for (const std::vector<std::string>& view :
       {std::vector<std::string>{"--re", "-0.75", "--im", "0", "--zoom", "1", "--iterations", "300"},
        std::vector<std::string>{"--location", location_file("5e113.txt")}}) {
    std::vector<std::string> outputs;
    for (const char* threads : {"1", "2"}) {
      const std::string png = scratch_path(std::string("mandel_threads") + threads + ".png");
      const std::string npy = scratch_path(std::string("mandel_threads") + threads + ".npy");
      std::vector<std::string> args{"mandelbrot", "--size", "48x36", "--smooth", "--threads",
                                    threads,      "-o",     png,     "--counts", npy};
      args.insert(args.end(), view.begin(), view.end());
      CliRun run = run_glint(args);
      ASSERT_EQ(run.exit_status, 0) << run.err;
      outputs.push_back(read_bytes(png) + read_bytes(npy));
    }
    EXPECT_EQ(outputs[0], outputs[1]);
  }
}

TEST(MandelbrotCli, JuliaSixteenBitAndColorings) {
  const std::string png = scratch_path("julia16.png");
  CliRun run = run_glint({"julia", "--c", "-1,0", "--zoom", "1.5", "--size", "30x20", "--depth", "16", "--equalize",
                          "--distance", "--palette", "ocean", "-o", png});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  auto image = read_png(png);
  ASSERT_TRUE(image.ok());
  ASSERT_TRUE(std::holds_alternative<Image16>(*image));
  EXPECT_EQ(std::get<Image16>(*image).width, 30);
  run = run_glint({"julia", "--c", "-0.8,0.156", "--formula", "minus", "--power", "3", "--size", "20x20", "-o", png});
  EXPECT_EQ(run.exit_status, 0) << run.err;
}

TEST(MandelbrotCli, FramesFromTheViewOut) {
  const std::string base = scratch_path("zoomseq.png");
  for (int i = 0; i < 3; ++i) std::remove(scratch_path("zoomseq-000" + std::to_string(i) + ".png").c_str());
  CliRun run = run_glint({"mandelbrot", "--location", location_file("1e14.txt"), "--iterations", "2000", "--size",
                          "24x16", "--frames", "3", "-o", base, "--write-location", scratch_path("zoomseq.txt")});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(exists(scratch_path("zoomseq-000" + std::to_string(i) + ".png"))) << i;
  EXPECT_NE(read_bytes(scratch_path("zoomseq-0001.txt")).find("Zoom: 1.000000000000000e7"), std::string::npos);
  EXPECT_NE(read_bytes(scratch_path("zoomseq-0002.txt")).find("Zoom: 1.000000000000000e0"), std::string::npos);
}

TEST(MandelbrotCli, BadInputIsExitTwoWithOneLine) {
  const std::string png = scratch_path("mandel_bad.png");
  const std::vector<std::vector<std::string>> cases = {
      {"mandelbrot", "--re", "-0.7x5", "-o", png},
      {"mandelbrot", "--im", "abc", "-o", png},
      {"mandelbrot", "--zoom", "0", "-o", png},
      {"mandelbrot", "--zoom", "-1e10", "-o", png},
      {"mandelbrot", "--zoom", "1e", "-o", png},
      {"mandelbrot", "--iterations", "0", "-o", png},
      {"mandelbrot", "--size", "1000000x1000000", "-o", png},
      {"mandelbrot", "--size", "12", "-o", png},
      {"mandelbrot", "--formula", "times", "-o", png},
      {"mandelbrot", "--palette", "nope", "-o", png},
      {"mandelbrot", "--power", "1", "-o", png},
      {"mandelbrot", "--depth", "12", "-o", png},
      {"mandelbrot", "--location", scratch_path("no-such-location.txt"), "-o", png},
      {"mandelbrot", "--location", location_file("1e14.txt"), "--zoom", "5", "-o", png},
      {"mandelbrot", "--bands", "--smooth", "-o", png},
      {"mandelbrot", "--bands", "--equalize", "-o", png},
      {"julia", "--c", "1;2", "-o", png},
      {"julia", "-o", png},
      {"mandelbrot"},
  };
  for (const auto& args : cases) {
    std::remove(png.c_str());
    CliRun run = run_glint(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(run.exit_status, 2) << joined << "\n" << run.err;
    EXPECT_EQ(run.err.rfind("glint: ", 0), 0u) << joined << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << joined << run.err;
    EXPECT_FALSE(exists(png)) << joined;
  }
}

TEST(MandelbrotCli, BadLocationFileNamesItsLine) {
  const std::string loc = scratch_path("bad_location.txt");
  {
    std::ofstream out(loc);
    out << "Re: -0.75\nIm: 0.1.2\nZoom: 1\n";
  }
  CliRun run = run_glint({"mandelbrot", "--location", loc, "-o", scratch_path("mandel_bad2.png")});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("bad_location.txt:2"), std::string::npos) << run.err;
}

// The glint binary next to this test's build tree, for a run we signal.
std::string glint_binary() {
  if (const char* env = std::getenv("GLINT_CLI"); env != nullptr && *env != '\0') return env;
  char self[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  std::string dir = std::string(self, n > 0 ? static_cast<std::size_t>(n) : 0);
  dir = dir.substr(0, dir.find_last_of('/'));  // .../tests/cli
  return dir + "/../../apps/glint/glint";
}

TEST(MandelbrotCli, InterruptLeavesNoFile) {
  const std::string png = scratch_path("mandel_interrupted.png");
  std::remove(png.c_str());
  const std::string binary = glint_binary();
  const pid_t child = fork();
  if (child == 0) {
    const int devnull = open("/dev/null", O_RDWR);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(binary.c_str(), binary.c_str(), "mandelbrot", "--location", location_file("1e50.txt").c_str(), "--size",
          "2048x2048", "-o", png.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Its temporary file exists from before the render starts: then glint is
  // ready for the signal (under the sanitizers, start-up alone takes a while).
  auto temporary_exists = [&] {
    for (const auto& entry : std::filesystem::directory_iterator(output_dir()))
      if (entry.path().filename().string().rfind("mandel_interrupted.png.tmp", 0) == 0) return true;
    return false;
  };
  for (int waited_ms = 0; !temporary_exists() && waited_ms < 60000; waited_ms += 10)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(temporary_exists()) << "glint did not start rendering";
  kill(child, SIGINT);
  int status = 0;
  const auto start = std::chrono::steady_clock::now();
  while (waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(20)) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      FAIL() << "glint did not stop within 20 s of SIGINT";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_FALSE(exists(png));
  EXPECT_FALSE(temporary_exists());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}


TEST(MandelbrotCli, DefaultColouringIsTheViewsRangeAndBandsStayReachable) {
  // The default: the smooth counts over the view's range, one pass through
  // the palette; --bands the course's palette[n mod 256]; --cycle alone
  // smooth cycling, the same picture as --smooth --cycle.
  auto render = [](const std::string& name, std::vector<std::string> flags) {
    const std::string png = scratch_path(name + ".png");
    std::vector<std::string> args{"mandelbrot", "--location", location_file("1e14.txt"), "--size", "48x32", "-o", png};
    args.insert(args.end(), flags.begin(), flags.end());
    const CliRun run = run_glint(args);
    EXPECT_EQ(run.exit_status, 0) << run.err;
    return read_bytes(png);
  };
  const std::string default_colours = render("colour_default", {});
  const std::string bands = render("colour_bands", {"--bands"});
  EXPECT_NE(default_colours, bands);
  EXPECT_EQ(render("colour_cycle", {"--cycle", "40"}), render("colour_smooth_cycle", {"--smooth", "--cycle", "40"}));
  EXPECT_NE(render("colour_bands_cycle", {"--bands", "--cycle", "40"}), bands);
  const CliRun both = run_glint({"mandelbrot", "--bands", "--smooth", "-o", scratch_path("colour_both.png")});
  EXPECT_EQ(both.err, "glint: mandelbrot: --bands: cannot be combined with smooth or equalised colouring\n");
}

}  // namespace
}  // namespace glint::test
