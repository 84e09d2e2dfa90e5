// How every command writes its outputs: links followed, streams (standard
// output, FIFOs, devices) written directly, modes and hard links kept,
// read-only files refused, a full disk named in one line, all outputs or
// none, and no temporary file left after SIGINT, SIGTERM or SIGHUP. Device
// nodes are private ones made with mknod in the test's own folder, never
// the real /dev; without the privilege those tests skip.
#include <algorithm>
#include <cstdlib>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <glint/core/file.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;

const std::string png_signature = "\x89PNG\r\n\x1a\n";

// A small, quick picture: the whole Mandelbrot set at 16 x 16.
std::vector<std::string> small_mandelbrot(const std::string& output) {
  return {"mandelbrot", "--size", "16x16", "-q", "-o", output};
}

std::string contents(const std::string& path) {
  auto text = read_file(path);
  return text ? *text : std::string();
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

std::string device_node(const std::string& dir, const std::string& name, unsigned minor) {
  const std::string path = dir + "/" + name;
  return ::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0 ? path : std::string();
}

TEST(Outputs, DashIsStandardOutput) {
  const CliRun run = run_glint(small_mandelbrot("-"));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(starts_with(run.out, png_signature));
  EXPECT_EQ(run.err, "");
}

// A command whose output can be standard output, and the start of the text
// summary it prints (empty: it prints none).
struct StreamCase {
  const char* name;
  std::vector<std::string> (*command)(const std::string& output);
  const char* summary;
  const char* file = "out.png";  // the file it writes instead
};

class DashOutput : public testing::TestWithParam<StreamCase> {};

// `-o -` writes the same bytes as a file would, and nothing else: the
// summary that goes to standard output beside a file goes to standard error.
TEST_P(DashOutput, IsByteIdenticalToTheFileAndHoldsNoSummary) {
  const StreamCase& c = GetParam();
  const std::string dir = fresh_folder(std::string("outputs-dash-") + c.name);
  const std::string file = dir + "/" + c.file;
  const CliRun to_file = run_glint(c.command(file));
  ASSERT_EQ(to_file.exit_status, 0) << to_file.err;
  const CliRun to_stdout = run_glint(c.command("-"));
  ASSERT_EQ(to_stdout.exit_status, 0) << to_stdout.err;
  const std::string expected = contents(file);
  ASSERT_FALSE(expected.empty());
  EXPECT_TRUE(to_stdout.out == expected) << "standard output differs from the file: " << to_stdout.out.size()
                                         << " bytes against " << expected.size();
  EXPECT_TRUE(starts_with(to_file.out, c.summary)) << to_file.out;
  EXPECT_TRUE(starts_with(to_stdout.err, c.summary)) << to_stdout.err;
}

std::vector<std::string> curve_svg(const std::string& output) {
  return {"curve", "koch", "--depth", "3", "--format", "svg", "-o", output};
}
std::vector<std::string> curve_png(const std::string& output) {
  return {"curve", "dragon", "--depth", "6", "--size", "64", "--format", "png", "-o", output};
}
std::vector<std::string> profile_csv(const std::string& output) {
  return {"profile", "--points", "65", "--format", "csv", "-o", output};
}
std::vector<std::string> terrain_heightmap(const std::string& output) {
  return {"terrain", "--size", "33", "--heightmap", output};
}
std::vector<std::string> terrain_view(const std::string& output) {
  return {"terrain", "--size", "17", "--image-size", "32x24", "-o", output};
}
std::vector<std::string> render_png(const std::string& output) {
  return {"render", source_dir() + "/examples/showcase.json", "--size", "32x24", "-o", output};
}

INSTANTIATE_TEST_SUITE_P(
    EveryCommand, DashOutput,
    testing::Values(StreamCase{"curve_svg", curve_svg, "koch: segment initiator", "out.svg"},
                    StreamCase{"curve_png", curve_png, "koch: segment initiator, dragon generator"},
                    StreamCase{"profile_csv", profile_csv, "midpoint", "out.csv"},
                    StreamCase{"terrain_heightmap", terrain_heightmap, "terrain: "},
                    StreamCase{"terrain_view", terrain_view, "terrain: "},
                    StreamCase{"mandelbrot", small_mandelbrot, ""}, StreamCase{"render", render_png, ""}),
    [](const testing::TestParamInfo<StreamCase>& param) { return std::string(param.param.name); });

TEST(Outputs, DashNeedsAFormatWhereTheNameGivesIt) {
  const CliRun run = run_glint({"curve", "koch", "-o", "-"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("curve: -o: standard output has no extension: give --format svg, png or csv"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.out, "");
}

TEST(Outputs, SymbolicLinkWritesItsTarget) {
  const std::string dir = fresh_folder("outputs-link");
  ASSERT_TRUE(write_text_file(dir + "/target.png", "old"));
  fs::create_symlink("target.png", dir + "/link.png");
  const CliRun run = run_glint(small_mandelbrot(dir + "/link.png"));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(fs::is_symlink(dir + "/link.png"));
  EXPECT_TRUE(starts_with(contents(dir + "/target.png"), png_signature));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"link.png", "target.png"}));
}

