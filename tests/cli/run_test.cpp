// `glint run` end to end, on an example program linked against glint_gl
// (examples/gl/animation_timer.c: a timer animation with keys: space pauses,
// q quits) and on bad input.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glint/core/png.h>

#include "support/cli_runner.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;

const std::string animation = GLINT_GL_RUN_EXAMPLE;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = scratch_path(name);
  fs::remove_all(dir);
  return dir;
}

Image8 frame(const fs::path& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%04d.png", k);
  auto image = read_png_rgba8((dir / name).string());
  EXPECT_TRUE(image) << (dir / name);
  return image ? *image : Image8{};
}

TEST(RunCli, WritesTheRequestedFramesAtTheRequestedSize) {
  const fs::path dir = fresh_dir("run-frames");
  const CliRun run = run_glint({"run", animation, "--frames", "3", "--size", "64x48", "--output", dir.string()});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_EQ(run.out, "3 frames in " + dir.string() + "\n");
  const Image8 a = frame(dir, 0), b = frame(dir, 1), c = frame(dir, 2);
  EXPECT_EQ(a.width, 64);
  EXPECT_EQ(a.height, 48);
  EXPECT_NE(a.samples, b.samples);  // the animation moved between frames
  EXPECT_NE(b.samples, c.samples);
  EXPECT_FALSE(fs::exists(dir / "frame-0003.png"));
}

TEST(RunCli, ScriptedKeysReachTheKeyboardCallback) {
  // Space pauses the animation at the first tick: every later frame repeats the first.
  const fs::path dir = fresh_dir("run-keys");
  const CliRun run =
      run_glint({"run", animation, "--frames", "3", "--size", "40x30", "--keys", " ", "-o", dir.string()});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_EQ(frame(dir, 0).samples, frame(dir, 1).samples);
  EXPECT_EQ(frame(dir, 1).samples, frame(dir, 2).samples);
  // q quits the program (exit(0) in its callback) after the first frame.
  const fs::path quit = fresh_dir("run-quit");
  const CliRun q =
      run_glint({"run", animation, "--frames", "5", "--size", "40x30", "--keys", "q", "-o", quit.string()});
  ASSERT_EQ(q.exit_status, 0) << q.err;
  EXPECT_EQ(q.out, "1 frame in " + quit.string() + "\n");
}

void expect_refused(const CliRun& run, const std::string& part, int status) {
  EXPECT_EQ(run.exit_status, status) << run.err;
  EXPECT_EQ(run.err.rfind("glint: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(part), std::string::npos) << run.err;
}

TEST(RunCli, RefusesBadInput) {
  const std::string dir = fresh_dir("run-bad").string();
  expect_refused(run_glint({"run", animation, "--keys", "a<nope>", "-o", dir}), "--keys: unknown key <nope>", 2);
  expect_refused(run_glint({"run", animation, "--keys", "<left", "-o", dir}), "--keys: unclosed '<'", 2);
  expect_refused(run_glint({"run", animation, "--size", "0x10", "-o", dir}), "--size", 2);
  expect_refused(run_glint({"run", animation, "--size", "1000000x10", "-o", dir}), "over the limit", 2);
  expect_refused(run_glint({"run", scratch_path("no-such-program"), "-o", dir}), "no such program", 2);
  expect_refused(run_glint({"run", animation, "--frames", "0", "-o", dir}), "--frames", 2);
  EXPECT_FALSE(fs::exists(fs::path(dir) / "frame-0000.png"));
}

TEST(RunCli, ReportsProgramsThatFailOrDrawNothing) {
  const std::string dir = fresh_dir("run-fail").string();
  expect_refused(run_glint({"run", "/bin/false", "-o", dir}), "exited with status 1", 1);
  expect_refused(run_glint({"run", "/bin/true", "-o", dir}), "wrote no frame", 1);
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Waits until the program is writing a frame: its temporary file exists.
bool frame_being_written(const fs::path& dir, int pid) {
  for (int waited_ms = 0; waited_ms < 60000; waited_ms += 2) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.path().filename().string().find(".png.tmp") != std::string::npos) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) != 0) return false;
    usleep(2000);
  }
  return false;
}

class RunOnSignal : public testing::TestWithParam<int> {};

// The signal goes to glint alone (not to its process group, as Ctrl-C
// would): glint passes it on to the program, waits for it to end, removes the
// frame it was writing and exits with 128 + the signal.
TEST_P(RunOnSignal, ForwardsTheSignalAndLeavesNoTemporaryFrame) {
  const int signal = GetParam();
  const fs::path dir = fresh_dir("run-signal-" + std::to_string(signal));
  fs::create_directories(dir);
  const int pid = start_glint({"run", animation, "--frames", "100000", "--size", "1024x1024", "-o", dir.string()});
  ASSERT_TRUE(frame_being_written(dir, pid)) << "glint run ended before writing a frame";
  ::kill(pid, signal);
  const int status = wait_for_exit(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << " instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
  const std::vector<std::string> names = names_in(dir);
  for (const std::string& name : names) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
  // The program ended with glint: no frame is written afterwards.
  usleep(500000);
  EXPECT_EQ(names_in(dir), names);
}

INSTANTIATE_TEST_SUITE_P(StoppingSignals, RunOnSignal, testing::Values(SIGINT, SIGTERM, SIGHUP),
                         [](const testing::TestParamInfo<int>& param) {
                           return std::string(sigabbrev_np(param.param));
                         });

}  // namespace
}  // namespace glint::test