TEST(Outputs, ModeAndHardLinksAreKept) {
  const std::string dir = fresh_folder("outputs-mode");
  ASSERT_TRUE(write_text_file(dir + "/a.png", "old"));
  ASSERT_EQ(::chmod((dir + "/a.png").c_str(), 0600), 0);
  fs::create_hard_link(dir + "/a.png", dir + "/b.png");
  const CliRun run = run_glint(small_mandelbrot(dir + "/a.png"));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  struct stat info {};
  ASSERT_EQ(::stat((dir + "/a.png").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0600u);
  EXPECT_EQ(info.st_nlink, 2u);
  EXPECT_TRUE(starts_with(contents(dir + "/b.png"), png_signature));
  EXPECT_EQ(contents(dir + "/a.png"), contents(dir + "/b.png"));
}

TEST(Outputs, ReadOnlyFileIsRefused) {
  const std::string dir = fresh_folder("outputs-readonly");
  const std::string path = dir + "/keep.png";
  ASSERT_TRUE(write_text_file(path, "precious"));
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  const CliRun run = run_glint(small_mandelbrot(path));
  EXPECT_EQ(run.exit_status, 1);
  EXPECT_EQ(run.err,
            "glint: mandelbrot: " + path + ": is read-only; glint does not replace a file without write permission\n");
  EXPECT_EQ(contents(path), "precious");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"keep.png"});
}

TEST(Outputs, FifoIsWrittenDirectly) {
  const std::string fifo = fresh_folder("outputs-fifo") + "/pipe.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::FILE* in = std::fopen(fifo.c_str(), "rb");
    if (in == nullptr) return;
    char buffer[4096];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, in)) > 0) received.append(buffer, got);
    std::fclose(in);
  });
  const CliRun run = run_glint(small_mandelbrot(fifo));
  reader.join();
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(starts_with(received, png_signature));
  struct stat info {};
  ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
}

TEST(Outputs, DeviceIsWrittenNotReplaced) {
  const std::string dir = fresh_folder("outputs-device");
  const std::string null = device_node(dir, "null.png", 3);
  if (null.empty()) GTEST_SKIP() << "mknod needs CAP_MKNOD (the suite runs as root)";
  const CliRun run = run_glint(small_mandelbrot(null));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  struct stat info {};
  ASSERT_EQ(::lstat(null.c_str(), &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"null.png"});
}

TEST(Outputs, FullDiskIsOneLineWithTheCause) {
  const std::string full = device_node(fresh_folder("outputs-full"), "full.png", 7);
  if (full.empty()) GTEST_SKIP() << "mknod needs CAP_MKNOD (the suite runs as root)";
  const CliRun run = run_glint(small_mandelbrot(full));
  EXPECT_EQ(run.exit_status, 1);
  EXPECT_EQ(run.err, "glint: mandelbrot: " + full + ": no space left on device\n");
}

TEST(Outputs, EveryPathIsCheckedBeforeTheWork) {
  const std::string dir = fresh_folder("outputs-check");
  CliRun run =
      run_glint({"mandelbrot", "--size", "16x16", "-q", "-o", dir + "/m.png", "--counts", dir + "/nodir/c.npy"});
  EXPECT_EQ(run.exit_status, 1);
  EXPECT_NE(run.err.find(dir + "/nodir/c.npy"), std::string::npos) << run.err;
  run = run_glint({"terrain", "--size", "65", "--heightmap", dir + "/h.png", "--texture", dir + "/t.png", "--mesh",
                   dir + "/nodir/m.obj"});
  EXPECT_EQ(run.exit_status, 1);
  EXPECT_NE(run.err.find(dir + "/nodir/m.obj"), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");  // it stopped before generating anything
  EXPECT_TRUE(names_in(dir).empty()) << names_in(dir).front();
}

TEST(Outputs, AllOutputsOrNone) {
  const std::string dir = fresh_folder("outputs-none");
  const std::string full = device_node(dir, "full.png", 7);
  if (full.empty()) GTEST_SKIP() << "mknod needs CAP_MKNOD (the suite runs as root)";
  const CliRun run = run_glint(
      {"terrain", "--size", "65", "--heightmap", dir + "/h.png", "--texture", full, "--mesh", dir + "/m.obj"});
  EXPECT_EQ(run.exit_status, 1);
  EXPECT_EQ(run.err, "glint: " + full + ": no space left on device\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"full.png"});

  const CliRun written = run_glint({"terrain", "--size", "65", "--heightmap", dir + "/h.png", "--texture",
                                    dir + "/t.png", "--mesh", dir + "/m.obj"});
  ASSERT_EQ(written.exit_status, 0) << written.err;
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"full.png", "h.png", "m.mtl", "m.obj", "t.png"}));
}

// Waits until glint has reserved its outputs: their temporary files exist
// from before the work starts.
bool temporary_file_appears(const std::string& dir, int pid) {
  for (int waited_ms = 0; waited_ms < 60000; waited_ms += 10) {
    for (const std::string& name : names_in(dir))
      if (name.find(".tmp") != std::string::npos) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) != 0) return false;
    usleep(10000);
  }
  return false;
}

struct Interrupted {
  const char* name;
  int signal;
  std::vector<std::string> (*command)(const std::string& dir);
};

class OutputsOnSignal : public testing::TestWithParam<Interrupted> {};

TEST_P(OutputsOnSignal, RemovesTemporaryFilesAndExitsWith128PlusTheSignal) {
  const Interrupted& c = GetParam();
  const std::string dir = fresh_folder(std::string("outputs-signal-") + c.name);
  const int pid = start_glint(c.command(dir));
  ASSERT_TRUE(temporary_file_appears(dir, pid)) << "glint ended before reserving its outputs";
  ::kill(pid, c.signal);
  const int status = wait_for_exit(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << " instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 128 + c.signal);
  EXPECT_TRUE(names_in(dir).empty()) << names_in(dir).front();
}

std::vector<std::string> long_render(const std::string& dir) {
  return {"render",      source_dir() + "/examples/showcase.json", "--size", "2000x2000", "--samples", "4", "-o",
          dir + "/r.png"};
}
std::vector<std::string> long_mandelbrot(const std::string& dir) {
  return {"mandelbrot",  "--location",   source_dir() + "/tests/data/mandelbrot/1e50.txt",
          "--size",      "2048x2048",    "-q",
          "-o",          dir + "/m.png", "--counts",
          dir + "/m.npy"};
}
std::vector<std::string> long_terrain(const std::string& dir) {
  return {"terrain", "--size", "4097", "--method", "spectral", "--heightmap", dir + "/h.png", "-o", dir + "/v.png"};
}

// Under mpirun, which stops the other ranks when one fails, the root alone
// says so: a rank the launcher numbered above 0 (known from its environment
// before MPI starts) stops without a word, the root with its line.
TEST(OutputsOnSignal, OnlyTheLaunchersFirstRankSaysItWasStopped) {
  for (const char* rank : {"0", "1"}) {
    const std::string dir = fresh_folder(std::string("outputs-signal-rank-") + rank);
    const std::string error_path = scratch_path(std::string("outputs-signal-rank-") + rank + ".err");
    setenv("OMPI_COMM_WORLD_RANK", rank, 1);
    const int pid = start_glint(long_mandelbrot(dir), error_path);
    unsetenv("OMPI_COMM_WORLD_RANK");
    ASSERT_TRUE(temporary_file_appears(dir, pid)) << "glint ended before reserving its outputs";
    ::kill(pid, SIGTERM);
    const int status = wait_for_exit(pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << " instead of exiting";
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
    std::ifstream error_file(error_path);
    const std::string said((std::istreambuf_iterator<char>(error_file)), std::istreambuf_iterator<char>());
    if (std::string(rank) == "0")
      EXPECT_NE(said.find("glint: stopped by SIGTERM"), std::string::npos) << said;
    else
      EXPECT_EQ(said, "") << "rank " << rank;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryKind, OutputsOnSignal,
                         testing::Values(Interrupted{"render_int", SIGINT, long_render},
                                         Interrupted{"render_term", SIGTERM, long_render},
                                         Interrupted{"render_hup", SIGHUP, long_render},
                                         Interrupted{"mandelbrot_int", SIGINT, long_mandelbrot},
                                         Interrupted{"mandelbrot_term", SIGTERM, long_mandelbrot},
                                         Interrupted{"mandelbrot_hup", SIGHUP, long_mandelbrot},
                                         Interrupted{"terrain_int", SIGINT, long_terrain},
                                         Interrupted{"terrain_term", SIGTERM, long_terrain},
                                         Interrupted{"terrain_hup", SIGHUP, long_terrain}),
                         [](const testing::TestParamInfo<Interrupted>& param) {
                           return std::string(param.param.name);
                         });

}  // namespace
}  // namespace glint::test
